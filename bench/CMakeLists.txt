find_package(benchmark REQUIRED)
file(GLOB PROPWAVE_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_executable(propwave_bench ${PROPWAVE_BENCH_SOURCES})
target_link_libraries(propwave_bench PRIVATE propwave_lib benchmark::benchmark propwave_warnings)
target_compile_definitions(propwave_bench PRIVATE
  PROPWAVE_SOURCE_DIR="${CMAKE_SOURCE_DIR}" PROPWAVE_SHARED_DIR="${PROPWAVE_SHARED_DIR}")

# Studies that print tables for the docs (not timed benchmarks).
add_executable(propwave_surrogate_study surrogate_study.cpp)
target_link_libraries(propwave_surrogate_study PRIVATE propwave_lib propwave_warnings)
target_compile_definitions(propwave_surrogate_study PRIVATE PROPWAVE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# The propwave library: the method's steps as modules (see docs/architecture.md).
execute_process(COMMAND git describe --always --dirty --tags
                WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE PROPWAVE_GIT_DESCRIBE OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET)
if(NOT PROPWAVE_GIT_DESCRIBE)
  set(PROPWAVE_GIT_DESCRIBE "unknown")
endif()
configure_file(propwave/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/propwave/version.hpp @ONLY)

file(GLOB_RECURSE PROPWAVE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/propwave/*.cpp)
add_library(propwave_lib STATIC ${PROPWAVE_SOURCES})
target_include_directories(propwave_lib PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(propwave_lib
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json fmt::fmt tomlplusplus::tomlplusplus
         Threads::Threads
  PRIVATE propwave_warnings)
set_target_properties(propwave_lib PROPERTIES OUTPUT_NAME propwave)
# Complex arithmetic in the seakeeping kernels without the inf/NaN recovery of __muldc3 and
# __divdc3 (several times faster; no infinite or NaN complex values occur there).
target_compile_options(propwave_lib PRIVATE -fcx-limited-range)
# The Biot-Savart loops carry '#pragma omp simd' (vectorisation only, no threads); without
# errno from sqrt the loop can vectorise.
target_compile_options(propwave_lib PRIVATE -fopenmp-simd -fno-math-errno)

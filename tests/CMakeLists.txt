find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB PROPWAVE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(propwave_tests ${PROPWAVE_TEST_SOURCES})
target_link_libraries(propwave_tests PRIVATE propwave_lib GTest::gtest GTest::gtest_main propwave_warnings)
target_compile_definitions(propwave_tests PRIVATE
  PROPWAVE_SHARED_DIR="${PROPWAVE_SHARED_DIR}"
  PROPWAVE_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  PROPWAVE_BINARY="$<TARGET_FILE:propwave>")
add_dependencies(propwave_tests propwave)
gtest_discover_tests(propwave_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

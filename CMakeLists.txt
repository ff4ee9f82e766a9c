cmake_minimum_required(VERSION 3.25)
project(propwave VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Propeller performance under wave-induced heave and pitch")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(PROPWAVE_BUILD_TESTS "Build the test suite" ON)
option(PROPWAVE_BUILD_BENCH "Build the benchmarks" ON)
option(PROPWAVE_WERROR "Treat warnings as errors" OFF)

# Reference data lives beside the checkout (../shared); tests read it from there.
set(PROPWAVE_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" CACHE PATH "Reference data directory")

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(fmt REQUIRED)
find_package(Threads REQUIRED)

include(cmake/warnings.cmake)
include(cmake/python.cmake)

add_subdirectory(src)
add_subdirectory(app)

if(PROPWAVE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PROPWAVE_BUILD_BENCH)
  add_subdirectory(bench)
endif()

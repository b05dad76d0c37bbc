cmake_minimum_required(VERSION 3.25)
project(trustfly VERSION 0.1.0 LANGUAGES C CXX)

# Release by default: the simulation and the DDS loop are measured, not just run.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(TRUSTFLY_BUILD_TESTS "Build the test suite" ON)
option(TRUSTFLY_BUILD_BENCH "Build the benchmarks" ON)

find_package(CycloneDDS REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(spdlog REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)  # every --json output (libs/core json_text.hpp)
find_package(Ceres REQUIRED)  # Levenberg-Marquardt training of the FNN baseline (libs/fnn)
if(TRUSTFLY_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
endif()
if(TRUSTFLY_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()

include(cmake/TrustflyTargets.cmake)

add_subdirectory(idl)
add_subdirectory(libs)
add_subdirectory(services)
add_subdirectory(foreign)  # Fast DDS participant; option TRUSTFLY_BUILD_FOREIGN (default ON) in foreign/CMakeLists.txt
if(TRUSTFLY_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(TRUSTFLY_BUILD_BENCH)
  add_subdirectory(bench)
endif()

install(DIRECTORY configs/ DESTINATION share/trustfly/configs)
install(DIRECTORY deploy/ DESTINATION share/trustfly/deploy)

# The fuzz build: the libraries under test and the fuzz targets with clang, libFuzzer and
# the address and undefined-behaviour sanitizers, in its own build directory (the main
# build is gcc).
# Configured and run by tests/fuzz/run-fuzz.sh.
cmake_minimum_required(VERSION 3.25)
project(trustfly_fuzz LANGUAGES C CXX)  # C: the idlc-generated type descriptors
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "the fuzz build needs clang (libFuzzer); got ${CMAKE_CXX_COMPILER_ID}")
endif()
get_filename_component(ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../../.. ABSOLUTE)

set(SANITIZE -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
file(GLOB MCAP_SOURCES CONFIGURE_DEPENDS ${ROOT}/libs/mcap/src/*.cpp)
add_library(mcap_sanitized STATIC ${MCAP_SOURCES})
target_include_directories(mcap_sanitized PUBLIC ${ROOT}/libs/mcap/include)
target_compile_options(mcap_sanitized PRIVATE -O1 -g ${SANITIZE} -fsanitize=fuzzer-no-link)
target_link_options(mcap_sanitized PUBLIC ${SANITIZE})

add_executable(mcap_reader_fuzz ${ROOT}/tests/fuzz/mcap_reader_fuzz.cpp)
target_compile_options(mcap_reader_fuzz PRIVATE -O1 -g ${SANITIZE} -fsanitize=fuzzer)
target_link_options(mcap_reader_fuzz PRIVATE -fsanitize=fuzzer)
target_link_libraries(mcap_reader_fuzz PRIVATE mcap_sanitized)

add_executable(mcap_seed_corpus ${ROOT}/tests/fuzz/mcap_seed_corpus.cpp)
target_compile_options(mcap_seed_corpus PRIVATE -O1 -g ${SANITIZE})
target_link_libraries(mcap_seed_corpus PRIVATE mcap_sanitized)

# What a service does with a sample's bytes (every table type), and the YAML loaders.
find_package(CycloneDDS REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(spdlog REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Ceres REQUIRED)
idlc_generate(TARGET idl_sanitized_generated FILES ${ROOT}/idl/trustfly.idl WARNINGS no-implicit-extensibility)
set(LOADER_LIBS config deploy scenario sim dynamics sensors estimation disturbance control trajectory bridge math esn fnn params
    core)
set(LOADER_SOURCES)
set(LOADER_INCLUDES)
foreach(lib ${LOADER_LIBS})
  file(GLOB lib_sources CONFIGURE_DEPENDS ${ROOT}/libs/${lib}/src/*.cpp)
  list(APPEND LOADER_SOURCES ${lib_sources})
  list(APPEND LOADER_INCLUDES ${ROOT}/libs/${lib}/include)
endforeach()
# libs/dds: the codec, the table and the refusal counter (no participants here).
foreach(f error.cpp types.cpp topic_table.cpp cdr_codec.cpp wire_refusals.cpp)
  list(APPEND LOADER_SOURCES ${ROOT}/libs/dds/src/${f})
endforeach()
list(APPEND LOADER_INCLUDES ${ROOT}/libs/dds/include)
add_library(trustfly_sanitized STATIC ${LOADER_SOURCES})
target_include_directories(trustfly_sanitized PUBLIC ${LOADER_INCLUDES})
target_compile_options(trustfly_sanitized PRIVATE -O1 -g ${SANITIZE} -fsanitize=fuzzer-no-link)
target_link_options(trustfly_sanitized PUBLIC ${SANITIZE})
target_link_libraries(trustfly_sanitized PUBLIC idl_sanitized_generated CycloneDDS::ddsc Eigen3::Eigen spdlog::spdlog
                      yaml-cpp Ceres::ceres)

foreach(target wire_decode_fuzz config_loader_fuzz)
  add_executable(${target} ${ROOT}/tests/fuzz/${target}.cpp)
  target_compile_options(${target} PRIVATE -O1 -g ${SANITIZE} -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${target} PRIVATE trustfly_sanitized)
endforeach()
add_executable(wire_seed_corpus ${ROOT}/tests/fuzz/wire_seed_corpus.cpp)
target_compile_options(wire_seed_corpus PRIVATE -O1 -g ${SANITIZE})
target_link_libraries(wire_seed_corpus PRIVATE trustfly_sanitized)

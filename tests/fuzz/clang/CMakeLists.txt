# The fuzz build: libs/mcap and the fuzz target with clang, libFuzzer and the address and
# undefined-behaviour sanitizers, in its own build directory (the main build is gcc).
# Configured and run by tests/fuzz/run-fuzz.sh.
cmake_minimum_required(VERSION 3.25)
project(trustfly_fuzz LANGUAGES CXX)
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

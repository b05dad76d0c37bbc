# Helpers that keep every target's flags identical.

# Warnings on for our own code only (generated code and third-party headers stay quiet).
function(trustfly_warnings target)
  target_compile_options(${target} PRIVATE
    $<$<COMPILE_LANGUAGE:CXX>:-Wno-restrict -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Woverloaded-virtual -Wconversion -Wno-sign-conversion>)
endfunction()

# trustfly_library(NAME <name> SOURCES ... DEPS ...)
# Creates trustfly_<name> with alias trustfly::<name>, public include dir libs/<name>/include.
function(trustfly_library)
  cmake_parse_arguments(ARG "" "NAME" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  set(target trustfly_${ARG_NAME})
  if(ARG_SOURCES)
    add_library(${target} STATIC ${ARG_SOURCES})
    target_include_directories(${target} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
    target_link_libraries(${target} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
    trustfly_warnings(${target})
  else()
    add_library(${target} INTERFACE)
    target_include_directories(${target} INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
    target_link_libraries(${target} INTERFACE ${ARG_DEPS})
  endif()
  add_library(trustfly::${ARG_NAME} ALIAS ${target})
endfunction()

# trustfly_test(NAME <name> SOURCES ... DEPS ... [LABELS ...] [TIMEOUT s])
# One GoogleTest executable registered with CTest as one test (gtest filters stay usable).
function(trustfly_test)
  cmake_parse_arguments(ARG "" "NAME;TIMEOUT" "SOURCES;DEPS;LABELS" ${ARGN})
  add_executable(${ARG_NAME} ${ARG_SOURCES})
  target_link_libraries(${ARG_NAME} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main)
  trustfly_warnings(${ARG_NAME})
  add_test(NAME ${ARG_NAME} COMMAND ${ARG_NAME})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  set_tests_properties(${ARG_NAME} PROPERTIES TIMEOUT ${ARG_TIMEOUT}
    LABELS "${ARG_LABELS}"
    ENVIRONMENT "TRUSTFLY_SOURCE_DIR=${PROJECT_SOURCE_DIR};TRUSTFLY_BINARY_DIR=${PROJECT_BINARY_DIR}")
endfunction()

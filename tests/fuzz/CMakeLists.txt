# The fuzz targets run as CTest tests (label fuzz): run-fuzz.sh builds them with clang +
# libFuzzer in its own directory and fuzzes one target for a bounded time with a fixed
# seed. They share that build directory, hence the resource lock.
find_program(TRUSTFLY_FUZZ_CLANG NAMES clang++-14 clang++)
if(TRUSTFLY_FUZZ_CLANG)
  foreach(pair "mcap_reader_fuzz;mcap" "config_loader_fuzz;config" "wire_decode_fuzz;wire")
    list(GET pair 0 name)
    list(GET pair 1 target)
    add_test(NAME ${name}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run-fuzz.sh --target ${target} --time 30 --seed 1 --jobs 2
                     --build-dir ${CMAKE_BINARY_DIR}/fuzz)
    set_tests_properties(${name} PROPERTIES LABELS fuzz TIMEOUT 1200 RESOURCE_LOCK trustfly_fuzz_build)
  endforeach()
else()
  message(WARNING "clang++ not found: the fuzz tests (tests/fuzz) are not registered; scripts/install-deps installs clang")
endif()

# The MCAP reader fuzz target runs as a CTest test (label fuzz): run-fuzz.sh builds it with
# clang + libFuzzer in its own directory and fuzzes for a bounded time with a fixed seed.
find_program(TRUSTFLY_FUZZ_CLANG NAMES clang++-14 clang++)
if(TRUSTFLY_FUZZ_CLANG)
  add_test(NAME mcap_reader_fuzz
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run-fuzz.sh --time 60 --seed 1 --jobs 2
                   --build-dir ${CMAKE_BINARY_DIR}/fuzz)
  set_tests_properties(mcap_reader_fuzz PROPERTIES LABELS fuzz TIMEOUT 900)
else()
  message(WARNING "clang++ not found: the MCAP fuzz test (tests/fuzz) is not registered; scripts/install-deps installs clang")
endif()

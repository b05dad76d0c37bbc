# The shared --json writer (libs/core json_text.hpp).
trustfly_test(NAME core_json_test SOURCES json_text_test.cpp DEPS trustfly::core LABELS unit)

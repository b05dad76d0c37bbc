# Sensor models: noise statistics against the datasheet conventions, bias walks,
# latency and dropouts of fixes, presets, validation, determinism.
trustfly_test(NAME sensors_test
  SOURCES sensor_suite_test.cpp
  DEPS trustfly::sensors trustfly::math)

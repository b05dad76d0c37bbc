# DDS Security: the PKI library on its own, then secured sets of real services attacked
# by real processes (docs/security.md).
trustfly_test(NAME security_policy_test SOURCES policy_test.cpp DEPS trustfly::security trustfly::dds)

add_executable(intruder intruder.cpp)
target_link_libraries(intruder PRIVATE trustfly::dds trustfly::service CLI11::CLI11)
trustfly_warnings(intruder)

add_test(NAME security_test
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/security_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} $<TARGET_FILE:intruder>)
set_tests_properties(security_test PROPERTIES TIMEOUT 400 LABELS integration RUN_SERIAL TRUE)

# DDS Security: the PKI library on its own, then secured sets of real services attacked
# by real processes (docs/security.md).
trustfly_test(NAME security_policy_test SOURCES policy_test.cpp DEPS trustfly::security trustfly::dds)

add_executable(intruder intruder.cpp)
target_link_libraries(intruder PRIVATE trustfly::dds trustfly::service CLI11::CLI11)
trustfly_warnings(intruder)

# The builtin access-control plugin with its local checks removed (a patched attacker).
# Linked by file: the imported plugin target's link interface names OpenSSL::SSL, which
# would need find_package(OpenSSL) where CycloneDDS is found.
get_target_property(tf_builtin_access_control CycloneDDS::dds_security_ac LOCATION)
add_library(local_checks_removed_ac MODULE local_checks_removed_ac.cpp)
target_link_libraries(local_checks_removed_ac PRIVATE CycloneDDS::ddsc ${tf_builtin_access_control})
trustfly_warnings(local_checks_removed_ac)
add_dependencies(intruder local_checks_removed_ac)

add_test(NAME security_test
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/security_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} $<TARGET_FILE:intruder>
          $<TARGET_FILE:local_checks_removed_ac>)
set_tests_properties(security_test PROPERTIES TIMEOUT 400 LABELS integration RUN_SERIAL TRUE)

# Multi-process tests: real service executables over real DDS (loopback), pinned to cores.
trustfly_test(NAME lockstep_equivalence_test SOURCES lockstep_equivalence_test.cpp DEPS trustfly::scenario
              LABELS integration TIMEOUT 300)
add_dependencies(lockstep_equivalence_test trustfly-plant trustfly-disturbance trustfly-controller)

# `trustfly sim --out` MCAP logs and `trustfly report` (run the CLI as a user would).
trustfly_test(NAME sim_out_test SOURCES sim_out_test.cpp DEPS trustfly::recording trustfly::mcap trustfly::dds
              LABELS integration TIMEOUT 300)
add_dependencies(sim_out_test trustfly)

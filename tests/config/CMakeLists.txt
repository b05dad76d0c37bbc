trustfly_test(NAME config_test SOURCES yaml_node_test.cpp fields_test.cpp DEPS trustfly::config)

# Checked YAML access (file:line errors, unknown keys, ranges). Used by loaders only;
# the math libraries never see YAML.
trustfly_library(NAME config SOURCES src/yaml_node.cpp DEPS yaml-cpp trustfly::params)

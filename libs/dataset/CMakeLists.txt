# Ch. 3 data sets: the pilot-like trajectory generator, data-set files and the (3.1)
# feature/label table. Pure computation (no DDS); the MCAP recording lives in the CLI.
trustfly_library(NAME dataset
  SOURCES src/pilot_trajectory.cpp src/feature_table.cpp src/table_csv.cpp src/dataset_spec.cpp
          src/stick_trajectory.cpp src/dataset_statistics.cpp
  DEPS trustfly::trajectory trustfly::sim trustfly::scenario trustfly::config trustfly::params trustfly::math)

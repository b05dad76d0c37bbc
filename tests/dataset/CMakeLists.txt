# libs/dataset: pilot-like generator, (3.1) table, CSV, data-set files (shipped configs).
trustfly_test(NAME dataset_test SOURCES dataset_test.cpp DEPS trustfly::dataset LABELS pinn TIMEOUT 300)

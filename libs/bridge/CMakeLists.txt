# IDL message structs <-> library value types (exact copies). No DDS calls here.
trustfly_library(NAME bridge SOURCES src/messages.cpp src/reference.cpp src/snapshot.cpp src/snapshot_cdr.cpp
                 src/sensor_samples.cpp
                 DEPS trustfly::idl trustfly::trajectory trustfly::esn Eigen3::Eigen)
target_include_directories(trustfly_bridge PUBLIC ${PROJECT_SOURCE_DIR}/libs/dynamics/include
                                                ${PROJECT_SOURCE_DIR}/libs/sensors/include)

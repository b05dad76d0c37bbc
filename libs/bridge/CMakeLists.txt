# IDL message structs <-> library value types (exact copies), the only library that
# includes the generated IDL besides libs/dds. No DDS calls here.
trustfly_library(NAME bridge SOURCES src/messages.cpp src/reference.cpp src/snapshot.cpp src/snapshot_cdr.cpp src/plant_inputs.cpp src/step_messages.cpp src/received_inputs.cpp
                 src/sensor_samples.cpp
                 DEPS trustfly::idl trustfly::sim trustfly::control trustfly::trajectory trustfly::esn Eigen3::Eigen)
target_include_directories(trustfly_bridge PUBLIC ${PROJECT_SOURCE_DIR}/libs/dynamics/include
                                                ${PROJECT_SOURCE_DIR}/libs/sensors/include)

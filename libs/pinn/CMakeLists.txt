# Physics-informed modeling of thesis Ch. 3: DNN/PINN training (libtorch, CPU), the
# linearised model (3.2), the annealing schedule (3.4), CCE metrics and the Table 3.3
# grid. libtorch is confined to src/torch_trainer.cpp; its include directories stay
# private so no other target compiles torch headers.
find_package(Torch REQUIRED)
trustfly_library(NAME pinn
  SOURCES src/annealing.cpp src/cce.cpp src/metrics.cpp src/linearized_model.cpp src/torch_trainer.cpp
          src/table_3_3.cpp src/paired_test.cpp src/seeds_csv.cpp
  DEPS trustfly::dataset trustfly::dynamics trustfly::params
  PRIVATE_DEPS ${TORCH_LIBRARIES})
# Torch headers are third-party: no warnings from them.
get_target_property(_torch_includes torch INTERFACE_INCLUDE_DIRECTORIES)
if(_torch_includes)
  target_include_directories(trustfly_pinn SYSTEM PRIVATE ${_torch_includes})
endif()

# Unit tests per library, then multi-process integration tests (real DDS, real processes).
foreach(area core math config deploy dynamics disturbance control trajectory esn dds bridge sim scenario integration mcap node foreign)
  add_subdirectory(${area})
endforeach()
add_subdirectory(dataset)  # Ch. 3 data sets
add_subdirectory(pinn)     # Ch. 3 DNN/PINN

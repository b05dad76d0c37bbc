# Unit tests per library, then multi-process integration tests (real DDS, real processes).
foreach(area core math config deploy launch logger dynamics sensors estimation disturbance control trajectory esn fnn dds bridge sim scenario integration hostile mcap node foreign report plot foxglove_ws security)
  add_subdirectory(${area})
endforeach()
# Post-hoc analysis: t-SNE (libs/tsne) and `trustfly analyze` (libs/analysis).
add_subdirectory(tsne)
add_subdirectory(analysis)
add_subdirectory(dataset)  # Ch. 3 data sets
add_subdirectory(pinn)     # Ch. 3 DNN/PINN

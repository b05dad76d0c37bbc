# Benchmarks print medians and percentiles; none of them is a test.
foreach(area dynamics estimation control esn fnn dds logger replay)
  add_subdirectory(${area})
endforeach()
add_subdirectory(tsne)  # t-SNE time for a 50 s readout history (trustfly analyze)
add_subdirectory(pinn)  # Ch. 3 training time per epoch, DNN vs PINN

# Benchmarks print medians and percentiles; none of them is a test.
foreach(area dynamics control esn dds logger)
  add_subdirectory(${area})
endforeach()
add_subdirectory(pinn)  # Ch. 3 training time per epoch, DNN vs PINN

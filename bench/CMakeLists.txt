# Benchmarks print medians and percentiles; none of them is a test.
foreach(area dynamics control esn dds logger tsne)
  add_subdirectory(${area})
endforeach()

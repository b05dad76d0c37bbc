# Benchmarks print medians and percentiles; none of them is a test.
foreach(area dynamics control esn fnn dds logger)
  add_subdirectory(${area})
endforeach()

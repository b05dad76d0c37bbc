# Benchmarks print medians and percentiles; none of them is a test.
foreach(area dynamics control esn dds logger replay)
  add_subdirectory(${area})
endforeach()

# Unit tests per library, then multi-process integration tests (real DDS, real processes).
foreach(area core math config dynamics disturbance control trajectory dds integration)
  add_subdirectory(${area})
endforeach()

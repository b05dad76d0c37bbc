# Unit tests per library, then multi-process integration tests (real DDS, real processes).
foreach(area core math config dynamics disturbance control trajectory dds bridge scenario integration)
  add_subdirectory(${area})
endforeach()

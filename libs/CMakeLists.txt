# Pure libraries first (no DDS, no clock, no threads), then the DDS layer.
add_subdirectory(core)
add_subdirectory(math)
add_subdirectory(config)
add_subdirectory(dynamics)
add_subdirectory(disturbance)
add_subdirectory(control)
add_subdirectory(trajectory)
add_subdirectory(dds)

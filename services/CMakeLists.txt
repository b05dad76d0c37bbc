# Thin executables: the `trustfly` command line and one process per service.
add_subdirectory(common)
add_subdirectory(trustfly)
add_subdirectory(plant)
add_subdirectory(disturbance)
add_subdirectory(estimator)  # trustfly-estimator: the ESKF on the plant's sensor samples (state_source: estimated)
add_subdirectory(controller)
add_subdirectory(learner)
add_subdirectory(logger)
add_subdirectory(viewer)  # trustfly-viewer: live view (Foxglove WebSocket, browser page)
add_subdirectory(pinn)  # trustfly-pinn: the torch-linked Ch. 3 commands

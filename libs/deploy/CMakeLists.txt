# Deploy manifests (deploy/*.yaml): the service set `trustfly up` starts and supervises,
# as plain values, with checked YAML loading and start-order resolution. No DDS, no
# processes: the launcher in services/trustfly does those.
trustfly_library(NAME deploy
  SOURCES src/manifest.cpp src/manifest_loader.cpp src/start_order.cpp src/executables.cpp src/vehicle_scenario.cpp src/fleet_expansion.cpp src/fleet_run.cpp
  DEPS trustfly::config trustfly::scenario)

# The launcher of `trustfly up`: the supervision state machine (start order, readiness
# gates, foreign roles, restarts, frozen services, the end of a run) as events in and
# actions out, and the process side that carries the actions out (process groups,
# output forwarding, reaping, RSS), and each vehicle's measurement (tracking metrics,
# controller faults). No DDS: the CLI's run monitor feeds the heartbeats and samples.
trustfly_library(NAME launch
  SOURCES src/supervision.cpp src/processes.cpp src/vehicle_tracker.cpp
  DEPS trustfly::deploy trustfly::sim
  PRIVATE_DEPS spdlog::spdlog)

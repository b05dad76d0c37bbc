# The launcher of `trustfly up`: the supervision state machine (start order, readiness
# gates, foreign roles, restarts, frozen services, the end of a run) as events in and
# actions out, and the process side that carries the actions out (process groups,
# output forwarding, reaping, RSS). No DDS: the CLI's run monitor feeds the heartbeats.
trustfly_library(NAME launch
  SOURCES src/supervision.cpp src/processes.cpp
  DEPS trustfly::deploy
  PRIVATE_DEPS spdlog::spdlog)

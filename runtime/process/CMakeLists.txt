# Process lifecycle, shared by every process of the runtime: the supervisor of
# `swarmrl train`, the stop rule and signals, the shutdown watchdog, process
# ids, and transport options from flags, environment and config.
add_library(swarmrl_process STATIC
  memory_policy.cpp
  random_id.cpp
  shutdown_watchdog.cpp
  stop_rule.cpp
  stop_signals.cpp
  supervisor.cpp
  transport_config.cpp
)
target_link_libraries(swarmrl_process
  PUBLIC swarmrl_transport swarmrl_security swarmrl_config Threads::Threads
  PRIVATE swarmrl_warnings)

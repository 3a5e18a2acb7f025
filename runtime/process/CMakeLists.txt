# The runtime's processes over the vendor-free transport: the learner and
# actor loops, fragment validation, batch assembly, the supervisor of
# `swarmrl train`, the monitor's views (a run, a fielded mission).
add_library(swarmrl_process_core STATIC
  batch_assembler.cpp
  distributed_train.cpp
  fragment_codec.cpp
  learner_follower.cpp
  weights_subscription.cpp
  mission_codec.cpp
  mission_view.cpp
  monitor_view.cpp
  random_id.cpp
  shutdown_watchdog.cpp
  stop_rule.cpp
  stop_signals.cpp
  supervisor.cpp
  transport_config.cpp
)
target_link_libraries(swarmrl_process_core
  PUBLIC swarmrl_transport swarmrl_security swarmrl_config swarmrl_learner Threads::Threads
  PRIVATE swarmrl_warnings)

add_library(swarmrl_process STATIC learner_process.cpp actor_process.cpp mission_process.cpp
  uav_process.cpp)
target_link_libraries(swarmrl_process PUBLIC swarmrl_process_core swarmrl_actor swarmrl_learner swarmrl_env
  PRIVATE swarmrl_warnings)

# The coverage environment of ENV_SPEC.md, its batch, baselines, episode logs
# and evaluation metrics. Depends on nothing of the project but the config schema.
add_library(swarmrl_env STATIC
  baseline_policy.cpp
  coverage_env.cpp
  observation.cpp
  env_batch.cpp
  episode_log.cpp
  eval_metrics.cpp
  wind_load.cpp
  lane_planner.cpp
  layout.cpp
  log_replay.cpp
  random_policy.cpp
  region_partition.cpp
  replan_planner.cpp
  replan_policy.cpp
  rollout.cpp
  scenario.cpp
)
target_link_libraries(swarmrl_env PUBLIC swarmrl_include)
target_link_libraries(swarmrl_env PUBLIC swarmrl_proto PRIVATE nlohmann_json::nlohmann_json swarmrl_warnings swarmrl_optimize)

# One binary per env unit; the JSON-reading tests also link nlohmann_json.
foreach(name rng scenario layout coverage_env baseline_policy env_batch env_batch_alloc
    observation_reference region_partition lane_planner replan_planner replan_policy
    replan_dynamics dynamics rollout field_state swarm_planners)
  swarmrl_add_test(${name}_test SOURCES ${name}_test.cpp LIBS swarmrl_env LABELS unit)
endforeach()
foreach(name episode_log eval_metrics static_golden_log log_replay)
  swarmrl_add_test(${name}_test SOURCES ${name}_test.cpp LIBS swarmrl_env nlohmann_json::nlohmann_json
    LABELS unit)
endforeach()

swarmrl_add_test(rollout_worker_test SOURCES rollout_worker_test.cpp LIBS swarmrl_actor LABELS unit)
swarmrl_add_test(learning_smoke_test SOURCES learning_smoke_test.cpp LIBS swarmrl_actor LABELS slow
  TIMEOUT 300)
swarmrl_add_test(checkpoint_policy_test SOURCES checkpoint_policy_test.cpp LIBS swarmrl_actor LABELS unit)

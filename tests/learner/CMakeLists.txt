swarmrl_add_test(learner_numerics_test
  SOURCES adam_test.cpp categorical_test.cpp gae_test.cpp mlp_test.cpp ppo_loss_test.cpp
  LIBS swarmrl_learner LABELS unit)
swarmrl_add_test(learner_trainer_test SOURCES trainer_test.cpp observation_filter_test.cpp LIBS swarmrl_learner LABELS unit)
swarmrl_add_test(learner_parallel_pair_test SOURCES parallel_pair_test.cpp LIBS swarmrl_learner LABELS unit)
swarmrl_add_test(learner_files_test SOURCES checkpoint_test.cpp memory_estimate_test.cpp run_dir_test.cpp
  tensorboard_test.cpp
  LIBS swarmrl_learner LABELS unit)
swarmrl_add_test(train_command_test SOURCES train_command_test.cpp LABELS process)
add_dependencies(train_command_test swarmrl)
swarmrl_add_test(action_mask_test SOURCES action_mask_test.cpp LIBS swarmrl_learner LABELS unit)
swarmrl_add_test(best_checkpoint_test SOURCES best_checkpoint_test.cpp LIBS swarmrl_learner LABELS unit)
swarmrl_add_test(quickstart_learns_test SOURCES quickstart_learns_test.cpp LABELS slow TIMEOUT 300)
add_dependencies(quickstart_learns_test swarmrl)
swarmrl_add_test(fragment_test SOURCES fragment_test.cpp LIBS swarmrl_learner LABELS unit)

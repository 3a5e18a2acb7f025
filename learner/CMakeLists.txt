# PPO on an Eigen MLP: the model, its loss and optimiser, the trainer core and
# checkpoints. Depends on env/ only for the spaces (observation layout, scenario);
# no transport types.
add_library(swarmrl_learner STATIC
  action_mask.cpp
  actor_critic.cpp
  adam.cpp
  best_checkpoint.cpp
  categorical.cpp
  checkpoint.cpp
  fragment.cpp
  gae.cpp
  memory_estimate.cpp
  memory_limit.cpp
  mlp.cpp
  observation_filter.cpp
  ppo_loss.cpp
  progress_line.cpp
  append_file.cpp
  run_dir.cpp
  tensorboard_writer.cpp
  parallel_pair.cpp
  trainer.cpp
  training_session.cpp
)
target_link_libraries(swarmrl_learner PUBLIC swarmrl_include)
# swarmrl_optimize is PUBLIC: every TU that sees Eigen types of this library
# must agree on -march (Eigen's alignment and vector width depend on it).
target_link_libraries(swarmrl_learner PUBLIC Eigen3::Eigen swarmrl_proto swarmrl_config swarmrl_env swarmrl_optimize Threads::Threads
  PRIVATE swarmrl_warnings)
# GCC 12s AVX-512 intrinsics trip -Wmaybe-uninitialized (and, at -O2 with
# sanitizers, -Wuninitialized) inside Eigen's packet
# code (_mm512_undefined_*; GCC bug 105593), a false positive.
target_compile_options(swarmrl_learner PUBLIC
  $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized -Wno-uninitialized>)

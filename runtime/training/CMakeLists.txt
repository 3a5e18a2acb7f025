# Distributed training over the vendor-free transport: the learner and actor
# loops, fragment validation, batch assembly, following one learner's weights.
add_library(swarmrl_training_core STATIC
  actor_step_file.cpp
  batch_assembler.cpp
  distributed_train.cpp
  fragment_codec.cpp
  learner_follower.cpp
  step_ledger.cpp
  weights_subscription.cpp
)
target_link_libraries(swarmrl_training_core
  PUBLIC swarmrl_process swarmrl_learner swarmrl_admission
  PRIVATE swarmrl_warnings)

add_library(swarmrl_training STATIC learner_process.cpp actor_process.cpp)
target_link_libraries(swarmrl_training
  PUBLIC swarmrl_training_core swarmrl_actor swarmrl_learner swarmrl_env
  PRIVATE swarmrl_warnings)

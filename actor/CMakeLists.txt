# Rollout worker: a policy copy for inference, a batch of envs, trajectory
# fragments; and a checkpoint as an env::Policy. Depends on env/ and the model
# of learner/.
add_library(swarmrl_actor STATIC checkpoint_policy.cpp rollout_worker.cpp)
target_link_libraries(swarmrl_actor PUBLIC swarmrl_include)
target_link_libraries(swarmrl_actor PUBLIC swarmrl_learner swarmrl_env PRIVATE swarmrl_warnings)

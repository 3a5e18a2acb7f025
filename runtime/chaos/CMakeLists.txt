# A rogue participant for chaos tests (`swarmrl flood`): random samples on
# every topic of a run, and RTPS garbage on the domain's ports.
add_library(swarmrl_chaos STATIC flood.cpp rtps_garbage.cpp)
target_link_libraries(swarmrl_chaos
  PUBLIC swarmrl_transport swarmrl_env
  PRIVATE swarmrl_training_core swarmrl_warnings)

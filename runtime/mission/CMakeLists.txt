# Fielded missions: the mission process, one UAV process per vehicle, and the
# mission state and command codec between them.
add_library(swarmrl_mission_codec STATIC mission_codec.cpp)
target_link_libraries(swarmrl_mission_codec
  PUBLIC swarmrl_transport swarmrl_env
  PRIVATE swarmrl_warnings)

add_library(swarmrl_mission STATIC mission_process.cpp uav_process.cpp)
target_link_libraries(swarmrl_mission
  PUBLIC swarmrl_mission_codec swarmrl_training_core swarmrl_actor swarmrl_env
  PRIVATE swarmrl_warnings)

# DDS-loopback integration tests: real vendor participants on this host, each
# test on its own domain id and partition (dds_test_util.h).
swarmrl_add_test(transport_test SOURCES transport_test.cpp
  LIBS swarmrl_transport swarmrl_process LABELS integration TIMEOUT 60)
# learner / actor / train processes over DDS (domains 160..187).
swarmrl_add_test(distributed_test SOURCES distributed_test.cpp
  LIBS swarmrl_transport swarmrl_learner swarmrl_env swarmrl_config LABELS integration TIMEOUT 90)
add_dependencies(distributed_test swarmrl)
swarmrl_add_test(fastdds_profile_test SOURCES fastdds_profile_test.cpp
  LIBS swarmrl_transport swarmrl_process LABELS integration TIMEOUT 60)
swarmrl_add_test(discovery_server_test SOURCES discovery_server_test.cpp
  LIBS swarmrl_transport LABELS integration TIMEOUT 90)
add_dependencies(discovery_server_test swarmrl)
# swarmrl monitor beside a run (domains 152..153) and a fielded mission (90..91).
swarmrl_add_test(monitor_test SOURCES monitor_test.cpp
  LIBS swarmrl_transport LABELS integration TIMEOUT 90)
add_dependencies(monitor_test swarmrl)
# Fast DDS <-> Cyclone DDS at the transport level (domains 200..222).
add_subdirectory(interop)
# --set of swarmrl train reaches the learner and actor processes (domains 140..141).
swarmrl_add_test(config_path_test SOURCES config_path_test.cpp
  LIBS swarmrl_transport swarmrl_learner swarmrl_config LABELS integration TIMEOUT 120)
add_dependencies(config_path_test swarmrl)
# Fielded missions: swarmrl mission --launch and its swarmrl uav processes
# (domains 192..195, 224..227), a killed mission (64..65), a returning UAV
# (76..77), bench mission (88..89).
swarmrl_add_test(mission_test SOURCES mission_test.cpp
  LIBS swarmrl_transport swarmrl_config nlohmann_json::nlohmann_json LABELS integration TIMEOUT 240)
add_dependencies(mission_test swarmrl)
# DDS-Security: secure runs per vendor and mixed, isolation, refused files (domains 40..63).
swarmrl_add_test(secure_swarm_test SOURCES secure_swarm_test.cpp
  LIBS swarmrl_transport LABELS integration TIMEOUT 120)
add_dependencies(secure_swarm_test swarmrl)

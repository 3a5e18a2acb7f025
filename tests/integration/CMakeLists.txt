# DDS-loopback integration tests: real vendor participants on this host, each
# test on its own domain id and partition (dds_test_util.h).
swarmrl_add_test(transport_test SOURCES transport_test.cpp
  LIBS swarmrl_transport LABELS integration TIMEOUT 60)
# learner / actor / train processes over DDS (domains 160..187).
swarmrl_add_test(distributed_test SOURCES distributed_test.cpp
  LIBS swarmrl_transport swarmrl_learner swarmrl_env swarmrl_config LABELS integration TIMEOUT 90)
add_dependencies(distributed_test swarmrl)
swarmrl_add_test(fastdds_profile_test SOURCES fastdds_profile_test.cpp
  LIBS swarmrl_transport LABELS integration TIMEOUT 60)
swarmrl_add_test(discovery_server_test SOURCES discovery_server_test.cpp
  LIBS swarmrl_transport LABELS integration TIMEOUT 90)
add_dependencies(discovery_server_test swarmrl)
swarmrl_add_test(monitor_test SOURCES monitor_test.cpp
  LIBS swarmrl_transport LABELS integration TIMEOUT 90)
add_dependencies(monitor_test swarmrl)
# Fast DDS <-> Cyclone DDS at the transport level (domains 200..222).
add_subdirectory(interop)

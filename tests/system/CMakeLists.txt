# Multi-host tests in network namespaces and the compose test: they run the
# scripts beside this file as root (namespaces, podman) and check what the
# deployments leave behind. Label `system`; each scenario bounds its own time.
swarmrl_add_test(dds_netns_test SOURCES dds_netns_test.cpp system_run.cpp LABELS system TIMEOUT 90)
add_dependencies(dds_netns_test swarmrl)
swarmrl_add_test(multihost_test SOURCES multihost_test.cpp system_run.cpp LABELS system TIMEOUT 300)
add_dependencies(multihost_test swarmrl)
# A fielded mission with the mission and each UAV on its own host; a link cut.
swarmrl_add_test(mission_hosts_test SOURCES mission_hosts_test.cpp system_run.cpp
  LIBS nlohmann_json::nlohmann_json LABELS system TIMEOUT 180)
add_dependencies(mission_hosts_test swarmrl)
# Builds the image (runtime stage around this build's binary), then trains
# (the plain and the secure compose file) or flies a mission (the mission
# compose file: one container per UAV), each building its image.
swarmrl_add_test(compose_test SOURCES compose_test.cpp system_run.cpp
  LIBS nlohmann_json::nlohmann_json LABELS system TIMEOUT 1200)
add_dependencies(compose_test swarmrl)

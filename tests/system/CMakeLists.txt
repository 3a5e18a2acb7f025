# Multi-host tests in network namespaces and the compose test: they run the
# scripts beside this file as root (namespaces, podman) and check what the
# deployments leave behind. Label `system`; each scenario bounds its own time.
swarmrl_add_test(dds_netns_test SOURCES dds_netns_test.cpp system_run.cpp LABELS system TIMEOUT 90)
add_dependencies(dds_netns_test swarmrl)
swarmrl_add_test(multihost_test SOURCES multihost_test.cpp system_run.cpp LABELS system TIMEOUT 150)
add_dependencies(multihost_test swarmrl)
# Builds the image (runtime stage around this build's binary), then trains.
swarmrl_add_test(compose_test SOURCES compose_test.cpp system_run.cpp LABELS system TIMEOUT 600)
add_dependencies(compose_test swarmrl)

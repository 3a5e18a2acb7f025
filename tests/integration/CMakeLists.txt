# DDS-loopback integration tests: real vendor participants on this host, each
# test on its own domain id and partition (dds_test_util.h).
swarmrl_add_test(transport_test SOURCES transport_test.cpp
  LIBS swarmrl_transport LABELS integration TIMEOUT 60)

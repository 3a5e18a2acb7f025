# The Fast DDS backend's QoS, read without creating a participant (Fast DDS
# headers: like the backend itself, this test sees them).
swarmrl_add_test(fastdds_participant_qos_test SOURCES participant_qos_test.cpp
  LIBS swarmrl_transport_fastdds fastrtps fastcdr LABELS unit)

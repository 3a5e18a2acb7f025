<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Fast DDS 2.9 participant profile for swarmrl (the same setup the runtime
  builds in code when no profile is given): shared memory with a 32 MiB
  segment (the 512 KiB default drops the 0.8 MB weights) and UDPv4 with 4 MiB
  socket buffers for fragmented large samples.
  Use:  FASTDDS_DEFAULT_PROFILES_FILE=deploy/fastdds_profiles.xml swarmrl learner ...
   or:  --set transport.profile=deploy/fastdds_profiles.xml
  Topic QoS (reliability, durability, history, liveliness) is set in code so
  every participant of a run agrees; this file configures transports and
  discovery only. For a Discovery Server, prefer --discovery-server HOST:PORT
  or ROS_DISCOVERY_SERVER.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>swarmrl_shm</transport_id>
        <type>SHM</type>
        <segment_size>33554432</segment_size>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>swarmrl_udp</transport_id>
        <type>UDPv4</type>
        <sendBufferSize>4194304</sendBufferSize>
        <receiveBufferSize>4194304</receiveBufferSize>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="swarmrl_participant" is_default_profile="true">
      <rtps>
        <name>swarmrl</name>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>swarmrl_shm</transport_id>
          <transport_id>swarmrl_udp</transport_id>
        </userTransports>
        <builtin>
          <discovery_config>
            <leaseDuration><sec>10</sec></leaseDuration>
            <leaseAnnouncement><sec>2</sec></leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>

<?xml version="1.0" encoding="UTF-8"?>
<!-- Fast DDS on one host's loopback only: UDPv4 bound to 127.0.0.1, discovery
     by unicast to the local participants (initial peers), nothing sent on any
     other interface. For host-network containers on one machine
     (deploy/docker-compose.test.yml) and for tests:
       FASTDDS_DEFAULT_PROFILES_FILE=deploy/fastdds_loopback.xml -->
<profiles xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <transport_descriptors>
    <transport_descriptor>
      <transport_id>swarmrl_udp_loopback</transport_id>
      <type>UDPv4</type>
      <!-- large samples (weights) arrive as bursts of 64 KB datagrams -->
      <sendBufferSize>4194304</sendBufferSize>
      <receiveBufferSize>4194304</receiveBufferSize>
      <interfaceWhiteList>
        <address>127.0.0.1</address>
      </interfaceWhiteList>
    </transport_descriptor>
  </transport_descriptors>
  <participant profile_name="swarmrl_loopback" is_default_profile="true">
    <rtps>
      <useBuiltinTransports>false</useBuiltinTransports>
      <userTransports>
        <transport_id>swarmrl_udp_loopback</transport_id>
      </userTransports>
      <builtin>
        <discovery_config>
          <leaseDuration><sec>4</sec></leaseDuration>
          <leaseAnnouncement><sec>1</sec></leaseAnnouncement>
        </discovery_config>
        <metatrafficUnicastLocatorList>
          <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
        </metatrafficUnicastLocatorList>
        <initialPeersList>
          <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
        </initialPeersList>
      </builtin>
      <defaultUnicastLocatorList>
        <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
      </defaultUnicastLocatorList>
    </rtps>
  </participant>
</profiles>

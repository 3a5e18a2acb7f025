<?xml version="1.0" encoding="UTF-8"?>
<!--
  swarmrl's Cyclone DDS 0.10 configuration, for the `cyclonedds` transport.
  Load it with the usual variable, for every process of a run:
    export CYCLONEDDS_URI=file://$PWD/deploy/cyclonedds.xml
  or per process with `--set transport.profile=deploy/cyclonedds.xml`.

  swarmrl always applies its built-in settings first (the same large-sample
  values as below, set in code by runtime/cyclonedds/domain_config.cpp) and
  this file after them, so anything here overrides them. The file is meant
  to be edited: pick the interface, or switch to static peers.
-->
<CycloneDDS xmlns="https://cdds.io/config"
            xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
            xsi:schemaLocation="https://cdds.io/config https://raw.githubusercontent.com/eclipse-cyclonedds/cyclonedds/releases/0.10.x/etc/cyclonedds.xsd">
  <Domain id="any">
    <General>
      <!-- Which interface to use; "auto" lets Cyclone pick one. Use e.g.
           <NetworkInterface name="eth0"/> or name="lo" for one host only. -->
      <Interfaces>
        <NetworkInterface autodetermine="true" priority="default" multicast="default"/>
      </Interfaces>
      <!-- Large samples: weights are 0.8 MB (default network) to 8 MB
           ([1024, 1024] network). 64 KB datagrams carrying ~62 KB fragments
           send an 8 MB sample in ~130 datagrams instead of ~6000 of the
           1344 B default fragment. On a network whose path MTU makes IP
           fragmentation costly, lower both (e.g. 8972B / 8900B for jumbo
           frames, or the defaults 14720B / 1344B). -->
      <MaxMessageSize>65500B</MaxMessageSize>
      <FragmentSize>62000B</FragmentSize>
      <!-- Networks without multicast: uncomment, and list the peers below.
      <AllowMulticast>false</AllowMulticast>
      -->
    </General>
    <Discovery>
      <!-- A killed process is forgotten after this lease (swarmrl's
           built-in value is 2 x transport.liveliness_lease_s = 10 s). -->
      <LeaseDuration>10s</LeaseDuration>
      <!-- Static peers, for networks without multicast (with
           AllowMulticast false above). Every host of the run, itself
           included. A participant index is needed for unicast discovery;
           "auto" takes the lowest free one per host, up to
           MaxAutoParticipantIndex (one per swarmrl process on the host).
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>32</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="192.168.1.10"/>
        <Peer address="192.168.1.11"/>
        <Peer address="localhost"/>
      </Peers>
      -->
    </Discovery>
    <Internal>
      <!-- Bursts of 64 KB datagrams need big socket buffers; "default"
           minimum: take what the kernel allows (net.core.rmem_max) rather
           than fail. Raise rmem_max / wmem_max to >= 4 MB on the hosts. -->
      <SocketReceiveBufferSize min="default" max="4MB"/>
      <SocketSendBufferSize min="default" max="4MB"/>
      <Watermarks>
        <!-- A writer is suspended when this many bytes are unacknowledged:
             above two 8 MB samples. -->
        <WhcHigh>32MB</WhcHigh>
      </Watermarks>
    </Internal>
    <!-- Shared memory (iceoryx) stays off: Cyclone 0.10 carries only
         fixed-size types of volatile KEEP_LAST topics over it and needs a
         RouDi daemon; swarmrl's samples are variable-size sequences, so
         processes on one host talk over UDP loopback. -->
    <!-- Debugging: uncomment to trace everything into a file.
    <Tracing>
      <Category>trace</Category>
      <OutputFile>cyclonedds-${CYCLONEDDS_PID}.log</OutputFile>
    </Tracing>
    -->
  </Domain>
</CycloneDDS>

<?xml version="1.0" encoding="UTF-8"?>
<!-- TCF on a real network: one process per computer (robots on Wi-Fi), see docs/deployment.md.
     TCF_DDS_INTERFACE names the interface (default wlan0); one Peer per computer of the
     fleet goes between the peers markers (scripts/lib/dds_config.sh lan writes them).
     Unicast discovery: Wi-Fi access points often drop or rate-limit multicast. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="${TCF_DDS_INTERFACE:-wlan0}" multicast="false"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
      <!-- One RTPS message per Ethernet/Wi-Fi frame: no IP fragmentation, so a lost frame
           costs one fragment's retransmission, not the whole datagram's. -->
      <MaxMessageSize>1400B</MaxMessageSize>
      <FragmentSize>1300B</FragmentSize>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <!-- One TCF process per computer, a few tools beside it: discovery probes only these
           indices on each peer. -->
      <MaxAutoParticipantIndex>9</MaxAutoParticipantIndex>
      <Peers>
        <!-- peers -->
        <Peer address="localhost"/>
        <!-- /peers -->
      </Peers>
      <!-- A lost announcement is repeated within 1 s, not the default 30 s. -->
      <SPDPInterval>1s</SPDPInterval>
      <!-- A participant is dropped after 10 s without a sign of life: a Wi-Fi fade shorter
           than that does not lose the robot. -->
      <LeaseDuration>10s</LeaseDuration>
    </Discovery>
    <Internal>
      <!-- The lockstep waits for every sample of a step: repair a lost one within tens of ms
           rather than Cyclone's defaults (100 ms NACK delay, 1 s NACK repeat). -->
      <HeartbeatInterval min="5ms" minsched="10ms" max="200ms">20ms</HeartbeatInterval>
      <NackDelay>5ms</NackDelay>
      <AutoReschedNackDelay>50ms</AutoReschedNackDelay>
      <SocketReceiveBufferSize min="1MB"/>
      <SocketSendBufferSize min="1MB"/>
    </Internal>
  </Domain>
</CycloneDDS>

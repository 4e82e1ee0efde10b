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
      <!-- The lockstep waits for every sample of a step, and with one sample per writer and
           step only a heartbeat reveals a lost one: heartbeats every 2 ms while data is
           unacknowledged (tens of bytes each), NACK at once, repeat a NACK after 20 ms.
           Cyclone's defaults (100 ms heartbeat, 100 ms NACK delay, 1 s NACK repeat) gave
           13 steps/s at 10 % loss on 6T-2R; these give about 460 (docs/benchmarks/fleet.md). -->
      <HeartbeatInterval min="1ms" minsched="1ms" max="100ms">2ms</HeartbeatInterval>
      <NackDelay>1ms</NackDelay>
      <AutoReschedNackDelay>20ms</AutoReschedNackDelay>
      <SocketReceiveBufferSize min="1MB"/>
      <SocketSendBufferSize min="1MB"/>
    </Internal>
  </Domain>
</CycloneDDS>

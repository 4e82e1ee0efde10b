<?xml version="1.0" encoding="UTF-8"?>
<!-- Every TCF process, test and script uses this configuration: loopback only,
     no multicast, unicast discovery to 127.0.0.1. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces><NetworkInterface name="lo"/></Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>120</MaxAutoParticipantIndex>
      <!-- Agents list only indices 0-4 as peers, so one that starts after the coordinator's
           first announcement hears of it only at the next: every 1 s, not Cyclone's 8 s. -->
      <SPDPInterval>1s</SPDPInterval>
      <Peers><Peer address="127.0.0.1"/></Peers>
    </Discovery>
  </Domain>
</CycloneDDS>

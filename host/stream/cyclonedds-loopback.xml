<?xml version="1.0" encoding="UTF-8"?>
<!-- ergolift's default Cyclone DDS 0.10 configuration: loopback only. Every ergolift DDS
     program uses it unless CYCLONEDDS_URI is set. Traffic stays on the interface lo,
     multicast is off and participants find each other by unicast on 127.0.0.1 (participant
     indices 0..19, so up to 20 participants on this host). -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="lo"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>19</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1"/>
      </Peers>
    </Discovery>
  </Domain>
</CycloneDDS>

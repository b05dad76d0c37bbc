<?xml version="1.0" encoding="UTF-8"?>
<!--
  Cyclone DDS configuration of the real-time manifests (deploy/realtime-*.yaml): the
  loopback-only configuration (loopback.xml) with multicast for discovery (SPDP) only.
  User data goes unicast to the processes that read it: with multicast every sample of
  a topic reaches every participant of the domain on lo, so a process that does not
  read the topic still wakes its receive thread (on the loop's core) to drop it.
-->
<CycloneDDS>
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="lo" multicast="true"/>
      </Interfaces>
      <AllowMulticast>spdp</AllowMulticast>
      <DontRoute>true</DontRoute>
    </General>
    <Discovery>
      <MaxAutoParticipantIndex>120</MaxAutoParticipantIndex>
    </Discovery>
  </Domain>
</CycloneDDS>

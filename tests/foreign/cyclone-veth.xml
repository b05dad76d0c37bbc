<?xml version="1.0" encoding="UTF-8"?>
<!--
  Cyclone DDS bound to the veth interface v0 (10.77.0.1) of the private network
  namespace that tests/foreign/fastdds_mission_test.sh creates. Cyclone rejects the
  127.0.0.1 locators Fast DDS advertises on loopback, so interop needs a real
  interface; the namespace keeps every packet off the machine's network.
-->
<CycloneDDS>
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="v0" multicast="true"/>
      </Interfaces>
      <AllowMulticast>true</AllowMulticast>
    </General>
    <Discovery>
      <MaxAutoParticipantIndex>120</MaxAutoParticipantIndex>
    </Discovery>
  </Domain>
</CycloneDDS>

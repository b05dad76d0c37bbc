<?xml version="1.0" encoding="UTF-8"?>
<!--
  trustfly's default Cyclone DDS configuration: every participant talks over the
  loopback interface only, with multicast discovery on lo. Used by every test, every
  benchmark and the default run; built into the binaries (libs/dds) and applied
  whenever CYCLONEDDS_URI is not set. Multicast on lo keeps discovery independent of
  participant indices, so any number of processes can join (Cyclone issues #1400, #1475).
  The lockstep services use this configuration with data by unicast only (AllowMulticast
  spdp, derived from this file in libs/dds/CMakeLists.txt): with multicast data every
  participant on lo receives every sample of every topic, also of topics it does not
  read (its own included), and wakes to drop it (docs/topics.md, lockstep throughput).
-->
<CycloneDDS>
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="lo" multicast="true"/>
      </Interfaces>
      <AllowMulticast>true</AllowMulticast>
      <DontRoute>true</DontRoute>
    </General>
    <Discovery>
      <MaxAutoParticipantIndex>120</MaxAutoParticipantIndex>
    </Discovery>
  </Domain>
</CycloneDDS>

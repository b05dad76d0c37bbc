<?xml version="1.0" encoding="UTF-8"?>
<!--
  Fast DDS profile for the foreign participant in the test namespace: one UDPv4
  transport restricted to the veth address 10.77.0.1 and no built-in transports (the
  built-in ones add shared memory and every interface, including loopback locators
  that Cyclone DDS 0.10 does not accept from a remote participant).
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>veth_udpv4</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList>
          <address>10.77.0.1</address>
        </interfaceWhiteList>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="trustfly_foreign" is_default_profile="true">
      <rtps>
        <name>trustfly-fastdds-peer</name>
        <userTransports>
          <transport_id>veth_udpv4</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>
  </profiles>
</dds>

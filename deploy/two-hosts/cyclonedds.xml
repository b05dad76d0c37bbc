<?xml version="1.0" encoding="UTF-8"?>
<!--
  Cyclone DDS configuration for the two-host layout (vehicle.yaml, learner.yaml): DDS binds
  to the one interface named by TRUSTFLY_DDS_INTERFACE (Cyclone expands ${...} from the
  environment) and discovers the other host by multicast on it. Unset, it is "lo", and the
  two manifests then run side by side on one machine over loopback.

  For networks without multicast, add the other host's address as a peer, e.g.
    <Discovery><Peers><Peer address="192.168.1.20"/></Peers></Discovery>
  and set AllowMulticast to "spdp" or "false" (docs/topics.md, "Across hosts").
-->
<CycloneDDS>
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="${TRUSTFLY_DDS_INTERFACE:-lo}" multicast="default"/>
      </Interfaces>
      <AllowMulticast>default</AllowMulticast>
    </General>
  </Domain>
</CycloneDDS>

#!/usr/bin/env bash
# Proves that trustfly's default Cyclone configuration keeps all DDS traffic on loopback.
#
# Inside a network namespace made here, with lo and a veth pair that has an address and
# a multicast route (so Cyclone *could* use it), two processes exchange every topic type
# with the default configuration. The veth's packet counters must not move while lo's
# do. A control run configured onto the veth must move them, which shows the
# measurement can see DDS traffic at all. Needs root (CI runs as root).
set -euo pipefail
peer="$1"
source "$(dirname "$0")/../support/netns.sh"
tf_require_root

ns="tf-lo-$$"
trap tf_netns_cleanup EXIT
in_ns() { ip netns exec "$ns" "$@"; }
tf_netns_single "$ns" 10.77.0.1

# packets (rx + tx) on an interface, read inside the namespace
packets() { in_ns awk -v dev="$1:" '$1 == dev { print $3 + $11 }' /proc/net/dev; }

exchange() {  # domain
  in_ns "$peer" read-all "$1" 5 10 > /dev/null & local reader=$!
  in_ns "$peer" write-all "$1" 5 10
  wait "$reader"
}

v0_before=$(packets v0); lo_before=$(packets lo)
env -u CYCLONEDDS_URI bash -c "$(declare -f in_ns exchange); ns=$ns; peer=$peer; exchange 11"
v0_after=$(packets v0); lo_after=$(packets lo)
echo "default config: v0 packets +$((v0_after - v0_before)), lo packets +$((lo_after - lo_before))"
if (( v0_after != v0_before )); then echo "FAIL: DDS traffic left loopback"; exit 1; fi
if (( lo_after - lo_before < 50 )); then echo "FAIL: no DDS traffic seen on lo"; exit 1; fi
# The variant the lockstep services use (data by unicast) binds the same way.
v0_before=$(packets v0); lo_before=$(packets lo)
env -u CYCLONEDDS_URI TRUSTFLY_TEST_UNICAST_DATA=1 bash -c "$(declare -f in_ns exchange); ns=$ns; peer=$peer; exchange 13"
v0_after=$(packets v0); lo_after=$(packets lo)
echo "default config, data by unicast: v0 packets +$((v0_after - v0_before)), lo packets +$((lo_after - lo_before))"
if (( v0_after != v0_before )); then echo "FAIL: DDS traffic left loopback (data by unicast)"; exit 1; fi
if (( lo_after - lo_before < 50 )); then echo "FAIL: no DDS traffic seen on lo (data by unicast)"; exit 1; fi

# Control: the same exchange told to use v0 must be visible on v0. (Unicast to our own
# address is routed over lo by the kernel, so what shows on v0 is the multicast
# discovery traffic, which is exactly what would leak with a wrong configuration.)
config=$(mktemp)
tf_cyclone_config_on v0 > "$config"
v0_before=$(packets v0)
CYCLONEDDS_URI="file://$config" bash -c "$(declare -f in_ns exchange); ns=$ns; peer=$peer; exchange 12"
v0_after=$(packets v0)
rm -f "$config"
echo "control (config on v0): v0 packets +$((v0_after - v0_before))"
if (( v0_after - v0_before < 1 )); then echo "FAIL: control run not visible on v0; the check is blind"; exit 1; fi
echo "PASS: default configuration keeps DDS on loopback"

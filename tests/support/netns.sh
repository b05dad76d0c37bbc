# Network namespaces for the tests that need an interface other than lo (sourced, bash).
# Every namespace made here is private to the test, has IPv6 off (Cyclone then binds
# IPv4 only) and is removed by tf_netns_cleanup, which the caller traps on EXIT.
#
#   tf_netns_single NS ADDR        one namespace with lo and a veth pair v0/v1 inside it,
#                                  v0 = ADDR/24 with the multicast route (a machine with
#                                  one real-looking interface)
#   tf_netns_pair NS_A ADDR_A NS_B ADDR_B
#                                  two namespaces ("hosts") joined by a veth pair, vA in
#                                  NS_A and vB in NS_B, each with its address and the
#                                  multicast route: DDS discovery works between them
#   tf_netns_star SWITCH NS ADDR [NS ADDR ...]
#                                  a switch namespace SWITCH holding a bridge, and one
#                                  namespace ("host") per NS with an interface veth0 at ADDR,
#                                  its veth peer a port of the bridge (multicast flooded to
#                                  every port: DDS discovery works between all hosts)
#   tf_cyclone_config_on IFACE     prints a Cyclone XML config bound to IFACE with
#                                  multicast discovery
#   tf_netns_cleanup               deletes every namespace made by these functions
#   tf_require_root                exits 77 (CTest skip) when not root
_tf_netns_made=()

tf_require_root() {
  if [[ $(id -u) -ne 0 ]]; then echo "SKIP: needs root for ip netns"; exit 77; fi
}

_tf_netns_new() {  # NS
  ip netns add "$1"
  _tf_netns_made+=("$1")
  ip netns exec "$1" sysctl -qw net.ipv6.conf.all.disable_ipv6=1
  ip netns exec "$1" sysctl -qw net.ipv6.conf.default.disable_ipv6=1
  ip netns exec "$1" ip link set lo up
}

tf_netns_single() {  # NS ADDR
  local ns="$1" addr="$2"
  _tf_netns_new "$ns"
  ip netns exec "$ns" ip link add v0 type veth peer name v1
  ip netns exec "$ns" ip addr add "$addr/24" dev v0
  ip netns exec "$ns" ip link set v0 up
  ip netns exec "$ns" ip link set v1 up
  ip netns exec "$ns" ip route add 224.0.0.0/4 dev v0
  sleep 0.5  # the veth comes up asynchronously
}

tf_netns_pair() {  # NS_A ADDR_A NS_B ADDR_B
  local a="$1" addr_a="$2" b="$3" addr_b="$4"
  _tf_netns_new "$a"
  _tf_netns_new "$b"
  ip link add "vA-$$" type veth peer name "vB-$$"
  ip link set "vA-$$" netns "$a" name vA
  ip link set "vB-$$" netns "$b" name vB
  ip netns exec "$a" ip addr add "$addr_a/24" dev vA
  ip netns exec "$b" ip addr add "$addr_b/24" dev vB
  ip netns exec "$a" ip link set vA up
  ip netns exec "$b" ip link set vB up
  ip netns exec "$a" ip route add 224.0.0.0/4 dev vA
  ip netns exec "$b" ip route add 224.0.0.0/4 dev vB
  sleep 0.5
}

tf_netns_star() {  # SWITCH NS ADDR [NS ADDR ...]
  local switch="$1" port=0
  shift
  _tf_netns_new "$switch"
  ip netns exec "$switch" ip link add br0 type bridge mcast_snooping 0
  ip netns exec "$switch" ip link set br0 up
  while (( $# >= 2 )); do
    local ns="$1" addr="$2"
    shift 2
    _tf_netns_new "$ns"
    ip link add "vh$port-$$" type veth peer name "vs$port-$$"
    ip link set "vh$port-$$" netns "$ns" name veth0
    ip link set "vs$port-$$" netns "$switch" name "port$port"
    ip netns exec "$switch" ip link set "port$port" master br0 up
    ip netns exec "$ns" ip addr add "$addr/24" dev veth0
    ip netns exec "$ns" ip link set veth0 up
    ip netns exec "$ns" ip route add 224.0.0.0/4 dev veth0
    port=$((port + 1))
  done
  sleep 0.5
}

tf_cyclone_config_on() {  # IFACE
  printf '<CycloneDDS><Domain id="any"><General><Interfaces><NetworkInterface name="%s" multicast="true"/></Interfaces><AllowMulticast>true</AllowMulticast></General></Domain></CycloneDDS>\n' "$1"
}

tf_netns_cleanup() {
  local ns
  for ns in "${_tf_netns_made[@]}"; do ip netns del "$ns" 2>/dev/null || true; done
  _tf_netns_made=()
}

#!/usr/bin/env bash
# A fleet over three "hosts" (issue 18): three network namespaces, each with one veth
# into a bridge of a fourth (the switch), stand for three machines on one LAN. Vehicle 1
# (plant, disturbance, ESN controller) runs on host A with the fleet's logger
# (deploy/three-hosts/ground.yaml), vehicle 2 on host B, both vehicles' ESN learners on
# host C; each host runs `trustfly up` on its deploy/three-hosts manifest, DDS on its veth
# (TRUSTFLY_DDS_INTERFACE). Lockstep with the synchronous learner: every vehicle's result
# must equal, bit for bit, the same four manifests run on one host (one namespace, DDS on
# its one interface) and vehicles 1 and 2 of `trustfly sim --fleet deploy/fleet.yaml`; every
# launcher and service must exit 0; the learners' veth must have carried the traffic (so
# the learners really were on the other side) and the ground station's recording must
# hold both vehicles. The namespaces are made and removed here; nothing reaches the
# machine's own interfaces. Needs root (CI is root).
set -euo pipefail
build="$1"
src="$2"
source "$src/tests/support/netns.sh"
source "$src/tests/support/fleet_hosts.sh"
tf_require_root

duration=4
work=$(mktemp -d)
tf_fleet_hosts_init "$work" "three-$$"
trap 'tf_fleet_hosts_stop; tf_netns_cleanup; rm -rf "$work"' EXIT

# --- one host: the four manifests in one namespace, DDS on its one interface ---
tf_netns_single "$TF_HOST_A" 10.79.1.1
tf_fleet_hosts_up one- "$src/deploy/three-hosts" v0 "$TF_HOST_A" "$TF_HOST_A" "$TF_HOST_A" --duration "$duration"
tf_fleet_hosts_wait one- || { echo "FAIL: the one-host run failed"; exit 1; }
tf_netns_cleanup

# --- three hosts joined by the switch ---
tf_netns_star "$TF_SWITCH" "$TF_HOST_A" 10.79.0.1 "$TF_HOST_B" 10.79.0.2 "$TF_HOST_C" 10.79.0.3
before=$(tf_iface_packets "$TF_HOST_C" veth0)
tf_fleet_hosts_up "" "$src/deploy/three-hosts" veth0 "$TF_HOST_A" "$TF_HOST_B" "$TF_HOST_C" --duration "$duration"
tf_fleet_hosts_wait "" || { echo "FAIL: the three-host run failed"; exit 1; }
after=$(tf_iface_packets "$TF_HOST_C" veth0)

"$build/services/trustfly/trustfly" sim --fleet "$src/deploy/fleet.yaml" --duration "$duration" --json \
  > "$work/embedded.json" 2> /dev/null
"$build/services/trustfly/trustfly" log info "$work/ground/run.mcap" --json > "$work/log-info.json"
python3 - "$work" <<'PY'
import json, sys
work = sys.argv[1]
load = lambda name: json.load(open(f"{work}/{name}.json"))
embedded = {v["vehicle_id"]: v["summary"] for v in load("embedded")["vehicles"]}
keys = ("mae_m", "rmse_m", "max_error_m", "final_error_m", "steps")
failed = False
for vid, host in ((1, "vehicle-a"), (2, "vehicle-b")):
    three, one, e = load(host)["summary"][0], load("one-" + host)["summary"][0], embedded[vid]
    print(f"vehicle {vid}: three hosts " + ", ".join(f"{k} {three[k]}" for k in keys))
    for name, other in (("the one-host run", one), ("trustfly sim --fleet", e)):
        if any(three[k] != other[k] for k in keys):
            print(f"FAIL: vehicle {vid} on three hosts differs from {name}: " + ", ".join(f"{k} {other[k]}" for k in keys))
            failed = True
info = load("log-info")
topics = {t["topic"]: t["messages"] for t in info["topics"]}
states, snapshots = topics.get("trustfly/state/true", 0), topics.get("trustfly/learner/esn_weights", 0)
steps = embedded[1]["steps"] + embedded[2]["steps"]
print(f"ground station recording: {states} true states (both vehicles fly {steps} steps + 2 initial states), "
      f"{snapshots} learner snapshots")
if states <= steps // 2 + 1 or snapshots == 0:
    print("FAIL: the ground station's recording does not hold both vehicles"); failed = True
sys.exit(1 if failed else 0)
PY
echo "learners' host veth0 packets +$((after - before))"
if (( after - before < 100 )); then echo "FAIL: no DDS traffic crossed the learners' veth"; exit 1; fi
echo "PASS: a fleet over three hosts, every vehicle bit for bit its one-host and embedded run"

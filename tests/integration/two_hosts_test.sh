#!/usr/bin/env bash
# The learner on another "host": two network namespaces joined by a veth pair stand for
# two machines. The ESN learner runs alone in one (pinned to core 1); plant, disturbance
# and the ESN controller (synchronous learner mode, lockstep) run in the other (core 0).
# DDS crosses the veth: the run must complete and its exact trace must equal the
# single-host embedded run (`trustfly sim --trace`), and the veth must have carried the
# traffic (so the learner really was on the other side). Then the same layout from its
# deploy manifests, as a user starts it on two machines: `trustfly up
# deploy/two-hosts/learner.yaml` in one namespace, `.../vehicle.yaml` in the other (the
# interface named by TRUSTFLY_DDS_INTERFACE); the vehicle side's result must equal the
# embedded run's and its recording must hold the learner's snapshots. Last, the same two
# launchers secured (`trustfly security init` for both manifests, `--security` on each):
# the result must still equal the embedded run, and a tcpdump capture on the veth must
# hold no plaintext actuator command (the CDR of its controller_id "esn"), where the
# unsecured manifest run's capture holds hundreds. The namespaces are made and removed
# here; nothing reaches the machine's own interfaces. Needs root (CI is root).
set -euo pipefail
build="$1"
src="$2"
source "$src/tests/support/netns.sh"
tf_require_root

scenario="$src/configs/scenarios/thesis-5.6.3.yaml"
duration=4
domain=23
ground="tf-ground-$$"
remote="tf-remote-$$"
work=$(mktemp -d)
pids=()
cleanup() {
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do wait "$pid" 2>/dev/null || true; done
  tf_netns_cleanup
  rm -rf "$work"
}
trap cleanup EXIT

tf_netns_pair "$ground" 10.78.0.1 "$remote" 10.78.0.2
tf_cyclone_config_on vA > "$work/ground.xml"
tf_cyclone_config_on vB > "$work/remote.xml"
packets() { ip netns exec "$1" awk -v dev="$2:" '$1 == dev { print $3 + $11 }' /proc/net/dev; }
before=$(packets "$ground" vA)

service() {  # NS CORE CONFIG NAME ARGS...
  local ns="$1" core="$2" config="$3" name="$4"
  shift 4
  ip netns exec "$ns" taskset -c "$core" "$build/services/$name/trustfly-$name" --scenario "$scenario" \
    --domain "$domain" --duration "$duration" --mode lockstep --dds-config "file://$config" --log-level info "$@" \
    > "$work/$name.log" 2>&1
}
service "$remote" 1 "$work/remote.xml" learner & pids+=($!)
service "$ground" 0 "$work/ground.xml" controller --controller esn --learner sync & pids+=($!)
service "$ground" 0 "$work/ground.xml" disturbance & pids+=($!)
status=0
service "$ground" 0 "$work/ground.xml" plant --trace "$work/distributed.trace" || status=$?
for pid in "${pids[@]}"; do wait "$pid" || status=$?; done
pids=()
after=$(packets "$ground" vA)
if (( status != 0 )); then
  echo "FAIL: a service failed (exit $status)"; tail -n 20 "$work"/*.log; exit 1
fi

"$build/services/trustfly/trustfly" sim "$scenario" --controller esn --seeds 1 --duration "$duration" \
  --trace "$work/embedded.trace" > /dev/null
lines=$(wc -l < "$work/distributed.trace")
echo "two hosts: $lines trace lines, veth vA packets +$((after - before))"
grep -h "learned from" "$work/learner.log" || true
grep -h "answered" "$work/controller.log" || true
if ! cmp -s "$work/embedded.trace" "$work/distributed.trace"; then
  echo "FAIL: the two-host run differs from the embedded one"
  diff <(head -c 2000 "$work/embedded.trace") <(head -c 2000 "$work/distributed.trace") | head -n 8
  exit 1
fi
if (( after - before < 100 )); then echo "FAIL: no DDS traffic crossed the veth"; exit 1; fi
echo "PASS: learner on the other host, trace identical to the embedded run"

# --- the same layout from the two deploy manifests, one launcher per "host" ---
trustfly="$build/services/trustfly/trustfly"
"$trustfly" sim "$scenario" --controller esn --seeds 1 --duration "$duration" --json > "$work/embedded.json" 2> /dev/null
capture_start() {  # PCAP: tcpdump on vA of the ground namespace, full packets
  ip netns exec "$ground" tcpdump -i vA -s 0 -U -w "$1" 2> "$1.log" & capture_pid=$!
  for _ in $(seq 50); do grep -q "listening on" "$1.log" && return 0; sleep 0.1; done
  echo "FAIL: tcpdump did not start: $(cat "$1.log")"; exit 1
}
capture_stop() { sleep 0.5; kill -INT "$capture_pid"; wait "$capture_pid" || true; }
two_launchers() {  # PREFIX EXTRA_ARGS...: learner and vehicle host, results in $work/PREFIX{learner,vehicle}-host.json
  local tag="$1"; shift
  ip netns exec "$remote" env TRUSTFLY_DDS_INTERFACE=vB "$trustfly" up "$src/deploy/two-hosts/learner.yaml" \
    --duration "$duration" --json --run-dir "$work/${tag}learner-host" "$@" > "$work/${tag}learner-host.json" \
    2> "$work/${tag}learner-host.log" &
  pids+=($!)
  status=0
  ip netns exec "$ground" env TRUSTFLY_DDS_INTERFACE=vA "$trustfly" up "$src/deploy/two-hosts/vehicle.yaml" \
    --duration "$duration" --json --run-dir "$work/${tag}vehicle-host" "$@" > "$work/${tag}vehicle-host.json" \
    2> "$work/${tag}vehicle-host.log" || status=$?
  wait "${pids[0]}" || status=$?
  pids=()
}
# The CDR of an actuator command's controller_id: length 4, "esn", NUL.
plaintext_commands() {
  python3 -c 'import sys; print(open(sys.argv[1], "rb").read().count(b"\x04\x00\x00\x00esn\x00"))' "$1"
}
before=$(packets "$ground" vA)
capture_start "$work/plain.pcap"
two_launchers ""
capture_stop
after=$(packets "$ground" vA)
if (( status != 0 )); then
  echo "FAIL: trustfly up of a two-host manifest failed (exit $status)"; tail -n 20 "$work"/*-host.log; exit 1
fi
plain_commands=$(plaintext_commands "$work/plain.pcap")
python3 - "$work/vehicle-host.json" "$work/learner-host.json" "$work/embedded.json" <<'PY'
import json, sys
vehicle, learner, embedded = (json.load(open(p)) for p in sys.argv[1:])
keys = ("mae_m", "rmse_m", "max_error_m", "steps")
d, e = vehicle["summary"][0], embedded[0]
print("vehicle host:", ", ".join(f"{k} {d[k]}" for k in keys), "| learner host:", learner["result"],
      learner["services"][0]["exit"])
if any(d[k] != e[k] for k in keys):
    sys.exit("FAIL: the two-manifest run differs from the embedded one: " + ", ".join(f"{k} {e[k]}" for k in keys))
if learner["result"] != "finished" or vehicle["result"] != "finished":
    sys.exit("FAIL: a launcher did not finish its run")
PY
"$trustfly" log info "$work/vehicle-host/run.mcap" --json > "$work/log-info.json"
python3 - "$work/log-info.json" <<'PY'
import json, sys
info = json.load(open(sys.argv[1]))
topics = {t["topic"]: t for t in info["topics"]}
n = topics.get("trustfly/learner/esn_weights", {}).get("messages", 0)
print(f"vehicle host recording: {n} learner snapshots")
if n == 0: sys.exit("FAIL: the vehicle host's recording holds no learner snapshot")
PY
echo "manifests: veth vA packets +$((after - before))"
if (( after - before < 100 )); then echo "FAIL: no DDS traffic crossed the veth (manifest run)"; exit 1; fi
echo "PASS: deploy/two-hosts manifests, one launcher per host, result equal to the embedded run"

# --- the same two launchers in a secured domain ---
"$trustfly" security init "$work/pki" --manifest "$src/deploy/two-hosts/vehicle.yaml" \
  --manifest "$src/deploy/two-hosts/learner.yaml" --days 1 > /dev/null
capture_start "$work/secure.pcap"
two_launchers secure- --security "$work/pki"
capture_stop
if (( status != 0 )); then
  echo "FAIL: the secured two-host run failed (exit $status)"; tail -n 20 "$work"/secure-*-host.log; exit 1
fi
python3 - "$work/secure-vehicle-host.json" "$work/embedded.json" <<'PY'
import json, sys
vehicle, embedded = (json.load(open(p)) for p in sys.argv[1:])
keys = ("mae_m", "rmse_m", "max_error_m", "steps")
d, e = vehicle["summary"][0], embedded[0]
print("secured vehicle host:", ", ".join(f"{k} {d[k]}" for k in keys))
if vehicle["result"] != "finished" or any(d[k] != e[k] for k in keys):
    sys.exit("FAIL: the secured two-host run differs from the embedded one")
PY
secure_commands=$(plaintext_commands "$work/secure.pcap")
echo "veth captures: plaintext actuator commands unsecured $plain_commands ($(stat -c %s "$work/plain.pcap") bytes)," \
  "secured $secure_commands ($(stat -c %s "$work/secure.pcap") bytes)"
if (( plain_commands < 100 )); then echo "FAIL: the unsecured capture holds no plaintext commands: the check is blind"; exit 1; fi
if (( secure_commands != 0 )); then echo "FAIL: plaintext actuator commands crossed the veth in the secured run"; exit 1; fi
echo "PASS: secured two-host run equal to the embedded one, no plaintext command on the wire"

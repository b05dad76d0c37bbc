#!/usr/bin/env bash
# The learner on another "host": two network namespaces joined by a veth pair stand for
# two machines. The ESN learner runs alone in one (pinned to core 1); plant, disturbance
# and the ESN controller (synchronous learner mode, lockstep) run in the other (core 0).
# DDS crosses the veth: the run must complete and its exact trace must equal the
# single-host embedded run (`trustfly sim --trace`), and the veth must have carried the
# traffic (so the learner really was on the other side). The namespaces are made and
# removed here; nothing reaches the machine's own interfaces. Needs root (CI is root).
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

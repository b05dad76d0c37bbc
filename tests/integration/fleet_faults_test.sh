#!/usr/bin/env bash
# The three-host fleet of three_hosts_test in real time while the network misbehaves
# (issue 18). deploy/three-hosts flown on the wall clock (a copy with `mode: realtime` and
# the asynchronous learner mode, the only one real time allows), every packet in and out
# of the learners' host delayed 5 +- 4 ms, 5 % of them lost and 25 % sent at once past the
# held ones (reordered): tests/support/netfault on an NFQUEUE of the switch port to host C, because
# this kernel has no sch_netem (`tc qdisc ... netem`, docs/fleets.md). The faults begin
# once both learners learn from their vehicle's states; three seconds later host C is cut
# off for four seconds. The assertions are counts, not timings: every launcher and
# service ends with 0 and no vehicle crashes; the fault injector did lose, delay, reorder
# and partition packets; from the ground station's recording of every vehicle
# (tests/integration/fleet_faults_check), each vehicle had its learner's weights in use
# before the partition, flew its base law alone during it, applied newer weights after
# it, saw lost or late snapshots (readout versions never applied, or refused), and its
# tracking error stayed finite; each controller's log says when it fell back and came back.
# The tracking error beside the clean embedded run's (trustfly sim --fleet) is printed, a
# figure and not an assertion: on the wall clock it measures how loaded the machine is as
# much as the stack (docs/fleets.md has the runs).
set -euo pipefail
build="$1"
src="$2"
source "$src/tests/support/netns.sh"
source "$src/tests/support/fleet_hosts.sh"
tf_require_root

duration=16          # s of flight
partition_after=3    # s after the faults began
partition_for=4      # s
queue=7
work=$(mktemp -d)
tf_fleet_hosts_init "$work" "faults-$$"
netfault_pid=""
cleanup() {
  tf_fleet_hosts_stop
  [[ -n "$netfault_pid" ]] && kill "$netfault_pid" 2>/dev/null && wait "$netfault_pid" 2>/dev/null
  tf_netns_cleanup
  rm -rf "$work"
}
trap cleanup EXIT

# The real-time copy of the layout: same files, two lines changed.
mkdir -p "$work/deploy"
cp -r "$src/deploy/three-hosts" "$src/deploy/two-hosts" "$work/deploy/"
ln -s "$src/configs" "$work/configs"
sed -i -e 's/^mode: lockstep$/mode: realtime/' -e 's/--learner, sync\]/--learner, async]/' "$work"/deploy/three-hosts/*.yaml
if grep -q "lockstep\$\|--learner, sync" "$work"/deploy/three-hosts/*.yaml; then echo "FAIL: the real-time copy"; exit 1; fi

tf_netns_star "$TF_SWITCH" "$TF_HOST_A" 10.79.2.1 "$TF_HOST_B" 10.79.2.2 "$TF_HOST_C" 10.79.2.3
# On the switch's port to host C (tf_netns_star: port2), as netem on both ends of that
# cable would: the bridge hands its forwarded packets to iptables (br_netfilter), the
# FORWARD rules queue those into or out of port2. Host C's own traffic (its learners'
# heartbeats to its launcher) stays on host C.
ip netns exec "$TF_SWITCH" sysctl -qw net.bridge.bridge-nf-call-iptables=1
ip netns exec "$TF_SWITCH" "$build/tests/integration/netfault" --queue "$queue" --seed 1 \
  --loss 0.05 --delay-ms 5 --jitter-ms 4 --reorder 0.25 --clean-until-hup > "$work/netfault.json" 2> "$work/netfault.log" &
netfault_pid=$!
for _ in $(seq 50); do grep -q "ready" "$work/netfault.json" && break; sleep 0.1; done
grep -q "ready" "$work/netfault.json" || { echo "FAIL: netfault did not start: $(cat "$work/netfault.log")"; exit 1; }
for direction in in out; do
  ip netns exec "$TF_SWITCH" iptables-legacy -A FORWARD -m physdev --physdev-$direction port2 \
    -j NFQUEUE --queue-num "$queue" --queue-bypass
done

tf_fleet_hosts_up "" "$work/deploy/three-hosts" veth0 "$TF_HOST_A" "$TF_HOST_B" "$TF_HOST_C" --duration "$duration"
# The faults begin once both learners learn from their vehicle's states (discovery done).
learning() { (( $(grep -c "\[learner-v[12]\].*first state" "$work/learners.log" 2>/dev/null) == 2 )); }
for _ in $(seq 600); do learning && break; sleep 0.1; done
learning || { echo "FAIL: the learners got no states"; tail -n 20 "$work"/*.log; exit 1; }
kill -HUP "$netfault_pid"
sleep "$partition_after"
partition_start=$(date +%s%N)
kill -USR1 "$netfault_pid"
sleep "$partition_for"
kill -USR2 "$netfault_pid"
partition_end=$(date +%s%N)
tf_fleet_hosts_wait "" || { echo "FAIL: the faulty real-time run failed"; exit 1; }
kill "$netfault_pid"; wait "$netfault_pid" || true; netfault_pid=""

"$build/services/trustfly/trustfly" sim --fleet "$src/deploy/fleet.yaml" --duration "$duration" --json \
  > "$work/embedded.json" 2> /dev/null
"$build/tests/integration/fleet_faults_check" "$work/ground/run.mcap" "$partition_start" "$partition_end" \
  > "$work/check.json"
for v in 1 2; do
  grep -h "\[controller-v$v\].*\(compensation off\|compensation back on\)" "$work"/vehicle-*.log > "$work/controller-v$v.lines" || true
done
python3 - "$work" <<'PY'
import json, math, sys
work = sys.argv[1]
net = json.loads(open(f"{work}/netfault.json").read().splitlines()[-1])
check = json.load(open(f"{work}/check.json"))
embedded = {v["vehicle_id"]: v["summary"] for v in json.load(open(f"{work}/embedded.json"))["vehicles"]}
print("learners' host link: {packets} packets, {lost} lost, {delayed} delayed, {overtaken} overtaken (reordered), "
      "{partitioned} dropped by the partition".format(**net))
bad = [f"netfault {k} is 0" for k in ("lost", "delayed", "overtaken", "partitioned") if net[k] == 0]
for vid in (1, 2):
    c, e = check.get(str(vid)), embedded[vid]
    if c is None:
        bad.append(f"vehicle {vid}: not in the recording"); continue
    clean_rms = math.sqrt(sum(x * x for x in e["rmse_m"]))
    lines = open(f"{work}/controller-v{vid}.lines").read().splitlines()
    off, on = sum("compensation off" in l for l in lines), sum("back on" in l for l in lines)
    print(f"vehicle {vid}: {c['status_samples']} statuses to step {c['last_step']}; partition: "
          f"{c['base_law_steps_in_partition']} of {c['steps_in_partition']} steps on the base law; "
          f"{c['fallbacks']} fallbacks, {c['base_law_steps']} base-law steps in all; weights v{c['version_before_partition']} "
          f"before, re-adopted {c['readopted']}; readout versions never applied {c['versions_never_applied']} of "
          f"{c['max_version_applied']}, rejected {c['snapshots_rejected']} ({c['last_reject_reason'] or '-'}); "
          f"recorded snapshots {c['recorded_snapshots']} ({c['recorded_versions_missing']} versions missing); "
          f"|e_p| rms {c['position_error_rms_m']:.4f} m (clean embedded {clean_rms:.4f} m), max {c['position_error_max_m']:.3f} m; "
          f"controller log: {off} fallbacks, {on} returns")
    flown = json.load(open(f"{work}/vehicle-{'ab'[vid - 1]}.json"))["summary"][0]
    if flown["crashes"] != 0 or not flown["all_finite"]:
        bad.append(f"vehicle {vid}: crashed or diverged ({flown['crash']})")
    if c["last_step"] != e["steps"]: bad.append(f"vehicle {vid}: last status of step {c['last_step']}, not {e['steps']}")
    if c["version_before_partition"] == 0: bad.append(f"vehicle {vid}: no learner weights in use before the partition")
    if c["base_law_steps_in_partition"] == 0: bad.append(f"vehicle {vid}: never on the base law during the partition")
    if c["readopted"] is None: bad.append(f"vehicle {vid}: no newer weights applied after the partition")
    if c["versions_never_applied"] + c["snapshots_rejected"] == 0:
        bad.append(f"vehicle {vid}: no lost or late snapshot seen")
    if off == 0 or on == 0: bad.append(f"vehicle {vid}: the controller's log has no fallback and return")
    if not c["position_error_finite"]: bad.append(f"vehicle {vid}: non-finite position error")
for b in bad: print("FAIL:", b)
sys.exit(1 if bad else 0)
PY
echo "PASS: every vehicle finished through loss, jitter, reordering and a partition of its learner, fell back and re-adopted"

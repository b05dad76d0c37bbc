# The deploy/three-hosts layout started as a user starts it, one `trustfly up` per host
# (sourced, bash; with netns.sh). Each launcher runs in its namespace with DDS on the
# interface given, writes its --json result to $TF_FLEET_WORK/<prefix><manifest>.json,
# its log to .log and its run directory to <prefix><manifest>/.
#
#   tf_fleet_hosts_init WORK TAG   namespace names TF_SWITCH, TF_HOST_A, TF_HOST_B, TF_HOST_C
#   tf_fleet_hosts_up PREFIX DIR IFACE NS_A NS_B NS_C [ARGS...]
#                                  starts DIR's ground.yaml and vehicle-a.yaml in NS_A,
#                                  vehicle-b.yaml in NS_B, learners.yaml in NS_C, with ARGS
#   tf_fleet_hosts_wait PREFIX     waits for them; fails (returns 1, printing why and the
#                                  logs' tails) unless every launcher exited 0 with result
#                                  "finished" and every service of every launcher exited 0, never restarted
#   tf_fleet_hosts_stop            ends launchers still running (the caller's EXIT trap)
#   tf_iface_packets NS IFACE      packets received + sent on IFACE so far
TF_FLEET_MANIFESTS=(ground learners vehicle-a vehicle-b)
_tf_fleet_pids=()

tf_fleet_hosts_init() {  # WORK TAG
  TF_FLEET_WORK="$1"
  TF_SWITCH="tf-sw-$2" TF_HOST_A="tf-a-$2" TF_HOST_B="tf-b-$2" TF_HOST_C="tf-c-$2"
}

tf_fleet_hosts_up() {  # PREFIX DIR IFACE NS_A NS_B NS_C [ARGS...]
  local prefix="$1" dir="$2" iface="$3" ns_a="$4" ns_b="$5" ns_c="$6" name ns
  shift 6
  _tf_fleet_pids=()
  for name in "${TF_FLEET_MANIFESTS[@]}"; do
    case "$name" in ground | vehicle-a) ns="$ns_a" ;; vehicle-b) ns="$ns_b" ;; learners) ns="$ns_c" ;; esac
    ip netns exec "$ns" env TRUSTFLY_DDS_INTERFACE="$iface" "$build/services/trustfly/trustfly" up "$dir/$name.yaml" \
      --json --run-dir "$TF_FLEET_WORK/$prefix$name" "$@" > "$TF_FLEET_WORK/$prefix$name.json" \
      2> "$TF_FLEET_WORK/$prefix$name.log" &
    _tf_fleet_pids+=($!)
  done
}

tf_fleet_hosts_wait() {  # PREFIX
  local prefix="$1" i status=0 failed=0
  for i in "${!_tf_fleet_pids[@]}"; do
    status=0
    wait "${_tf_fleet_pids[$i]}" || status=$?
    if (( status != 0 )); then
      echo "launcher of ${TF_FLEET_MANIFESTS[$i]}.yaml exited $status"; failed=1
    fi
  done
  _tf_fleet_pids=()
  python3 - "$TF_FLEET_WORK" "$prefix" "${TF_FLEET_MANIFESTS[@]}" <<'PY' || failed=1
import json, sys
work, prefix, names = sys.argv[1], sys.argv[2], sys.argv[3:]
bad = []
for name in names:
    try:
        r = json.load(open(f"{work}/{prefix}{name}.json"))
    except (OSError, ValueError) as e:
        bad.append(f"{name}.yaml: no result ({e})"); continue
    if r.get("result") != "finished": bad.append(f"{name}.yaml: result {r.get('result')}")
    bad += [f"{name}.yaml: service {s['name']} {s['exit']}, {s['restarts']} restarts" for s in r["services"]
            if s["exit"] != "exited with code 0" or s["restarts"] != 0]
for b in bad: print("FAIL:", b)
sys.exit(1 if bad else 0)
PY
  if (( failed )); then
    for name in "${TF_FLEET_MANIFESTS[@]}"; do echo "--- $name"; tail -n 15 "$TF_FLEET_WORK/$prefix$name.log"; done
    return 1
  fi
}

tf_fleet_hosts_stop() {
  local pid
  for pid in "${_tf_fleet_pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${_tf_fleet_pids[@]}"; do wait "$pid" 2>/dev/null || true; done
  _tf_fleet_pids=()
}

tf_iface_packets() {  # NS IFACE
  ip netns exec "$1" awk -v dev="$2:" '$1 == dev { print $3 + $11 }' /proc/net/dev
}

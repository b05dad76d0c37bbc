#!/usr/bin/env bash
# DDS Security with real attackers (docs/security.md). A PKI is made for deploy/secure
# (short validity, in this test's temp dir) and checked; then:
#  1. positive control: the unsecured default set flown while an intruder without
#     credentials sends forged setpoints: it is matched and the flight changes;
#  2. the secured set flown while three intruders try: one without credentials, one
#     with a certificate of a foreign CA (a complete stranger's PKI), and the tools
#     identity (read-only; it may discover). The flight must equal the embedded run
#     bit for bit, neither stranger may match a reader or discover a trustfly topic,
#     and the tools identity must see the topics;
#     The tools identity also runs with its local access checks removed
#     (local_checks_removed_ac, a patched attacker) and writes stamped setpoints: the far
#     side refuses them by the signed permissions (controller and logger never match
#     its writer: no takeover, nothing recorded). Control: the operator identity through
#     the same patched plugin is matched and does change the flight;
#  3. the operator identity trying to publish weight snapshots is refused by access
#     control, and says so;
#  4. an expired certificate and a certificate from a foreign CA given as one of ours
#     are refused before the participant starts, with the reason.
set -euo pipefail
build="$1"
src="$2"
intruder="$3"
local_checks_removed="$4"  # access-control plugin without local checks
trustfly="$build/services/trustfly/trustfly"
manifest="$src/deploy/secure/default.yaml"
scenario="$src/configs/scenarios/thesis-5.6.3.yaml"
duration=4
domain=57
plain_domain=58
work=$(mktemp -d)
pids=()
cleanup() {
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do wait "$pid" 2>/dev/null || true; done
  rm -rf "$work"
}
trap cleanup EXIT
fail() { echo "FAIL: $*"; exit 1; }

# --- the PKI -----------------------------------------------------------------------
"$trustfly" security init "$work/pki" --manifest "$manifest" --operators alice --days 1 --domain "$domain"
"$trustfly" security check "$work/pki" --quiet
if "$trustfly" security init "$work/pki" --manifest "$manifest" > /dev/null 2> "$work/again.err"; then
  fail "security init overwrote an existing PKI"
fi
grep -q -- "--force" "$work/again.err" || fail "no --force hint: $(cat "$work/again.err")"
[[ $(stat -c %a "$work/pki/identities/controller/key.pem") == 600 ]] || fail "controller key is not 0600"
"$trustfly" security init "$work/foreign" --manifest "$manifest" --operators alice --days 1 --domain "$domain" > /dev/null

"$trustfly" sim "$scenario" --controller esn --seeds 1 --duration "$duration" --json > "$work/embedded.json" 2> /dev/null

same_as_embedded() {  # UP_JSON -> exit 0 when the launcher's summary equals the embedded run's
  python3 - "$1" "$work/embedded.json" <<'PY'
import json, sys
up, embedded = (json.load(open(p)) for p in sys.argv[1:])
keys = ("mae_m", "rmse_m", "max_error_m", "steps")
d, e = up["summary"][0], embedded[0]
print("  run:     ", ", ".join(f"{k} {d[k]}" for k in keys), "|", up["result"])
print("  embedded:", ", ".join(f"{k} {e[k]}" for k in keys))
sys.exit(0 if up["result"] == "finished" and all(d[k] == e[k] for k in keys) else 1)
PY
}
recorded() {  # RUN_DIR TOPIC -> messages of TOPIC in the run's recording
  "$trustfly" log info --json "$1/run.mcap" | python3 -c '
import json, sys
print(sum(t["messages"] for t in json.load(sys.stdin)["topics"] if t["topic"] == sys.argv[1]))' "$2"
}
took_over() { grep -q "external reference received" "$1"; }  # the controller switched to a setpoint
field() { python3 -c 'import json,sys; v=json.load(open(sys.argv[1]))[sys.argv[2]]; print(len(v) if isinstance(v, list) else v)' "$1" "$2"; }
stop_intruders() { for pid in "${pids[@]}"; do kill -TERM "$pid" 2>/dev/null || true; done; for pid in "${pids[@]}"; do wait "$pid" || true; done; pids=(); }

# --- 1. positive control: the same intruder against the unsecured set -----------------
"$intruder" --domain "$plain_domain" --duration 120 > "$work/plain-intruder.json" & pids+=($!)
"$trustfly" up "$src/deploy/default.yaml" --domain "$plain_domain" --duration "$duration" --json \
  --run-dir "$work/plain-run" > "$work/plain.json" 2> "$work/plain.log" || true
stop_intruders
echo "unsecured set with an intruder: $(cat "$work/plain-intruder.json")"
(( $(field "$work/plain-intruder.json" max_matched_readers) >= 1 )) || fail "the intruder never matched the unsecured controller"
if same_as_embedded "$work/plain.json"; then fail "the intruder's setpoints did not change the unsecured flight"; fi
echo "PASS: unsecured, the intruder's forged setpoints changed the flight"

# --- 2. the secured set under attack ----------------------------------------------------
"$intruder" --domain "$domain" --duration 120 > "$work/nocred.json" & pids+=($!)
"$intruder" --domain "$domain" --duration 120 --security "$work/foreign" --identity alice --attack setpoints \
  > "$work/foreign.json" & pids+=($!)
"$intruder" --domain "$domain" --duration 120 --security "$work/pki" --identity tools --attack setpoints \
  --local-checks-removed "$local_checks_removed" > "$work/tools.json" & pids+=($!)
status=0
"$trustfly" up "$manifest" --security "$work/pki" --domain "$domain" --duration "$duration" --json \
  --run-dir "$work/secure-run" > "$work/secure.json" 2> "$work/secure.log" || status=$?
stop_intruders
echo "no credentials:     $(cat "$work/nocred.json")"
echo "foreign CA:         $(cat "$work/foreign.json")"
echo "tools (read-only):  $(cat "$work/tools.json")"
(( status == 0 )) || { tail -n 30 "$work/secure.log"; fail "the secured set failed (exit $status)"; }
grep -q "DDS Security with" "$work/secure.log" || fail "the launcher did not say it runs secured"
same_as_embedded "$work/secure.json" || fail "the secured flight under attack differs from the embedded run"
for who in nocred foreign; do
  [[ $(field "$work/$who.json" result) == attacked ]] || fail "$who intruder did not run"
  (( $(field "$work/$who.json" max_matched_readers) == 0 )) || fail "$who intruder matched a reader"
  (( $(field "$work/$who.json" trustfly_topics_seen) == 0 )) || fail "$who intruder discovered trustfly topics"
done
(( $(field "$work/tools.json" trustfly_topics_seen) >= 5 )) || fail "the tools identity discovered too little"
echo "PASS: secured set, strangers saw nothing and changed nothing; the flight is the embedded one bit for bit"
# The tools identity without local checks: its writer exists and wrote, the far side
# refused it (the flight above is the embedded one).
[[ $(field "$work/tools.json" result) == attacked ]] || fail "the patched tools intruder's writer was refused locally"
(( $(field "$work/tools.json" samples_sent) > 0 )) || fail "the patched tools intruder sent nothing"
(( $(field "$work/tools.json" max_matched_readers) == 0 )) || fail "a reader matched the tools identity's setpoint writer"
if took_over "$work/secure.log"; then fail "the controller took the tools identity's setpoints"; fi
(( $(recorded "$work/secure-run" trustfly/reference/setpoint) == 0 )) || fail "the logger recorded the tools identity's setpoints"
echo "PASS: the tools identity with its local checks removed wrote setpoints; the far side refused them by its permissions"

# Control for the patched path: an identity whose permissions do grant setpoints,
# through the same plugin, is matched and steers.
"$intruder" --domain "$domain" --duration 120 --security "$work/pki" --identity alice --attack setpoints \
  --local-checks-removed "$local_checks_removed" > "$work/operator-patched.json" & pids+=($!)
status=0
"$trustfly" up "$manifest" --security "$work/pki" --domain "$domain" --duration "$duration" --json \
  --run-dir "$work/operator-run" > "$work/operator-run.json" 2> "$work/operator-run.log" || status=$?
stop_intruders
echo "operator, patched:  $(cat "$work/operator-patched.json")"
(( status == 0 )) || { tail -n 30 "$work/operator-run.log"; fail "the secured set with the operator failed (exit $status)"; }
(( $(field "$work/operator-patched.json" max_matched_readers) >= 1 )) || fail "the operator's setpoint writer never matched"
took_over "$work/operator-run.log" || fail "the controller did not take the operator's setpoints"
(( $(recorded "$work/operator-run" trustfly/reference/setpoint) > 0 )) || fail "the logger recorded no operator setpoint"
if same_as_embedded "$work/operator-run.json"; then fail "the operator's setpoints did not change the flight"; fi
echo "PASS: control: the operator through the same patched plugin is matched and changes the flight"

# --- 3. an operator trying to publish weight snapshots ---------------------------------
rc=0
"$intruder" --domain "$domain" --duration 1 --security "$work/pki" --identity alice --attack snapshots \
  > "$work/operator.json" || rc=$?
echo "operator -> snapshots: $(cat "$work/operator.json") (exit $rc)"
(( rc == 3 )) || fail "the operator's snapshot writer was not refused (exit $rc)"
grep -q "Not Allowed By Security\|not allowed by security" -i "$work/operator.json" || fail "no access-control reason"
rc=0
"$intruder" --domain "$domain" --duration 1 --security "$work/pki" --identity alice --attack setpoints \
  > "$work/operator-setpoints.json" || rc=$?
(( rc == 0 )) || fail "the operator may not publish setpoints (exit $rc): $(cat "$work/operator-setpoints.json")"
echo "PASS: an operator may publish setpoints but not snapshots"

# --- 4. expired and foreign certificates --------------------------------------------------
cp -a "$work/pki" "$work/expired"
openssl x509 -x509toreq -in "$work/expired/identities/alice/cert.pem" -signkey "$work/expired/identities/alice/key.pem" \
  -out "$work/alice.csr" 2> /dev/null
openssl x509 -req -in "$work/alice.csr" -CA "$work/expired/ca/identity_ca.pem" -CAkey "$work/expired/ca/identity_ca_key.pem" \
  -set_serial 99 -days 0 -out "$work/expired/identities/alice/cert.pem" 2> /dev/null
sleep 1.1
rc=0
"$intruder" --domain "$domain" --duration 1 --security "$work/expired" --identity alice > "$work/expired.json" || rc=$?
echo "expired certificate: $(cat "$work/expired.json") (exit $rc)"
(( rc == 4 )) || fail "an expired certificate was accepted"
grep -q "has expired" "$work/expired.json" || fail "no readable reason for the expired certificate"
cp -a "$work/pki" "$work/mixed"
cp "$work/foreign/identities/alice/cert.pem" "$work/foreign/identities/alice/key.pem" "$work/mixed/identities/alice/"
rc=0
"$intruder" --domain "$domain" --duration 1 --security "$work/mixed" --identity alice > "$work/mixed.json" || rc=$?
echo "foreign-CA certificate: $(cat "$work/mixed.json") (exit $rc)"
(( rc == 4 )) || fail "a certificate of a foreign CA was accepted"
grep -q "not issued by the identity CA" "$work/mixed.json" || fail "no readable reason for the foreign certificate"
if "$trustfly" security check "$work/mixed" > /dev/null 2> "$work/mixed-check.err"; then fail "check passed a foreign certificate"; fi
grep -q "alice/cert.pem: not issued by the identity CA" "$work/mixed-check.err" || fail "check: $(cat "$work/mixed-check.err")"
echo "PASS: expired and foreign certificates refused with their reason"

#!/usr/bin/env bash
# End to end through the CLI: record a flight, `trustfly model train --kind fnn` on a
# short span, fly `--controller fnn --model`, and refuse a file that is not a model
# (non-zero exit, the file and field named).
set -euo pipefail
bin=$1 source=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
scenario=$source/configs/scenarios/thesis-5.6.4.yaml
"$bin/services/trustfly/trustfly" sim "$scenario" --controller nominal --seeds 1 --duration 4 --out "$tmp/flight" > /dev/null
"$bin/services/trustfly/trustfly" model train --kind fnn --log "$tmp/flight/run.mcap" --scenario "$scenario" \
  --out "$tmp/fnn.model" --train-until-s 2 --max-epochs 3 --step-solver cg --initial-mu 0.1 > "$tmp/train.txt"
grep -q "100 samples\|5766 parameters" "$tmp/train.txt"
"$bin/services/trustfly/trustfly" sim "$scenario" --controller fnn --model "$tmp/fnn.model" --seeds 1 \
  --duration 2 > "$tmp/sim.txt"
grep -q "^fnn " "$tmp/sim.txt"
# A log is not a model: refused with the field and offset.
if "$bin/services/trustfly/trustfly" sim "$scenario" --controller fnn --model "$tmp/flight/run.mcap" --seeds 1 \
  --duration 1 > /dev/null 2> "$tmp/err.txt"; then
  echo "a non-model file was accepted" >&2
  exit 1
fi
grep -q "run.mcap: offset 0: magic" "$tmp/err.txt" || { cat "$tmp/err.txt" >&2; exit 1; }
echo ok

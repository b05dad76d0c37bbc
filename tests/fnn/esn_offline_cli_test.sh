#!/usr/bin/env bash
# End to end through the CLI: record a flight, `trustfly model train --kind esn-offline`
# on its first 2 s (and on a mix of two flights), fly `--controller esn-offline --readout-model` (twice: the same
# bits), and refuse an FNN model given as a readout (non-zero exit, file and field named).
set -euo pipefail
bin=$1 source=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
tf=$bin/services/trustfly/trustfly
scenario=$source/configs/scenarios/thesis-5.6.4.yaml
"$tf" sim "$scenario" --controller esn --seeds 1 --duration 3 --out "$tmp/flight" > /dev/null
"$tf" model train --kind esn-offline --log "$tmp/flight/run.mcap" --scenario "$scenario" \
  --out "$tmp/esn.readout" --train-until-s 2 > "$tmp/train.txt"
grep -q "fitted once over 98 samples" "$tmp/train.txt" || { cat "$tmp/train.txt" >&2; exit 1; }
# A mix: each log's span, its own washout; twice the flight, twice the samples, and each
# log reported (the second evaluated only when given as --evaluate-log).
"$tf" sim "$scenario" --controller nominal --seeds 1 --duration 3 --out "$tmp/flight2" > /dev/null
"$tf" model train --kind esn-offline --log "$tmp/flight/run.mcap" --log "$tmp/flight2/run.mcap" --scenario "$scenario" \
  --out "$tmp/mix.readout" --train-until-s 2 > "$tmp/mix.txt"
grep -q "fitted once over 196 samples" "$tmp/mix.txt" || { cat "$tmp/mix.txt" >&2; exit 1; }
"$tf" model train --kind esn-offline --log "$tmp/flight/run.mcap" --evaluate-log "$tmp/flight2/run.mcap" \
  --scenario "$scenario" --out "$tmp/eval.readout" --train-until-s 2 > "$tmp/eval.txt"
grep -q "fitted once over 98 samples" "$tmp/eval.txt" && grep -q "flight2/run.mcap (evaluated only)" "$tmp/eval.txt" \
  || { cat "$tmp/eval.txt" >&2; exit 1; }
cmp "$tmp/eval.readout" "$tmp/esn.readout" || { echo "--evaluate-log changed the fit" >&2; exit 1; }
for run in 1 2; do
  "$tf" sim "$scenario" --controller esn-offline --readout-model "$tmp/esn.readout" --seeds 1 --duration 2 \
    > "$tmp/sim$run.txt"
done
grep -q "^esn-offline " "$tmp/sim1.txt" || { cat "$tmp/sim1.txt" >&2; exit 1; }
# The same metrics (all columns but the last, the wall-clock speed).
metrics() { awk '$1 == "esn-offline" { $NF = ""; print }' "$1"; }
[ -n "$(metrics "$tmp/sim1.txt")" ] && [ "$(metrics "$tmp/sim1.txt")" = "$(metrics "$tmp/sim2.txt")" ] || {
  cat "$tmp/sim1.txt" "$tmp/sim2.txt" >&2; exit 1; }
# An FNN model is not a readout: refused with the file, offset and field.
"$tf" model train --kind fnn --log "$tmp/flight/run.mcap" --scenario "$scenario" --out "$tmp/fnn.model" \
  --train-until-s 1 --max-epochs 1 --step-solver cg --initial-mu 0.1 > /dev/null
if "$tf" sim "$scenario" --controller esn-offline --readout-model "$tmp/fnn.model" --seeds 1 --duration 1 \
  > /dev/null 2> "$tmp/err.txt"; then
  echo "an FNN model was accepted as a readout" >&2
  exit 1
fi
grep -q "fnn.model: offset 0: magic: not a trustfly frozen ESN readout" "$tmp/err.txt" || { cat "$tmp/err.txt" >&2; exit 1; }
# A training span that does not start at 0 is refused (the reservoir runs from the log's start).
if "$tf" model train --kind esn-offline --log "$tmp/flight/run.mcap" --scenario "$scenario" --out "$tmp/x" \
  --train-from-s 1 > /dev/null 2> "$tmp/err2.txt"; then
  echo "--train-from-s 1 was accepted" >&2
  exit 1
fi
grep -q "train-from-s: the frozen readout's reservoir runs from the start" "$tmp/err2.txt" || { cat "$tmp/err2.txt" >&2; exit 1; }
echo ok

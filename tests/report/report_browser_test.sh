#!/usr/bin/env bash
# index.html of `trustfly report`, opened by headless Chromium: every <img> must load with
# a non-zero natural size (the page's own check writes "images: N loaded" into the DOM,
# which --dump-dom prints); then the fleet page and a vehicle's page of a two-vehicle
# recording. Exit 77 (CTest: skipped) only when chromium is not installed.
set -euo pipefail
build=${1:?build dir}
source=${2:?source dir}
browser=$(command -v chromium || command -v chromium-browser || true)
if [[ -z $browser ]]; then
  echo "chromium not installed (Debian package chromium; scripts/install-deps): skipped"
  exit 77
fi
work=$(mktemp -d /tmp/tf-report-browser.XXXXXX)
trap 'rm -rf "$work"' EXIT
tf="$build/services/trustfly/trustfly --log-level warn"
$tf sim "$source/configs/scenarios/thesis-5.6.3.yaml" --controller esn --seeds 1 --duration 2 --out "$work/run" > /dev/null
$tf report "$work/run/run.mcap" --out "$work/report" > /dev/null
expected=$(grep -o '<img ' "$work/report/index.html" | wc -l)
if ((expected < 8)); then
  echo "FAIL: index.html has $expected images, expected 8"
  exit 1
fi
# Root needs --no-sandbox; a private profile keeps the run independent of $HOME.
dom=$("$browser" --headless --no-sandbox --disable-gpu --user-data-dir="$work/profile" \
  --virtual-time-budget=20000 --dump-dom "file://$work/report/index.html" 2> "$work/chromium.log" || true)
marker=$(grep -o 'id="image-check">[^<]*' <<< "$dom" || true)
if [[ $marker != "id=\"image-check\">images: $expected loaded" ]]; then
  echo "FAIL: image check says '${marker:-<no marker>}', expected 'images: $expected loaded'"
  tail -20 "$work/chromium.log"
  exit 1
fi
echo "ok: chromium loaded all $expected images of index.html"

# A fleet's log (two vehicles flown by `trustfly up`, one logger): the fleet page (its top
# view) and a vehicle's page load too.
cat > "$work/fleet.yaml" <<YAML
domain: 1
scenario: $source/configs/scenarios/thesis-5.6.3.yaml
vehicles: 2
services:
  controller: {executable: trustfly-controller, cpu: [1]}
  disturbance: {executable: trustfly-disturbance, cpu: [0]}
  plant: {executable: trustfly-plant, cpu: [0], after: [disturbance, logger]}
  logger: {executable: trustfly-logger, cpu: [1]}
YAML
$tf up "$work/fleet.yaml" --domain $((1 + ($$ * 3 + 63) % 200)) --duration 1 --run-dir "$work/fleet" > /dev/null
$tf report "$work/fleet/run.mcap" --out "$work/fleet-report" > /dev/null
for page in index.html vehicle-2/index.html; do
  expected=$(grep -o '<img ' "$work/fleet-report/$page" | wc -l)
  dom=$("$browser" --headless --no-sandbox --disable-gpu --user-data-dir="$work/profile" \
    --virtual-time-budget=20000 --dump-dom "file://$work/fleet-report/$page" 2> "$work/chromium.log" || true)
  marker=$(grep -o 'id="image-check">[^<]*' <<< "$dom" || true)
  if ((expected < 1)) || [[ $marker != "id=\"image-check\">images: $expected loaded" ]]; then
    echo "FAIL: fleet report $page: image check says '${marker:-<no marker>}', expected 'images: $expected loaded'"
    tail -20 "$work/chromium.log"
    exit 1
  fi
  echo "ok: chromium loaded all $expected images of the fleet report's $page"
done

#!/usr/bin/env bash
# Builds the fuzz targets with clang + libFuzzer + ASan/UBSan in a separate build
# directory, writes a seed corpus, and fuzzes one target for a bounded time with a fixed
# seed. A crash leaves its input in the build directory (crash-*) and fails the run.
# Targets:
#   mcap    libs/mcap's readers (seeds: our writer's files + tests/mcap/fuzz-regressions)
#   wire    decode-and-validate of every received type's CDR (seeds: our codec's samples
#           + tests/fuzz/wire-regressions)
#   config  the scenario and deploy-manifest loaders (seeds: configs/scenarios, deploy
#           + tests/fuzz/config-regressions)
# Usage: run-fuzz.sh [--target mcap|wire|config] [--time S] [--seed N] [--build-dir DIR] [--jobs N]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
target=mcap time_s=60 seed=1 jobs=2 build="$root/build-fuzz"
while (($#)); do
  case "$1" in
    --target) target="$2"; shift 2 ;;
    --time) time_s="$2"; shift 2 ;;
    --seed) seed="$2"; shift 2 ;;
    --build-dir) build="$2"; shift 2 ;;
    --jobs) jobs="$2"; shift 2 ;;
    *) echo "usage: $0 [--target mcap|wire|config] [--time S] [--seed N] [--build-dir DIR] [--jobs N]" >&2; exit 2 ;;
  esac
done
build="$(realpath -m "$build")"  # the fuzzer runs from inside it
cxx="$(command -v clang++-14 || command -v clang++ || true)"
cc="$(command -v clang-14 || command -v clang || true)"
if [[ -z "$cxx" || -z "$cc" ]]; then echo "run-fuzz: clang not found (scripts/install-deps installs clang)" >&2; exit 1; fi
launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache); fi
cmake -S "$here/clang" -B "$build" -G Ninja -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_C_COMPILER="$cc" -DCMAKE_BUILD_TYPE= \
  "${launcher[@]}" >/dev/null

seeds="$build/seeds-$target" corpus="$build/corpus-$target"
rm -rf "$seeds" "$corpus"
mkdir -p "$seeds" "$corpus"
case "$target" in
  mcap)
    nice cmake --build "$build" -j "$jobs" --target mcap_reader_fuzz mcap_seed_corpus >/dev/null
    "$build/mcap_seed_corpus" "$seeds"
    if compgen -G "$root/tests/mcap/fuzz-regressions/*" >/dev/null; then cp "$root"/tests/mcap/fuzz-regressions/* "$seeds"/; fi
    fuzzer="$build/mcap_reader_fuzz" max_len=8192 ;;
  wire)
    nice cmake --build "$build" -j "$jobs" --target wire_decode_fuzz wire_seed_corpus >/dev/null
    "$build/wire_seed_corpus" "$seeds"
    if compgen -G "$here/wire-regressions/*" >/dev/null; then cp "$here"/wire-regressions/* "$seeds"/; fi
    fuzzer="$build/wire_decode_fuzz" max_len=16384 ;;
  config)
    nice cmake --build "$build" -j "$jobs" --target config_loader_fuzz >/dev/null
    # Selector byte 0: scenario (its vehicle by absolute path, so mutations get past the
    # vehicle file); 1: manifest.
    for f in "$root"/configs/scenarios/*.yaml; do
      { printf '\x00'; sed -E "s#^vehicle: *([A-Za-z0-9_.-]+) *\$#vehicle: $root/configs/vehicles/\\1.yaml#" "$f"; } \
        >"$seeds/scenario-$(basename "$f")"
    done
    for f in "$root"/deploy/*.yaml; do { printf '\x01'; cat "$f"; } >"$seeds/manifest-$(basename "$f")"; done
    if compgen -G "$here/config-regressions/*" >/dev/null; then cp "$here"/config-regressions/* "$seeds"/; fi
    fuzzer="$build/config_loader_fuzz" max_len=16384 ;;
  *) echo "run-fuzz: unknown target '$target' (mcap, wire or config)" >&2; exit 2 ;;
esac
echo "run-fuzz: $target: $(ls "$seeds" | wc -l) seed inputs; fuzzing for ${time_s} s with seed ${seed}"
cd "$build"
# New inputs go to corpus-<target>/ (scratch); seeds-<target>/ is read only.
exec nice "$fuzzer" -max_total_time="$time_s" -seed="$seed" -max_len="$max_len" -timeout=10 \
  -rss_limit_mb=2048 -print_final_stats=1 "$corpus" "$seeds"

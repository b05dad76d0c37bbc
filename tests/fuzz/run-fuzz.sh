#!/usr/bin/env bash
# Builds libs/mcap and its fuzz target with clang + libFuzzer + ASan/UBSan in a separate
# build directory, writes a seed corpus with our writer, adds the regression inputs of
# tests/mcap/fuzz-regressions, and fuzzes for a bounded time with a fixed seed.
# A crash leaves its input in the build directory (crash-*) and fails the run.
# Usage: run-fuzz.sh [--time S] [--seed N] [--build-dir DIR] [--jobs N]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
time_s=60 seed=1 jobs=2 build="$root/build-fuzz"
while (($#)); do
  case "$1" in
    --time) time_s="$2"; shift 2 ;;
    --seed) seed="$2"; shift 2 ;;
    --build-dir) build="$2"; shift 2 ;;
    --jobs) jobs="$2"; shift 2 ;;
    *) echo "usage: $0 [--time S] [--seed N] [--build-dir DIR] [--jobs N]" >&2; exit 2 ;;
  esac
done
cxx="$(command -v clang++-14 || command -v clang++ || true)"
if [[ -z "$cxx" ]]; then echo "run-fuzz: clang++ not found (scripts/install-deps installs clang)" >&2; exit 1; fi
launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
cmake -S "$here/clang" -B "$build" -G Ninja -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_BUILD_TYPE= "${launcher[@]}" >/dev/null
nice cmake --build "$build" -j "$jobs" >/dev/null

seeds="$build/seeds" corpus="$build/corpus"
rm -rf "$seeds" "$corpus"
mkdir -p "$seeds" "$corpus"
"$build/mcap_seed_corpus" "$seeds"
if compgen -G "$root/tests/mcap/fuzz-regressions/*" >/dev/null; then cp "$root"/tests/mcap/fuzz-regressions/* "$seeds"/; fi
echo "run-fuzz: $(ls "$seeds" | wc -l) seed inputs; fuzzing for ${time_s} s with seed ${seed}"
cd "$build"
# New inputs go to corpus/ (scratch); seeds/ is read only. -max_len covers the seed files.
exec nice "$build/mcap_reader_fuzz" -max_total_time="$time_s" -seed="$seed" -max_len=8192 -timeout=10 \
  -rss_limit_mb=2048 -print_final_stats=1 "$corpus" "$seeds"

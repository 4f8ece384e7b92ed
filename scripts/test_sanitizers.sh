#!/usr/bin/env bash
# The C++ tests built with AddressSanitizer and UndefinedBehaviorSanitizer (dipte_sweep and
# the consumer tests inherit the flags), then every libFuzzer target for a bounded time on
# its corpus in tests/fuzz/corpus/ (new inputs go to a scratch folder; the kept corpus is not
# changed). The fuzz targets are single-threaded: as many run at once as there are cores,
# each for its full time. Exits non-zero on any report.
#   DIPTE_FUZZ_SECONDS   seconds per fuzz target (default 60)
#   DIPTE_FUZZ_SEED      libFuzzer's seed (default 1: the same exploration every run)
# Usage: bash scripts/test_sanitizers.sh [--build-only]
#   --build-only         only the two builds (.ci/run compiles them while the wheel check
#                        runs, then runs this script again for the tests, with nothing beside)
# Longer runs for maintainers: see README, "Sanitizers and fuzzing".
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
bash scripts/setup.sh
source scripts/common.sh

jobs="$(nproc 2>/dev/null || echo 2)"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"

stage "sanitizers: C++ build with ASan + UBSan (build/asan)"
cmake -S . -B build/asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DDIPTE_SANITIZE=ON \
      -DDIPTE_BUILD_TESTS=ON -DDIPTE_BUILD_APPS=ON >/dev/null
cmake --build build/asan -j "$jobs"
stage "sanitizers: libFuzzer targets' build (clang, build/fuzz)"
cmake -S . -B build/fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DDIPTE_FUZZ=ON -DDIPTE_BUILD_TESTS=OFF -DDIPTE_BUILD_APPS=OFF >/dev/null
cmake --build build/fuzz -j "$jobs"
if [ "${1:-}" = "--build-only" ]; then
  stage ""
  exit 0
fi

stage "sanitizers: ctest with ASan + UBSan (build/asan)"
ctest --test-dir build/asan --output-on-failure -j "$jobs" --no-tests=error
seconds="${DIPTE_FUZZ_SECONDS:-60}"
seed="${DIPTE_FUZZ_SEED:-1}"

# fuzz NAME: runs one fuzz target for $seconds on tests/fuzz/corpus/NAME, its log in a
# scratch folder; on a finding prints the log's tail and returns non-zero. The C++ targets
# write a crashing input into $root, the Python one (atheris: libFuzzer for the Python readers
# of .npz charts, databases and probability runs) into its scratch folder.
fuzz() {
  local name="$1" scratch
  scratch="$(mktemp -d)"
  echo "fuzz_$name: ${seconds} s on tests/fuzz/corpus/$name" >&2
  # A fixed seed: CI explores the same inputs each run (a finding reproduces); longer runs vary it.
  if [ "$name" = npz ]; then
    (cd "$scratch" && "$root/.venv/bin/python" "$root/tests/fuzz/fuzz_npz.py" -seed="$seed" \
        -max_total_time="$seconds" -max_len=32768 -rss_limit_mb=2048 -print_final_stats=1 \
        "$scratch" "$root/tests/fuzz/corpus/npz" 2>"$scratch.log")
  else
    "build/fuzz/tests/fuzz/fuzz_$name" -seed="$seed" -max_total_time="$seconds" -max_len=4096 -rss_limit_mb=2048 \
        -print_final_stats=1 "$scratch" "tests/fuzz/corpus/$name" 2>"$scratch.log"
  fi || {
    tail -n 60 "$scratch.log" >&2
    if [ "$name" = npz ]; then
      echo "fuzz_npz found a failure; the input is in $scratch (crash-*)" >&2
    else
      echo "fuzz_$name found a failure; the input is in $root (crash-*, leak-* or timeout-*)" >&2
    fi
    return 1
  }
  grep -E "^Done|stat::number_of_executed_units" "$scratch.log" | sed "s/^/fuzz_$name: /" >&2
  rm -rf "$scratch" "$scratch.log"
}

# "$jobs" targets at a time, as background jobs; every job's exit status is checked.
stage "sanitizers: fuzzing, $jobs targets at a time, ${seconds} s each"
targets=(profile config mesh vehicle npz)
failed=()
for ((i = 0; i < ${#targets[@]}; i += jobs)); do
  batch=("${targets[@]:i:jobs}")
  pids=()
  for name in "${batch[@]}"; do
    fuzz "$name" &
    pids+=($!)
  done
  for k in "${!pids[@]}"; do
    wait "${pids[$k]}" || failed+=("fuzz_${batch[$k]}")
  done
done
stage ""
if ((${#failed[@]})); then
  echo "test_sanitizers: failed: ${failed[*]}" >&2
  exit 1
fi
echo "test_sanitizers: ASan + UBSan tests passed; fuzz targets ran ${seconds} s each without a finding: ${targets[*]}" >&2

#!/usr/bin/env bash
# The C++ tests built with AddressSanitizer and UndefinedBehaviorSanitizer (dipte_sweep and
# the consumer tests inherit the flags), then every libFuzzer target for a bounded time on
# its corpus in tests/fuzz/corpus/ (new inputs go to a scratch folder; the kept corpus is not
# changed). One clang build (build/asan) serves both: the core is compiled once with the
# sanitizers and libFuzzer's coverage instrumentation, the GoogleTest suite links it without
# libFuzzer, the fuzz targets with it. The fuzz targets are single-threaded and all run at
# once, each for (its seconds) x (targets) / (cores) of wall-clock time: the same CPU time
# per target as one after another on a core of its own. Exits non-zero on any report.
#   DIPTE_FUZZ_SECONDS   CPU seconds per fuzz target (default 60)
#   DIPTE_FUZZ_SEED      libFuzzer's seed (default 1: the same exploration every run)
# Usage: bash scripts/test_sanitizers.sh [--build-only]
#   --build-only         only the build (.ci/run compiles it while the wheel check runs, then
#                        runs this script again for the tests, with nothing beside)
# Longer runs for maintainers: see README, "Sanitizers and fuzzing".
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
# The build needs only the Debian packages; the fuzz runs need .venv too (atheris).
if [ "${1:-}" = "--build-only" ]; then
  bash scripts/setup.sh --test --debian-only
else
  bash scripts/setup.sh --test
fi
source scripts/common.sh

jobs="$(nproc 2>/dev/null || echo 2)"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1"
# halt_on_error: every report stops the program, the recoverable float-cast check included;
# the suppressions name only a third-party header (see the file).
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$root/tests/ubsan.supp"

# -O1 (the optimisation AddressSanitizer's documentation advises) and line tables only (all
# that a report's stack trace needs: functions, files and lines) compile faster than -O2 -g.
stage "sanitizers: clang build with ASan + UBSan and the libFuzzer targets (build/asan)"
cmake -S . -B build/asan -G Ninja -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only -DNDEBUG" \
      -DDIPTE_SANITIZE=ON -DDIPTE_FUZZ=ON -DDIPTE_BUILD_TESTS=ON -DDIPTE_BUILD_APPS=ON >/dev/null
cmake --build build/asan  # ninja's default jobs (cores + 2), as scripts/test.sh
if [ "${1:-}" = "--build-only" ]; then
  stage ""
  exit 0
fi

stage "sanitizers: ctest with ASan + UBSan (build/asan)"
ctest --test-dir build/asan --output-on-failure -j "$jobs" --no-tests=error
# 43 CPU s for each of the seven targets: the 300 CPU s the five earlier targets had at 60 s each.
seconds="${DIPTE_FUZZ_SECONDS:-43}"
seed="${DIPTE_FUZZ_SEED:-1}"
targets=(profile profile_columns config mesh mesh_vehicle vehicle npz)
# All targets at once on "$jobs" cores: each runs ${#targets[@]}/$jobs times as long in wall-clock
# time for the same CPU time (libFuzzer's -max_total_time counts wall-clock seconds).
# (A target uses one core at most: with as many cores as targets, each runs its own seconds.)
wall=$(( (seconds * ${#targets[@]} + jobs - 1) / jobs ))
((wall >= seconds)) || wall=$seconds

# fuzz NAME: runs one fuzz target for $wall s on tests/fuzz/corpus/NAME, its log in a
# scratch folder; on a finding prints the log's tail and returns non-zero. The C++ targets
# write a crashing input into $root, the Python one (atheris: libFuzzer for the Python readers
# of .npz charts, databases and probability runs) into its scratch folder.
fuzz() {
  local name="$1" scratch
  scratch="$(mktemp -d)"
  echo "fuzz_$name: ${wall} s of wall-clock time on tests/fuzz/corpus/$name" >&2
  # A fixed seed: CI explores the same inputs each run (a finding reproduces); longer runs vary it.
  if [ "$name" = npz ]; then
    (cd "$scratch" && "$root/.venv/bin/python" "$root/tests/fuzz/fuzz_npz.py" -seed="$seed" \
        -max_total_time="$wall" -max_len=32768 -rss_limit_mb=2048 -print_final_stats=1 \
        "$scratch" "$root/tests/fuzz/corpus/npz" 2>"$scratch.log")
  else
    "build/asan/tests/fuzz/fuzz_$name" -seed="$seed" -max_total_time="$wall" -max_len=4096 -rss_limit_mb=2048 \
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

# Every target as a background job; every job's exit status is checked.
stage "sanitizers: fuzzing, ${#targets[@]} targets at once on $jobs cores, ${wall} s (${seconds} CPU s each)"
failed=()
pids=()
for name in "${targets[@]}"; do
  fuzz "$name" &
  pids+=($!)
done
for k in "${!pids[@]}"; do
  wait "${pids[$k]}" || failed+=("fuzz_${targets[$k]}")
done
stage ""
if ((${#failed[@]})); then
  echo "test_sanitizers: failed: ${failed[*]}" >&2
  exit 1
fi
echo "test_sanitizers: ASan + UBSan tests passed; fuzz targets ran ${seconds} CPU s each (${wall} s at once) without a finding: ${targets[*]}" >&2

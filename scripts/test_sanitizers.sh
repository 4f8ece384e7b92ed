#!/usr/bin/env bash
# The C++ tests built with AddressSanitizer and UndefinedBehaviorSanitizer (dipte_sweep and
# the installed-package consumer inherit the flags), then every libFuzzer target for a
# bounded time on its corpus in tests/fuzz/corpus/ (new inputs go to a scratch folder; the
# kept corpus is not changed). Exits non-zero on any report.
#   DIPTE_FUZZ_SECONDS   seconds per fuzz target (default 60)
#   DIPTE_FUZZ_SEED      libFuzzer's seed (default 1: the same exploration every run)
# Longer runs for maintainers: see README, "Sanitizers and fuzzing".
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
bash scripts/setup.sh

jobs="$(nproc 2>/dev/null || echo 2)"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"

echo "== C++ tests with ASan + UBSan" >&2
cmake -S . -B build/asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DDIPTE_SANITIZE=ON \
      -DDIPTE_BUILD_TESTS=ON -DDIPTE_BUILD_APPS=ON >/dev/null
cmake --build build/asan -j "$jobs"
ctest --test-dir build/asan --output-on-failure -j "$jobs" --no-tests=error

echo "== libFuzzer targets (clang)" >&2
cmake -S . -B build/fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DDIPTE_FUZZ=ON -DDIPTE_BUILD_TESTS=OFF -DDIPTE_BUILD_APPS=OFF >/dev/null
cmake --build build/fuzz -j "$jobs"
seconds="${DIPTE_FUZZ_SECONDS:-60}"
for target in profile config mesh vehicle; do
  scratch="$(mktemp -d)"
  echo "fuzz_$target: ${seconds} s on tests/fuzz/corpus/$target" >&2
  # A fixed seed: CI explores the same inputs each run (a finding reproduces); longer runs vary it.
  "build/fuzz/tests/fuzz/fuzz_$target" -seed="${DIPTE_FUZZ_SEED:-1}" -max_total_time="$seconds" -max_len=4096 -rss_limit_mb=2048 \
      -print_final_stats=1 "$scratch" "tests/fuzz/corpus/$target" 2>"$scratch.log" || {
    tail -n 60 "$scratch.log" >&2
    echo "fuzz_$target found a failure; the input is in $root (crash-*, leak-* or timeout-*)" >&2
    exit 1
  }
  grep -E "^Done|stat::number_of_executed_units" "$scratch.log" >&2
  rm -rf "$scratch" "$scratch.log"
done
# The Python readers of .npz charts, databases and probability runs (atheris: libFuzzer for Python).
scratch="$(mktemp -d)"
echo "fuzz_npz: ${seconds} s on tests/fuzz/corpus/npz" >&2
(cd "$scratch" && "$root/.venv/bin/python" "$root/tests/fuzz/fuzz_npz.py" -seed="${DIPTE_FUZZ_SEED:-1}" \
    -max_total_time="$seconds" -max_len=32768 -rss_limit_mb=2048 -print_final_stats=1 \
    "$scratch" "$root/tests/fuzz/corpus/npz" 2>"$scratch.log") || {
  tail -n 60 "$scratch.log" >&2
  echo "fuzz_npz found a failure; the input is in $scratch (crash-*)" >&2
  exit 1
}
grep -E "^Done|stat::number_of_executed_units" "$scratch.log" >&2
rm -rf "$scratch" "$scratch.log"

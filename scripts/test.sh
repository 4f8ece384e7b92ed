#!/usr/bin/env bash
# Runs every test: the C++ GoogleTest suite and the consumer-package tests (ctest), the
# Python suite (pytest, on every core with pytest-xdist), then the documentation build
# (Sphinx, warnings as errors). Exits non-zero on any failure or when no test ran.
# Arguments, if any, go to a single pytest run instead (e.g. a test file, -n 2 for workers).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
bash scripts/setup.sh --test
source scripts/common.sh

jobs="$(nproc 2>/dev/null || echo 2)"
stage "test: C++ Release build (build/cpp)"
cmake -S . -B build/cpp -G Ninja -DCMAKE_BUILD_TYPE=Release -DDIPTE_BUILD_TESTS=ON >/dev/null
# No -j: ninja's own default, cores + 2 jobs, as the editable install's build (pip runs ninja
# without -j too): a job waiting on its disk reads leaves no core idle, and beside other work
# on the machine the build keeps its share of the cores.
cmake --build build/cpp
stage "test: ctest (build/cpp)"
ctest --test-dir build/cpp --output-on-failure -j "$jobs" --no-tests=error

# The tests are independent (each writes only below its tmp_path), so they run in "$jobs"
# worker processes; --dist loadfile keeps a file's tests in one worker, so that a module's
# expensive fixtures (the quick report, the aero database) are computed once. No test reads
# the wall clock (signals are raised at the n-th interruption check or progress line), so
# none needs the cores to itself. With arguments, one pytest run of just those.
if (($#)); then
  stage "test: pytest $*"
  .venv/bin/python -m pytest "$@"
else
  stage "test: pytest, $jobs workers"
  .venv/bin/python -m pytest -n "$jobs" --dist loadfile
fi

# docs/ (the markdown docs and the API reference from the docstrings): a warning fails it.
stage "test: Sphinx"
.venv/bin/python -m sphinx -W --keep-going -q -b html docs build/docs
stage ""

#!/usr/bin/env bash
# Runs every test: the C++ GoogleTest suite and the consumer-package test (ctest), the
# Python suite (pytest), then the documentation build (Sphinx, warnings as errors).
# Exits non-zero on any failure or when no test ran.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
bash scripts/setup.sh

jobs="$(nproc 2>/dev/null || echo 2)"
cmake -S . -B build/cpp -G Ninja -DCMAKE_BUILD_TYPE=Release -DDIPTE_BUILD_TESTS=ON >/dev/null
cmake --build build/cpp -j "$jobs"
ctest --test-dir build/cpp --output-on-failure -j "$jobs" --no-tests=error

.venv/bin/python -m pytest "$@"

# docs/ (the markdown docs and the API reference from the docstrings): a warning fails it.
.venv/bin/python -m sphinx -W --keep-going -q -b html docs build/docs

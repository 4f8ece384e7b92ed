#!/usr/bin/env bash
# Installs everything dipte needs on a fresh Debian 12 machine, idempotently:
#   Debian packages (compilers, CMake, SUNDIALS, Eigen, GoogleTest, toml++, CLI11, Chromium),
#   a virtual environment .venv with the Python dependencies, and dipte itself into it
#   (editable, no build isolation, persistent build dir: reruns rebuild only what changed).
# Usage: bash scripts/setup.sh        (run as root, or with sudo available)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"

# One setup at a time: .ci/run runs the wheel check and the sanitizer stage side by side, and
# each of them calls this script; the second waits here, then finds everything in place.
mkdir -p build
exec 9>build/.setup.lock
flock 9

# libcli11-dev: dipte_sweep's argument parser. chromium: the report test opens report.html in a headless browser. clang-14,
# libclang-rt-14-dev and libomp-14-dev: the libFuzzer targets (scripts/test_sanitizers.sh).
# ccache: the builds that compile the same sources with the same flags share their objects
# (scripts/common.sh).
debs=(g++ cmake ninja-build pkg-config libsundials-dev libeigen3-dev libgtest-dev
      libtomlplusplus-dev libcli11-dev python3-venv chromium clang-14 libclang-rt-14-dev libomp-14-dev
      ccache)
missing=()
for p in "${debs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing Debian packages: ${missing[*]}" >&2
  sudo=""; [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}" >/dev/null
fi

py="${PYTHON:-python3}"
if [ ! -x .venv/bin/python ]; then
  echo "setup: creating .venv" >&2
  "$py" -m venv .venv
fi
stamp=.venv/.dipte-requirements
if [ ! -f "$stamp" ] || ! cmp -s requirements-dev.txt "$stamp"; then
  echo "setup: installing Python packages from requirements-dev.txt" >&2
  .venv/bin/python -m pip install -q --upgrade pip
  .venv/bin/python -m pip install -q -r requirements-dev.txt
  cp requirements-dev.txt "$stamp"
fi

# After the Debian packages: ccache is one of them.
source scripts/common.sh

# (Re)install dipte when any source changed since the last install. Not for the bytecode that
# importing the editable package writes into python/dipte/__pycache__ (every test run does).
installed=.venv/.dipte-installed
if [ ! -f "$installed" ] || [ -n "$(find CMakeLists.txt pyproject.toml cmake cpp python data \
      -name __pycache__ -prune -o -newer "$installed" -type f -print -quit)" ]; then
  stage "setup: building and installing dipte into .venv (editable)"
  .venv/bin/python -m pip install -q --no-build-isolation --no-deps -e .
  touch "$installed"
  stage ""
fi

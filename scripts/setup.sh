#!/usr/bin/env bash
# Installs what dipte needs on a fresh Debian 12 machine, idempotently, one line per stage:
#   Debian packages (compilers, CMake, SUNDIALS, Eigen, toml++, CLI11, python3-venv, ccache),
#   a virtual environment .venv with the Python packages of requirements.txt, and dipte itself
#   into it (editable, no build isolation, persistent build dir: reruns rebuild only what
#   changed).
# With --test (scripts/test.sh, scripts/test_sanitizers.sh and scripts/check_wheel.sh pass
# it), also what only the tests need: GoogleTest, Chromium (the report's browser test), clang
# 14 with its sanitizer and OpenMP runtimes (the sanitizer and libFuzzer build), and the test,
# documentation and wheel-check packages of requirements-dev.txt.
# With --debian-only, only the Debian packages (the sanitizer build needs nothing else).
# Usage: bash scripts/setup.sh [--test] [--debian-only]     (run as root, or with sudo available)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
test_deps=0
debian_only=0
for arg in "$@"; do
  case "$arg" in
    --test) test_deps=1 ;;
    --debian-only) debian_only=1 ;;
    *) echo "usage: bash scripts/setup.sh [--test] [--debian-only]" >&2; exit 2 ;;
  esac
done
source scripts/common.sh

# One setup at a time: .ci/run runs the test command, the wheel check and the sanitizer build
# side by side, and each of them calls this script; the later ones wait here, then find
# everything in place. Two locks, so that the sanitizer build (--debian-only) can start while
# the Python packages install.
mkdir -p build
exec 8>build/.setup-debian.lock
flock 8

# libcli11-dev: dipte_sweep's argument parser. ccache: the builds that compile the same
# sources with the same flags share their objects (scripts/common.sh).
debs=(g++ cmake ninja-build pkg-config libsundials-dev libeigen3-dev libtomlplusplus-dev
      libcli11-dev python3-venv ccache)
# The tests': GoogleTest; chromium: the report test opens report.html in a headless browser;
# clang-14, libclang-rt-14-dev and libomp-14-dev: the sanitizer tests and the libFuzzer
# targets (scripts/test_sanitizers.sh).
test_debs=(libgtest-dev chromium clang-14 libclang-rt-14-dev libomp-14-dev)
((test_deps)) && debs+=("${test_debs[@]}")
missing=()
for p in "${debs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  stage "setup: installing Debian packages: ${missing[*]}"
  sudo=""; [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -q
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q "${missing[@]}"
  use_ccache   # ccache is one of them
else
  echo "setup: Debian packages present" >&2
fi
flock -u 8
if ((debian_only)); then
  stage ""
  exit 0
fi
exec 9>build/.setup.lock
flock 9

py="${PYTHON:-python3}"
if [ ! -x .venv/bin/python ]; then
  stage "setup: creating .venv"
  "$py" -m venv .venv
  .venv/bin/python -m pip install --upgrade pip
fi
# A requirements file is installed again only when it changed since its last install.
reqs=(requirements.txt)
((test_deps)) && reqs+=(requirements-dev.txt)
for req in "${reqs[@]}"; do
  stamp=".venv/.dipte-$req"
  if [ ! -f "$stamp" ] || ! cmp -s "$req" "$stamp"; then
    stage "setup: installing the Python packages of $req"
    .venv/bin/python -m pip install -r "$req"
    cp "$req" "$stamp"
  else
    echo "setup: the Python packages of $req present" >&2
  fi
done

# (Re)install dipte when any source changed since the last install. Not for the bytecode that
# importing the editable package writes into python/dipte/__pycache__ (every test run does).
# pip -v shows the build's progress (CMake's configure output, then ninja's [n/N] lines).
installed=.venv/.dipte-installed
if [ ! -f "$installed" ] || [ -n "$(find CMakeLists.txt pyproject.toml cmake cpp python data \
      -name __pycache__ -prune -o -newer "$installed" -type f -print -quit)" ]; then
  stage "setup: building and installing dipte into .venv (editable)"
  .venv/bin/python -m pip install -v --no-build-isolation --no-deps -e .
  touch "$installed"
else
  echo "setup: dipte in .venv is current" >&2
fi
stage ""

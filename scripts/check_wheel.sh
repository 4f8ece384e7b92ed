#!/usr/bin/env bash
# Builds a binary wheel of dipte and checks it with auditwheel: which manylinux platform its
# compiled module and dipte_sweep qualify for and which shared libraries they need from the
# system. With --repair it also runs `auditwheel repair` (which copies those libraries, here
# SUNDIALS' libsundials_cvode and GCC's libgomp, into the wheel), installs the repaired wheel
# into a scratch environment and runs `dipte analyze --quick` and dipte_sweep from it, outside
# the repository. .ci/run runs it with --repair; not part of scripts/test.sh. Its own build
# folder, but with ccache (scripts/common.sh) the objects of the editable install's build are
# reused: what is left is linking, packaging and the scratch environment's installs.
# Usage: bash scripts/check_wheel.sh [--repair]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
bash scripts/setup.sh --test
source scripts/common.sh

stage "wheel: pip wheel (build/wheel)"
out=build/wheelhouse
rm -rf "$out"
# Its own build folder: the editable install's (build/<wheel tag>) is left alone.
.venv/bin/python -m pip wheel . -q --no-build-isolation --no-deps -w "$out" -C build-dir=build/wheel
wheel="$(ls "$out"/dipte-*.whl)"
echo "== auditwheel show $wheel" >&2
.venv/bin/auditwheel show "$wheel"

if [ "${1:-}" = "--repair" ]; then
  stage "wheel: auditwheel repair, a fresh venv, dipte analyze --quick"
  export PATH="$root/.venv/bin:$PATH"   # patchelf from PyPI, installed into .venv
  .venv/bin/auditwheel repair "$wheel" -w "$out/repaired"
  repaired="$(ls "$out"/repaired/dipte-*.whl)"
  .venv/bin/auditwheel show "$repaired"
  scratch="$(mktemp -d)"
  trap 'rm -rf "$scratch"' EXIT
  # A fresh environment (numpy and matplotlib from PyPI) holding only the repaired wheel.
  .venv/bin/python -m venv "$scratch/venv"
  "$scratch/venv/bin/python" -m pip install -q "$repaired"
  module="$("$scratch/venv/bin/python" -c 'import dipte._core as c; print(c.__file__)')"
  echo "== the repaired wheel in $scratch/venv: its module loads these libraries" >&2
  ldd "$module" | grep -E "sundials|gomp"
  # SUNDIALS and libgomp must come from inside the wheel (dipte.libs), not from the system.
  if ldd "$module" | grep -E "sundials|gomp" | grep -v "$scratch/venv/"; then
    echo "check_wheel: the repaired module loads a library from outside the wheel (above)" >&2
    exit 1
  fi
  # The main job, from outside the repository, on the installed wheel alone.
  (cd "$scratch" && "$scratch/venv/bin/dipte" analyze --quick --quiet --output-dir "$scratch/report" &&
   test -s "$scratch/report/report.html" && test -s "$scratch/report/results.json" &&
   "$scratch/venv/bin/dipte_sweep" --quiet --set "sweep.axes=[{name='cma',start=-2.0,stop=-1.0,num=2,scale='linear'}]" \
     --csv "$scratch/c.csv" && tail -n 2 "$scratch/c.csv")
  echo "check_wheel: the repaired wheel installs into a fresh venv and runs dipte analyze --quick" >&2
fi
stage ""

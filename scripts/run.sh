#!/usr/bin/env bash
# The main job on the embedded default (after installing what it needs):
#   bash scripts/run.sh              -> dipte analyze (the DiPTE stability report in ./dipte-report)
#   bash scripts/run.sh COMMAND ...  -> dipte COMMAND ...
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/setup.sh"
if [ "$#" -eq 0 ]; then set -- analyze; fi
exec "$root/.venv/bin/dipte" "$@"

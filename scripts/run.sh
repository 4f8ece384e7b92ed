#!/usr/bin/env bash
# The main job on the embedded default (after installing what it needs):
#   bash scripts/run.sh              -> dipte orbit (the DiPTE orbit and atmosphere summary)
#   bash scripts/run.sh COMMAND ...  -> dipte COMMAND ...
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/setup.sh"
if [ "$#" -eq 0 ]; then set -- orbit; fi
exec "$root/.venv/bin/dipte" "$@"

#!/usr/bin/env bash
# One command: install what is missing, build, and start VSA Workbench on the simulated plant.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bash scripts/setup.sh
bash scripts/build.sh default
if [ -x build/app/vsa-workbench ] && { [ -n "${DISPLAY:-}" ] || [ -n "${WAYLAND_DISPLAY:-}" ]; }; then
  exec build/app/vsa-workbench "$@"
fi
echo "No display: running the Figure 2 study on the command line instead (fig2.csv)."
exec build/app/sim/vsa-sim run resources/studies/fig2_friction_constant_k.json --summary /dev/stdout --out fig2.csv

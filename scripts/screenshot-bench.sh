#!/usr/bin/env bash
# Screenshot of Bench mode under Xvfb: vsa-workbench starts on the Bench tab, connects to the
# in-process virtual rig and arms (--bench-arm); builds nothing (run scripts/build.sh first).
#   scripts/screenshot-bench.sh            → docs/screenshots/bench.png
# Environment: BUILD_DIR (default build), WAIT_S (seconds before the shot, default 8), OUT.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
OUT=${OUT:-docs/screenshots/bench.png} WAIT_S=${WAIT_S:-8} exec bash scripts/screenshot.sh \
  --tab bench --bench-arm "$@"

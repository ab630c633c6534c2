#!/usr/bin/env bash
# Screenshot of Bench mode under Xvfb: vsa-workbench starts on the Bench tab, connects to the
# in-process virtual rig and arms (--bench-arm); builds nothing (run scripts/build.sh first).
#   scripts/screenshot-bench.sh            → docs/screenshots/bench.png
# Environment: BUILD_DIR (default build), WAIT_S (seconds before the shot, default 8), OUT.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
build=${BUILD_DIR:-build}
wait_s=${WAIT_S:-8}
out=${OUT:-docs/screenshots/bench.png}
app="$build/app/vsa-workbench"
[ -x "$app" ] || app="$build/app/workbench/vsa-workbench"
[ -x "$app" ] || { echo "screenshot-bench: vsa-workbench not found in $build; build first" >&2; exit 1; }
mkdir -p "$(dirname "$out")"
display=":$(( 90 + RANDOM % 100 ))"
Xvfb "$display" -screen 0 1500x950x24 -nolisten tcp >/dev/null 2>&1 &
xvfb=$!
app_pid=
settings=$(mktemp -d)
cleanup() {
  if [ -n "$app_pid" ]; then kill "$app_pid" 2>/dev/null || true; fi
  kill "$xvfb" 2>/dev/null || true
  rm -rf "$settings"
}
trap cleanup EXIT
sleep 1
# A clean settings directory, so a remembered window layout doesn't change the picture.
DISPLAY="$display" XDG_CONFIG_HOME="$settings" QT_QPA_PLATFORM=xcb "$app" --tab bench --bench-arm \
  "$@" 2> >(grep -v -e OpenGL -e XDG_RUNTIME_DIR >&2) &
app_pid=$!
sleep "$wait_s"
DISPLAY="$display" import -window root "$out"
echo "screenshot-bench: wrote $out"

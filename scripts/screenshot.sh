#!/usr/bin/env bash
# Takes a screenshot of the running workbench under Xvfb; builds nothing (run scripts/build.sh).
#   scripts/screenshot.sh                        → docs/screenshots/workbench.png (Live tab)
#   OUT=docs/screenshots/workbench-study.png scripts/screenshot.sh --tab study
#   OUT=docs/screenshots/frequency.png scripts/screenshot.sh --tab frequency   (Figure 7's Bode plot)
# Environment: BUILD_DIR (default build), WAIT_S (seconds before the shot, default 10), OUT,
# SCREEN (the virtual screen, default 1500x950; e.g. SCREEN=1024x700 for a small laptop's).
# Arguments are passed to vsa-workbench after --run.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
build=${BUILD_DIR:-build}
wait_s=${WAIT_S:-10}
screen=${SCREEN:-1500x950}
out=${OUT:-docs/screenshots/workbench.png}
app="$build/app/vsa-workbench"
[ -x "$app" ] || { echo "screenshot: $app not found; build first (scripts/build.sh)" >&2; exit 1; }
mkdir -p "$(dirname "$out")"
display=":$(( 90 + RANDOM % 100 ))"
Xvfb "$display" -screen 0 "${screen}x24" -nolisten tcp >/dev/null 2>&1 &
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
DISPLAY="$display" XDG_CONFIG_HOME="$settings" QT_QPA_PLATFORM=xcb "$app" --run "$@" \
  2> >(grep -v -e OpenGL -e XDG_RUNTIME_DIR >&2) &
app_pid=$!
sleep "$wait_s"
DISPLAY="$display" import -window root "$out"
echo "screenshot: wrote $out"

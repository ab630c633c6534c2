#!/usr/bin/env bash
# Takes docs/screenshots/workbench.png of the running workbench under Xvfb (builds nothing itself:
# run scripts/build.sh first). Usage: scripts/screenshot.sh [BUILD_DIR] [SECONDS] [-- workbench args]
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
build=${1:-build}
wait_s=${2:-6}
shift $(( $# > 2 ? 2 : $# ))
[ "${1:-}" = "--" ] && shift
app="$build/app/vsa-workbench"
[ -x "$app" ] || { echo "screenshot: $app not found; build first (scripts/build.sh)" >&2; exit 1; }
mkdir -p docs/screenshots
display=":$(( 90 + RANDOM % 100 ))"
Xvfb "$display" -screen 0 1500x950x24 -nolisten tcp >/dev/null 2>&1 &
xvfb=$!
app_pid=
cleanup() {
  [ -n "$app_pid" ] && kill "$app_pid" 2>/dev/null || true
  kill "$xvfb" 2>/dev/null || true
}
trap cleanup EXIT
sleep 1
# A clean settings directory, so a remembered window layout doesn't change the picture.
export XDG_CONFIG_HOME
XDG_CONFIG_HOME=$(mktemp -d)
DISPLAY="$display" QT_QPA_PLATFORM=xcb "$app" --run "$@" &
app_pid=$!
sleep "$wait_s"
DISPLAY="$display" import -window root docs/screenshots/workbench.png
echo "screenshot: wrote docs/screenshots/workbench.png"

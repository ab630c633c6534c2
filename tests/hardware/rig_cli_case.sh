#!/usr/bin/env bash
# One vsa-sim rig case: rig_cli_case.sh EXPECTED_EXIT EXPECTED_TEXT COMMAND ARGS…
# Passes when the command exits with EXPECTED_EXIT and its output (stdout + stderr) contains
# EXPECTED_TEXT; prints the output either way.
set -uo pipefail
want_rc=$1
want_text=$2
shift 2
out=$("$@" 2>&1)
rc=$?
printf '%s\n' "$out"
if [ "$rc" -ne "$want_rc" ]; then
  echo "rig_cli_case: exit code $rc, expected $want_rc" >&2
  exit 1
fi
if ! grep -qF -- "$want_text" <<<"$out"; then
  echo "rig_cli_case: output lacks: $want_text" >&2
  exit 1
fi

#!/usr/bin/env bash
# End-to-end checks of `vsa-sim identify` (issue 15): vsa-sim path, case, resources.
set -uo pipefail
sim=$1
case=$2
res=$3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
study="$res/studies/identification.json"
open="open loop, multisine T_pm"
# A 1 s open-loop record of the identification study with J 30 % above the default.
record() {
  "$sim" run "$study" --set plant.J=0.0239629 --set sim.duration=1 --out "$tmp/run.csv" \
    2>/dev/null || fail "vsa-sim run failed"
}
# The command must fail with exit code $1 and a message matching $2; the rest is the command line.
expect_refusal() {
  local code=$1 pattern=$2
  shift 2
  local out
  out=$("$sim" identify "$@" 2>&1)
  local rc=$?
  [[ $rc == "$code" ]] || fail "exit $rc, not $code, for identify $*: $out"
  grep -q -- "$pattern" <<<"$out" || fail "no \"$pattern\" in: $out"
}

case "$case" in
  identify)
    # Fits J back from the default start, writes a scenario that runs and a report with value,
    # std_error, initial and the NRMSE per channel.
    record
    out=$("$sim" identify "$tmp/run.csv" --variant "$open" --from "$study" --fit plant.J \
      --hold smooth --out "$tmp/fitted.json" --report "$tmp/report.json" 2>&1) \
      || fail "identify failed: $out"
    python3 - "$tmp/report.json" "$tmp/fitted.json" <<'PY' || fail "report or fitted scenario wrong: $out"
import json, sys
r = json.load(open(sys.argv[1]))
f = json.load(open(sys.argv[2]))
p = r["parameters"]["plant.J"]
assert abs(p["value"] - 0.0239629) < 0.03 * 0.0239629, p
assert p["initial"] == 0.018433, p
assert p["std_error"] > 0, p
assert r["nrmse"]["theta"] < 1e-3 and r["nrmse"]["theta_pm"] < 1e-3, r["nrmse"]
assert f["plant"]["J"] == p["value"], f["plant"]
PY
    "$sim" run "$tmp/fitted.json" --set sim.duration=0.01 --out /dev/null 2>/dev/null \
      || fail "the fitted scenario does not run"
    ;;
  identify-bad-input)
    record
    # A record without the needed columns.
    printf 't,theta,T_pm\n0,0,0\n' > "$tmp/cols.csv"
    expect_refusal 1 'no column "theta_pm"' "$tmp/cols.csv" --fit plant.J --out "$tmp/f.json"
    # A NaN, named by row and column (the label holds a comma: awk sees theta_pm as $6, t as $3).
    awk -F, -v OFS=, 'NR == 20 { $6 = "nan" } { print }' "$tmp/run.csv" > "$tmp/nan.csv"
    expect_refusal 1 'row 19, column theta_pm: not a finite number' "$tmp/nan.csv" \
      --variant "$open" --fit plant.J --out "$tmp/f.json"
    # Time that does not increase.
    awk -F, -v OFS=, 'NR == 30 { $3 = "0" } { print }' "$tmp/run.csv" > "$tmp/time.csv"
    expect_refusal 1 'row 29, column t: time' "$tmp/time.csv" --variant "$open" --fit plant.J \
      --out "$tmp/f.json"
    # Too short to identify anything.
    head -n 21 "$tmp/run.csv" > "$tmp/short.csv"
    expect_refusal 1 'too short' "$tmp/short.csv" --variant "$open" --fit plant.J \
      --out "$tmp/f.json"
    # A name that is not a scenario key, and one that cannot be fitted.
    expect_refusal 1 'unknown scenario key "plant.Jx"' "$tmp/run.csv" --variant "$open" \
      --fit plant.Jx --out "$tmp/f.json"
    expect_refusal 1 'only as the gravity torque' "$tmp/run.csv" --variant "$open" \
      --fit plant.m,plant.L1 --out "$tmp/f.json"
    # An output that cannot be written: I/O error, before any fitting.
    expect_refusal 4 'cannot' "$tmp/run.csv" --variant "$open" --fit plant.J \
      --out "$tmp/no/such/dir/f.json"
    [[ ! -e "$tmp/f.json" ]] || fail "a refused identify wrote its output"
    ;;
  *) fail "unknown case $case" ;;
esac

#!/usr/bin/env bash
# End-to-end checks of the vsa-sim command line: vsa-sim path, case name, resources dir.
set -uo pipefail
sim=$1
case=$2
res=$3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

case "$case" in
  bad-scenario)
    echo '{"plant": {"J": -1}}' > "$tmp/bad.json"
    out=$("$sim" run "$tmp/bad.json" 2>&1) && fail "a negative inertia ran"
    grep -q "bad.json: key 'plant.J': must be > 0" <<<"$out" || fail "message: $out"
    echo '{"plant": {"J": 0.1}, "wat": 1}' > "$tmp/unknown.json"
    out=$("$sim" run "$tmp/unknown.json" 2>&1) && fail "an unknown key ran"
    grep -q "key 'wat': unknown key" <<<"$out" || fail "message: $out"
    echo '{"plant": ' > "$tmp/torn.json"
    out=$("$sim" run "$tmp/torn.json" 2>&1) && fail "torn JSON ran"
    grep -q "not valid JSON" <<<"$out" || fail "message: $out"
    ;;
  csv)
    "$sim" run "$res/studies/fig7_tracking_constant_k.json" --set sim.duration=0.01 \
      --out "$tmp/run.csv" --summary "$tmp/summary.json" 2>/dev/null || fail "run failed"
    head -1 "$tmp/run.csv" | grep -qx 'variant,t,theta,omega,theta_pm,omega_pm,K,T_pm,T_a,T_vs,T_f,T_g,T_d,theta_d,e1,s1,T_d_hat,T_a_star' \
      || fail "header: $(head -1 "$tmp/run.csv")"
    rows=$(($(wc -l < "$tmp/run.csv") - 1))
    [ "$rows" -eq 303 ] || fail "rows: $rows (3 variants × 101 samples expected)"
    grep -q '"rms_e1"' "$tmp/summary.json" || fail "summary has no tracking metrics"
    ;;
  lmi)
    out=$("$sim" lmi --xi 0.5 --omega 0.1 --X 3.9) || fail "lmi failed"
    grep -q "feasible 0.0506 <= X <= 3.9494" <<<"$out" || fail "range: $out"
    ;;
  table2)
    out=$("$sim" table2) || fail "table2 failed"
    [ "$(grep -c 'stiffness, ' <<<"$out")" -eq 4 ] || fail "rows: $out"
    ;;
  *)
    fail "unknown case $case"
    ;;
esac
echo "PASS: $case"

#!/usr/bin/env bash
# vsa-sim rig --virtual end to end, by what it wrote: rig_cli_log_check.sh VSA_SIM STUDY OUTDIR.
# Lockstep against the in-process virtual rig, 1 s at 2 kHz: the exit code, the sidecar's outcome
# and row count against the CSV, every armed row one period after the last, the tracking error,
# and the .mat file holding every column of the CSV.
set -uo pipefail
sim=$1
study=$2
dir=$3
fail() { echo "FAIL: $*" >&2; exit 1; }
mkdir -p "$dir"
csv=$dir/rig_log_check.csv
mat=$dir/rig_log_check.mat
rm -f "$csv" "$csv.json" "$mat"
out=$("$sim" rig --virtual --lockstep --study "$study" --variant 1 --rate 2000 \
  --watchdog-periods 1000 --duration 1 --torque-limit 60 --log "$csv" --mat "$mat" 2>&1)
rc=$?
[ "$rc" -eq 0 ] || fail "exit $rc: $out"
# The virtual rig's side, in the printed result: in lockstep every frame waited for its command.
rig_side=$(sed -n '/"virtual_rig": {/,/}/p' <<<"$out")
[ -n "$rig_side" ] || fail "no virtual_rig in the result: $out"
grep -q '"lockstep_misses": 0,' <<<"$rig_side" || fail "the rig ran without a command: $rig_side"
grep -q '"tx_dropped": 0,' <<<"$rig_side" || fail "the rig dropped frames: $rig_side"
grep -q '"outcome": "completed"' "$csv.json" || fail "sidecar outcome: $(grep outcome "$csv.json")"
grep -q '"rows_failed": 0' "$csv.json" || fail "sidecar: rows failed"
rows=$(sed -n 's/^  "rows": \([0-9]*\),$/\1/p' "$csv.json")
lines=$(($(wc -l < "$csv") - 1))
[ -n "$rows" ] && [ "$rows" -eq "$lines" ] || fail "sidecar rows '$rows', CSV rows $lines"
header=$(head -1 "$csv")
[ "$header" = "host_time,rig_time,t,seq,theta,omega,theta_pm,omega_pm,theta_d,e1,s1,T_cmd,T_meas,T_d_hat,K,armed,saturated,status,faults,period_us,latency_us,rtt_us" ] \
  || fail "header: $header"
# Armed rows: t from 0 to 1 s at 2 kHz, each 0.5 ms of rig time after the last; max |e1| after 0.3 s was
# 4.14e-5 rad when measured (lockstep: the same every run); the bound is 3x that.
awk -F, 'NR > 1 && $16 == 1 {
    n++
    if (have && ($2 - last) > 0.5e-3 + 1e-9) { print "gap of " ($2 - last) " s at rig time " $2; bad = 1 }
    if (have && ($2 - last) < 0.5e-3 - 1e-9) { print "rows closer than a period at " $2; bad = 1 }
    last = $2; have = 1
    if (n == 1) first_t = $3
    last_t = $3
    e = $10 < 0 ? -$10 : $10
    if ($3 > 0.3 && e > m) m = e
    if ($12 > 60 || $12 < -60) { print "T_cmd " $12 " beyond the 60 N·m limit"; bad = 1 }
  }
  END {
    # The run stops at the first poll after t reaches 1 s (a few ms later by the host clock).
    if (n < 2000 || first_t > 0.001 || last_t < 1.0 || last_t > 1.5) {
      print n " armed rows over t = " first_t " … " last_t " s: 1 s at 2 kHz expected"; bad = 1
    }
    if (!(m > 0 && m < 1.25e-4)) { print "max |e1| after 0.3 s = " m; bad = 1 }
    exit bad
  }' "$csv" || fail "armed rows of $csv"
# The .mat (MAT 5, uncompressed): the header's endian mark and one variable per CSV column.
[ "$(od -A n -c -j 126 -N 2 "$mat" | tr -d ' ')" = "IM" ] || fail "$mat is not a MAT 5 file"
names=$(strings -n 1 "$mat")  # names of up to 4 bytes sit beside their tag
IFS=, read -ra cols <<<"$header"
for c in "${cols[@]}"; do
  # A name whose length is a multiple of 8 fills its field: no NUL ends it in the file.
  if [ $((${#c} % 8)) -eq 0 ]; then pattern="^$c"; else pattern="^$c\$"; fi
  grep -q "$pattern" <<<"$names" || fail "no variable $c in $mat"
done
echo "ok: $rows rows, the .mat has ${#cols[@]} variables"

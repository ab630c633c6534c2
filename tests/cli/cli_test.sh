#!/usr/bin/env bash
# End-to-end checks of the vsa-sim command line: vsa-sim path, case name, resources dir.
set -uo pipefail
sim=$1
case=$2
res=$3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
# A study whose second variant diverges (RK4 at 1 ms is unstable for the motor chain).
write_diverging_study() {
  cat > "$1" <<'EOF'
{
  "study": {"name": "div", "title": "a variant that diverges"},
  "base": {"friction": {"enabled": false}, "input": {"type": "constant", "amplitude_Nm": 1},
           "sim": {"duration": 0.05}},
  "variants": [
    {"label": "calm", "set": {}},
    {"label": "runaway", "set": {"sim.dt": 1e-3, "sim.output_dt": 1e-3}}
  ],
  "plots": [{"title": "angle", "y": ["theta"], "x": "t"}]
}
EOF
}

case "$case" in
  bad-scenario)
    echo '{"plant": {"J": -1}}' > "$tmp/bad.json"
    out=$("$sim" run "$tmp/bad.json" 2>&1) && fail "a negative inertia ran"
    grep -q "bad.json: key 'plant.J': must be > 0" <<<"$out" || fail "message: $out"
    echo '{"plant": {"J": 0.1}, "wat": 1}' > "$tmp/unknown.json"
    out=$("$sim" run "$tmp/unknown.json" 2>&1) && fail "an unknown key ran"
    grep -q "key 'wat': unknown key" <<<"$out" || fail "message: $out"
    out=$("$sim" run "$tmp/missing.json" 2>&1); rc=$?
    [ "$rc" -eq 105 ] || fail "a missing file: exit $rc (105 documented): $out"
    grep -q "File does not exist" <<<"$out" || fail "message: $out"
    out=$("$sim" run "$tmp/bad.json" --no-such-option 2>&1); rc=$?
    [ "$rc" -eq 109 ] || fail "an unknown option: exit $rc (109 documented): $out"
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
    # Values, not only the shape: θd is the paper's reference 11π/90·sin(2πt − π/2) + 11π/90 held
    # from the last control instant (one 1 µs step before the sample), the motor torque is not
    # zero, and the load follows θd to within 1e-4 rad (the first variant's rows).
    grep '^"LMIDOB+SMC",' "$tmp/run.csv" | awk -F, '{
      pi = 3.141592653589793; t = $2 - 1e-6; if (t < 0) t = 0
      td = 11 * pi / 90 * sin(2 * pi * t - pi / 2) + 11 * pi / 90
      if (($14 - td) > 1e-9 || (td - $14) > 1e-9) { print "theta_d " $14 " at t " $2 " != " td; bad = 1 }
      if (($3 - td) > 1e-4 || (td - $3) > 1e-4) { print "theta " $3 " far from theta_d at t " $2; bad = 1 }
      if ($8 != 0) torque = 1
      n++
    } END { if (!torque) print "T_pm is zero in every row"; if (n != 101) print n " rows"
            exit bad || !torque || n != 101 }' || fail "values of run.csv"
    ;;
  summary-values)
    # The summary's metrics are the core's, computed over the same samples: recompute two from the
    # CSV (the first variant's rows; max |e1| after the summary's own t_skip) and compare.
    "$sim" run "$res/studies/fig7_tracking_constant_k.json" --set sim.duration=0.01 \
      --out "$tmp/run.csv" --summary "$tmp/summary.json" 2>/dev/null || fail "run failed"
    # The first variant's object comes first in the summary; its keys are sorted, so T_pm's "max"
    # is the first "max" and max_abs_e1/t_skip are in its "tracking".
    first=$(awk '/"label": "SMC"/ { exit } { print }' "$tmp/summary.json")
    tpm_max=$(grep -m1 '"max":' <<<"$first" | tr -dc '0-9.eE+-')
    e1_max=$(grep -m1 '"max_abs_e1":' <<<"$first" | sed 's/.*: //; s/,$//')
    t_skip=$(grep -m1 '"t_skip":' <<<"$first" | sed 's/.*: //; s/,$//')
    [ -n "$tpm_max" ] && [ -n "$e1_max" ] && [ -n "$t_skip" ] || fail "summary: $first"
    grep '^"LMIDOB+SMC",' "$tmp/run.csv" | awk -F, -v tpm="$tpm_max" -v e1="$e1_max" \
        -v skip="$t_skip" '
      function abs(x) { return x < 0 ? -x : x }
      { if ($8 > m) m = $8; if ($2 >= skip - 1e-12 && abs($15) > e) e = abs($15) }
      END {
        bad = 0
        # the CSV writes 10 significant digits
        if (abs(m - tpm) > 1e-8 * abs(tpm)) { print "T_pm max " m " != summary " tpm; bad = 1 }
        if (abs(e - e1) > 1e-6 * abs(e1)) { print "max |e1| " e " != summary " e1; bad = 1 }
        if (e1 <= 0) { print "max |e1| is " e1; bad = 1 }
        exit bad }' || fail "summary against the CSV"
    ;;
  bench)
    # vsa-sim bench: the paper setting runs every 1 µs step of the study, the fast setting fewer,
    # and it says how far the fast setting is from the paper's (within 1e-6 rad on Figure 2).
    out=$("$sim" bench --repeat 1 2>&1) || fail "bench failed: $out"
    grep -q '^paper  rk4    dt=1e-06   steps=4000000 ' <<<"$out" || fail "paper line: $out"
    steps=$(grep '^fast  *dopri5 ' <<<"$out" | sed 's/.*steps=\([0-9]*\).*/\1/')
    [ -n "$steps" ] && [ "$steps" -gt 0 ] && [ "$steps" -lt 400000 ] || fail "fast steps: $out"
    err=$(grep 'max |dtheta|' <<<"$out" | sed 's/.*= \([^ ]*\) rad over 40001 samples/\1/')
    awk -v e="$err" 'BEGIN { exit !(e + 0 < 1e-6 && e != "") }' || fail "fast setting error: $out"
    # Hostile options: a message and exit 1 (105 for CLI11's own checks), never a run.
    out=$("$sim" bench --repeat 0 2>&1); rc=$?
    [ "$rc" -eq 105 ] || fail "--repeat 0: exit $rc: $out"
    grep -q -- "--repeat" <<<"$out" || fail "message: $out"
    out=$("$sim" bench --variant 9 2>&1); rc=$?
    [ "$rc" -eq 1 ] || fail "--variant 9: exit $rc: $out"
    grep -q -- "--variant 9: .* has 2 variant(s)" <<<"$out" || fail "message: $out"
    out=$(timeout 5 "$sim" bench --fast sim.dt=abc 2>&1); rc=$?
    [ "$rc" -eq 1 ] || fail "--fast sim.dt=abc: exit $rc (refused before any run?): $out"
    grep -q "key 'sim.dt': expected a number" <<<"$out" || fail "message: $out"
    ;;
  keys)
    # Every key `vsa-sim run` accepts, for people and as JSON for tools (the same keys).
    "$sim" keys > "$tmp/keys.txt" || fail "keys failed"
    grep -q '^plant.K_a  *number, N·m/rad; default 13752; range (0, 1e+07]' "$tmp/keys.txt" \
      || fail "plant.K_a: $(grep '^plant.K_a ' "$tmp/keys.txt")"
    "$sim" keys --json > "$tmp/keys.json" || fail "keys --json failed"
    n_json=$(grep -c '"key": ' "$tmp/keys.json")
    [ "$n_json" -eq "$(wc -l < "$tmp/keys.txt")" ] || fail "--json lists $n_json keys"
    grep -q '"key": "controller.kp1"' "$tmp/keys.json" || fail "no controller.kp1 in --json"
    out=$("$sim" keys --json --markdown 2>&1) && fail "--json with --markdown was accepted"
    grep -q "excludes" <<<"$out" || fail "message: $out"
    out=$("$sim" keys > /dev/full 2>&1); rc=$?
    [ "$rc" -eq 4 ] || fail "keys > /dev/full: exit $rc: $out"
    ;;
  lmi)
    out=$("$sim" lmi --xi 0.5 --omega 0.1 --X 3.9) || fail "lmi failed"
    grep -q "feasible 0.05064113103820733 <= X <= 3.9493588689617924" <<<"$out" || fail "range: $out"
    # The verdict on an X outside the band, and the branch where Eq. 18 has no solution.
    out=$("$sim" lmi --xi 0.5 --omega 0.1 --X 5) || fail "lmi --X 5 failed"
    grep -q "X = 5 is INFEASIBLE" <<<"$out" || fail "verdict: $out"
    out=$("$sim" lmi --xi 2 --omega 1) || fail "lmi without solution failed"
    grep -q "Eq. 18 has no feasible X (needs xi\*Omega <= 1)" <<<"$out" || fail "no solution: $out"
    ;;
  table2)
    out=$("$sim" table2) || fail "table2 failed"
    [ "$(grep -c 'stiffness, ' <<<"$out")" -eq 4 ] || fail "rows: $out"
    # The model's side of every row (docs/model.md, Table 2): response s, stationary %, overshoot %.
    for row in "constant stiffness, LMIDOB+SMC.*0.00315    0.0001    0.0001" \
               "constant stiffness, SMC .*0.00315    0.0012    0.0000" \
               "variable stiffness, LMIDOB+SMC.*0.00315    0.0001    0.0001" \
               "variable stiffness, SMC .*0.00315    0.0012    0.0000"; do
      grep -q "$row" <<<"$out" || fail "row '$row' not in: $out"
    done
    ;;
  io-errors)
    # Every output is checked: exit 4 and a message naming the path and the reason.
    fig7=("$res/studies/fig7_tracking_constant_k.json" --set sim.duration=0.01)
    out=$("$sim" run "${fig7[@]}" --out /dev/full 2>&1); rc=$?
    [ "$rc" -eq 4 ] || fail "--out /dev/full: exit $rc: $out"
    grep -q "cannot write /dev/full: No space left on device" <<<"$out" || fail "message: $out"
    out=$("$sim" run "${fig7[@]}" --summary /dev/full 2>&1); rc=$?
    [ "$rc" -eq 4 ] || fail "--summary /dev/full: exit $rc: $out"
    grep -q "cannot write /dev/full: No space left on device" <<<"$out" || fail "message: $out"
    out=$("$sim" table2 2>&1 >/dev/full); rc=$?
    [ "$rc" -eq 4 ] || fail "table2 >/dev/full: exit $rc: $out"
    grep -q "cannot write standard output: No space left on device" <<<"$out" \
      || fail "message: $out"
    out=$("$sim" lmi --xi 0.5 --omega 0.1 2>&1 >/dev/full); rc=$?
    [ "$rc" -eq 4 ] || fail "lmi >/dev/full: exit $rc: $out"
    # A directory that does not exist.
    out=$("$sim" run "${fig7[@]}" --out "$tmp/no/such/dir/run.csv" 2>&1); rc=$?
    [ "$rc" -eq 4 ] || fail "missing directory: exit $rc: $out"
    grep -q "cannot write $tmp/no/such/dir/run.csv: No such file or directory" <<<"$out" \
      || fail "message: $out"
    ;;
  full-disk)
    # A file size limit of 64 KiB makes write() fail with EFBIG part way through, like a full
    # disk (SIGXFSZ ignored: a full disk sends no signal). A CSV that existed stays as it was; no
    # cut file and no temporary are left.
    echo "previous,run" > "$tmp/run.csv"
    cp "$tmp/run.csv" "$tmp/before.csv"
    out=$(trap '' XFSZ; ulimit -f 64; "$sim" run "$res/studies/fig7_tracking_constant_k.json" \
      --set sim.duration=0.5 --out "$tmp/run.csv" --summary "$tmp/summary.json" 2>&1); rc=$?
    [ "$rc" -eq 4 ] || fail "full disk: exit $rc: $out"
    grep -q "cannot write $tmp/run.csv: File too large" <<<"$out" || fail "message: $out"
    cmp -s "$tmp/run.csv" "$tmp/before.csv" || fail "the previous CSV was changed"
    [ ! -e "$tmp/summary.json" ] || fail "a summary was written after a failed CSV"
    left=$(ls -A "$tmp" | grep -v -x -e run.csv -e before.csv)
    [ -z "$left" ] || fail "left behind: $left"
    # Without a previous file, none appears.
    rm "$tmp/run.csv"
    out=$(trap '' XFSZ; ulimit -f 64; "$sim" run "$res/studies/fig7_tracking_constant_k.json" \
      --set sim.duration=0.5 --out "$tmp/run.csv" 2>&1); rc=$?
    [ "$rc" -eq 4 ] || fail "full disk, new file: exit $rc: $out"
    [ ! -e "$tmp/run.csv" ] || fail "a cut CSV was left: $(wc -c < "$tmp/run.csv") bytes"
    ;;
  diverged)
    # The second variant diverges (RK4 at 1 ms is unstable for the motor chain): exit 3, the
    # variant and t named, no output file, and a CSV that existed before is untouched.
    write_diverging_study "$tmp/div.json"
    out=$("$sim" run "$tmp/div.json" --out "$tmp/div.csv" --summary "$tmp/div_summary.json" 2>&1)
    rc=$?
    [ "$rc" -eq 3 ] || fail "divergence: exit $rc: $out"
    grep -q 'variant "runaway": simulation diverged at t = [0-9.e-]* s' <<<"$out" \
      || fail "message: $out"
    [ ! -e "$tmp/div.csv" ] || fail "a partial CSV was left: $(head -3 "$tmp/div.csv")"
    [ ! -e "$tmp/div_summary.json" ] || fail "a summary was left"
    printf 't,theta\n0,1\n' > "$tmp/div.csv"
    cp "$tmp/div.csv" "$tmp/div_before.csv"
    out=$("$sim" run "$tmp/div.json" --out "$tmp/div.csv" 2>&1); rc=$?
    [ "$rc" -eq 3 ] || fail "divergence over an existing CSV: exit $rc: $out"
    cmp -s "$tmp/div.csv" "$tmp/div_before.csv" || fail "the existing CSV was changed"
    left=$(ls -A "$tmp" | grep -v -x -e div.json -e div.csv -e div_before.csv)
    [ -z "$left" ] || fail "left behind: $left"
    ;;
  same-file)
    # --out or --summary naming the input (by any spelling, or a hard link) is refused.
    mkdir "$tmp/d"
    cp "$res/studies/fig7_tracking_constant_k.json" "$tmp/d/in.json"
    cp "$tmp/d/in.json" "$tmp/orig.json"
    ln "$tmp/d/in.json" "$tmp/hard.json"
    ln -s "$tmp/d/in.json" "$tmp/soft.json"
    for spelling in "$tmp/d/in.json" "$tmp/d/../d/in.json" "$tmp/hard.json" "$tmp/soft.json"; do
      out=$("$sim" run "$tmp/d/in.json" --set sim.duration=0.01 --out "$spelling" 2>&1); rc=$?
      [ "$rc" -eq 1 ] || fail "--out $spelling: exit $rc: $out"
      grep -q -F -- "--out $spelling is the input $tmp/d/in.json: refusing to overwrite it" \
        <<<"$out" || fail "message: $out"
      cmp -s "$tmp/d/in.json" "$tmp/orig.json" || fail "the input was changed by --out $spelling"
    done
    out=$("$sim" run "$tmp/d/in.json" --set sim.duration=0.01 --summary "$tmp/hard.json" 2>&1)
    [ $? -eq 1 ] || fail "--summary = input: $out"
    cmp -s "$tmp/d/in.json" "$tmp/orig.json" || fail "the input was changed by --summary"
    out=$("$sim" run "$tmp/d/in.json" --set sim.duration=0.01 --out "$tmp/a.csv" \
      --summary "$tmp/a.csv" 2>&1)
    [ $? -eq 1 ] || fail "--out = --summary: $out"
    grep -q "same file" <<<"$out" || fail "message: $out"
    # Both to /dev/null is fine.
    "$sim" run "$tmp/d/in.json" --set sim.duration=0.01 --out /dev/null --summary /dev/null \
      2>/dev/null || fail "--out /dev/null --summary /dev/null refused"
    ;;
  bounded-memory)
    # Samples stream to the CSV: a run four times as long needs no more memory. Held in memory,
    # the extra 750000 samples would take 108 MB. (The quarantine of ASan builds, which keeps
    # freed memory for a while, is turned off for the measurement.)
    maxrss() {
      ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}quarantine_size_mb=0" python3 -c '
import resource, subprocess, sys
r = subprocess.run(sys.argv[1:], stderr=subprocess.DEVNULL)
print(r.returncode, resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss)' "$@"
    }
    for d in 2.5 10; do
      echo "{\"sim\": {\"dt\": 1e-5, \"output_dt\": 1e-5, \"duration\": $d}}" > "$tmp/run_$d.json"
    done
    read -r rc1 kb1 < <(maxrss "$sim" run "$tmp/run_2.5.json" --out /dev/null)
    read -r rc2 kb2 < <(maxrss "$sim" run "$tmp/run_10.json" --out /dev/null \
      --summary "$tmp/long_summary.json")
    [ "$rc1" -eq 0 ] && [ "$rc2" -eq 0 ] || fail "long runs: exit $rc1, $rc2"
    grep -q '"samples": 1000001' "$tmp/long_summary.json" || fail "summary: not 1000001 samples"
    [ $((kb2 - kb1)) -lt 32768 ] \
      || fail "max RSS $kb1 kB for 250001 samples but $kb2 kB for 1000001: not bounded"
    echo "max RSS: $kb1 kB for 250001 samples, $kb2 kB for 1000001"
    ;;
  plot-io-errors)
    # vsa-sim plot (GUI builds): the figure is checked and appears complete or not at all.
    ln -s /dev/full "$tmp/fig.svg"
    out=$("$sim" plot "$res/studies/fig7_tracking_constant_k.json" --set sim.duration=0.01 \
      --out "$tmp/fig.svg" 2>&1); rc=$?
    [ "$rc" -eq 4 ] || fail "plot to /dev/full: exit $rc: $out"
    grep -q "cannot write $tmp/fig.svg: No space left on device" <<<"$out" || fail "message: $out"
    [ -c /dev/full ] || fail "/dev/full is no longer a device"
    # A study that diverges leaves the previous figure as it was, and no temporary.
    write_diverging_study "$tmp/div.json"
    echo "previous figure" > "$tmp/div.svg"
    out=$("$sim" plot "$tmp/div.json" --out "$tmp/div.svg" 2>&1); rc=$?
    [ "$rc" -eq 3 ] || fail "a diverging plot: exit $rc (3 expected): $out"
    grep -q 'variant "runaway": simulation diverged at t = ' <<<"$out" || fail "message: $out"
    [ "$(cat "$tmp/div.svg")" = "previous figure" ] || fail "the previous figure was changed"
    "$sim" plot "$tmp/div.json" --set sim.duration=0.002 --out "$tmp/ok.svg" 2>/dev/null \
      || fail "a short plot failed"
    grep -q "<svg" "$tmp/ok.svg" || fail "ok.svg is no SVG"
    left=$(ls -A "$tmp" | grep -v -x -e fig.svg -e div.json -e div.svg -e ok.svg)
    [ -z "$left" ] || fail "left behind: $left"
    ;;
  sweep-bad-input)
    # Hostile sweep options: a message naming the option and exit 1 (CLI11's own codes for its
    # checks), never a crash or a hang; no output file appears.
    fig7=("$res/studies/fig7_tracking_constant_k.json" --variant 0 --set sim.duration=0.01)
    refused() {  # expected message, then the sweep's options
      local want=$1; shift
      out=$(timeout 60 "$sim" sweep "${fig7[@]}" --out "$tmp/sweep.csv" "$@" 2>&1); rc=$?
      [ "$rc" -eq 1 ] || fail "sweep $*: exit $rc: $out"
      grep -q -F -- "$want" <<<"$out" || fail "sweep $*: message: $out"
      [ ! -e "$tmp/sweep.csv" ] || fail "sweep $*: an output was written"
    }
    refused "expected KEY=FROM:TO:N" --grid controller.kp1=1000:2000
    refused "expected KEY=FROM:TO:N" --grid controller.kp1
    refused "N '0' must be an integer from 1" --grid controller.kp1=1000:2000:0
    refused "N '1e9' must be an integer" --grid controller.kp1=1000:2000:1e9
    refused "points, more than the maximum of 100000 (--max-points raises it)" \
      --grid plant.J=0.01:0.02:1000 --grid plant.C=0:0.1:1000
    refused "3 points, more than the maximum of 2" --grid plant.J=0.01:0.02:3 --max-points 2
    "$sim" sweep "${fig7[@]}" --out "$tmp/ok.csv" --grid plant.J=0.01:0.02:3 --max-points 3 \
      2>/dev/null || fail "--max-points 3 did not allow 3 points"
    refused "unknown key 'controller.nope'" --grid controller.nope=1:2:2
    refused "key 'friction.enabled' is bool; a sweep varies number and integer keys" \
      --grid friction.enabled=0:1:2
    refused "FROM 'nan' is not finite" --grid controller.kp1=nan:2000:3
    refused "TO 'inf' is not finite" --grid controller.kp1=1000:inf:3
    refused "MEAN 'NaN' is not finite" --random controller.X=normal:NaN:1 --samples 3
    refused "--random needs --samples" --random controller.X=normal:3.9:0.1
    refused "--shard '0/3': need 1 <= K <= N" --grid plant.J=0.01:0.02:3 --shard 0/3
    refused "--shard '4/3': need 1 <= K <= N" --grid plant.J=0.01:0.02:3 --shard 4/3
    refused "expected K/N" --grid plant.J=0.01:0.02:3 --shard 2
    refused "unknown metric 'rms_e2' (known: rms_e1, max_abs_e1" --grid plant.J=0.01:0.02:3 \
      --metrics rms_e1,rms_e2
    out=$("$sim" sweep "$res/studies/fig7_tracking_constant_k.json" --grid plant.J=0.01:0.02:3 \
      --out "$tmp/sweep.csv" 2>&1); rc=$?
    [ "$rc" -eq 1 ] || fail "a study without --variant: exit $rc: $out"
    grep -q "is a study of 3 variants: choose one with --variant N" <<<"$out" || fail "message: $out"
    out=$("$sim" sweep "$res/studies/fig7_tracking_constant_k.json" --variant 7 \
      --grid plant.J=0.01:0.02:3 --out "$tmp/sweep.csv" 2>&1); rc=$?
    [ "$rc" -eq 1 ] || fail "--variant 7: exit $rc: $out"
    grep -q -F -- "--variant 7: " <<<"$out" || fail "message: $out"
    out=$("$sim" sweep "${fig7[@]}" --grid plant.J=0.01:0.02:3 --threads 0 --out "$tmp/s.csv" 2>&1)
    rc=$?
    [ "$rc" -eq 105 ] || fail "--threads 0: exit $rc: $out"
    ;;
  sweep-io-errors)
    # The sweep's and the merge's output: exit 4 naming the path and the reason, before any run;
    # the input is never overwritten.
    fig7=("$res/studies/fig7_tracking_constant_k.json" --variant 0 --set sim.duration=0.01
          --grid controller.kp1=1000:2000:2)
    out=$("$sim" sweep "${fig7[@]}" --out /dev/full 2>&1); rc=$?
    [ "$rc" -eq 4 ] || fail "sweep --out /dev/full: exit $rc: $out"
    grep -q "cannot write /dev/full: No space left on device" <<<"$out" || fail "message: $out"
    out=$("$sim" sweep "${fig7[@]}" --out "$tmp/no/such/dir/s.csv" 2>&1); rc=$?
    [ "$rc" -eq 4 ] || fail "sweep to a missing directory: exit $rc: $out"
    grep -q "cannot write $tmp/no/such/dir/s.csv: No such file or directory" <<<"$out" \
      || fail "message: $out"
    cp "$res/studies/fig7_tracking_constant_k.json" "$tmp/in.json"
    cp "$tmp/in.json" "$tmp/orig.json"
    out=$("$sim" sweep "$tmp/in.json" --variant 0 --grid plant.J=0.01:0.02:2 --out "$tmp/in.json" \
      2>&1); rc=$?
    [ "$rc" -eq 1 ] || fail "sweep --out = input: exit $rc: $out"
    cmp -s "$tmp/in.json" "$tmp/orig.json" || fail "the input was changed"
    "$sim" sweep "${fig7[@]}" --shard 1/2 --out "$tmp/p1.csv" 2>/dev/null || fail "part 1"
    "$sim" sweep "${fig7[@]}" --shard 2/2 --out "$tmp/p2.csv" 2>/dev/null || fail "part 2"
    out=$("$sim" sweep-merge "$tmp/p1.csv" "$tmp/p2.csv" --out /dev/full 2>&1); rc=$?
    [ "$rc" -eq 4 ] || fail "sweep-merge --out /dev/full: exit $rc: $out"
    cp "$tmp/p1.csv" "$tmp/p1_before.csv"
    out=$("$sim" sweep-merge "$tmp/p1.csv" "$tmp/p2.csv" --out "$tmp/p1.csv" 2>&1); rc=$?
    [ "$rc" -eq 1 ] || fail "sweep-merge --out = a part: exit $rc: $out"
    cmp -s "$tmp/p1.csv" "$tmp/p1_before.csv" || fail "a part was changed"
    ;;
  sweep-shard-merge)
    # Three shards merged are the unsharded run byte for byte (a grid with refused and diverged
    # points, and Monte Carlo); parts that do not make one sweep are refused.
    write_diverging_study "$tmp/div.json"
    grid=("$tmp/div.json" --variant 0 --grid sim.dt=1e-6:1e-3:2 --grid input.amplitude_Nm=-2000:1:4
          --metrics theta.max,T_pm.min)
    mc=("$res/studies/fig7_tracking_constant_k.json" --variant 0 --set sim.dt=2e-5
        --set sim.duration=0.02 --random controller.X=uniform:3:3.9
        --random plant.J=normal:0.018:0.002 --samples 7)
    mc_seed11=("${mc[@]}" --seed 11)
    for name in grid mc_seed11; do
      declare -n args=$name
      timeout 120 "$sim" sweep "${args[@]}" --threads 2 --out "$tmp/$name.csv" 2>/dev/null \
        || fail "$name: unsharded run"
      for k in 1 2 3; do
        timeout 120 "$sim" sweep "${args[@]}" --threads 1 --shard "$k/3" \
          --out "$tmp/$name.$k.csv" 2>/dev/null || fail "$name: shard $k/3"
      done
      "$sim" sweep-merge "$tmp/$name.3.csv" "$tmp/$name.1.csv" "$tmp/$name.2.csv" \
        --out "$tmp/$name.merged.csv" || fail "$name: merge"
      cmp "$tmp/$name.csv" "$tmp/$name.merged.csv" || fail "$name: merged != unsharded"
    done
    grep -q ',diverged$' "$tmp/grid.csv" || fail "no diverged row: $(cat "$tmp/grid.csv")"
    grep -q ",\"invalid: key 'input.amplitude_Nm'" "$tmp/grid.csv" || fail "no invalid row"
    [ "$(grep -c ',ok$' "$tmp/mc_seed11.csv")" -eq 7 ] || fail "mc: $(cat "$tmp/mc_seed11.csv")"
    "$sim" sweep "${mc[@]}" --seed 12 --shard 2/3 --out "$tmp/other.2.csv" 2>/dev/null \
      || fail "seed 12, shard 2/3"
    out=$("$sim" sweep-merge "$tmp/mc_seed11.1.csv" "$tmp/other.2.csv" "$tmp/mc_seed11.3.csv" \
      --out "$tmp/bad.csv" 2>&1); rc=$?
    [ "$rc" -eq 1 ] || fail "merge of two sweeps: exit $rc: $out"
    grep -q "other.2.csv: from another sweep" <<<"$out" || fail "message: $out"
    out=$("$sim" sweep-merge "$tmp/mc_seed11.1.csv" "$tmp/mc_seed11.3.csv" --out "$tmp/bad.csv" \
      2>&1); rc=$?
    [ "$rc" -eq 1 ] || fail "merge with a part missing: exit $rc: $out"
    grep -q "shard 2/3 is missing" <<<"$out" || fail "message: $out"
    [ ! -e "$tmp/bad.csv" ] || fail "a refused merge wrote its output"
    ;;
  *)
    fail "unknown case $case"
    ;;
esac
echo "PASS: $case"

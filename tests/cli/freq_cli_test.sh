#!/usr/bin/env bash
# End-to-end checks of `vsa-sim bode` and `vsa-sim frf` (issue 14) and `vsa-sim spectrum` (16): vsa-sim path, case, resources.
set -uo pipefail
sim=$1
case=$2
res=$3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
fig7="$res/studies/fig7_tracking_constant_k.json"
# Open loop, friction and gravity off (Eq. 1 is then linear), a multisine on T_pm: 2 … 400 Hz.
write_multisine() {
  cat > "$1" <<'EOF'
{"name": "ms", "friction": {"enabled": false}, "gravity": {"enabled": false},
 "input": {"type": "multisine", "amplitude_Nm": 1, "frequency_hz": 2, "f1_hz": 400,
           "period_s": 0.5},
 "sim": {"dt": 1e-5, "duration": 3, "output_dt": 1e-4}}
EOF
}
# A column of a CSV by name at the row whose first column is $3 (awk, numeric match).
cell() {
  awk -F, -v col="$2" -v key="$3" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == col) c = i; next }
    ($1 - key) < 1e-9 && (key - $1) < 1e-9 { print $c; exit }' "$1"
}

case "$case" in
  spectrum)
    # vsa-sim spectrum (issue 16): a 137 Hz sine (amplitude 0.8) on a 3 Hz one (amplitude 2) with
    # pseudo-noise, 10 kHz for 2 s; the peak from 50 Hz up is at 137 Hz within one bin, and the
    # flat-top window reads its amplitude.
    awk 'BEGIN { pi = 3.141592653589793; srand(5); print "t,T_pm"
      for (i = 0; i < 20000; i++) { t = i * 1e-4
        printf "%.4f,%.12g\n", t, 2 * sin(2 * pi * 3 * t) + 0.8 * sin(2 * pi * 137 * t) + 0.2 * (rand() - 0.5) } }' \
      > "$tmp/sig.csv"
    out=$("$sim" spectrum "$tmp/sig.csv" --column T_pm --window flattop --segments 4 \
      --peak-from 50 --out "$tmp/spec.csv") || fail "spectrum failed: $out"
    peak=$(sed 's/.*peak at \([^ ]*\) Hz.*/\1/' <<<"$out")
    res=$(sed 's/.*, \([^ ]*\) Hz resolution/\1/' <<<"$out")
    amp=$(sed 's/.*amplitude \([^;]*\);.*/\1/' <<<"$out")
    awk -v p="$peak" -v r="$res" -v a="$amp" 'BEGIN { d = p - 137; if (d < 0) d = -d
      exit !(d <= r && a > 0.79 && a < 0.81) }' || fail "peak: $out"
    head -1 "$tmp/spec.csv" | grep -qx 'f_hz,amplitude' || fail "header: $(head -1 "$tmp/spec.csv")"
    # Without --peak-from the 3 Hz component is the peak; the window [0.5, 1.5] s is what is used.
    out=$("$sim" spectrum "$tmp/sig.csv" --column T_pm --from 0.5 --to 1.5 --out "$tmp/s2.csv") \
      || fail "windowed spectrum failed: $out"
    grep -q "peak at 2.9997 Hz" <<<"$out" || fail "low peak (bin 3 of 10001 samples): $out"
    grep -q "1 segment(s) of 10001 samples" <<<"$out" || fail "window: $out"
    "$sim" spectrum "$tmp/sig.csv" --column T_pm --scaling psd --out "$tmp/psd.csv" >/dev/null \
      || fail "psd failed"
    head -1 "$tmp/psd.csv" | grep -qx 'f_hz,psd' || fail "psd header"
    ;;
  spectrum-bad-input)
    printf 't,T_pm\n0,1\n0.001,2\n0.002,1\n' > "$tmp/short.csv"
    awk 'BEGIN { print "t,T_pm"; for (i = 0; i < 200; i++) printf "%.3f,%d\n", i * 1e-3, i % 2 }' \
      > "$tmp/ok.csv"
    out=$("$sim" spectrum "$tmp/short.csv" --column T_pm --out "$tmp/x.csv" 2>&1); rc=$?
    [ "$rc" -eq 1 ] || fail "3 rows: exit $rc: $out"
    out=$("$sim" spectrum "$tmp/ok.csv" --column nope --out "$tmp/x.csv" 2>&1); rc=$?
    [ "$rc" -eq 1 ] && grep -q "nope" <<<"$out" || fail "unknown column: exit $rc: $out"
    out=$("$sim" spectrum "$tmp/ok.csv" --window kaiser --out "$tmp/x.csv" 2>&1); rc=$?
    [ "$rc" -eq 1 ] && grep -q "one of rectangular, hann" <<<"$out" || fail "window: $rc: $out"
    out=$("$sim" spectrum "$tmp/ok.csv" --from 0.1 --to 0.1 --out "$tmp/x.csv" 2>&1); rc=$?
    [ "$rc" -eq 1 ] && grep -q "before --to" <<<"$out" || fail "from = to: exit $rc: $out"
    out=$("$sim" spectrum "$tmp/ok.csv" --from 0.1 --to 0.105 --out "$tmp/x.csv" 2>&1); rc=$?
    [ "$rc" -eq 1 ] && grep -q "at least 16 are needed" <<<"$out" || fail "6 samples: $rc: $out"
    out=$("$sim" spectrum "$tmp/ok.csv" --segments 0 --out "$tmp/x.csv" 2>&1); rc=$?
    [ "$rc" -eq 105 ] || fail "--segments 0: exit $rc: $out"
    out=$("$sim" spectrum "$tmp/ok.csv" --out /dev/full 2>&1); rc=$?
    [ "$rc" -eq 4 ] || fail "--out /dev/full: exit $rc: $out"
    out=$("$sim" spectrum "$tmp/ok.csv" --out "$tmp/ok.csv" 2>&1); rc=$?
    [ "$rc" -eq 1 ] && grep -q "refusing to overwrite" <<<"$out" || fail "out = in: $rc: $out"
    [ ! -e "$tmp/x.csv" ] || fail "a refused run left $tmp/x.csv"
    ;;
  bode)
    "$sim" bode "$fig7" --variant 0 --loop --set loop.sample_period=5e-4 --from 1 --to 999 \
      --points 200 --out "$tmp/bode.csv" --summary "$tmp/bode.json" || fail "bode failed"
    head -1 "$tmp/bode.csv" | grep -qx \
      'f_hz,theta_pm_db,theta_pm_deg,theta_db,theta_deg,omega_db,omega_deg,L_db,L_deg,S_db,T_db' \
      || fail "header: $(head -1 "$tmp/bode.csv")"
    rows=$(($(wc -l < "$tmp/bode.csv") - 1))
    [ "$rows" -eq 200 ] || fail "rows: $rows (200 expected)"
    for key in antiresonance_hz resonance_hz gain_margin_db phase_margin_deg poles zeros; do
      grep -q "\"$key\"" "$tmp/bode.json" || fail "summary has no $key"
    done
    # At 0.5 ms the Figure 7 loop is barely stable (its limit is 0.53 ms): a small gain margin.
    gm=$(grep '"gain_margin_db"' "$tmp/bode.json" | tr -dc '0-9.eE+-')
    awk -v g="$gm" 'BEGIN { exit !(g > 0 && g < 3) }' || fail "gain margin $gm dB"
    grep -q '"stable": true' "$tmp/bode.json" || fail "not stable at 0.5 ms"
    # Without --loop: the plant's columns only; open loop has no margins.
    "$sim" bode "$fig7" --variant 1 --points 3 --out "$tmp/p.csv" || fail "plant bode failed"
    head -1 "$tmp/p.csv" | grep -qx 'f_hz,theta_pm_db,theta_pm_deg,theta_db,theta_deg,omega_db,omega_deg' \
      || fail "plant header: $(head -1 "$tmp/p.csv")"
    ;;
  bode-bad-input)
    out=$("$sim" bode "$fig7" --out "$tmp/b.csv" 2>&1) && fail "a study without --variant ran"
    grep -q "choose one with --variant N" <<<"$out" || fail "message: $out"
    out=$("$sim" bode "$fig7" --variant 7 --out "$tmp/b.csv" 2>&1) && fail "--variant 7 ran"
    grep -q "has 3 variant(s)" <<<"$out" || fail "message: $out"
    write_multisine "$tmp/ms.json"
    out=$("$sim" bode "$tmp/ms.json" --loop --out "$tmp/b.csv" 2>&1); rc=$?
    [ "$rc" -eq 1 ] || fail "--loop open loop: exit $rc: $out"
    grep -q "\-\-loop needs a controller" <<<"$out" || fail "message: $out"
    out=$("$sim" bode "$fig7" --variant 0 --loop --set loop.sample_period=1e-3 --to 600 \
      --out "$tmp/b.csv" 2>&1) && fail "beyond Nyquist ran"
    grep -q "beyond the loop's Nyquist frequency 500" <<<"$out" || fail "message: $out"
    out=$("$sim" bode "$tmp/ms.json" --from 10 --to 5 --out "$tmp/b.csv" 2>&1) \
      && fail "from > to ran"
    grep -q "0 < from < to" <<<"$out" || fail "message: $out"
    out=$("$sim" bode "$tmp/ms.json" --out "$tmp/no/such/dir/b.csv" 2>&1); rc=$?
    [ "$rc" -eq 4 ] || fail "unwritable output: exit $rc: $out"
    grep -q "cannot write $tmp/no/such/dir/b.csv" <<<"$out" || fail "message: $out"
    out=$("$sim" bode "$tmp/ms.json" --out /dev/full 2>&1); rc=$?
    [ "$rc" -eq 4 ] || fail "/dev/full: exit $rc: $out"
    [ ! -e "$tmp/b.csv" ] || fail "a refused run left $tmp/b.csv"
    ;;
  frf)
    # The FRF of a simulated run equals the linear model's Bode (friction and gravity off).
    write_multisine "$tmp/ms.json"
    "$sim" run "$tmp/ms.json" --out "$tmp/run.csv" 2>/dev/null || fail "run failed"
    "$sim" frf "$tmp/run.csv" --input T_pm --output theta --segments 3 --skip 1 \
      --out "$tmp/frf.csv" 2>/dev/null || fail "frf failed"
    head -1 "$tmp/frf.csv" | grep -qx 'f_hz,magnitude_db,phase_deg,coherence' \
      || fail "header: $(head -1 "$tmp/frf.csv")"
    "$sim" bode "$tmp/ms.json" --from 10 --to 100 --points 2 --out "$tmp/bode.csv" \
      || fail "bode failed"
    for f in 10 100; do
      m=$(cell "$tmp/frf.csv" magnitude_db "$f"); p=$(cell "$tmp/frf.csv" phase_deg "$f")
      c=$(cell "$tmp/frf.csv" coherence "$f")
      bm=$(cell "$tmp/bode.csv" theta_db "$f"); bp=$(cell "$tmp/bode.csv" theta_deg "$f")
      awk -v m="$m" -v bm="$bm" -v p="$p" -v bp="$bp" -v c="$c" 'BEGIN {
        d = m - bm; e = p - bp; while (e > 180) e -= 360; while (e < -180) e += 360
        exit !(d < 0.5 && d > -0.5 && e < 3 && e > -3 && c > 0.95) }' \
        || fail "at $f Hz: frf $m dB $p deg (coherence $c), model $bm dB $bp deg"
    done
    # --from/--to select the rows written.
    "$sim" frf "$tmp/run.csv" --segments 3 --skip 1 --from 50 --to 60 --out "$tmp/band.csv" 2>/dev/null \
      || fail "frf band failed"
    rows=$(($(wc -l < "$tmp/band.csv") - 1))
    [ "$rows" -eq 11 ] || fail "rows in 50-60 Hz at 1 Hz: $rows"
    ;;
  frf-bad-input)
    printf 't,theta\n' > "$tmp/h.csv"
    for i in $(seq 0 99); do printf '%s,%s\n' "$(awk -v i="$i" 'BEGIN{print i*1e-3}')" 1 >> "$tmp/h.csv"; done
    out=$("$sim" frf "$tmp/h.csv" --input T_pm --output theta --out "$tmp/f.csv" 2>&1); rc=$?
    [ "$rc" -eq 1 ] || fail "missing column: exit $rc: $out"
    grep -q "no column 'T_pm' (columns: t, theta)" <<<"$out" || fail "message: $out"
    awk 'NR == 1 { print "t,theta,T_pm"; next } { print $0 ",1" }' "$tmp/h.csv" > "$tmp/ok.csv"
    sed '50s/,1,1$/,nan,1/' "$tmp/ok.csv" > "$tmp/nan.csv"
    out=$("$sim" frf "$tmp/nan.csv" --out "$tmp/f.csv" 2>&1) && fail "a NaN ran"
    grep -q "row 50, column 'theta': 'nan' is not a finite number" <<<"$out" || fail "message: $out"
    sed '60d' "$tmp/ok.csv" > "$tmp/gap.csv"
    out=$("$sim" frf "$tmp/gap.csv" --out "$tmp/f.csv" 2>&1) && fail "a gap ran"
    grep -q "time 't' is not uniform" <<<"$out" || fail "message: $out"
    head -20 "$tmp/ok.csv" > "$tmp/short.csv"
    out=$("$sim" frf "$tmp/short.csv" --out "$tmp/f.csv" 2>&1) && fail "a short log ran"
    grep -q "19 rows; at least 64" <<<"$out" || fail "message: $out"
    out=$("$sim" frf "$tmp/ok.csv" --to 501 --out "$tmp/f.csv" 2>&1) && fail "beyond Nyquist ran"
    grep -q "beyond the Nyquist frequency 500" <<<"$out" || fail "message: $out"
    out=$("$sim" frf "$tmp/ok.csv" --segments 20 --out "$tmp/f.csv" 2>&1) && fail "tiny segments"
    grep -q "at least 16 are needed" <<<"$out" || fail "message: $out"
    out=$("$sim" frf "$tmp/ok.csv" --out "$tmp/no/such/dir/f.csv" 2>&1); rc=$?
    [ "$rc" -eq 4 ] || fail "unwritable output: exit $rc: $out"
    grep -q "cannot write $tmp/no/such/dir/f.csv" <<<"$out" || fail "message: $out"
    out=$("$sim" frf "$tmp/ok.csv" --out "$tmp/ok.csv" 2>&1) && fail "overwrote the input"
    grep -q "refusing to overwrite it" <<<"$out" || fail "message: $out"
    # A study's run CSV holds several variants: refused, the variant named.
    "$sim" run "$fig7" --set sim.duration=0.01 --out "$tmp/study.csv" 2>/dev/null || fail "run"
    out=$("$sim" frf "$tmp/study.csv" --out "$tmp/f.csv" 2>&1) && fail "many variants ran"
    grep -q "more than one variant" <<<"$out" || fail "message: $out"
    [ ! -e "$tmp/f.csv" ] || fail "a refused frf left $tmp/f.csv"
    # A bench log: the armed rows of the rig's columns (T_meas → theta).
    { echo "host_time,t,theta,T_meas,armed"
      for i in $(seq 0 199); do awk -v i="$i" 'BEGIN{printf "%g,%g,%g,%g,1\n", i*1e-3, i*1e-3, sin(i/7), cos(i/5)}'; done
      echo "0.2,0,0,0,0"; } > "$tmp/bench.csv"
    "$sim" frf "$tmp/bench.csv" --input T_meas --output theta --segments 3 --out "$tmp/f.csv" \
      2>/dev/null || fail "a bench log was refused"
    ;;
  *)
    fail "unknown case $case"
    ;;
esac
echo "ok: $case"

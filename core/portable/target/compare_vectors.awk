# Compares the test vectors of the host (first file) and the target (second), line by line: the
# same words, every number within `tol` relative (|a − b| ≤ tol·max(|a|, |b|)). Prints the largest
# relative difference and where; exits 1 on any mismatch or a different number of lines.
function abs(x) { return x < 0 ? -x : x }
function numeric(s) { return s ~ /^[-+]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][-+]?[0-9]+)?$/ }
FNR == NR { host[FNR] = $0; lines = FNR; next }
{
  if (FNR > lines) { print "target has more lines than the host (" lines ")"; bad = 1; exit }
  n = split(host[FNR], a, " "); m = split($0, b, " ")
  if (n != m) { print "line " FNR ": " n " fields on the host, " m " on the target"; bad = 1; next }
  for (i = 1; i <= n; ++i) {
    if (a[i] == b[i]) continue
    if (!numeric(a[i]) || !numeric(b[i])) { print "line " FNR ": '" a[i] "' vs '" b[i] "'"; bad = 1; continue }
    r = abs(a[i] - b[i]) / (abs(a[i]) > abs(b[i]) ? abs(a[i]) : abs(b[i]))
    ++differ
    if (r > worst) { worst = r; where = "line " FNR " field " i ": " a[i] " vs " b[i] }
    if (r > tol) { print "line " FNR " field " i ": " a[i] " vs " b[i] " (relative " r ")"; bad = 1 }
  }
  seen = FNR
}
END {
  if (seen < lines) { print "target stopped after " seen " of " lines " lines"; bad = 1 }
  printf "%d lines, %d numbers differ, largest relative difference %.3g (%s); tolerance %g\n",
         lines, differ, worst, where, tol
  exit bad
}

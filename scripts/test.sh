#!/usr/bin/env bash
# One command: install what is missing, build, and run every test (release, ASan/UBSan and TSan builds).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
# Each stage's wall time, printed at the end (also when a stage fails), so that the end of a CI
# log says where the time went (issue 19 asks for the whole command within 30 minutes).
stages=()
stage_start=$SECONDS
stage() {  # stage <name> <command…>
  local t0=$SECONDS rc=0
  "${@:2}" || rc=$?
  stages+=("$(printf '%6d s  %s%s' $((SECONDS - t0)) "$1" "$([ $rc -eq 0 ] || echo "  (failed, exit $rc)")")")
  return $rc
}
summary() {
  echo "== stage times =="
  printf '%s\n' "${stages[@]}"
  printf '%6d s  total\n' $((SECONDS - stage_start))
}
trap summary EXIT
stage setup bash scripts/setup.sh
stage format bash scripts/check-format.sh
stage "build default" bash scripts/build.sh default
stage "test default" env QT_QPA_PLATFORM=offscreen ctest --preset default -j "$(nproc)"
stage "build sanitize" bash scripts/build.sh sanitize
stage "test sanitize" ctest --preset sanitize -j "$(nproc)"
# ThreadSanitizer over the threaded code (simulation thread, study threads, logger, transports,
# rig core). Its preset leaves out the single-threaded Section 3/4 physics runs (minutes under
# TSan, nothing to race) and, for now, the real-time tests against the virtual rig, which falls
# behind real time under TSan since it runs the rig core (docs/architecture.md, "Sanitizers").
# The hardware tests run one at a time there.
stage "build tsan" bash scripts/build.sh tsan
stage "test tsan" ctest --preset tsan -LE hardware -j "$(nproc)"
stage "test tsan hardware" ctest --preset tsan -L hardware -j 1
# The wire decoders, the scenario reader and the SLCAN parser under libFuzzer + ASan/UBSan, 10 s
# each (issue 5); 20 s each had the command at 1767 s of its 30 minutes on the 2-core CI (issue 19).
stage fuzz bash scripts/fuzz.sh 10

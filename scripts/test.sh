#!/usr/bin/env bash
# One command: install what is missing, build, and run every test (release, ASan/UBSan and TSan builds).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bash scripts/setup.sh
bash scripts/check-format.sh
bash scripts/build.sh default
QT_QPA_PLATFORM=offscreen ctest --preset default -j "$(nproc)"
bash scripts/build.sh sanitize
ctest --preset sanitize -j "$(nproc)"
# ThreadSanitizer over the threaded code (simulation thread, study threads, logger, transports,
# rig core). Its preset leaves out the single-threaded Section 3/4 physics runs (minutes under
# TSan, nothing to race) and, for now, the real-time tests against the virtual rig, which falls
# behind real time under TSan since it runs the rig core (docs/architecture.md, "Sanitizers").
# The hardware tests run one at a time there.
bash scripts/build.sh tsan
ctest --preset tsan -LE hardware -j "$(nproc)"
ctest --preset tsan -L hardware -j 1
# The wire decoder under libFuzzer + ASan/UBSan for a short while (hardware/, issue 5).
bash scripts/fuzz.sh 20

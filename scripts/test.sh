#!/usr/bin/env bash
# One command: install what is missing, build, and run every test (release and sanitizer builds).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bash scripts/setup.sh
bash scripts/check-format.sh
bash scripts/build.sh default
QT_QPA_PLATFORM=offscreen ctest --preset default -j "$(nproc)"
bash scripts/build.sh sanitize
ctest --preset sanitize -j "$(nproc)"
# The wire decoder under libFuzzer + ASan/UBSan for a short while (hardware/, issue 5).
bash scripts/fuzz.sh 20

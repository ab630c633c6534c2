#!/usr/bin/env bash
# Builds the wire-decoder fuzz target with clang (libFuzzer + ASan + UBSan) and runs it briefly.
# Usage: scripts/fuzz.sh [seconds]   (default 20; CI runs it with the default)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
seconds=${1:-20}
out=build-fuzz
mkdir -p "$out/corpus"
clang++ -std=c++20 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all \
  -I hardware/include tests/hardware/fuzz/decoder_fuzz.cpp -o "$out/decoder_fuzz"
"$out/decoder_fuzz" -max_total_time="$seconds" -max_len=512 -print_final_stats=1 "$out/corpus"

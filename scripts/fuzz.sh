#!/usr/bin/env bash
# Builds the fuzz targets with clang (libFuzzer + ASan + UBSan) and runs each one briefly:
#   decoder   the wire decoders (COBS/CRC stream, raw frames, CAN reassembly)
#   scenario  the scenario / study reader (JSON text plus --set overrides)
#   slcan     the SLCAN line parser and the SLCAN transport's line splitting
# Usage: scripts/fuzz.sh [seconds per target] [target…]   (default 20 s each, all three; CI runs
# it with 10). Corpora are kept in build-fuzz/corpus-<target>; a crash leaves its input
# in build-fuzz/ (crash-…) and fails the script.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
seconds=${1:-20}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(decoder scenario slcan)
out=build-fuzz
mkdir -p "$out/obj"
flags=(-std=c++20 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
jobs=$(nproc 2>/dev/null || echo 2)

# Objects of library sources (no main) into OBJS, rebuilt when the source or a header is newer.
compile_objects() {  # compile_objects <include flags…> -- <sources…>
  local inc=() src o todo=()
  while [ "$1" != "--" ]; do inc+=("$1"); shift; done
  shift
  OBJS=()
  for src in "$@"; do
    o="$out/obj/$(echo "$src" | tr / _).o"
    OBJS+=("$o")
    if [ ! -f "$o" ] || [ "$src" -nt "$o" ] || [ -n "$(find core/include core/portable hardware/include core/src \
      hardware/src -name '*.hpp' -newer "$o" -print -quit)" ]; then
      todo+=("$src" "$o")
    fi
  done
  [ ${#todo[@]} -gt 0 ] || return 0
  printf '%s\0' "${todo[@]}" | xargs -0 -n2 -P "$jobs" bash -c \
    'clang++ "${@:1:$#-2}" -c "${@: -2:1}" -o "${@: -1}"' _ \
    "${flags[@]/-fsanitize=fuzzer,/-fsanitize=fuzzer-no-link,}" "${inc[@]}"
}

core_inc=(-I core/include -I core/portable/include -isystem /usr/include/eigen3
  "-DVSA_RESOURCE_DIR=\"$PWD/resources\"")
hw_inc=(-I hardware/include -I core/include)

for target in "${targets[@]}"; do
  corpus="$out/corpus-$target"
  mkdir -p "$corpus"
  run_flags=(-max_total_time="$seconds" -print_final_stats=1)
  case "$target" in
    decoder)
      clang++ "${flags[@]}" -I hardware/include tests/hardware/fuzz/decoder_fuzz.cpp \
        -o "$out/decoder_fuzz"
      run_flags+=(-max_len=512)
      ;;
    scenario)
      # The core sources the reader and validation use (not the simulation, metrics or reports).
      # The control core (core/portable) holds the gain validation, the LMI and the stiffness
      # maths the reader checks against.
      compile_objects "${core_inc[@]}" -- core/src/{json_reader,keys,scenario_json,scenario_validate}.cpp \
        core/src/{study,stiffness,controller,lmi,signal,plant,friction,sample}.cpp \
        core/portable/src/*.cpp
      clang++ "${flags[@]}" "${core_inc[@]}" tests/hardware/fuzz/scenario_fuzz.cpp "${OBJS[@]}" \
        -o "$out/scenario_fuzz"
      cp -n resources/studies/*.json "$corpus/" 2>/dev/null || true
      run_flags+=(-max_len=8192 -dict=tests/hardware/fuzz/scenario.dict -timeout=10)
      ;;
    slcan)
      compile_objects "${hw_inc[@]}" -- hardware/src/transport.cpp hardware/src/serial_baud.cpp \
        hardware/src/port_lock.cpp
      clang++ "${flags[@]}" "${hw_inc[@]}" tests/hardware/fuzz/slcan_fuzz.cpp "${OBJS[@]}" \
        -pthread -o "$out/slcan_fuzz"
      printf 't1230\r' > "$corpus/seed-empty"
      printf '\001t1238DEADBEEF00112233\rz\rV\r\a' > "$corpus/seed-frames"
      run_flags+=(-max_len=1024 -dict=tests/hardware/fuzz/slcan.dict)
      ;;
    *)
      echo "fuzz.sh: unknown target '$target' (decoder, scenario, slcan)" >&2
      exit 2
      ;;
  esac
  echo "== fuzz $target for $seconds s"
  (cd "$out" && "./${target}_fuzz" "${run_flags[@]/#-dict=/-dict=../}" "corpus-$target")
done

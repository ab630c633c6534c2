#!/usr/bin/env bash
# The control core on a Cortex-M7 (issue 12), for CTest:
#   run_target.sh vectors <build dir> <host vsa_control_vectors>
#     cross-build the images, print arm-none-eabi-size of the control core, run the test vectors
#     under qemu-system-arm (mps2-an500, semihosting) and compare them with the host's within
#     1e-12 relative; then the instruction count per update (bench image, -icount).
#   run_target.sh rig <build dir>
#     cross-build the rig core (hardware/rig/src) and print its arm-none-eabi-size.
# A missing toolchain or QEMU fails, naming the Debian packages: CI installs them (setup.sh).
set -euo pipefail
mode=$1 build=$2
here=$(cd "${0%/*}" && pwd)
packages="gcc-arm-none-eabi libstdc++-arm-none-eabi-newlib qemu-system-arm"

missing=()
for tool in arm-none-eabi-g++ arm-none-eabi-size qemu-system-arm; do
  command -v "$tool" > /dev/null || missing+=("$tool")
done
# The C++ headers (<cmath>, <cstdio>) are libstdc++-arm-none-eabi-newlib's.
if command -v arm-none-eabi-g++ > /dev/null &&
   ! echo '#include <cmath>' | arm-none-eabi-g++ -x c++ -fsyntax-only - 2> /dev/null; then
  missing+=("the arm-none-eabi C++ headers")
fi
if ((${#missing[@]})); then
  echo "FAIL: ${missing[*]} not found. Install the Debian packages: $packages" \
       "(scripts/setup.sh installs scripts/packages.txt)" >&2
  exit 1
fi

launcher=()
command -v ccache > /dev/null && launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache
                                           -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
if [[ ! -f $build/build.ninja ]]; then
  cmake -S "$here" -B "$build" -G Ninja -DCMAKE_TOOLCHAIN_FILE="$here/toolchain-cortex-m7.cmake" \
        "${launcher[@]}" > "$build.configure.log" 2>&1 || { cat "$build.configure.log"; exit 1; }
fi

qemu() {
  timeout 60 qemu-system-arm -M mps2-an500 -cpu cortex-m7 -nographic -monitor none -serial null \
    -semihosting-config enable=on,target=native "$@"
}

case $mode in
  vectors)
    host=$3
    cmake --build "$build" --target vsa_control_vectors vsa_control_bench
    echo "== arm-none-eabi-size, the control core (text = flash, data + bss = RAM):"
    arm-none-eabi-size -t "$build/libvsa_control_m7.a" | tail -1
    echo "== the test-vector image:"
    arm-none-eabi-size "$build/vsa_control_vectors.elf" | tail -1
    "$host" > "$build/vectors.host.txt"
    qemu -kernel "$build/vsa_control_vectors.elf" > "$build/vectors.target.txt"
    awk -v tol=1e-12 -f "$here/compare_vectors.awk" "$build/vectors.host.txt" \
        "$build/vectors.target.txt"
    echo "== QEMU -icount shift=0 (instructions, not cycles: docs/model.md):"
    qemu -icount shift=0 -kernel "$build/vsa_control_bench.elf"
    ;;
  rig)
    cmake --build "$build" --target vsa_rig_core_m7
    echo "== arm-none-eabi-size, the rig core without the control core:"
    arm-none-eabi-size -t "$build/libvsa_rig_core_m7.a"
    ;;
  *)
    echo "usage: $0 vectors|rig <build dir> [host vectors]" >&2
    exit 2
    ;;
esac

#!/usr/bin/env bash
# Fails when a tracked C++ file is not clang-formatted (run `bash scripts/format.sh` to fix).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
mapfile -t files < <(git ls-files '*.cpp' '*.hpp' '*.h' 2>/dev/null || find core hardware widgets app tests -name '*.[ch]pp')
[ ${#files[@]} -eq 0 ] && exit 0
clang-format --dry-run -Werror "${files[@]}"

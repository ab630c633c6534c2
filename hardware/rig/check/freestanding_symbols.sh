#!/usr/bin/env bash
# Fails when any of the given object files needs the heap, exceptions, RTTI, iostreams, threads,
# <chrono> or thread-safe statics: what a freestanding firmware build does not have.
# Usage: freestanding_symbols.sh <nm> <file.o>...
set -euo pipefail
nm=$1
shift
forbidden='^(_Znw|_Zna|_Zdl|_Zda|malloc$|calloc$|realloc$|free$|__cxa_throw|__cxa_allocate_exception|__cxa_begin_catch|__cxa_rethrow|__gxx_personality|_Unwind_|__dynamic_cast|_ZTI|_ZSt4cout|_ZSt4cerr|_ZNSt8ios_base|_ZNSo|_ZNSi|pthread_|_ZNSt6chrono|_ZNSt6thread|__cxa_guard_|_ZN5boost)'
[[ $# -gt 0 ]] || { echo "no object files given" >&2; exit 2; }
undefined=$("$nm" -u "$@")  # fails (and so does this script) on a missing or unreadable file
bad=$(awk 'NF >= 2 {print $2}' <<<"$undefined" | grep -E "$forbidden" | sort -u || true)
if [[ -n "$bad" ]]; then
  echo "not freestanding: undefined symbols" >&2
  echo "$bad" >&2
  exit 1
fi
echo "freestanding: $# object files, no heap/exception/iostream/thread symbols"

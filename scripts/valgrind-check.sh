#!/usr/bin/env bash
# Runs the C callers of tests/c/ and the Rust harness (the memcheck_workload test of
# tests/fmu_valgrind.rs) under valgrind memcheck; fails on any invalid access, use of uninitialised
# memory, or leak (definite, indirect or possible).
#
# Usage: scripts/valgrind-check.sh [LIB_DIR HARNESS_EXE]
#   LIB_DIR      directory holding libtethered_uav_fmu.so
#   HARNESS_EXE  the fmu_valgrind test binary
# Without arguments it builds both (release) with cargo first. Installs valgrind with apt-get when
# it is missing (Debian; needs root).
set -euo pipefail
cd "$(dirname "$0")/.."

if ! command -v valgrind >/dev/null 2>&1; then
  echo "valgrind not found: installing it with apt-get" >&2
  if [ "$(id -u)" -ne 0 ]; then
    echo "valgrind is missing and this is not root: apt-get install -y valgrind" >&2
    exit 1
  fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq >&2
  apt-get install -y -qq valgrind >&2
fi

if [ $# -eq 0 ]; then
  harness=$(cargo test --release --no-run --test fmu_valgrind --message-format=json 2>/dev/null |
    grep -o '"executable":"[^"]*fmu_valgrind[^"]*"' | tail -1 | cut -d'"' -f4)
  [ -n "$harness" ] || { echo "could not build the fmu_valgrind test binary" >&2; exit 1; }
  lib_dir=$(dirname "$harness")
elif [ $# -eq 2 ]; then
  lib_dir=$1
  harness=$2
else
  echo "usage: $0 [LIB_DIR HARNESS_EXE]" >&2
  exit 2
fi
[ -f "$lib_dir/libtethered_uav_fmu.so" ] || { echo "no libtethered_uav_fmu.so in $lib_dir" >&2; exit 1; }

md=modelDescription/modelDescription.xml
guid=$(grep -o 'guid="[^"]*"' "$md" | head -1 | cut -d'"' -f2)
vr_of() { grep -o "name=\"$1\" valueReference=\"[0-9]*\"" "$md" | grep -o '[0-9]*"$' | tr -d '"'; }

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cc=${CC:-cc}
for prog in simulate_default hardening; do
  "$cc" -std=c99 -g -O1 -Wall -Wextra -Werror -pedantic "tests/c/$prog.c" -Iinclude \
    -L"$lib_dir" -Wl,-rpath,"$lib_dir" -ltethered_uav_fmu -lm -o "$work/$prog"
done

memcheck() {
  local name=$1
  shift
  if LD_LIBRARY_PATH="$lib_dir" valgrind --quiet --error-exitcode=1 --leak-check=full \
    --show-leak-kinds=definite,indirect,possible --errors-for-leak-kinds=definite,indirect,possible \
    --keep-debuginfo=yes --suppressions=scripts/valgrind.supp --log-file="$work/$name.log" "$@" >"$work/$name.out" 2>&1; then
    echo "memcheck clean: $name"
  else
    echo "memcheck FAILED: $name" >&2
    cat "$work/$name.log" >&2
    tail -50 "$work/$name.out" >&2
    exit 1
  fi
}

memcheck simulate_default "$work/simulate_default" "$guid" "$(vr_of top_tension)" "$(vr_of uav_x)"
memcheck hardening "$work/hardening" "$guid"
memcheck "rust harness" "$harness" --exact memcheck_workload --test-threads=1

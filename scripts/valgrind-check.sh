#!/usr/bin/env bash
# Runs the C callers of tests/c/ (among them closed_loop.c, which couples both FMUs of the
# workspace through dlopen) and the Rust harness (the memcheck_workload test of
# tests/fmu_valgrind.rs, and memcheck_workload_fmi3 for the FMI 3.0 front of both FMUs) under
# valgrind memcheck; fails on any invalid access, use of uninitialised
# memory, or leak (definite, indirect or possible).
#
# Usage: scripts/valgrind-check.sh [LIB_DIR HARNESS_EXE]
#   LIB_DIR      directory holding libtethered_uav_fmu.so and libtether_controller.so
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
for lib in libtethered_uav_fmu.so libtether_controller.so; do
  [ -f "$lib_dir/$lib" ] || { echo "no $lib in $lib_dir" >&2; exit 1; }
done

md=modelDescription/modelDescription.xml
controller_md=crates/tether-controller/modelDescription/modelDescription.xml
guid_of() { grep -o 'guid="[^"]*"' "$1" | head -1 | cut -d'"' -f2; }
guid=$(guid_of "$md")
# The value references of the named variables of a model description, comma-separated.
vrs_in() {
  local file=$1 name out=()
  shift
  for name in "$@"; do
    out+=("$(grep -o "name=\"$name\" valueReference=\"[0-9]*\"" "$file" | grep -o '[0-9]*"$' | tr -d '"')")
  done
  (IFS=,; echo "${out[*]}")
}
vr_of() { vrs_in "$md" "$1"; }

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cc=${CC:-cc}
for prog in simulate_default hardening; do
  "$cc" -std=c99 -g -O1 -Wall -Wextra -Werror -pedantic "tests/c/$prog.c" -Iinclude \
    -L"$lib_dir" -Wl,-rpath,"$lib_dir" -ltethered_uav_fmu -lm -o "$work/$prog"
done
"$cc" -std=c99 -g -O1 -Wall -Wextra -Werror -pedantic tests/c/closed_loop.c -Iinclude -ldl \
  -o "$work/closed_loop"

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
memcheck "closed loop, both FMUs" "$work/closed_loop" "$lib_dir/libtethered_uav_fmu.so" "$guid" \
  "$lib_dir/libtether_controller.so" "$(guid_of "$controller_md")" 0.01 100 0.2 \
  "$(vrs_in "$md" rotor_speed_1 rotor_speed_2 rotor_speed_3 rotor_speed_4 uav_y top_tension gust_start)" \
  "$(vrs_in "$controller_md" uav_height top_tension height_setpoint rotor_speed_1 rotor_speed_2 rotor_speed_3 rotor_speed_4)"
memcheck "rust harness" "$harness" --exact memcheck_workload --test-threads=1
memcheck "rust harness, FMI 3.0" "$harness" --exact memcheck_workload_fmi3 --test-threads=1

#!/usr/bin/env bash
# Tests the other platforms' libraries of `scripts/build-fmu.sh --all-platforms` on this x86-64
# Linux machine (docs/platforms.md), taken out of the packed .fmu files:
#   - Windows x86-64: tests/cross/harness.c, built with mingw, run by wine: the base case (120 s,
#     lumped and Galerkin) through the FMI 2.0 and FMI 3.0 APIs and the hardening checks, and
#     tests/cross/closed_loop.c: TetheredUAV with TetherController in closed loop (60 s), both APIs;
#     tests/cross/step_fmu.c: FlightController on its own, a hover off its setpoint (10 s), both APIs;
#   - Linux aarch64: the same programs, built by zig, run by qemu-aarch64;
#   - both platforms' trajectories compared with the same programs on the x86-64 Linux library
#     (tests/cross/compare_trajectories.py: bit for bit, the model computes with the pure-Rust libm;
#     docs/platforms.md);
#   - macOS x86-64 and arm64 (NOT run, there is no Mac): tests/cross/check_macho.py checks
#     architecture, exports, dependencies and install name, and the C headers compile for macOS;
#   - every library of the three FMUs exports the x86-64 Linux library's FMI functions (the
#     standard's 34 + 75) and nothing else, and the archives pass fmpy's validate_fmu.
# Prints how long each part took (docs/platforms.md, "Costs").
# Installs its toolchain with scripts/setup-cross.sh. Exits non-zero if a check fails.
set -euo pipefail
cd "$(dirname "$0")/.."
target_dir="${CARGO_TARGET_DIR:-target}"

tools_bin=$(./scripts/setup-cross.sh | tail -n 1)
zig=("$tools_bin/python" -m ziglang)
t0=$SECONDS
./scripts/build-fmu.sh --all-platforms
echo "test-cross.sh: build-fmu.sh --all-platforms took $((SECONDS - t0)) s"
t_checks=$SECONDS

work="$target_dir/cross/test"
rm -rf "$work"
mkdir -p "$work"
failures=0
fail() {
  echo "FAILED: $*" >&2
  failures=$((failures + 1))
}

# rustc 1.85 (Debian 12's rustc-web before its security updates) must keep building the cross
# crates' dependency tree: no declared rust-version newer (tests/cross/msrv.py).
cargo metadata --format-version 1 --locked > "$work/metadata.json"
python3 tests/cross/msrv.py "$work/metadata.json" | sed "s/^/C185: /" ||
  fail "C185: a dependency needs a rustc newer than 1.85"

# The archives, unpacked, and their platform folders.
fmus=(TetheredUAV TetherController FlightController)
for fmu in "${fmus[@]}"; do
  for std in fmi2 fmi3; do
    archive="$target_dir/fmu/$fmu.fmu"
    want="linux64 win64 darwin64"
    if [ "$std" = fmi3 ]; then
      archive="$target_dir/fmu/fmi3/$fmu.fmu"
      want="aarch64-darwin aarch64-linux x86_64-darwin x86_64-linux x86_64-windows"
    fi
    python3 -m zipfile -e "$archive" "$work/$fmu-$std"
    have=$(find "$work/$fmu-$std/binaries" -mindepth 1 -maxdepth 1 -printf '%f\n' | sort | xargs)
    if [ "$have" = "$(echo "$want" | tr ' ' '\n' | sort | xargs)" ]; then
      echo "ok: C176: $archive carries binaries/{${have// /,}}"
    else
      fail "C176: $archive carries binaries/{$have}, expected {$want}"
    fi
  done
done
# The FMI 2.0 and 3.0 archives hold the same library (it exports both APIs).
for fmu in "${fmus[@]}"; do
  for pair in win64:x86_64-windows:dll linux64:x86_64-linux:so; do
    IFS=: read -r f2 f3 ext <<< "$pair"
    cmp -s "$work/$fmu-fmi2/binaries/$f2/$fmu.$ext" "$work/$fmu-fmi3/binaries/$f3/$fmu.$ext" ||
      fail "C176: the FMI 2.0 and FMI 3.0 $fmu.fmu hold different libraries in $f2 and $f3"
  done
done

# The C library's transcendental functions (C197; check_macho.py has the same list for Mach-O).
platform_libm='^_*(sin|cos|tan|asin|acos|atan|atan2|sinh|cosh|tanh|asinh|acosh|atanh|exp|exp2|expm1|exp10|log|log10|log2|log1p|pow|hypot|cbrt|sincos|sincos_stret|fma|erf|erfc|lgamma|tgamma)f?$'
# Exports: the x86-64 Linux library's FMI functions are the reference (C54 checks them against the
# standard's headers on Linux); here: 34 fmi2 and 75 fmi3 functions and nothing else.
for fmu in "${fmus[@]}"; do
  linux_so="$work/$fmu-fmi3/binaries/x86_64-linux/$fmu.so"
  nm -D --defined-only "$linux_so" | awk '$2 == "T" { print $3 }' | sort > "$work/$fmu.symbols"
  n2=$(grep -c '^fmi2[A-Z]' "$work/$fmu.symbols" || true)
  n3=$(grep -c '^fmi3[A-Z]' "$work/$fmu.symbols" || true)
  if [ "$n2" -eq 34 ] && [ "$n3" -eq 75 ] && [ "$(wc -l < "$work/$fmu.symbols")" -eq 109 ]; then
    echo "ok: C177: $linux_so exports the 34 FMI 2.0 and 75 FMI 3.0 functions and nothing else"
  else
    fail "C177: $linux_so exports $n2 fmi2, $n3 fmi3 and $(wc -l < "$work/$fmu.symbols") symbols in all"
  fi
  for so in "$work/$fmu-fmi3/binaries/aarch64-linux/$fmu.so"; do
    if [ "$(readelf -h "$so" | awk -F: '/Machine/ { gsub(/^ +/, "", $2); print $2 }')" != AArch64 ]; then
      fail "C178: $so is not an AArch64 ELF"
    fi
    if ! nm -D --defined-only "$so" | awk '$2 == "T" { print $3 }' | sort | cmp -s - "$work/$fmu.symbols"; then
      fail "C177: $so exports other functions than $linux_so"
    else
      echo "ok: C177: $so (AArch64) exports the same $(wc -l < "$work/$fmu.symbols") FMI functions"
    fi
  done
  dll="$work/$fmu-fmi2/binaries/win64/$fmu.dll"
  x86_64-w64-mingw32-objdump -p "$dll" > "$work/$fmu.dll.txt"
  sed -n '/\[Ordinal\/Name Pointer\] Table/,/^$/p' "$work/$fmu.dll.txt" \
    | awk '/\[/ && NR > 1 { print $NF }' | sort > "$work/$fmu.dll.symbols"
  if cmp -s "$work/$fmu.dll.symbols" "$work/$fmu.symbols"; then
    echo "ok: C177: $dll exports the $(wc -l < "$work/$fmu.symbols") FMI functions of $linux_so"
  else
    fail "C177: $dll exports other functions than $linux_so: $(diff "$work/$fmu.symbols" "$work/$fmu.dll.symbols" | head -5 | xargs)"
  fi
  # Only DLLs every Windows since 8 has (bcryptprimitives: Rust's std's random seed).
  imports=$(awk '/DLL Name:/ { print tolower($3) }' "$work/$fmu.dll.txt" | sort -u | xargs)
  extra=$(echo "$imports" | tr ' ' '\n' | grep -vE '^(kernel32|ntdll|msvcrt|bcryptprimitives|advapi32|userenv|ws2_32|api-ms-win-[a-z0-9-]+)\.dll$' || true)
  if [ -z "$extra" ]; then
    echo "ok: C178: $dll imports only system DLLs ($imports)"
  else
    fail "C178: $dll imports $extra"
  fi
  # C197: no transcendental function of the platform's C library is imported (the ELF's dynamic
  # symbols, the DLL's import table) or linked in (mingw-w64's own exp, log, ... in the DLL's
  # symbol table): the model's come from the pure-Rust libm (tether_model::numerics::math).
  for so in "$linux_so" "$work/$fmu-fmi3/binaries/aarch64-linux/$fmu.so"; do
    found=$(nm -D --undefined-only "$so" | awk '{ sub(/@.*/, "", $NF); print $NF }' |
      grep -E "$platform_libm" | xargs || true)
    if [ -z "$found" ]; then
      echo "ok: C197: $so imports no transcendental function of the C library"
    else
      fail "C197: $so imports $found from the C library"
    fi
  done
  found=$( { awk -F'[ \t]+' '/^\t[0-9a-f]+\t +[0-9]+ +[^ ]+$/ { print $NF }' "$work/$fmu.dll.txt"
    x86_64-w64-mingw32-nm "$dll" | awk '$2 ~ /^[TtWw]$/ { print $3 }'; } |
    grep -E "$platform_libm" | sort -u | xargs || true)
  if [ -z "$found" ]; then
    echo "ok: C197: $dll neither imports nor links in a transcendental function of the C library"
  else
    fail "C197: $dll imports or links in $found"
  fi
  for mac in "darwin64:$fmu-fmi2:x86_64,arm64" "x86_64-darwin:$fmu-fmi3:x86_64" \
    "aarch64-darwin:$fmu-fmi3:arm64"; do
    IFS=: read -r folder dir archs <<< "$mac"
    python3 tests/cross/check_macho.py "$work/$dir/binaries/$folder/$fmu.dylib" "$archs" \
      "@rpath/$fmu.dylib" "$work/$fmu.symbols" | sed "s/^\(ok\|FAILED\): /\1: C177-C178: /" ||
      fail "C177-C178: $work/$dir/binaries/$folder/$fmu.dylib"
  done
done

# The C headers of the three FMUs compile for both Macs, each on its own, and the harness (which
# includes TetheredUAV's two) and the closed loop compile too.
headers=(include/TetheredUAV.h include/TetheredUAV_fmi3.h
  crates/tether-controller/include/TetherController.h
  crates/tether-controller/include/TetherController_fmi3.h
  crates/flight-controller/include/FlightController.h
  crates/flight-controller/include/FlightController_fmi3.h)
for mac in aarch64-macos x86_64-macos; do
  ok=1
  for h in "${headers[@]}" tests/cross/harness.c tests/cross/closed_loop.c; do
    "${zig[@]}" cc -target "$mac" -std=c99 -Wall -Werror -Iinclude -x c -c \
      -o "$work/$(basename "$h").$mac.o" "$h" || { ok=0; fail "C179: $h does not compile for $mac"; }
  done
  if [ "$ok" -eq 1 ]; then
    echo "ok: C179: the six headers and both test programs compile for $mac (zig cc)"
  fi
done

# fmpy's validate_fmu on the merged archives (the model descriptions and the folder names).
python=$(./scripts/setup-venv.sh | tail -n 1)
for fmu in "${fmus[@]}"; do
  for archive in "$target_dir/fmu/$fmu.fmu" "$target_dir/fmu/fmi3/$fmu.fmu"; do
    if problems=$("$python" -c 'import sys; from fmpy.validation import validate_fmu
p = validate_fmu(sys.argv[1]); print("; ".join(p)); sys.exit(1 if p else 0)' "$archive"); then
      echo "ok: C184: fmpy validate_fmu $archive: no problem"
    else
      fail "C184: fmpy validate_fmu $archive: $problems"
    fi
  done
done

# The programs on three platforms, each on the libraries of its folders.
attr() { grep -o "$2=\"[^\"]*\"" "$work/$1/modelDescription.xml" | head -n 1 | cut -d'"' -f2; }
guid=$(attr TetheredUAV-fmi2 guid)
token=$(attr TetheredUAV-fmi3 instantiationToken)
c_guid=$(attr TetherController-fmi2 guid)
c_token=$(attr TetherController-fmi3 instantiationToken)
f_guid=$(attr FlightController-fmi2 guid)
f_token=$(attr FlightController-fmi3 instantiationToken)
uav_names=(rotor_speed_1 rotor_speed_2 rotor_speed_3 rotor_speed_4 uav_y top_tension gust_start)
controller_names=(uav_height top_tension height_setpoint rotor_speed_1 rotor_speed_2 rotor_speed_3
  rotor_speed_4)
u_vrs=$(python3 tests/cross/vrs.py "$work/TetheredUAV-fmi2/modelDescription.xml" "${uav_names[@]}")
c_vrs=$(python3 tests/cross/vrs.py "$work/TetherController-fmi2/modelDescription.xml" \
  "${controller_names[@]}")
# closed_loop.c passes the same value references to both APIs.
if [ "$u_vrs" != "$(python3 tests/cross/vrs.py "$work/TetheredUAV-fmi3/modelDescription.xml" \
  "${uav_names[@]}")" ] || [ "$c_vrs" != "$(python3 tests/cross/vrs.py \
  "$work/TetherController-fmi3/modelDescription.xml" "${controller_names[@]}")" ]; then
  fail "the FMI 2.0 and FMI 3.0 model descriptions give the connected variables other value references"
fi
# The closed loop of docs/closed-loop.md: h = 0.01 s, 60 s, the gust from 5 s.
loop_args=(0.01 6000 5 "$u_vrs" "$c_vrs")
# FlightController on its own (tests/cross/step_fmu.c): 10 s at h = 0.01 s of a hover measured off
# its setpoint (x 5 cm, z -2 cm, vy 1 cm/s, tilted 0.02 rad about x, rolling at 0.05 rad/s), the
# rotor speeds 1 and 2 and the collective thrust every second.
f_md="$work/FlightController-fmi2/modelDescription.xml"
f_sets=$(python3 tests/cross/vrs.py "$f_md" uav_x uav_z uav_vy uav_qw uav_qx uav_roll_rate |
  python3 -c 'import sys; vrs = sys.stdin.read().strip().split(",")
print(",".join(f"{v}={x}" for v, x in zip(vrs, ["0.05", "-0.02", "0.01", "0.99995", "0.01", "0.05"])))')
f_outs=$(python3 tests/cross/vrs.py "$f_md" rotor_speed_1 rotor_speed_2 collective_thrust)
[ "$f_outs" = "$(python3 tests/cross/vrs.py "$work/FlightController-fmi3/modelDescription.xml" \
  rotor_speed_1 rotor_speed_2 collective_thrust)" ] ||
  fail "FlightController's FMI 2.0 and FMI 3.0 value references differ"
cflags=(-std=c99 -O1 -Wall -Wextra -Werror -Iinclude)
# The boundary probe's GUID and token (crates/boundary-probe: panics on request, never packed).
cargo build --release -p boundary-probe --lib --bin probe_tokens
mapfile -t probe_tokens < <("$target_dir/release/probe_tokens")
# run_programs PLATFORM RUNNER DIR UAV_LIB CONTROLLER_LIB FLIGHT_LIB PROBE_LIB: the three programs
# (DIR/harness, DIR/closed_loop, DIR/step_fmu, with .exe on Windows), their output (api, case, t
# and three values a line; the checks) in $work/PLATFORM.txt.
run_programs() {
  local platform=$1 runner=$2 dir=$3 uav=$4 ctrl=$5 flight=$6 probe=$7 t0=$SECONDS exe=""
  [ "$platform" = x86_64-windows ] && exe=.exe
  local harness=$dir/harness$exe loop=$dir/closed_loop$exe step=$dir/step_fmu$exe
  # shellcheck disable=SC2086 # the runner is a command line (empty natively)
  $runner "$harness" "$uav" "$guid" "$token" "$probe" "${probe_tokens[@]}" | tr -d '\r' \
    > "$work/$platform.txt" ||
    fail "the harness on $platform (see $work/$platform.txt)"
  # shellcheck disable=SC2086
  $runner "$loop" "$uav" "$guid" "$token" "$ctrl" "$c_guid" "$c_token" "${loop_args[@]}" |
    tr -d '\r' >> "$work/$platform.txt" || fail "the closed loop on $platform"
  # shellcheck disable=SC2086
  $runner "$step" "$flight" "$f_guid" "$f_token" flight 0.01 1000 "$f_sets" "$f_outs" |
    tr -d '\r' >> "$work/$platform.txt" || fail "FlightController on $platform"
  echo "test-cross.sh: the programs on $platform took $((SECONDS - t0)) s"
}

programs=(harness closed_loop step_fmu)
mkdir -p "$work/linux" "$work/win" "$work/aarch64"
for p in "${programs[@]}"; do
  gcc "${cflags[@]}" -o "$work/linux/$p" "tests/cross/$p.c" -ldl
done
run_programs x86_64-linux "" "$work/linux" \
  "$work/TetheredUAV-fmi3/binaries/x86_64-linux/TetheredUAV.so" \
  "$work/TetherController-fmi3/binaries/x86_64-linux/TetherController.so" \
  "$work/FlightController-fmi3/binaries/x86_64-linux/FlightController.so" \
  "$target_dir/release/libboundary_probe.so"

# Windows: the programs and the DLLs in one folder (LoadLibrary looks there first), run from it.
for p in "${programs[@]}"; do
  x86_64-w64-mingw32-gcc "${cflags[@]}" -o "$work/win/$p.exe" "tests/cross/$p.c"
done
x86_64-w64-mingw32-gcc -O2 -Wall -Werror -shared -o "$work/win/bcryptprimitives.dll" \
  tests/cross/processprng.c -ladvapi32
cp "$work/TetheredUAV-fmi2/binaries/win64/TetheredUAV.dll" \
  "$work/TetherController-fmi2/binaries/win64/TetherController.dll" \
  "$work/FlightController-fmi2/binaries/win64/FlightController.dll" "$work/win/"
cp "$target_dir/cross/x86_64-pc-windows-gnu/release/boundary_probe.dll" "$work/win/BoundaryProbe.dll"
# A prefix per machine, kept between runs (creating one costs half a minute).
wine_prefix="${TUAV_TOOL_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/tethered-uav-fmu}/wine-prefix"
wine_run() {
  (cd "$work/win" && WINEPREFIX="$wine_prefix" WINEDEBUG=-all \
    WINEDLLOVERRIDES="bcryptprimitives=n;mscoree,mshtml=" /usr/lib/wine/wine64 "$(basename "$1")" \
    "${@:2}")
}
run_programs x86_64-windows wine_run . TetheredUAV.dll TetherController.dll FlightController.dll \
  BoundaryProbe.dll

for p in "${programs[@]}"; do
  "${zig[@]}" cc -target aarch64-linux-gnu.2.17 "${cflags[@]}" -o "$work/aarch64/$p" \
    "tests/cross/$p.c" -ldl
done
run_programs aarch64-linux "qemu-aarch64 -L /usr/aarch64-linux-gnu" "$work/aarch64" \
  "$work/TetheredUAV-fmi3/binaries/aarch64-linux/TetheredUAV.so" \
  "$work/TetherController-fmi3/binaries/aarch64-linux/TetherController.so" \
  "$work/FlightController-fmi3/binaries/aarch64-linux/FlightController.so" \
  "$target_dir/cross/aarch64-unknown-linux-gnu/release/libboundary_probe.so"

for pair in x86_64-windows:C180 aarch64-linux:C181; do
  IFS=: read -r platform id <<< "$pair"
  grep -E '^(ok|FAILED):' "$work/$platform.txt" | sed "s/^/$platform: /" || true
  python3 tests/cross/compare_trajectories.py "$work/x86_64-linux.txt" "$work/$platform.txt" \
    "$id: $platform" || fail "$id: the $platform trajectories differ from x86-64 Linux's"
done

echo "test-cross.sh: the checks and runs took $((SECONDS - t_checks)) s"
if [ "$failures" -ne 0 ]; then
  echo "test-cross.sh: $failures check(s) failed" >&2
  exit 1
fi
echo "test-cross.sh: every check passed (macOS checked, not run: there is no Mac)"

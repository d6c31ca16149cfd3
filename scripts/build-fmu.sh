#!/usr/bin/env bash
# Builds the release shared libraries and packages the workspace's three FMUs:
#   target/fmu/TetheredUAV.fmu       (the tethered UAV)
#   target/fmu/TetherController.fmu  (the height/tension controller)
#   target/fmu/FlightController.fmu  (the cascaded position controller of the rigid-body UAV)
#   target/fmu/fmi3/TetheredUAV.fmu, target/fmu/fmi3/TetherController.fmu,
#   target/fmu/fmi3/FlightController.fmu  (the same libraries, which export both APIs, as FMI 3.0
#                                    Co-Simulation FMUs)
# each with modelDescription.xml, binaries/<platform>/<id>.<so|dll|dylib> and
# documentation/index.html. Then, on x86-64 Linux (where the Rust master loads the FMUs, to compute the
# setpoints), the coupled system as SSP 1.0 (docs/ssp.md):
#   target/ssp/TetheredUAVHeightHold.ssp  (TetheredUAV + TetherController, the closed-loop height hold)
#   target/ssp/TetheredUAVSystem.ssp      (the rigid-body TetheredUAV + FlightController, position hold)
#
# On x86-64 Linux the libraries are portable: linked by zig (cargo-zigbuild, both from PyPI, set up
# in ./.venv by scripts/setup-venv.sh) against the glibc 2.17 baseline of manylinux2014, so they
# load on every Linux since 2014 (README, "Platforms"). On Windows and macOS (and with --native)
# cargo builds for the machine itself. The packagers and the native libraries are built as well:
# the packagers run here, and the tests compare the native build with the portable one.
#
# Options:
#   --native                    link with the system's linker (needs the build machine's glibc)
#   --all-platforms             also cross-build Windows x86-64, macOS x86-64 and arm64 and Linux
#                               arm64 (x86-64 Linux only; the toolchain from scripts/setup-cross.sh,
#                               docs/platforms.md) and pack them all: FMI 2.0 linux64, win64 and
#                               darwin64 (a universal x86-64 + arm64 dylib), FMI 3.0 x86_64-linux,
#                               aarch64-linux, x86_64-windows, x86_64-darwin and aarch64-darwin
#   --add-binary PLATFORM=PATH  also put a library built elsewhere into binaries/PLATFORM of
#                               TetheredUAV.fmu (PLATFORM: linux64, linux32, win64, win32, darwin64)
#   --add-controller-binary PLATFORM=PATH  the same for TetherController.fmu
#   --add-flight-controller-binary PLATFORM=PATH  the same for FlightController.fmu
# Respects CARGO_TARGET_DIR. (Empty arrays are expanded the way bash 3.2, macOS's, accepts.)
set -euo pipefail
cd "$(dirname "$0")/.."
target_dir="${CARGO_TARGET_DIR:-target}"

native=0
all_platforms=0
uav_extra=()
controller_extra=()
flight_extra=()
while [ $# -gt 0 ]; do
  case "$1" in
    --native) native=1 ;;
    --all-platforms) all_platforms=1 ;;
    --add-binary) uav_extra+=(--add-binary "${2:?--add-binary needs PLATFORM=PATH}"); shift ;;
    --add-controller-binary)
      controller_extra+=(--add-binary "${2:?--add-controller-binary needs PLATFORM=PATH}"); shift ;;
    --add-flight-controller-binary)
      flight_extra+=(--add-binary "${2:?--add-flight-controller-binary needs PLATFORM=PATH}"); shift ;;
    *) echo "build-fmu.sh: unknown argument $1 (see the comment at the top of the script)" >&2; exit 2 ;;
  esac
  shift
done

case "$(uname -s)" in
  Linux) prefix=lib ext=so ;;
  Darwin) prefix=lib ext=dylib ;;
  MINGW* | MSYS* | CYGWIN* | Windows_NT) prefix="" ext=dll ;;
  *) echo "build-fmu.sh: no FMI 2.0 platform for $(uname -s)" >&2; exit 1 ;;
esac

# The packagers, the SSP writer and the native libraries (what `cargo test` loads, too), in one
# build so that the dependencies they share are compiled once.
cargo build --release -p tethered-uav-fmu -p tether-controller -p flight-controller -p cosim --lib \
  --bin package_fmu --bin package_controller_fmu --bin package_flight_controller_fmu --bin write_ssp
libs="$target_dir/release"

if [ "$native" -eq 0 ] && [ "$(uname -s)" = Linux ] && [ "$(uname -m)" = x86_64 ]; then
  # glibc 2.17 is manylinux2014's baseline; the suffix makes zig link against its symbol versions.
  portable_target=x86_64-unknown-linux-gnu.2.17
  python=$(./scripts/setup-venv.sh | tail -n 1)
  venv_bin=$(dirname "$python")
  # cargo-zigbuild finds zig as `python3 -m ziglang` of the venv first on PATH.
  PATH="$venv_bin:$PATH" cargo zigbuild --release --target "$portable_target" \
    -p tethered-uav-fmu -p tether-controller -p flight-controller --lib
  libs="$target_dir/x86_64-unknown-linux-gnu/release"
fi

# FMI 3.0 only: the ARM folders, and macOS split by architecture (FMI 2.0 has one darwin64).
uav_extra3=()
controller_extra3=()
flight_extra3=()
if [ "$all_platforms" -eq 1 ]; then
  if [ "$native" -eq 1 ] || [ "$(uname -s)-$(uname -m)" != Linux-x86_64 ]; then
    echo "build-fmu.sh: --all-platforms cross-builds from x86-64 Linux with zig (not --native)" >&2
    exit 2
  fi
  tools_bin=$(./scripts/setup-cross.sh | tail -n 1)
  # A second toolchain: Debian's rustc-web, whose std cargo compiles for each target (-Zbuild-std,
  # unlocked by RUSTC_BOOTSTRAP), in a target dir of its own so it never invalidates target/release.
  # That dir is kept per machine, not per clone (like fmi-sim, scripts/setup-fmi-sim.sh): the four
  # standard libraries and the dependencies are most of the cost, and a fresh clone reuses them
  # (only the workspace's own crates, whose paths differ, are compiled again).
  # No stripping: it would need rust-objcopy, which rustc-web lacks (and debug is off anyway).
  # macOS: linked by LLVM's ld64.lld (scripts/macos-ld64.py, installed by setup-cross.sh into the
  # cache): zig's Mach-O linker ignores the export list rustc hands it and exports linker and std
  # symbols beyond the FMI functions. The Rust symbols are hidden in the objects as well
  # (-Zdefault-visibility=hidden, std included). The install name comes from the build scripts
  # (fmi_shell::header::build_script).
  cache="${TUAV_TOOL_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/tethered-uav-fmu}"
  cross_cache="${TUAV_CROSS_TARGET_DIR:-$cache/cross-target}"
  cross_dir="$target_dir/cross"
  mkdir -p "$cross_cache" "$cross_dir"
  cross_cargo() {
    PATH="$tools_bin:$PATH" RUSTC=/usr/bin/rustc RUSTC_BOOTSTRAP=1 CARGO_TARGET_DIR="$cross_cache" \
      CARGO_PROFILE_RELEASE_STRIP=none \
      CARGO_TARGET_X86_64_PC_WINDOWS_GNU_LINKER=x86_64-w64-mingw32-gcc \
      CARGO_TARGET_X86_64_APPLE_DARWIN_RUSTFLAGS=-Zdefault-visibility=hidden \
      CARGO_TARGET_AARCH64_APPLE_DARWIN_RUSTFLAGS=-Zdefault-visibility=hidden \
      CARGO_TARGET_X86_64_APPLE_DARWIN_LINKER="$cache/macos-ld/ld64.lld" \
      CARGO_TARGET_AARCH64_APPLE_DARWIN_LINKER="$cache/macos-ld/ld64.lld" "$@"
  }
  # The boundary probe (crates/boundary-probe) is for scripts/test-cross.sh only, never packed.
  crates=(-p tethered-uav-fmu -p tether-controller -p flight-controller -p boundary-probe --lib)
  std=(-Zbuild-std=std,panic_abort)
  # One target at a time, all three FMU crates in one invocation (std built once per target).
  # copy_out TRIPLE FILE...: this clone's copies of the cached libraries, in target/cross/TRIPLE.
  copy_out() {
    local triple=$1
    shift
    mkdir -p "$cross_dir/$triple/release"
    for f in "$@"; do
      cp "$cross_cache/$triple/release/$f" "$cross_dir/$triple/release/$f"
    done
  }
  # timed LABEL COMMAND...: runs it and says how long it took (docs/platforms.md, "Costs").
  timed() {
    local label=$1 t0=$SECONDS
    shift
    "$@"
    echo "build-fmu.sh: $label built in $((SECONDS - t0)) s" >&2
  }
  timed x86_64-pc-windows-gnu cross_cargo cargo build --release "${std[@]}" \
    --target x86_64-pc-windows-gnu "${crates[@]}"
  copy_out x86_64-pc-windows-gnu tethered_uav_fmu.dll tether_controller.dll flight_controller.dll \
    boundary_probe.dll
  timed aarch64-unknown-linux-gnu cross_cargo cargo zigbuild --release "${std[@]}" \
    --target aarch64-unknown-linux-gnu.2.17 "${crates[@]}"
  copy_out aarch64-unknown-linux-gnu libtethered_uav_fmu.so libtether_controller.so \
    libflight_controller.so libboundary_probe.so
  for mac in x86_64-apple-darwin aarch64-apple-darwin; do
    timed "$mac" cross_cargo cargo build --release "${std[@]}" --target "$mac" "${crates[@]}"
    copy_out "$mac" libtethered_uav_fmu.dylib libtether_controller.dylib libflight_controller.dylib \
      libboundary_probe.dylib
  done
  # FMI 2.0 has one folder for both Macs: a universal dylib (fat header, FAT_MAGIC, big-endian;
  # slices aligned to 2^14, arm64's page), as lipo -create writes it.
  lipo_create() {
    python3 - "$@" <<'PY'
import struct, sys
out, *slices = sys.argv[1:]
blobs = [open(p, "rb").read() for p in slices]
align = 14
offset, header, body = 4096, [], b""
for b in blobs:
    cputype, cpusubtype = struct.unpack_from("<iI", b, 4)
    offset = -(-offset // (1 << align)) * (1 << align)
    header.append(struct.pack(">iIIII", cputype, cpusubtype & 0x00FFFFFF, offset, len(b), align))
    body += b"\0" * (offset - 4096 - len(body)) + b
    offset += len(b)
fat = struct.pack(">II", 0xCAFEBABE, len(blobs)) + b"".join(header)
open(out, "wb").write(fat + b"\0" * (4096 - len(fat)) + body)
PY
  }
  for lib in tethered_uav_fmu tether_controller flight_controller; do
    lipo_create "$cross_dir/lib$lib.universal.dylib" \
      "$cross_dir/x86_64-apple-darwin/release/lib$lib.dylib" \
      "$cross_dir/aarch64-apple-darwin/release/lib$lib.dylib"
  done
  uav_extra+=(--add-binary "win64=$cross_dir/x86_64-pc-windows-gnu/release/tethered_uav_fmu.dll")
  controller_extra+=(--add-binary
    "win64=$cross_dir/x86_64-pc-windows-gnu/release/tether_controller.dll")
  flight_extra+=(--add-binary
    "win64=$cross_dir/x86_64-pc-windows-gnu/release/flight_controller.dll")
  uav_extra3=(--add-binary "aarch64-linux=$cross_dir/aarch64-unknown-linux-gnu/release/libtethered_uav_fmu.so"
    --add-binary "darwin64=$cross_dir/x86_64-apple-darwin/release/libtethered_uav_fmu.dylib"
    --add-binary "aarch64-darwin=$cross_dir/aarch64-apple-darwin/release/libtethered_uav_fmu.dylib")
  controller_extra3=(--add-binary "aarch64-linux=$cross_dir/aarch64-unknown-linux-gnu/release/libtether_controller.so"
    --add-binary "darwin64=$cross_dir/x86_64-apple-darwin/release/libtether_controller.dylib"
    --add-binary "aarch64-darwin=$cross_dir/aarch64-apple-darwin/release/libtether_controller.dylib")
  flight_extra3=(--add-binary "aarch64-linux=$cross_dir/aarch64-unknown-linux-gnu/release/libflight_controller.so"
    --add-binary "darwin64=$cross_dir/x86_64-apple-darwin/release/libflight_controller.dylib"
    --add-binary "aarch64-darwin=$cross_dir/aarch64-apple-darwin/release/libflight_controller.dylib")
  uav_fmi2_mac=(--add-binary "darwin64=$cross_dir/libtethered_uav_fmu.universal.dylib")
  controller_fmi2_mac=(--add-binary "darwin64=$cross_dir/libtether_controller.universal.dylib")
  flight_fmi2_mac=(--add-binary "darwin64=$cross_dir/libflight_controller.universal.dylib")
fi

"$target_dir/release/package_fmu" "$libs/${prefix}tethered_uav_fmu.$ext" \
  "$target_dir/fmu/TetheredUAV.fmu" ${uav_extra[@]+"${uav_extra[@]}"} \
  ${uav_fmi2_mac[@]+"${uav_fmi2_mac[@]}"}
"$target_dir/release/package_controller_fmu" "$libs/${prefix}tether_controller.$ext" \
  "$target_dir/fmu/TetherController.fmu" ${controller_extra[@]+"${controller_extra[@]}"} \
  ${controller_fmi2_mac[@]+"${controller_fmi2_mac[@]}"}
"$target_dir/release/package_flight_controller_fmu" "$libs/${prefix}flight_controller.$ext" \
  "$target_dir/fmu/FlightController.fmu" ${flight_extra[@]+"${flight_extra[@]}"} \
  ${flight_fmi2_mac[@]+"${flight_fmi2_mac[@]}"}
"$target_dir/release/package_fmu" --fmi3 "$libs/${prefix}tethered_uav_fmu.$ext" \
  "$target_dir/fmu/fmi3/TetheredUAV.fmu" ${uav_extra[@]+"${uav_extra[@]}"} \
  ${uav_extra3[@]+"${uav_extra3[@]}"}
"$target_dir/release/package_controller_fmu" --fmi3 "$libs/${prefix}tether_controller.$ext" \
  "$target_dir/fmu/fmi3/TetherController.fmu" ${controller_extra[@]+"${controller_extra[@]}"} \
  ${controller_extra3[@]+"${controller_extra3[@]}"}
"$target_dir/release/package_flight_controller_fmu" --fmi3 "$libs/${prefix}flight_controller.$ext" \
  "$target_dir/fmu/fmi3/FlightController.fmu" ${flight_extra[@]+"${flight_extra[@]}"} \
  ${flight_extra3[@]+"${flight_extra3[@]}"}
if [ "$(uname -s)-$(uname -m)" = Linux-x86_64 ]; then
  "$target_dir/release/write_ssp" --uav "$target_dir/fmu/TetheredUAV.fmu" \
    --controller "$target_dir/fmu/TetherController.fmu" \
    --out "$target_dir/ssp/TetheredUAVHeightHold.ssp" \
    --flight-controller "$target_dir/fmu/FlightController.fmu" \
    --system-out "$target_dir/ssp/TetheredUAVSystem.ssp"
else
  echo "build-fmu.sh: no .ssp on $(uname -s)-$(uname -m) (write_ssp initializes the Linux x86-64 FMUs)" >&2
fi
echo "wrote $target_dir/fmu/TetheredUAV.fmu, $target_dir/fmu/TetherController.fmu and $target_dir/fmu/FlightController.fmu, and their FMI 3.0 versions in $target_dir/fmu/fmi3/ (libraries from $libs)"

#!/usr/bin/env bash
# Builds the release shared libraries and packages the workspace's two FMUs:
#   target/fmu/TetheredUAV.fmu       (the tethered UAV)
#   target/fmu/TetherController.fmu  (the height/tension controller)
#   target/fmu/fmi3/TetheredUAV.fmu, target/fmu/fmi3/TetherController.fmu  (the same libraries,
#                                    which export both APIs, as FMI 3.0 Co-Simulation FMUs)
# each with modelDescription.xml, binaries/<platform>/<id>.<so|dll|dylib> and
# documentation/index.html.
#
# On x86-64 Linux the libraries are portable: linked by zig (cargo-zigbuild, both from PyPI, set up
# in ./.venv by scripts/setup-venv.sh) against the glibc 2.17 baseline of manylinux2014, so they
# load on every Linux since 2014 (README, "Platforms"). On Windows and macOS (and with --native)
# cargo builds for the machine itself. The packagers and the native libraries are built as well:
# the packagers run here, and the tests compare the native build with the portable one.
#
# Options:
#   --native                    link with the system's linker (needs the build machine's glibc)
#   --add-binary PLATFORM=PATH  also put a library built elsewhere into binaries/PLATFORM of
#                               TetheredUAV.fmu (PLATFORM: linux64, linux32, win64, win32, darwin64)
#   --add-controller-binary PLATFORM=PATH  the same for TetherController.fmu
# Respects CARGO_TARGET_DIR. (Empty arrays are expanded the way bash 3.2, macOS's, accepts.)
set -euo pipefail
cd "$(dirname "$0")/.."
target_dir="${CARGO_TARGET_DIR:-target}"

native=0
uav_extra=()
controller_extra=()
while [ $# -gt 0 ]; do
  case "$1" in
    --native) native=1 ;;
    --add-binary) uav_extra+=(--add-binary "${2:?--add-binary needs PLATFORM=PATH}"); shift ;;
    --add-controller-binary)
      controller_extra+=(--add-binary "${2:?--add-controller-binary needs PLATFORM=PATH}"); shift ;;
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

# The packagers and the native libraries (what `cargo test` loads, too).
cargo build --release -p tethered-uav-fmu --lib --bin package_fmu
cargo build --release -p tether-controller --lib --bin package_controller_fmu
libs="$target_dir/release"

if [ "$native" -eq 0 ] && [ "$(uname -s)" = Linux ] && [ "$(uname -m)" = x86_64 ]; then
  # glibc 2.17 is manylinux2014's baseline; the suffix makes zig link against its symbol versions.
  portable_target=x86_64-unknown-linux-gnu.2.17
  python=$(./scripts/setup-venv.sh | tail -n 1)
  venv_bin=$(dirname "$python")
  # cargo-zigbuild finds zig as `python3 -m ziglang` of the venv first on PATH.
  PATH="$venv_bin:$PATH" cargo zigbuild --release --target "$portable_target" \
    -p tethered-uav-fmu -p tether-controller --lib
  libs="$target_dir/x86_64-unknown-linux-gnu/release"
fi

"$target_dir/release/package_fmu" "$libs/${prefix}tethered_uav_fmu.$ext" \
  "$target_dir/fmu/TetheredUAV.fmu" ${uav_extra[@]+"${uav_extra[@]}"}
"$target_dir/release/package_controller_fmu" "$libs/${prefix}tether_controller.$ext" \
  "$target_dir/fmu/TetherController.fmu" ${controller_extra[@]+"${controller_extra[@]}"}
"$target_dir/release/package_fmu" --fmi3 "$libs/${prefix}tethered_uav_fmu.$ext" \
  "$target_dir/fmu/fmi3/TetheredUAV.fmu" ${uav_extra[@]+"${uav_extra[@]}"}
"$target_dir/release/package_controller_fmu" --fmi3 "$libs/${prefix}tether_controller.$ext" \
  "$target_dir/fmu/fmi3/TetherController.fmu" ${controller_extra[@]+"${controller_extra[@]}"}
echo "wrote $target_dir/fmu/TetheredUAV.fmu and $target_dir/fmu/TetherController.fmu, and their FMI 3.0 versions in $target_dir/fmu/fmi3/ (libraries from $libs)"

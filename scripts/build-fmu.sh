#!/usr/bin/env bash
# Builds the release shared libraries and packages the workspace's two FMUs:
#   target/fmu/TetheredUAV.fmu       (the tethered UAV)
#   target/fmu/TetherController.fmu  (the height/tension controller)
# each with modelDescription.xml, binaries/linux64/<id>.so and documentation/index.html.
# No arguments. Respects CARGO_TARGET_DIR.
set -euo pipefail
cd "$(dirname "$0")/.."
target_dir="${CARGO_TARGET_DIR:-target}"
cargo build --release -p tethered-uav-fmu --lib --bin package_fmu
cargo build --release -p tether-controller --lib --bin package_controller_fmu
"$target_dir/release/package_fmu" "$target_dir/release/libtethered_uav_fmu.so" "$target_dir/fmu/TetheredUAV.fmu"
"$target_dir/release/package_controller_fmu" "$target_dir/release/libtether_controller.so" "$target_dir/fmu/TetherController.fmu"
echo "wrote $target_dir/fmu/TetheredUAV.fmu and $target_dir/fmu/TetherController.fmu"

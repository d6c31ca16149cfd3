#!/usr/bin/env bash
# Builds the release shared library and packages it as target/fmu/TetheredUAV.fmu
# (modelDescription.xml, binaries/linux64/TetheredUAV.so, documentation/index.html).
# No arguments. Respects CARGO_TARGET_DIR.
set -euo pipefail
cd "$(dirname "$0")/.."
target_dir="${CARGO_TARGET_DIR:-target}"
cargo build --release --lib --bin package_fmu
"$target_dir/release/package_fmu" "$target_dir/release/libtethered_uav_fmu.so" "$target_dir/fmu/TetheredUAV.fmu"
echo "wrote $target_dir/fmu/TetheredUAV.fmu"

#!/usr/bin/env bash
# The closed loop under four masters: builds both FMUs and the Rust master, sets up the venv, then
# runs TetheredUAV.fmu + TetherController.fmu through the paper's gust (gust at 5 s, 60 s, step 0.01 s)
#   1. with the Rust master (examples/closed_loop/), closed and open loop,
#   2. with the Ecos engine (ecospy, examples/closed_loop_ecospy.py),
#   3. with DNV's libcosim (libcosimpy, examples/closed_loop_libcosim.py),
#   4. with fmpy and the control law as a Python function (examples/closed_loop_fmpy.py),
# compares them (uav_y within 1e-6 relative, else exit 1) and plots open vs closed loop.
# Writes out/closed_loop_{rust,ecospy,libcosim,fmpy}.csv, out/open_loop_{rust,fmpy}.csv,
# out/closed_loop.png.
set -euo pipefail
cd "$(dirname "$0")/.."
target_dir="${CARGO_TARGET_DIR:-target}"

echo "==> building both FMUs (scripts/build-fmu.sh) and the Rust master"
./scripts/build-fmu.sh
cargo build --release --example closed_loop
echo "==> setting up the Python venv (scripts/setup-venv.sh)"
python=$(./scripts/setup-venv.sh | tail -n 1)
mkdir -p out
uav="$target_dir/fmu/TetheredUAV.fmu"
controller="$target_dir/fmu/TetherController.fmu"

echo "==> Rust master"
"$target_dir/release/examples/closed_loop" --uav "$uav" --controller "$controller" --out out/closed_loop_rust.csv
"$target_dir/release/examples/closed_loop" --uav "$uav" --controller "$controller" --open-loop --out out/open_loop_rust.csv
echo "==> Ecos (ecospy)"
LD_LIBRARY_PATH="$PWD/.venv/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}" \
  "$python" examples/closed_loop_ecospy.py --uav "$uav" --controller "$controller" --out out/closed_loop_ecospy.csv
echo "==> libcosim (libcosimpy)"
"$python" examples/closed_loop_libcosim.py --uav "$uav" --controller "$controller" --out out/closed_loop_libcosim.csv
echo "==> fmpy with the law in Python"
"$python" examples/closed_loop_fmpy.py --uav "$uav" --controller "$controller" --out out/closed_loop_fmpy.csv
"$python" examples/closed_loop_fmpy.py --uav "$uav" --controller "$controller" --open-loop --out out/open_loop_fmpy.csv
echo "==> comparing the masters"
"$python" examples/compare_closed_loop.py --also open-loop=out/open_loop_fmpy.csv \
  rust=out/closed_loop_rust.csv ecospy=out/closed_loop_ecospy.csv libcosim=out/closed_loop_libcosim.csv \
  fmpy=out/closed_loop_fmpy.csv
echo "==> plotting"
"$python" examples/plot_closed_loop.py --uav "$uav" --controller "$controller" \
  --closed-csv out/closed_loop_ecospy.csv --out out/closed_loop.png
echo "wrote out/closed_loop.png"

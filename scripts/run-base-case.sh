#!/usr/bin/env bash
# The main job: builds the FMU, sets up the Python venv, and simulates the paper's base case
# (Table 1, the paper's gust, the DefaultExperiment 0-120 s) through the FMU with fmpy.
# Writes out/base_case.csv and out/base_case.png and prints the static state and the extremes.
# Extra arguments go to examples/simulate_base_case.py, e.g. --set tether_model=2 --stop 60.
set -euo pipefail
cd "$(dirname "$0")/.."

echo "==> building the FMU (scripts/build-fmu.sh)"
./scripts/build-fmu.sh
echo "==> setting up the Python venv (scripts/setup-venv.sh)"
python=$(./scripts/setup-venv.sh | tail -n 1)
echo "==> simulating the base case with fmpy"
"$python" examples/simulate_base_case.py --fmu target/fmu/TetheredUAV.fmu --out out "$@"

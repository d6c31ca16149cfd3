#!/usr/bin/env bash
# Cross-validation against MoorDyn: installs the `moordyn` PyPI package into ./.venv (via
# scripts/setup-venv.sh), builds the Rust example and bench, runs both models on the issue's cases
# (Table 1 at 555 rad/s and as printed at 482 rad/s, the paper's gust, 120 s; N = 20 and 50; N = 20
# at dt/2) and writes the tables into docs/validation.md. Extra arguments go to compare.py; the
# sheared comparison (its own section, no bench) is
#   .venv/bin/python validation/moordyn/compare.py --cases suspended,paper-base --segments 20 \
#       --set wind_shear_exponent=0.14 --write-doc --section moordyn-shear
# Then the rigid body on the 3-D tether against MoorDyn in 3-D (compare3d.py: the wind from 0°, the
# gust along it and from 90°, N = 20 and 50, its own section of docs/validation.md, with the 3-D
# kernel's RK4 step beside MoorDyn's from `cargo bench -p tether-model --bench lumped -- spatial`).
set -euo pipefail
cd "$(dirname "$0")/../.."
python=$(./scripts/setup-venv.sh | tail -n 1)
cargo build --release --quiet -p tether-model --example lumped_case --example spatial_case
"$python" validation/moordyn/compare.py --halve-dt --bench --write-doc "$@"
exec "$python" validation/moordyn/compare3d.py --bench --write-doc

#!/usr/bin/env bash
# Runs every test of the project (extended as the FMU and its Python tests land).
set -euo pipefail
cd "$(dirname "$0")/.."
cargo fmt --all -- --check
cargo clippy --all-targets -- -D warnings
cargo test --all-targets

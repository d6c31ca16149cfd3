#!/usr/bin/env bash
# Explores the FMU fuzzers with fresh random seeds (CI checks the committed seed only, see
# crates/fmi-conformance/src/fuzz/mod.rs): runs the whole-FMU fuzz tests of the three FMUs N times
# (default 5), each with FUZZ_SEED=random, and stops at the first failure, which names the seed
# that reproduces it (FUZZ_SEED=<seed> cargo test ...). Keep what it finds as a regression
# (fmi_conformance::fuzz::replay_call_sequence) once fixed.
set -euo pipefail
cd "$(dirname "$0")/.."
rounds="${1:-5}"
for i in $(seq 1 "$rounds"); do
    echo "== round $i of $rounds"
    for crate in tethered-uav-fmu tether-controller flight-controller; do
        log="$(mktemp)"
        if ! FUZZ_SEED=random cargo test --profile ci -p "$crate" --test fmu -- \
            random_call_sequences forged_states >"$log" 2>&1; then
            grep -E "FUZZ_SEED|panicked|GetReal|-> " "$log" | head -60
            echo "round $i: $crate failed (the seed that reproduces it is printed above; log $log)"
            exit 1
        fi
        grep -E "^test result" "$log" | sed "s/^/$crate: /"
        rm -f "$log"
    done
done
echo "all $rounds rounds passed"

#!/usr/bin/env bash
# Runs every test of the project; `.ci/run` runs exactly this.
#
#   scripts/test.sh          everything: fmt, clippy, every cargo test and doctest, the FMU build,
#                            the other platforms (scripts/test-cross.sh) and pytest
#   scripts/test.sh --quick  fmt, clippy and the unit tests of the physics (tether-model) and the
#                            FMI shell (fmi-shell): under a minute with a warm target/
#
# Needs only Rust (cargo with rustfmt and clippy), gcc and Python 3.11: the Python packages are
# installed into the ignored ./.venv by scripts/setup-venv.sh, the cross toolchain (Debian packages,
# zig) by scripts/setup-cross.sh (root or sudo the first time on a machine). Every step runs even when an earlier
# one failed (except those that need a failed step's product), a summary table closes the run, and
# the exit status is non-zero if any step failed or was skipped.
set -uo pipefail
cd "$(dirname "$0")/.."

quick=0
case "${1:-}" in
  "") ;;
  --quick) quick=1 ;;
  *)
    echo "usage: $0 [--quick]" >&2
    exit 2
    ;;
esac

export CARGO_TERM_COLOR="${CARGO_TERM_COLOR:-never}"
# Two cores, shared: cargo uses both, the tests one at a time unless they say otherwise.
export CARGO_BUILD_JOBS="${CARGO_BUILD_JOBS:-2}"

names=()
statuses=()
durations=()
failed=0
t_all=$(date +%s)

# run_step NAME COMMAND...: runs the command, records PASS/FAIL and its duration.
run_step() {
  local name=$1
  shift
  echo
  echo "==> [$name] $*"
  local t0 rc
  t0=$(date +%s)
  "$@"
  rc=$?
  names+=("$name")
  durations+=($(($(date +%s) - t0)))
  if [ "$rc" -eq 0 ]; then
    statuses+=("PASS")
  else
    statuses+=("FAIL (exit $rc)")
    failed=$((failed + 1))
  fi
  return "$rc"
}

skip_step() {
  local name=$1 why=$2
  echo
  echo "==> [$name] SKIPPED: $why"
  names+=("$name")
  durations+=(0)
  statuses+=("SKIPPED ($why)")
  failed=$((failed + 1))
}

# summary: prints the table of the steps and exits non-zero if any failed or was skipped.
summary() {
  echo
  echo "================ test summary ================"
  for i in "${!names[@]}"; do
    printf '  %-15s %-32s %5ss\n' "${names[$i]}" "${statuses[$i]}" "${durations[$i]}"
  done
  local total=${#names[@]}
  echo "  total time: $(($(date +%s) - t_all))s"
  echo "steps: $((total - failed)) passed, $failed failed"
  if [ "$failed" -ne 0 ]; then
    exit 1
  fi
  exit 0
}

# The `ci` profile of Cargo.toml: release code without LTO (a link each test binary would
# otherwise pay). The tests integrate long simulations, so they need optimised code.
profile=ci
# The Python tests build the examples and `tuav` they run with this profile, so that they reuse
# what `cargo test` built (tests/python/conftest.py).
export TEST_CARGO_PROFILE=$profile

run_step "cargo fmt" cargo fmt --all -- --check
run_step "cargo clippy" cargo clippy --workspace --all-targets -- -D warnings
if [ "$quick" -eq 1 ]; then
  run_step "physics tests" cargo test --profile "$profile" -p tether-model --lib
  run_step "shell tests" cargo test --profile "$profile" -p fmi-shell --lib
  summary
fi
run_step "cargo test" cargo test --profile "$profile" --workspace --all-targets --no-fail-fast
run_step "cargo doctest" cargo test --profile "$profile" --workspace --doc

fmu_ok=0
run_step "build FMU" ./scripts/build-fmu.sh && fmu_ok=1
if [ "$fmu_ok" -eq 1 ] && [ ! -f target/fmu/TetheredUAV.fmu ]; then
  echo "scripts/build-fmu.sh succeeded but target/fmu/TetheredUAV.fmu does not exist" >&2
  statuses[${#statuses[@]} - 1]="FAIL (no target/fmu/TetheredUAV.fmu)"
  failed=$((failed + 1))
  fmu_ok=0
fi

# The other platforms (docs/platforms.md): scripts/test-cross.sh cross-builds every FMU for
# Windows x86-64, Linux arm64 and macOS x86-64 and arm64 (build-fmu.sh --all-platforms, its
# toolchain from scripts/setup-cross.sh, the cross target dir cached per machine), runs the Windows
# DLLs under wine and the arm64 libraries under qemu against the x86-64 Linux ones, and checks the
# macOS dylibs without running them (there is no Mac).
if [ "$fmu_ok" -eq 1 ]; then
  run_step "cross platforms" ./scripts/test-cross.sh
else
  skip_step "cross platforms" "no FMU"
fi

venv_ok=0
venv_python=""
setup_venv() {
  venv_python=$(./scripts/setup-venv.sh | tail -n 1) && [ -x "$venv_python" ]
}
run_step "python venv" setup_venv && venv_ok=1

# fmi-sim (rust-fmi's simulator), installed once per machine into ~/.cache/tethered-uav-fmu
# (compiled the first time) and passed
# to every pytest that runs it as FMI_SIM (tests/python/test_fmi_sim.py, the FMI 3.0 tests).
# Without it (a failed install) that pytest runs the script itself and fails with its message.
setup_fmi_sim() {
  FMI_SIM=$(./scripts/setup-fmi-sim.sh | tail -n 1) && [ -x "$FMI_SIM" ] && export FMI_SIM
}
run_step "fmi-sim" setup_fmi_sim

# pytest exits 5 when it collected no test: that is a failure here, like any non-zero exit.
run_pytest() {
  local rc
  LD_LIBRARY_PATH="$PWD/.venv/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}" \
    "$venv_python" -m pytest tests/python -ra -p no:cacheprovider \
    --ignore=tests/python/test_fmpy_hardening.py
  rc=$?
  # In a process of its own: it leaves fmpy's process-wide logger proxy pointing at its hostile
  # loggers (see the file's docstring).
  if [ "$rc" -eq 0 ]; then
    "$venv_python" -m pytest tests/python/test_fmpy_hardening.py -ra -p no:cacheprovider
    rc=$?
  fi
  if [ "$rc" -eq 5 ]; then
    echo "pytest collected no test (exit 5): counted as a failure" >&2
  fi
  return "$rc"
}
if [ "$venv_ok" -eq 1 ] && [ "$fmu_ok" -eq 1 ]; then
  run_step "pytest" run_pytest
elif [ "$venv_ok" -ne 1 ]; then
  skip_step "pytest" "no venv"
else
  skip_step "pytest" "no FMU"
fi

summary

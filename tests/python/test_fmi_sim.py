"""fmi-sim (rust-fmi's simulator, from crates.io) sets the selectors through `--init-values`, like
any Integer: the Galerkin model with every UAV selector off its default agrees with fmpy, and the
controller's `controlled_variable = 2` (tension) changes its first command.

fmi-sim is installed by scripts/setup-fmi-sim.sh (scripts/test.sh runs it once and passes the
binary as FMI_SIM; without FMI_SIM this runs the script, which compiles fmi-sim the first time).
"""

from __future__ import annotations

import os
import subprocess

import numpy as np
import pytest
from fmpy import simulate_fmu

from conftest import GALERKIN_CASE, REPO
from test_ecospy import MASTER_RTOL


@pytest.fixture(scope="module")
def fmi_sim() -> str:
    path = os.environ.get("FMI_SIM")
    if not path:
        proc = subprocess.run([str(REPO / "scripts" / "setup-fmi-sim.sh")], capture_output=True, text=True)
        if proc.returncode != 0:
            pytest.fail(f"scripts/setup-fmi-sim.sh failed:\n{proc.stderr[-3000:]}", pytrace=False)
        path = proc.stdout.strip().splitlines()[-1]
    assert os.access(path, os.X_OK), path
    return path


def run_fmi_sim(fmi_sim: str, fmu: str, values: dict, stop: float, step: float, tmp_path) -> np.ndarray:
    out = tmp_path / "fmi_sim.csv"
    args = [fmi_sim, "--model", fmu, "-o", str(out), "co-simulation", "--step", repr(step),
            "--output-interval", repr(step), "-n", "0", "-f", repr(stop)]
    for name, value in values.items():
        args += ["--init-values", f"{name}={value}"]
    proc = subprocess.run(args, capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr[-3000:]
    # Booleans are written as true/false.
    return np.genfromtxt(out, delimiter=",", names=True, dtype=np.float64,
                         converters={"cable_slack": lambda s: float(s.strip() == b"true")}
                         if "TetheredUAV" in fmu else None)


def test_fmi_sim_sets_every_uav_selector(fmi_sim, fmu_path, tmp_path):
    stop, step = 20.0, 0.05
    ours = run_fmi_sim(fmi_sim, fmu_path, GALERKIN_CASE, stop, step, tmp_path)
    reference = simulate_fmu(fmu_path, start_values=GALERKIN_CASE, stop_time=stop, output_interval=step)
    assert len(ours) == len(reference) == 401
    for name in ["top_tension", "uav_x", "uav_y", "total_wind_speed", "cable_on_ground_length"]:
        scale = max(1.0, float(np.max(np.abs(reference[name]))))
        assert float(np.max(np.abs(ours[name] - reference[name]))) / scale <= MASTER_RTOL, name
    assert np.all(ours["cable_on_ground_length"] == 0.0), "the Galerkin model: no ground"
    lumped = run_fmi_sim(fmi_sim, fmu_path, {k: v for k, v in GALERKIN_CASE.items() if k != "tether_model"},
                         stop, step, tmp_path)
    assert np.max(np.abs(lumped["uav_y"] - ours["uav_y"])) > 0.1


def test_fmi_sim_sets_the_controlled_variable(fmi_sim, controller_path, tmp_path):
    height = run_fmi_sim(fmi_sim, controller_path, {}, 0.1, 0.01, tmp_path)
    tension = run_fmi_sim(fmi_sim, controller_path, {"controlled_variable": 2}, 0.1, 0.01, tmp_path)
    # Inputs 0: a height error of 40 m saturates the rotors (482 + 40·40 > 1000 rad/s), a tension
    # error of 20 N asks 482 + 5·20 = 582 rad/s (the default gains, docs/closed-loop.md).
    assert height["rotor_speed_1"][1] == 1000.0
    assert tension["rotor_speed_1"][1] == pytest.approx(582.0, rel=1e-12)

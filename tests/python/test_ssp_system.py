"""The rigid-body UAV held by FlightController as SSP 1.0: target/ssp/TetheredUAVSystem.ssp
(scripts/build-fmu.sh writes it with crates/cosim's write_ssp, docs/ssp.md) run unchanged by the
Rust master (run_ssp), libcosim (CosimExecution.from_ssp_file) and fmpy's SSP reader with the Jacobi
loop of examples/ssp_engines.py (the UAV with blade-element rotors and 30 ms motors): the three agree on uav_x, uav_y, uav_z to 1e-6 m over 20 s, and
the controller holds the UAV through the paper's gust (from 5 s) within issue 27's targets.
"""

from __future__ import annotations

import csv
import re
import subprocess
import sys
import zipfile
from pathlib import Path

import numpy as np
import pytest

from conftest import CARGO_PROFILE_DIR, REPO, cargo_build

sys.path.insert(0, str(REPO / "examples"))
import ssp_engines  # noqa: E402

SSP = REPO / "target" / "ssp" / "TetheredUAVSystem.ssp"
STOP = 20.0
AGREEMENT = 1e-6
NAMES = ["uav.uav_x", "uav.uav_y", "uav.uav_z", "ctrl.rotor_speed_1"]


@pytest.fixture(scope="module")
def ssp_path() -> Path:
    if not SSP.is_file():
        pytest.fail(f"{SSP} does not exist: build it with ./scripts/build-fmu.sh", pytrace=False)
    return SSP


@pytest.fixture(scope="module")
def rust(ssp_path: Path, tmp_path_factory) -> dict[str, np.ndarray]:
    proc = cargo_build("-p", "cosim", "--bin", "run_ssp")
    assert proc.returncode == 0, proc.stderr
    out = tmp_path_factory.mktemp("ssp_system") / "rust.csv"
    run = subprocess.run([str(CARGO_PROFILE_DIR / "run_ssp"), str(ssp_path), "--record", ",".join(NAMES),
                          "--stop", repr(STOP), "--out", str(out)], capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    with open(out) as f:
        rows = list(csv.reader(f))
    assert rows[0] == ["time"] + NAMES
    table = np.asarray(rows[1:], dtype=np.float64)
    return {name: table[:, j] for j, name in enumerate(rows[0])}


def worst_difference(ours: dict[str, np.ndarray], rust: dict[str, np.ndarray]) -> float:
    assert len(ours["time"]) == len(rust["time"]) == round(STOP / 0.01) + 1
    np.testing.assert_allclose(ours["time"], rust["time"], rtol=0, atol=1e-12)
    return max(float(np.max(np.abs(ours[n] - rust[n]))) for n in NAMES[:3])


def test_the_system_flies_blade_element_rotors_and_lagging_motors(ssp_path: Path) -> None:
    """The parameter set is issue 27's scenario (crates/cosim flight_hold::RIGID_BODY_SETTINGS):
    the rigid body, the tether below the centre of mass, blade-element rotors, 30 ms motors."""
    with zipfile.ZipFile(ssp_path) as z:
        ssd = z.read("SystemStructure.ssd").decode()
    uav = ssd[ssd.index('name="uav"'):ssd.index('name="ctrl"')]
    values = dict(re.findall(r'<ssv:Parameter name="(\w+)"><ssv:\w+ value="([^"]+)"/>', uav))
    assert values["uav_dynamics"] == "2" and values["rotor_model"] == "2", values
    assert float(values["motor_time_constant"]) == 0.03, values
    assert float(values["tether_attachment_offset_z"]) == 0.1, values


def test_the_flight_controller_holds_the_rigid_body_through_the_gust(rust) -> None:
    x, y, z = (rust[f"uav.uav_{c}"] for c in "xyz")
    horizontal = np.hypot(x - x[0], z - z[0])
    vertical = np.abs(y - y[0])
    assert np.max(horizontal) < 2.0 and np.max(vertical) < 1.0, (np.max(horizontal), np.max(vertical))
    # the gust moved it: the check is not of a UAV at rest
    assert np.max(horizontal) + np.max(vertical) > 1e-3


def test_libcosim_runs_the_flight_system_unchanged_and_agrees(ssp_path, rust) -> None:
    ours = ssp_engines.run_libcosim(ssp_path, STOP, NAMES)
    worst = worst_difference(ours, rust)
    print(f"libcosim vs Rust master: {worst:.3e} m")
    assert worst <= AGREEMENT


def test_fmpy_reader_runs_the_flight_system_and_agrees(ssp_path, rust) -> None:
    ours = ssp_engines.run_fmpy(ssp_path, STOP, NAMES)
    worst = worst_difference(ours, rust)
    print(f"fmpy (reader + Jacobi) vs Rust master: {worst:.3e} m")
    assert worst <= AGREEMENT

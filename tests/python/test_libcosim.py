"""A fourth master: DNV's libcosim (libcosimpy from PyPI, the Open Simulation Platform's engine)
runs TetheredUAV alone and agrees with fmpy; it selects the Galerkin model and the other selectors
through their Integer declarations (it drops FMI 2.0 Enumerations, so before they were Integers
runs there silently stayed lumped); and it runs the closed loop with TetherController over its own
connections, agreeing with the Rust master (tests/python/test_closed_loop.py compares it).

libcosim reads the outputs before it applies the initial values of inputs (see
examples/closed_loop_libcosim.py). Those reads give provisional values with fmi2Warning
(docs/model.md §9.12), so a configuration valid only at the inputs libcosim sets next runs too:
the Galerkin model at 555 rad/s, whose cable hangs below the anchor at the 482 rad/s start values.
"""

from __future__ import annotations

import sys

import numpy as np
from fmpy import read_model_description, simulate_fmu

from conftest import GALERKIN_CASE, REPO, SELECTORS, fmu_outputs
from test_ecospy import MASTER_RTOL

sys.path.insert(0, str(REPO / "examples"))
from closed_loop_libcosim import run_libcosim  # noqa: E402
from fmu_selectors import selector_items  # noqa: E402

STEP = 0.05
STOP = 20.0


def libcosim_outputs(fmu_path: str, values: dict) -> dict[str, np.ndarray]:
    r = run_libcosim({"uav": fmu_path}, STEP, STOP, {f"uav::{k}": v for k, v in values.items()},
                     observe=[f"uav::{name}" for name, kind in fmu_outputs().items() if kind == "Real"])
    return {name.removeprefix("uav::"): v for name, v in r.items()}


def assert_agrees_with_fmpy(fmu_path: str, values: dict) -> dict[str, np.ndarray]:
    ours = libcosim_outputs(fmu_path, values)
    reference = simulate_fmu(fmu_path, start_values=values, stop_time=STOP, output_interval=STEP)
    assert len(reference) == len(ours["time"])
    np.testing.assert_allclose(ours["time"], reference["time"], rtol=0, atol=1e-12)
    for name in ours:
        if name == "time":
            continue
        scale = max(1.0, float(np.max(np.abs(reference[name]))))
        deviation = float(np.max(np.abs(ours[name] - reference[name]))) / scale
        # libcosim counts time in integer nanoseconds, fmpy as start + n·h: the step sizes the
        # FMU receives differ in the last bits, so the runs agree to round-off.
        assert deviation <= MASTER_RTOL, f"{name}: libcosim and fmpy differ by {deviation:.3e}"
    return ours


def test_libcosim_runs_the_galerkin_model_at_555_rad_s(fmu_path):
    rotors = {f"rotor_speed_{i}": 555.0 for i in range(1, 5)}
    ours = assert_agrees_with_fmpy(fmu_path, {"tether_model": 2, **rotors})
    assert np.ptp(ours["top_tension"]) > 1.0, "the gust moved the UAV"
    assert np.all(ours["cable_on_ground_length"] == 0.0), "the Galerkin model ran"


def test_libcosim_sees_every_selector_as_an_integer(fmu_path, controller_path):
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimSlave import CosimLocalSlave

    for path in (fmu_path, controller_path):
        # every selector the model description declares (a new one is checked without a list here)
        selectors = [v.name for v in read_model_description(path).modelVariables if selector_items(v)]
        assert set(selectors) >= (set(SELECTORS) if path == fmu_path else {"controlled_variable"}), selectors
        execution = CosimExecution.from_step_size(10_000_000)
        slave = CosimLocalSlave(fmu_path=path, instance_name="fmu")
        index = execution.add_local_slave(slave)
        kinds = {v.name.decode(): CosimVariableType(v.type) for v in execution.slave_variables(index)}
        described = {v.name for v in read_model_description(path).modelVariables}
        assert set(kinds) == described, f"libcosim dropped {sorted(described - set(kinds))}"
        for name in selectors:
            assert kinds[name] == CosimVariableType.INTEGER, name
        del execution, slave


def test_libcosim_single_run_agrees_with_fmpy(fmu_path):
    default = assert_agrees_with_fmpy(fmu_path, {})
    assert np.ptp(default["top_tension"]) > 1.0, "the gust moved the UAV"
    assert np.all(default["cable_on_ground_length"] > 0.0), "lumped: cable on the ground"


def test_libcosim_selects_the_galerkin_model_and_the_other_selectors(fmu_path):
    galerkin = assert_agrees_with_fmpy(fmu_path, GALERKIN_CASE)
    # The Galerkin model has no ground; the lumped one with the same parameters lays cable on it
    # at first and gives another trajectory: the selector was applied, not dropped.
    assert np.all(galerkin["cable_on_ground_length"] == 0.0)
    lumped = libcosim_outputs(fmu_path, {k: v for k, v in GALERKIN_CASE.items() if k != "tether_model"})
    assert np.max(np.abs(lumped["uav_y"] - galerkin["uav_y"])) > 0.1
    # The periodic gust repeats: the total wind at t and t + T (6 s) is the same.
    wind = galerkin["total_wind_speed"]
    period = int(round(6.0 / STEP))
    np.testing.assert_allclose(wind[period:2 * period], wind[2 * period:3 * period], rtol=0, atol=1e-9)
    assert np.ptp(wind[2 * period:]) > 5.0, "a second pulse"


def test_selector_meanings_are_in_the_descriptions(fmu_path, controller_path):
    uav = {v.name: v for v in read_model_description(fmu_path).modelVariables}
    assert selector_items(uav["tether_model"]) == {"lumped": 1, "galerkin": 2}
    assert selector_items(uav["cable_drag_law"]) == {"paper": 1, "reference": 2, "exact": 3}
    # the one selector whose values start at 0 (0 = automatic, docs/model.md §7.4)
    assert selector_items(uav["integrator"]) == {"automatic": 0, "rk4": 1, "dopri5": 2, "trbdf2": 3, "esdirk": 4, "bdf2": 5}
    ctrl = {v.name: v for v in read_model_description(controller_path).modelVariables}
    assert selector_items(ctrl["controlled_variable"]) == {"height": 1, "tension": 2}
    for v in [*uav.values(), *ctrl.values()]:
        assert v.type != "Enumeration", v.name
        if selector_items(v):
            values = sorted(selector_items(v).values())
            assert values == list(range(values[0], values[0] + len(values))), v.name
            assert (int(v.min), int(v.max)) == (values[0], values[-1]), v.name

"""TetheredUAV and TetherController in closed loop under three masters, on one scenario
(examples/closed_loop_case.py: gust from 5 s, h = 0.01 s, 0-60 s, setpoint = the static height):

* Ecos (examples/closed_loop_ecospy.py, both FMUs),
* fmpy (examples/closed_loop_fmpy.py, the UAV FMU and the law re-implemented in Python),
* the Rust master examples/closed_loop/ (its release binary),

which must agree on uav_y to 1e-6 relative. Also the controller FMU alone: its description
validates, and a height held below then above the setpoint drives its rotor speeds within their
limits, equal to the Python law's.

The Ecos run is a subprocess (the example's CLI at Ecos' debug level) so that its log, where Ecos
reports FMU errors it otherwise ignores, can be checked once for the module; the libcosim run too,
because libcosim aborts the process on an FMU error.
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description
from fmpy.validation import validate_fmu

from conftest import REPO, environment_for_tools
from test_ecospy import FMU_PROBLEMS

sys.path.insert(0, str(REPO / "examples"))
import closed_loop_case as case  # noqa: E402
from closed_loop_fmpy import LawSettings, PythonController, run_fmpy  # noqa: E402

RUST_HEADER = ["time", "uav_y", "uav_x", "top_tension", "rotor_speed_1", "height_error",
               "integral_action", "saturated"]
SCENARIO = {"h": case.STEP, "stop": case.STOP, "gust_start": case.GUST_START}
MASTER_RTOL = 1e-6


def relative_deviation(a: np.ndarray, b: np.ndarray) -> tuple[float, float]:
    """(max |a - b|, that relative to max |b| (at least 1))."""
    assert a.shape == b.shape, (a.shape, b.shape)
    assert np.all(np.isfinite(a)) and np.all(np.isfinite(b))
    diff = float(np.max(np.abs(a - b)))
    return diff, diff / max(1.0, float(np.max(np.abs(b))))


def assert_scenario_grid(result: dict) -> None:
    n = case.n_steps(case.STEP, case.STOP)
    assert len(result["time"]) == n + 1
    np.testing.assert_allclose(result["time"], np.arange(n + 1) * case.STEP, rtol=0, atol=1e-9)


# ---------------------------------------------------------------------------------------------
# The runs, once per module.


def run_ecos_cli(fmu_path, controller_path, out: Path, stop: float = case.STOP, extra=()):
    """(result, log) of examples/closed_loop_ecospy.py at Ecos' debug level."""
    proc = subprocess.run(
        [sys.executable, str(REPO / "examples" / "closed_loop_ecospy.py"), "--uav", fmu_path,
         "--controller", controller_path, "--step", repr(case.STEP), "--stop", repr(stop),
         "--gust-start", repr(case.GUST_START), "--log-level", "debug", "--out", str(out), *extra],
        capture_output=True, text=True, env=environment_for_tools(), timeout=900,
    )
    log = proc.stdout + proc.stderr
    if proc.returncode != 0:
        pytest.fail(f"closed_loop_ecospy.py failed (exit {proc.returncode}):\n{log[-4000:]}", pytrace=False)
    return case.read_csv(out), log


def run_libcosim_cli(fmu_path, controller_path, out: Path, stop: float = case.STOP, extra=()):
    """The result of examples/closed_loop_libcosim.py."""
    proc = subprocess.run(
        [sys.executable, str(REPO / "examples" / "closed_loop_libcosim.py"), "--uav", fmu_path,
         "--controller", controller_path, "--step", repr(case.STEP), "--stop", repr(stop),
         "--gust-start", repr(case.GUST_START), "--out", str(out), *extra],
        capture_output=True, text=True, timeout=900,
    )
    if proc.returncode != 0:
        pytest.fail(f"closed_loop_libcosim.py failed (exit {proc.returncode}):\n"
                    f"{(proc.stdout + proc.stderr)[-4000:]}", pytrace=False)
    return case.read_csv(out)


def fmu_problems(log: str) -> list[str]:
    return [line for line in log.splitlines() if any(p in line for p in FMU_PROBLEMS)]


@pytest.fixture(scope="module")
def ecos_run(fmu_path, controller_path, tmp_path_factory):
    out = tmp_path_factory.mktemp("ecos") / "closed_loop_ecospy.csv"
    return run_ecos_cli(fmu_path, controller_path, out)


@pytest.fixture(scope="module")
def libcosim_run(fmu_path, controller_path, tmp_path_factory):
    out = tmp_path_factory.mktemp("libcosim") / "closed_loop_libcosim.csv"
    return run_libcosim_cli(fmu_path, controller_path, out)


@pytest.fixture(scope="module")
def rust_run(fmu_path, controller_path, closed_loop_bin, tmp_path_factory):
    out = tmp_path_factory.mktemp("rust") / "closed_loop_rust.csv"
    proc = subprocess.run(
        [str(closed_loop_bin), "--uav", fmu_path, "--controller", controller_path,
         "--step", repr(case.STEP), "--stop", repr(case.STOP), "--gust-start", repr(case.GUST_START),
         "--out", str(out)],
        capture_output=True, text=True, timeout=900,
    )
    if proc.returncode != 0:
        pytest.fail(f"closed_loop failed (exit {proc.returncode}):\n{proc.stderr[-4000:]}", pytrace=False)
    header = out.read_text().splitlines()[0].split(",")
    assert header == RUST_HEADER, header
    return case.read_csv(out)


@pytest.fixture(scope="module")
def fmpy_run(fmu_path, controller_path):
    return run_fmpy(fmu_path, controller_path, **SCENARIO)


@pytest.fixture(scope="module")
def open_loop_run(fmu_path, controller_path):
    return run_fmpy(fmu_path, controller_path, **SCENARIO, open_loop=True)


# ---------------------------------------------------------------------------------------------
# (a) The controller FMU's description (fmutool: tests/python/test_fmutool.py, parametrized).


def test_controller_validates_in_fmpy(controller_path):
    problems = validate_fmu(controller_path)
    assert problems == [], "\n".join(problems)
    md = read_model_description(controller_path, validate=True)
    assert md.coSimulation is not None and md.coSimulation.modelIdentifier == "TetherController"
    v = {var.name: var for var in md.modelVariables}
    for name in ["uav_height", "top_tension", "height_setpoint", "tension_setpoint"]:
        assert v[name].causality == "input", name
    for name in case.ROTORS + ["height_error", "integral_action", "saturated"]:
        assert v[name].causality == "output", name
    # No direct feed-through: no output depends on an input.
    inputs = {var for var in md.modelVariables if var.causality == "input"}
    for unknown in md.outputs:
        assert not (set(unknown.dependencies or []) & inputs), unknown.variable.name


# ---------------------------------------------------------------------------------------------
# (b) The controller FMU alone: a height below, then above the setpoint.


HEIGHT_BELOW, HEIGHT_ABOVE, T_SWITCH, TENSION = 30.0, 45.0, 500, 10.0


def _height(k: int) -> float:
    """The measured height set before step k: 30 m (10 m below the 40 m start value of the
    setpoint) until 5 s, then 45 m."""
    return HEIGHT_BELOW if k < T_SWITCH else HEIGHT_ABOVE


def _controller_alone(controller_path, n: int = 1000, h: float = 0.01) -> dict[str, np.ndarray]:
    """The controller FMU alone in an fmpy FMU2Slave loop (exact inputs: an fmpy input table
    interpolates even constant stretches, which moves them by an ulp): the outputs at t_k = k·h."""
    import shutil

    from fmpy import extract
    from fmpy.fmi2 import FMU2Slave

    md = read_model_description(controller_path)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    reals = case.ROTORS + ["height_error", "integral_action"]
    unzipped = extract(controller_path)
    rows: dict[str, list] = {name: [] for name in ["time", *reals, "saturated"]}
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipped, modelIdentifier="TetherController",
                    instanceName="controller")
    try:
        fmu.instantiate()
        fmu.setupExperiment(startTime=0.0)
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        for k in range(n + 1):
            rows["time"].append(k * h)
            for name, value in zip(reals, fmu.getReal([vr[x] for x in reals])):
                rows[name].append(value)
            rows["saturated"].append(fmu.getBoolean([vr["saturated"]])[0])
            if k == n:
                break
            fmu.setReal([vr["uav_height"], vr["top_tension"]], [_height(k), TENSION])
            fmu.doStep(currentCommunicationPoint=k * h, communicationStepSize=h)
        fmu.terminate()
    finally:
        fmu.freeInstance()
        shutil.rmtree(unzipped, ignore_errors=True)
    return {name: np.asarray(v) for name, v in rows.items()}


def test_controller_alone_raises_rotor_speeds_within_limits(controller_path):
    s = LawSettings.from_fmu(controller_path)
    assert s.height_setpoint == 40.0 and s.controlled == "height"
    r = _controller_alone(controller_path)
    below = slice(1, T_SWITCH + 1)  # t_1..t_500: the commands of the samples at 30 m
    for name in case.ROTORS:
        w = r[name]
        assert np.all(w >= s.rotor_min) and np.all(w <= s.rotor_max), name
        assert w[0] == s.hover, "before the first sample: the hover speed"
        # 10 m below the setpoint: up by K_p·10 at once (a sample late), then by the integral.
        assert w[1] == pytest.approx(s.hover + s.kp * 10.0, rel=1e-12)
        assert np.all(np.diff(w[below]) >= 0.0), f"{name} must not fall while below the setpoint"
        assert np.all(w[below] > s.hover)
        # 5 m above the setpoint it ends below the hover speed.
        assert w[-1] < s.hover, name
    assert np.all(r["height_error"][below] == 10.0)
    assert np.all(r["height_error"][T_SWITCH + 1:] == -5.0)
    # The integral drives the rotors to rotor_speed_max, where they stay; it does not wind up.
    first = int(np.argmax(r["saturated"][: T_SWITCH + 1]))
    assert first > 1 and r["saturated"][first], "the rotors should reach rotor_speed_max"
    assert np.all(r["saturated"][first:T_SWITCH + 1])
    assert np.all(r["rotor_speed_1"][first:T_SWITCH + 1] == s.rotor_max)
    assert np.ptp(r["integral_action"][first:T_SWITCH + 1]) == 0.0, "wind-up while saturated"
    # Out of saturation above the setpoint, the integral runs down again.
    assert r["integral_action"][-1] < r["integral_action"][T_SWITCH]


def test_python_law_equals_the_controller_fmu(controller_path):
    """The Python re-implementation, fed the same held inputs, gives the FMU's outputs."""
    r = _controller_alone(controller_path)
    c = PythonController(LawSettings.from_fmu(controller_path))
    worst = 0.0
    for k in range(len(r["time"])):
        if k > 0:
            c.do_step(k * 0.01, _height(k - 1), TENSION)
        out = c.output
        for i, name in enumerate(case.ROTORS):
            worst = max(worst, abs(out["rotor_speeds"][i] - r[name][k]))
        worst = max(worst, abs(out["height_error"] - r["height_error"][k]),
                    abs(out["integral_action"] - r["integral_action"][k]))
        assert bool(out["saturated"]) == bool(r["saturated"][k]), k
    print(f"\nmax |Python law - controller FMU| = {worst:.3e}")
    assert worst <= 1e-9, f"Python law and FMU differ by {worst:.3e}"


# ---------------------------------------------------------------------------------------------
# (c) Ecos against fmpy with the Python controller; (e) the Ecos log.


def test_ecos_log_shows_no_fmu_error(ecos_run):
    _, log = ecos_run
    bad = fmu_problems(log)
    assert not bad, "the FMUs reported problems under Ecos:\n" + "\n".join(bad[:20])
    # The log was captured at the debug level (where Ecos puts the FMU messages).
    assert "[debug] Parameterset 'scenario' applied to 2 instances" in log, log[-2000:]


def test_ecos_log_check_is_live(fmu_path, controller_path, tmp_path):
    """A controller refusing its settings (hover speed below rotor_speed_min) at initialization:
    Ecos carries on, and only its log shows the errors."""
    _, log = run_ecos_cli(fmu_path, controller_path, tmp_path / "bad.csv", stop=0.05,
                          extra=["--set", "ctrl::rotor_speed_min=600"])
    bad = fmu_problems(log)
    assert any("TetherController" in line and "fmi2Error" in line for line in bad), log[-2000:]


def test_ecos_and_fmpy_with_python_controller_agree(ecos_run, fmpy_run, open_loop_run, fmu_path):
    ecos, _ = ecos_run
    for result in (ecos, fmpy_run):
        assert_scenario_grid(result)
    diff, rel = relative_deviation(ecos["uav_y"], fmpy_run["uav_y"])
    print(f"\nmax |uav_y ecospy - fmpy+Python| = {diff:.3e} m ({rel:.3e} relative)")
    assert rel <= MASTER_RTOL, f"uav_y: Ecos and fmpy differ by {rel:.3e} relative"
    for name in ("top_tension", "rotor_speed_1", "height_error"):
        _, rel = relative_deviation(ecos[name], fmpy_run[name])
        assert rel <= MASTER_RTOL, f"{name}: Ecos and fmpy differ by {rel:.3e} relative"
    # The loop is closed: the controller moves the rotors and holds the height better than open loop.
    setpoint = case.static_height(fmu_path, case.GUST_START)
    assert ecos["uav_y"][0] == setpoint and open_loop_run["uav_y"][0] == setpoint
    closed = float(np.max(np.abs(setpoint - ecos["uav_y"])))
    opened = float(np.max(np.abs(setpoint - open_loop_run["uav_y"])))
    print(f"max |height error|: closed loop {closed:.6g} m, open loop {opened:.6g} m")
    assert np.ptp(ecos["rotor_speed_1"]) > 1.0
    assert opened > 0.1, "the gust must move the open-loop UAV"
    assert closed < opened


# ---------------------------------------------------------------------------------------------
# (d) The Rust master, examples/closed_loop/.


def test_rust_master_agrees_with_ecos(ecos_run, rust_run):
    rust = rust_run
    assert_scenario_grid(rust)
    ecos, _ = ecos_run
    diff, rel = relative_deviation(rust["uav_y"], ecos["uav_y"])
    print(f"\nmax |uav_y Rust - ecospy| = {diff:.3e} m ({rel:.3e} relative)")
    assert rel <= MASTER_RTOL, f"uav_y: the Rust master and Ecos differ by {rel:.3e} relative"
    # The other UAV output too (the controller's columns may be recorded at another point of the
    # exchange; the contract fixes only their names).
    _, rel = relative_deviation(rust["top_tension"], ecos["top_tension"])
    assert rel <= MASTER_RTOL, f"top_tension: the Rust master and Ecos differ by {rel:.3e} relative"


# ---------------------------------------------------------------------------------------------
# (e) libcosim, with its own connections, against the Rust master.


def test_libcosim_agrees_with_the_rust_master(libcosim_run, rust_run):
    """On uav_y and the controller's outputs. Not on top_tension: it depends directly on the rotor
    speeds, and libcosim's observer samples it right after the step, before the exchange sets the
    new rotor speeds, where the other masters record it after the exchange (measured: 7e-5
    relative apart, one sample's lift change)."""
    assert_scenario_grid(libcosim_run)
    for name in ("uav_y", "rotor_speed_1", "height_error"):
        diff, rel = relative_deviation(libcosim_run[name], rust_run[name])
        print(f"\nmax |{name} libcosim - Rust| = {diff:.3e} ({rel:.3e} relative)")
        assert rel <= MASTER_RTOL, f"{name}: libcosim and the Rust master differ by {rel:.3e} relative"
    assert np.ptp(libcosim_run["rotor_speed_1"]) > 1.0, "the controller acted"


@pytest.mark.parametrize("master", ["ecos", "libcosim"])
def test_controlled_variable_is_set_by_name_in_ecos_and_libcosim(master, fmu_path, controller_path,
                                                                  tmp_path):
    """At t_0 the height error is 0 (the setpoint is the static height) and the tension error is
    not: in height mode the first command is the hover speed, in tension mode it is not."""
    def run(name: str, extra=()):
        if master == "ecos":
            return run_ecos_cli(fmu_path, controller_path, tmp_path / name, 0.05, extra)[0]
        return run_libcosim_cli(fmu_path, controller_path, tmp_path / name, 0.05, extra)

    height = run("height.csv")
    tension = run("tension.csv", ["--set", "ctrl::controlled_variable=tension"])
    hover = LawSettings.from_fmu(controller_path).hover
    assert height["rotor_speed_1"][1] == hover
    assert abs(tension["rotor_speed_1"][1] - hover) > 1.0, tension["rotor_speed_1"][:3]


# ---------------------------------------------------------------------------------------------
# The plot script (a short run: it only has to draw).


def test_plot_script_writes_a_png(fmu_path, controller_path, tmp_path):
    out = tmp_path / "closed_loop.png"
    proc = subprocess.run(
        [sys.executable, str(REPO / "examples" / "plot_closed_loop.py"), "--uav", fmu_path,
         "--controller", controller_path, "--stop", "6", "--gust-start", "1", "--out", str(out)],
        capture_output=True, text=True, timeout=300,
    )
    assert proc.returncode == 0, proc.stderr
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "closed loop" in proc.stdout, proc.stdout

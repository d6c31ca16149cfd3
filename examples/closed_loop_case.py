"""The closed-loop scenario shared by the Python masters (examples/closed_loop_ecospy.py,
examples/closed_loop_fmpy.py) and examples/closed_loop/:

* TetheredUAV at its defaults (lumped tether, 5 m/s wind, the 6 m/s, 6 s gust) with the gust
  starting at `gust_start` (5 s by default);
* communication step h = 0.01 s on the grid t_k = k·h, 0 ≤ t_k ≤ stop (60 s by default);
* TetherController at its defaults with `height_setpoint` = the UAV's static height at the hover
  rotor speed (482 rad/s), read once from an initialization-only run;
* connections UAV.uav_y -> C.uav_height, UAV.top_tension -> C.top_tension,
  C.rotor_speed_i -> UAV.rotor_speed_i (i = 1..4); Jacobi exchange (at t_k read every output, set
  every input, step both), connected inputs also set in initialization mode (as Ecos does).

Also the result format: a dict of equally long numpy arrays with the keys of `COLUMNS`, written as
CSV with exact (repr) numbers.
"""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
UAV_FMU = REPO / "target" / "fmu" / "TetheredUAV.fmu"
CONTROLLER_FMU = REPO / "target" / "fmu" / "TetherController.fmu"

STEP = 0.01
STOP = 60.0
GUST_START = 5.0
ROTORS = [f"rotor_speed_{i}" for i in range(1, 5)]

# The columns every master returns: at each t_k, the UAV's outputs, the rotor speed the UAV is
# given for [t_k, t_k+1] (the controller's output at t_k) and the controller's height_error output
# at t_k (the error of the sample whose command is in force; 0 before the first). top_tension
# depends directly on the rotor speeds: it is the value after the exchange at t_k (with the rotor
# speeds of [t_k, t_k+1]), which is what Ecos lets one read; the controller is given the value
# before the exchange (Jacobi: every output is read before any input is set), which in height mode
# it does not use. uav_y depends on the state only.
COLUMNS = ["time", "uav_y", "top_tension", "rotor_speed_1", "height_error"]


def add_scenario_arguments(parser) -> None:
    """The command-line options every closed-loop script shares: the two FMUs and the scenario."""
    parser.add_argument("--uav", default=str(UAV_FMU))
    parser.add_argument("--controller", default=str(CONTROLLER_FMU))
    parser.add_argument("--step", type=float, default=STEP)
    parser.add_argument("--stop", type=float, default=STOP)
    parser.add_argument("--gust-start", type=float, default=GUST_START)


def typed_settings(parser, pairs: list[str], uav_fmu: str | Path, controller_fmu: str | Path) -> dict:
    """`--set INSTANCE::NAME=VALUE` pairs as {"uav::NAME" or "ctrl::NAME": value}, typed from the
    model descriptions: a float for Reals, a bool for Booleans, an int for Integers (a selector by
    its name or number; the masters pick the setter from the Python type). Errors go to `parser`."""
    from fmpy import read_model_description

    from fmu_selectors import selector_value

    variables = {instance: {v.name: v for v in read_model_description(str(path)).modelVariables}
                 for instance, path in (("uav", uav_fmu), ("ctrl", controller_fmu))}
    settings: dict[str, float | int | bool] = {}
    for pair in pairs:
        name, sep, text = pair.partition("=")
        instance, _, variable = name.partition("::")
        v = variables.get(instance, {}).get(variable)
        if not sep or v is None:
            parser.error(f"--set {pair}: expected INSTANCE::NAME=VALUE with INSTANCE uav or ctrl and "
                         "NAME one of its variables")
        try:
            settings[name] = (selector_value(v, text) if v.type == "Integer"
                              else text.lower() in ("1", "true") if v.type == "Boolean" else float(text))
        except ValueError:
            parser.error(f"--set {pair}: {text!r} is not a valid {v.type} value")
    return settings


def master_main(argv: list[str] | None, doc: str, run, log_level: str, log_level_help: str) -> int:
    """The command line of a closed-loop script whose master runs both FMUs: the scenario's options,
    `--log-level`, `--set INSTANCE::NAME=VALUE` (repeatable) and `--out CSV`; `run(uav, controller,
    h, stop, gust_start, log_level, settings)` returns the COLUMNS, written to the CSV."""
    import argparse
    import time

    p = argparse.ArgumentParser(description=doc, formatter_class=argparse.RawDescriptionHelpFormatter)
    add_scenario_arguments(p)
    p.add_argument("--log-level", default=log_level, help=log_level_help)
    p.add_argument("--set", action="append", default=[], metavar="INSTANCE::NAME=VALUE",
                   help="extra start value, e.g. --set ctrl::height_rate_gain=30 or "
                   "--set ctrl::controlled_variable=tension (typed from the model descriptions; "
                   "a selector by its name or number)")
    p.add_argument("--out", required=True, help="CSV file to write")
    a = p.parse_args(argv)
    settings = typed_settings(p, a.set, a.uav, a.controller)
    t0 = time.perf_counter()
    result = run(a.uav, a.controller, a.step, a.stop, a.gust_start, a.log_level, settings)
    write_csv(a.out, result)
    err = np.max(np.abs(result["uav_y"][0] - result["uav_y"]))
    print(f"{a.out}: {len(result['time'])} rows in {time.perf_counter() - t0:.2f} s; "
          f"max |uav_y - uav_y(0)| = {err:.6g} m")
    return 0


def n_steps(step: float, stop: float) -> int:
    n = int(round(stop / step))
    if abs(n * step - stop) > 1e-9 * max(1.0, stop):
        raise ValueError(f"stop = {stop} is not a multiple of the step {step}")
    return n


def static_height(uav_fmu: str | Path, gust_start: float = GUST_START, rotor_speed: float | None = None) -> float:
    """The UAV's height after initialization (its static equilibrium) at the given rotor speed
    (default: the FMU's start value), from an fmpy run that only initializes. Checked equal to the
    calculated parameter static_uav_y."""
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave

    md = read_model_description(str(uav_fmu))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    unzipped = extract(str(uav_fmu))
    try:
        fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipped,
                        modelIdentifier=md.coSimulation.modelIdentifier, instanceName="statics")
        fmu.instantiate()
        try:
            fmu.setupExperiment(startTime=0.0)
            fmu.setReal([vr["gust_start"]], [float(gust_start)])
            if rotor_speed is not None:
                fmu.setReal([vr[n] for n in ROTORS], [float(rotor_speed)] * 4)
            fmu.enterInitializationMode()
            fmu.exitInitializationMode()
            y, y_static = fmu.getReal([vr["uav_y"], vr["static_uav_y"]])
            fmu.terminate()
        finally:
            fmu.freeInstance()
    finally:
        shutil.rmtree(unzipped, ignore_errors=True)
    if y != y_static:
        raise RuntimeError(f"uav_y = {y!r} after initialization, static_uav_y = {y_static!r}")
    return float(y)


def as_result(rows: dict[str, list[float]]) -> dict[str, np.ndarray]:
    result = {name: np.asarray(rows[name], dtype=np.float64) for name in COLUMNS}
    lengths = {len(v) for v in result.values()}
    if len(lengths) != 1:
        raise RuntimeError(f"columns of different lengths: { {k: len(v) for k, v in result.items()} }")
    return result


def write_csv(path: str | Path, result: dict[str, np.ndarray]) -> None:
    """CSV with a header of COLUMNS and every number as its repr (full precision)."""
    columns = [result[name] for name in COLUMNS]
    with open(path, "w") as f:
        f.write(",".join(COLUMNS) + "\n")
        for row in zip(*columns):
            f.write(",".join(repr(float(v)) for v in row) + "\n")


def read_csv(path: str | Path) -> dict[str, np.ndarray]:
    data = np.genfromtxt(path, delimiter=",", names=True, dtype=np.float64)
    return {name: np.asarray(data[name]) for name in data.dtype.names}

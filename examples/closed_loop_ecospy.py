#!/usr/bin/env python3
"""The closed-loop scenario of examples/closed_loop_case.py in Ecos (ecospy, C++): TetheredUAV and
TetherController as two instances with six real connections. Ecos is a Jacobi master (it steps
every instance, then transfers every connection) and also transfers the connections in
initialization mode, which is the scenario's exchange.

Ecos carries on after an FMU error and reports it only in its log (at its debug level): callers
that must know pass `log_level="debug"` and read the log (tests/python/test_closed_loop.py).

    .venv/bin/python examples/closed_loop_ecospy.py --out out/closed_loop_ecospy.csv
        [--uav FMU] [--controller FMU] [--step H] [--stop T] [--gust-start T]
        [--log-level debug] [--set INSTANCE::NAME=VALUE ...]
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from closed_loop_case import (  # noqa: E402
    CONTROLLER_FMU,
    GUST_START,
    ROTORS,
    STEP,
    STOP,
    UAV_FMU,
    as_result,
    n_steps,
    master_main,
    static_height,
)


def _preload_tbb() -> None:
    """ecospy's libecosc.so needs libtbb.so.12 from the `tbb` wheel, in the venv's lib folder:
    loaded by path, so that LD_LIBRARY_PATH is not needed."""
    import ctypes

    lib = Path(sys.prefix) / "lib" / "libtbb.so.12"
    if lib.exists():
        ctypes.CDLL(str(lib), mode=ctypes.RTLD_GLOBAL)


def run_ecospy(uav_fmu: str | Path = UAV_FMU, controller_fmu: str | Path = CONTROLLER_FMU,
               h: float = STEP, stop: float = STOP, gust_start: float = GUST_START,
               log_level: str = "warn", parameters: dict[str, float | int | bool] | None = None) -> dict[str, np.ndarray]:
    """The scenario in Ecos; returns the columns of closed_loop_case.COLUMNS on t_k = k·h.
    `parameters` adds start values to the scenario's, by Ecos name ("uav::NAME", "ctrl::NAME";
    ints for Integer parameters and selectors)."""
    _preload_tbb()
    from ecospy import EcosLib, EcosSimulation, EcosSimulationStructure

    from fmpy import read_model_description

    md = read_model_description(str(controller_fmu))
    hover = float(next(v.start for v in md.modelVariables if v.name == "hover_rotor_speed"))
    setpoint = static_height(uav_fmu, gust_start, hover)
    n = n_steps(h, stop)
    EcosLib.set_log_level(log_level)
    rows: dict[str, list[float]] = {"time": [], "uav_y": [], "top_tension": [], "rotor_speed_1": [],
                                    "height_error": []}
    with EcosSimulationStructure() as ss:
        ss.add_model("uav", str(uav_fmu))
        ss.add_model("ctrl", str(controller_fmu))
        ss.make_real_connection("uav::uav_y", "ctrl::uav_height")
        ss.make_real_connection("uav::top_tension", "ctrl::top_tension")
        for name in ROTORS:
            ss.make_real_connection(f"ctrl::{name}", f"uav::{name}")
        values = {"uav::gust_start": float(gust_start), "ctrl::height_setpoint": float(setpoint)}
        values.update(parameters or {})
        ss.add_parameter_set("scenario", values)
        with EcosSimulation(structure=ss, step_size=h) as sim:
            if not sim.init(parameter_set="scenario"):
                raise RuntimeError(f"Ecos failed to initialize: {EcosLib.get_last_error()}")

            def record(k: int) -> None:
                t = sim.get_time()
                if abs(t - k * h) > 1e-9 * max(1.0, k * h):
                    raise RuntimeError(f"Ecos is at t = {t!r} at step {k}, expected {k * h!r}")
                rows["time"].append(k * h)
                rows["uav_y"].append(sim.get_real("uav::uav_y"))
                rows["top_tension"].append(sim.get_real("uav::top_tension"))
                rows["rotor_speed_1"].append(sim.get_real("ctrl::rotor_speed_1"))
                rows["height_error"].append(sim.get_real("ctrl::height_error"))

            record(0)
            for k in range(1, n + 1):
                sim.step(1)
                record(k)
            sim.terminate()
    return as_result(rows)


def main(argv: list[str] | None = None) -> int:
    return master_main(argv, __doc__, run_ecospy, "warn", "Ecos log level (debug shows FMU messages)")


if __name__ == "__main__":
    sys.exit(main())

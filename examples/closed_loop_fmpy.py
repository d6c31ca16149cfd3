#!/usr/bin/env python3
"""The closed-loop scenario of examples/closed_loop_case.py with TetheredUAV in fmpy's own master
(`simulate_fmu` with a `step_finished` callback) and the controller as plain Python
(`PythonController`, an independent re-implementation of crates/tether-controller/src/law.rs whose
gains and limits are the start values of TetherController.fmu's modelDescription.xml).

Why `simulate_fmu` is faithful here: without an input table it sets no input between steps, and it
calls `step_finished(t_k+1, recorder)` after every doStep and after recording t_k+1, with one
doStep per output interval (= h). The callback advances the Python controller over [t_k, t_k+1]
with the measurements of t_k (the recorder's previous row) and sets its output at t_k+1 on the UAV
before the next doStep: the Jacobi exchange. The controller's output before the first sample (the
hover speed) is the UAV's rotor start value, set before initialization like Ecos' init transfer.

    .venv/bin/python examples/closed_loop_fmpy.py --out out/closed_loop_fmpy.csv [--open-loop]
        [--uav FMU] [--controller FMU] [--step H] [--stop T] [--gust-start T]
"""

from __future__ import annotations

import argparse
import sys
import time as _time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from closed_loop_case import (  # noqa: E402
    add_scenario_arguments,
    CONTROLLER_FMU,
    GUST_START,
    ROTORS,
    STEP,
    STOP,
    UAV_FMU,
    as_result,
    n_steps,
    static_height,
    write_csv,
)
from fmu_selectors import selector_name  # noqa: E402


@dataclass
class LawSettings:
    controlled: str  # "height" or "tension"
    kp: float
    ki: float
    kd: float
    hover: float
    rotor_min: float
    rotor_max: float
    sample_period: float
    offsets: tuple[float, float, float, float]
    height_setpoint: float
    tension_setpoint: float

    @classmethod
    def from_fmu(cls, controller_fmu: str | Path) -> "LawSettings":
        """The controller FMU's defaults, read from its modelDescription.xml start values."""
        from fmpy import read_model_description

        md = read_model_description(str(controller_fmu))
        v = {var.name: var for var in md.modelVariables}

        def start(name: str) -> float:
            return float(v[name].start)

        controlled = selector_name(v["controlled_variable"], v["controlled_variable"].start)
        prefix = {"height": "height", "tension": "tension"}[controlled]
        return cls(
            controlled=controlled,
            kp=start(f"{prefix}_proportional_gain"),
            ki=start(f"{prefix}_integral_gain"),
            kd=start(f"{prefix}_rate_gain"),
            hover=start("hover_rotor_speed"),
            rotor_min=start("rotor_speed_min"),
            rotor_max=start("rotor_speed_max"),
            sample_period=start("sample_period"),
            offsets=tuple(start(f"rotor_speed_offset_{i}") for i in range(1, 5)),
            height_setpoint=start("height_setpoint"),
            tension_setpoint=start("tension_setpoint"),
        )


class PythonController:
    """The sampled law: at each sample s_j = start + j·T_s, with e = r − y,

        u = Ω_hover + K_p·e + I − K_d·(y − y_prev)/T_s        (y_prev = y at the first sample)
        Ω_i = clamp(u + offset_i, Ω_min, Ω_max)
        I += K_i·T_s·e  unless a rotor is clamped in the direction the error pushes (anti-windup)

    and the command of sample s_j is put out from s_j+1 on (no direct feed-through). Before the
    first sample the output is the clamped hover speed with zero errors and integral."""

    def __init__(self, settings: LawSettings, start_time: float = 0.0):
        self.s = settings
        self.start_time = start_time
        self.next_sample = 0
        self.integral = 0.0
        self.previous = None
        self.queue: list[tuple[int, dict]] = []
        speeds, high, low = self._clamp(settings.hover)
        self.output = {"rotor_speeds": speeds, "height_error": 0.0, "tension_error": 0.0,
                       "integral_action": 0.0, "saturated": high or low}

    def _clamp(self, u: float):
        s = self.s
        wanted = [u + o for o in s.offsets]
        high = any(w > s.rotor_max for w in wanted)
        low = any(w < s.rotor_min for w in wanted)
        return [min(max(w, s.rotor_min), s.rotor_max) for w in wanted], high, low

    def _time(self, j: int) -> float:
        return self.start_time + j * self.s.sample_period

    def _sample(self, uav_height: float, top_tension: float) -> dict:
        s = self.s
        height_error = s.height_setpoint - uav_height
        tension_error = s.tension_setpoint - top_tension
        if s.controlled == "height":
            error, measured = height_error, uav_height
        else:
            error, measured = tension_error, top_tension
        previous = measured if self.previous is None else self.previous
        self.previous = measured
        rate = (measured - previous) / s.sample_period
        integral_action = self.integral
        u = s.hover + s.kp * error + integral_action - s.kd * rate
        speeds, high, low = self._clamp(u)
        if not ((high and low) or (high and error > 0.0) or (low and error < 0.0)):
            self.integral += s.ki * s.sample_period * error
        return {"rotor_speeds": speeds, "height_error": height_error, "tension_error": tension_error,
                "integral_action": integral_action, "saturated": high or low}

    def do_step(self, t_end: float, uav_height: float, top_tension: float) -> None:
        """Advances to t_end with the measurements held since the last communication point."""
        tol = 1e-6 * self.s.sample_period  # communication points that are sums of steps
        while self._time(self.next_sample) < t_end - tol:
            self.queue.append((self.next_sample, self._sample(uav_height, top_tension)))
            self.next_sample += 1
        while self.queue and self._time(self.queue[0][0] + 1) <= t_end + tol:
            self.output = self.queue.pop(0)[1]


def run_fmpy(uav_fmu: str | Path = UAV_FMU, controller_fmu: str | Path = CONTROLLER_FMU,
             h: float = STEP, stop: float = STOP, gust_start: float = GUST_START,
             open_loop: bool = False) -> dict[str, np.ndarray]:
    """The scenario in fmpy. `open_loop`: the rotor speeds stay at the hover speed (no controller
    in the loop); height_error is then setpoint − uav_y at t_k."""
    from fmpy import read_model_description, simulate_fmu

    settings = LawSettings.from_fmu(controller_fmu)
    settings.height_setpoint = static_height(uav_fmu, gust_start, settings.hover)
    controller = PythonController(settings, start_time=0.0)
    n = n_steps(h, stop)
    rotor = [controller.output["rotor_speeds"][0]]
    herr = [controller.output["height_error"]]
    tension: list[float] = []  # after t_0 (whose row the recorder takes after initialization)
    md = read_model_description(str(uav_fmu))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    vrs = [vr[name] for name in ROTORS]

    def step_finished(t: float, recorder) -> bool:
        names = [c[0] for c in recorder.cols]  # the recorder's columns are in value-reference order
        previous = recorder.rows[-2]            # t_k (rows[-1] is t_k+1, just recorded)
        controller.do_step(t, previous[names.index("uav_y")], previous[names.index("top_tension")])
        out = controller.output
        recorder.fmu.setReal(vrs, out["rotor_speeds"])
        # top_tension depends directly on the rotor speeds: record it with the new ones, as Ecos
        # does (it transfers the connections before the values can be read).
        tension.append(recorder.fmu.getReal([vr["top_tension"]])[0])
        rotor.append(out["rotor_speeds"][0])
        herr.append(out["height_error"])
        return True

    start = {"gust_start": float(gust_start)}
    for name, value in zip(ROTORS, controller.output["rotor_speeds"]):
        start[name] = float(value)
    r = simulate_fmu(str(uav_fmu), start_values=start, stop_time=n * h, output_interval=h,
                     output=["uav_y", "top_tension"],
                     step_finished=None if open_loop else step_finished)
    if len(r) != n + 1:
        raise RuntimeError(f"fmpy returned {len(r)} rows, expected {n + 1}")
    if open_loop:
        rotor = [settings.hover] * (n + 1)
        herr = list(settings.height_setpoint - r["uav_y"])
        tension = list(r["top_tension"][1:])
    return as_result({"time": r["time"], "uav_y": r["uav_y"], "top_tension": [r["top_tension"][0]] + tension,
                      "rotor_speed_1": rotor, "height_error": herr})


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    add_scenario_arguments(p)
    p.add_argument("--open-loop", action="store_true", help="rotor speeds held at the hover speed")
    p.add_argument("--out", required=True, help="CSV file to write")
    a = p.parse_args(argv)
    t0 = _time.perf_counter()
    result = run_fmpy(a.uav, a.controller, a.step, a.stop, a.gust_start, a.open_loop)
    write_csv(a.out, result)
    err = np.max(np.abs(result["uav_y"][0] - result["uav_y"]))
    print(f"{a.out}: {len(result['time'])} rows in {_time.perf_counter() - t0:.2f} s; "
          f"max |uav_y - uav_y(0)| = {err:.6g} m")
    return 0


if __name__ == "__main__":
    sys.exit(main())

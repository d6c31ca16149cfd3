#!/usr/bin/env python3
"""Plots the closed-loop scenario (examples/closed_loop_case.py) against open loop: UAV height with
the setpoint, rotor speed and top tension against time, the gust interval shaded. Both runs are
fmpy with the Python controller (examples/closed_loop_fmpy.py), or the closed loop from a CSV of
any master (`--closed-csv`, e.g. from examples/closed_loop_ecospy.py).

    .venv/bin/python examples/plot_closed_loop.py [--out out/closed_loop.png] [--closed-csv FILE]
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
from closed_loop_case import REPO, add_scenario_arguments, read_csv  # noqa: E402
from closed_loop_fmpy import run_fmpy  # noqa: E402


def gust_duration(uav_fmu: str | Path) -> float:
    from fmpy import read_model_description

    md = read_model_description(str(uav_fmu))
    return float(next(v.start for v in md.modelVariables if v.name == "gust_period"))


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    add_scenario_arguments(p)
    p.add_argument("--closed-csv", default=None, help="closed-loop result CSV (default: run fmpy)")
    p.add_argument("--out", default=str(REPO / "out" / "closed_loop.png"))
    a = p.parse_args(argv)

    opened = run_fmpy(a.uav, a.controller, a.step, a.stop, a.gust_start, open_loop=True)
    closed = read_csv(a.closed_csv) if a.closed_csv else run_fmpy(a.uav, a.controller, a.step, a.stop,
                                                                   a.gust_start)
    setpoint = float(opened["uav_y"][0])  # the static height, the controller's setpoint
    gust = (a.gust_start, a.gust_start + gust_duration(a.uav))

    fig, axes = plt.subplots(3, 1, figsize=(9, 9), sharex=True)
    ax = axes[0]
    ax.plot(opened["time"], opened["uav_y"], label="open loop (482 rad/s)", color="tab:gray")
    ax.plot(closed["time"], closed["uav_y"], label="closed loop (TetherController)", color="tab:blue")
    ax.axhline(setpoint, color="k", ls="--", lw=0.8, label=f"setpoint {setpoint:.3f} m")
    ax.set_ylabel("uav_y (m)")
    ax.legend(loc="best", fontsize=8)
    ax = axes[1]
    ax.plot(opened["time"], opened["rotor_speed_1"], color="tab:gray", label="open loop")
    ax.plot(closed["time"], closed["rotor_speed_1"], color="tab:blue", label="closed loop")
    ax.set_ylabel("rotor speed (rad/s)")
    ax.legend(loc="best", fontsize=8)
    ax = axes[2]
    ax.plot(opened["time"], opened["top_tension"], color="tab:gray", label="open loop")
    ax.plot(closed["time"], closed["top_tension"], color="tab:blue", label="closed loop")
    ax.set_ylabel("top tension (N)")
    ax.set_xlabel("time (s)")
    ax.legend(loc="best", fontsize=8)
    for ax in axes:
        ax.axvspan(*gust, color="tab:orange", alpha=0.15, lw=0)
        ax.grid(True, alpha=0.3)
    axes[0].set_title(f"Tethered UAV, gust {gust[0]:g}-{gust[1]:g} s (shaded), h = {a.step:g} s")
    fig.tight_layout()
    out = Path(a.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=120)
    e_open = float(np.max(np.abs(setpoint - opened["uav_y"])))
    e_closed = float(np.max(np.abs(setpoint - closed["uav_y"])))
    print(f"{out}: max |setpoint - uav_y| open loop {e_open:.6g} m, closed loop {e_closed:.6g} m")
    return 0


if __name__ == "__main__":
    sys.exit(main())

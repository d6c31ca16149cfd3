"""Compares closed-loop runs of different masters column by column (same grid), prints the largest
differences and the closed-loop figures, and exits 1 when any two runs differ in uav_y by more than
the tolerance (relative, point by point).

Usage: compare_closed_loop.py [--rtol 1e-6] [--also NAME=run.csv] NAME=run.csv NAME=run.csv [...]
(`--also`: a run whose figures are printed but which is not compared, e.g. the open loop.)
The CSVs are those of examples/closed_loop/, closed_loop_ecospy.py and closed_loop_fmpy.py.
"""

from __future__ import annotations

import argparse
import itertools
import sys

import numpy as np

from closed_loop_case import read_csv

COMPARED = ["uav_y", "top_tension", "rotor_speed_1", "height_error"]


def settling_time(time: np.ndarray, error: np.ndarray, band: float) -> float | None:
    """The time from which |error| stays within band (None: it ends outside)."""
    outside = np.nonzero(np.abs(error) > band)[0]
    if len(outside) == 0:
        return float(time[0])
    last = outside[-1]
    return None if last == len(time) - 1 else float(time[last + 1])


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--rtol", type=float, default=1e-6)
    p.add_argument("--also", action="append", default=[], metavar="NAME=CSV")
    p.add_argument("runs", nargs="+", metavar="NAME=CSV")
    args = p.parse_args(argv)

    def load(items: list[str]) -> dict[str, dict[str, np.ndarray]]:
        return {name: read_csv(path) for name, _, path in (i.partition("=") for i in items)}

    runs, others = load(args.runs), load(args.also)
    worst = 0.0
    for (a, ra), (b, rb) in itertools.combinations(runs.items(), 2):
        if len(ra["time"]) != len(rb["time"]) or np.max(np.abs(ra["time"] - rb["time"])) > 1e-9:
            print(f"{a} and {b} are not on the same grid", file=sys.stderr)
            return 1
        parts = []
        for column in COMPARED:
            if column in ra and column in rb:
                d = np.abs(ra[column] - rb[column])
                rel = float(np.max(d / np.maximum(np.abs(rb[column]), 1e-300)))
                parts.append(f"{column} {np.max(d):.2e} ({rel:.1e} rel)")
                if column == "uav_y":
                    worst = max(worst, rel)
        print(f"{a} vs {b}: max |difference| " + ", ".join(parts))
    for name, r in {**runs, **others}.items():
        setpoint = r["uav_y"][0]  # the scenario holds the static height the UAV starts at
        error = r["uav_y"] - setpoint
        t = r["time"]
        figures = [f"max |height error| {np.max(np.abs(error)):.3f} m at {t[np.argmax(np.abs(error))]:.2f} s"]
        for band in (1.0, 0.25):
            s = settling_time(t, error, band)
            figures.append(f"within {band} m from {s:.2f} s" if s is not None else f"not within {band} m at the end")
        figures.append(f"final {error[-1]:+.4f} m")
        print(f"{name}: start height {setpoint:.6f} m; " + "; ".join(figures))
    if worst > args.rtol:
        print(f"uav_y differs by {worst:.2e} relative > {args.rtol:g}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())

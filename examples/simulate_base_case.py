#!/usr/bin/env python3
"""Simulates the paper's base case through the FMU with fmpy and writes a CSV and a PNG.

The base case is the FMU's defaults: Table 1, the mean wind 5 m/s plus the paper's gust (a single
1 - cos pulse of 6 m/s over 6 s from t = 0), rotor speeds 482 rad/s, the default tether model, over
the DefaultExperiment (0-120 s). Run by ./scripts/run-base-case.sh; by hand:

    .venv/bin/python examples/simulate_base_case.py [--fmu FILE] [--out DIR] [--stop T]
        [--interval H] [--set NAME=VALUE ...]

Writes DIR/base_case.csv (time and every output) and DIR/base_case.png (top tension and the UAV's
tangential/normal displacement u1(l), u2(l) against time), and prints the static state and the
extremes.

The lumped tether runs at 2 m segments (100 for the 200 m cable) unless `--set lumped_segments=N`
says otherwise: at the FMU's default 20 segments (the golden case, comparable with the paper's
discretisation) each 10 m segment's node striking the ground or lifting off jerks the tension by
up to 2 N (high-frequency rms 0.53 N over 10-36 s); 2 m segments bring it to 0.035 N, the converged
curve (docs/model.md section 6.5).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(Path(__file__).resolve().parent))
from fmu_selectors import selector_name, selector_value  # noqa: E402


def parse_args(argv: list[str]) -> argparse.Namespace:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--fmu", default=str(REPO / "target" / "fmu" / "TetheredUAV.fmu"))
    p.add_argument("--out", default=str(REPO / "out"), help="output directory (default: out/)")
    p.add_argument("--stop", type=float, default=None, help="stop time (default: the DefaultExperiment's)")
    p.add_argument("--interval", type=float, default=0.05, help="output interval = communication step (s)")
    p.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                   help="FMU start value (parameter or input), e.g. --set tether_model=galerkin "
                   "(a selector by its name or number)")
    return p.parse_args(argv)


# The segment length of the main job's lumped tether (m): the contact chatter bound of
# docs/model.md section 6.5 (high-frequency rms of top_tension under 0.1 N over 10-36 s).
RESOLVED_SEGMENT_LENGTH = 2.0


def resolved_segments(values: dict, variables: dict) -> int | None:
    """The segment count the main job sets: None when the run is not the lumped tether's or the
    user chose the count."""
    if "lumped_segments" in values or "lumped_segments" not in variables:
        return None
    tether = values.get("tether_model", variables["tether_model"].start)
    if selector_name(variables["tether_model"], tether) != "lumped":
        return None
    length = float(values.get("cable_length", variables["cable_length"].start))
    v = variables["lumped_segments"]
    wanted = int(np.ceil(length / RESOLVED_SEGMENT_LENGTH - 1e-9))
    return min(max(int(v.start), wanted), int(v.max))


def start_values(pairs: list[str], variables: dict) -> dict:
    values = {}
    for pair in pairs:
        name, sep, text = pair.partition("=")
        if not sep or name not in variables:
            sys.exit(f"--set {pair}: expected NAME=VALUE with a variable of the FMU")
        v = variables[name]
        if v.type == "Boolean":
            values[name] = text.strip().lower() in ("1", "true", "yes")
        elif v.type == "Integer":
            values[name] = selector_value(v, text)
        else:
            values[name] = float(text)
    return values


def write_csv(path: Path, result: np.ndarray) -> None:
    names = result.dtype.names
    with open(path, "w") as f:
        f.write(",".join(names) + "\n")
        for row in result:
            f.write(",".join(repr(float(row[n])) for n in names) + "\n")


def plot(path: Path, result: np.ndarray, title: str, gust: tuple[float, float] | None) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = result["time"]
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(10, 7), sharex=True, constrained_layout=True)
    ax1.plot(t, result["top_tension"], color="tab:red", lw=1.4, label="top tension (at the UAV)")
    if "bottom_tension" in result.dtype.names:
        ax1.plot(t, result["bottom_tension"], color="tab:gray", lw=1.0, ls="--",
                 label="bottom tension (at the anchor)")
    ax1.set_ylabel("cable tension [N]")
    ax1.legend(loc="upper right")
    ax2.plot(t, result["uav_tangential_displacement"], color="tab:blue", lw=1.4,
             label="tangential $u_1(l)$ (along the static cable)")
    ax2.plot(t, result["uav_normal_displacement"], color="tab:green", lw=1.4,
             label="normal $u_2(l)$")
    ax2.axhline(0.0, color="black", lw=0.6)
    ax2.set_ylabel("UAV displacement [m]")
    ax2.set_xlabel("time [s]")
    ax2.legend(loc="upper right")
    for ax in (ax1, ax2):
        ax.grid(True, alpha=0.3)
        if gust is not None:
            ax.axvspan(gust[0], gust[1], color="orange", alpha=0.15, lw=0)
    if gust is not None:
        ax1.text(gust[1], 0.97, " gust", transform=ax1.get_xaxis_transform(), va="top", ha="left",
                 color="darkorange")
    ax1.set_xlim(t[0], t[-1])
    fig.suptitle(title)
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv: list[str]) -> int:
    from fmpy import read_model_description, simulate_fmu

    args = parse_args(argv)
    md = read_model_description(args.fmu)
    variables = {v.name: v for v in md.modelVariables}
    values = start_values(args.set, variables)
    segments = resolved_segments(values, variables)
    if segments is not None:
        values["lumped_segments"] = segments
        print(f"lumped_segments = {segments} ({RESOLVED_SEGMENT_LENGTH:g} m segments, so that the "
              f"ground contact does not chatter; the FMU's default "
              f"{variables['lumped_segments'].start} with --set "
              f"lumped_segments={variables['lumped_segments'].start})")
    outputs = [v.name for v in md.modelVariables if v.causality == "output"]
    calculated = [v.name for v in md.modelVariables if v.causality == "calculatedParameter"]

    result = simulate_fmu(args.fmu, start_values=values, stop_time=args.stop,
                          output_interval=args.interval, output=outputs + calculated)

    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    csv, png = out / "base_case.csv", out / "base_case.png"
    write_csv(csv, result[["time"] + outputs])

    def param(name, default=None):
        if name in values:
            return values[name]
        v = variables.get(name)
        return v.start if v is not None and v.start is not None else default

    tether = param("tether_model", "?")
    v = variables.get("tether_model")
    if v is not None:
        tether = selector_name(v, tether) or tether
    detail = ""
    if tether == "lumped":
        detail = f", {param('lumped_segments', '?')} segments"
    elif tether == "galerkin":
        detail = f", {param('galerkin_modes', '?')}+{param('galerkin_modes', '?')} modes"
    gust_start, gust_period = float(param("gust_start", 0.0)), float(param("gust_period", 6.0))
    gust_amp = float(param("gust_amplitude", 6.0))
    title = (f"Tethered UAV, paper base case (Table 1): {tether} tether{detail}; wind "
             f"{float(param('wind_speed', 5.0)):g} m/s + {gust_amp:g} m/s gust over {gust_period:g} s")
    plot(png, result, title, (gust_start, gust_start + gust_period) if gust_amp != 0 else None)

    t = result["time"]
    print(f"Simulated {t[0]:g}-{t[-1]:g} s through {args.fmu} with fmpy "
          f"({len(t)} points, step {args.interval:g} s).")
    print(f"Model: {tether} tether{detail}.")
    if calculated:
        print("Static state (calculated parameters at initialization):")
        for name in calculated:
            var = variables[name]
            unit = var.unit or (var.declaredType.unit if var.declaredType is not None else "") or ""
            value = result[name][0]
            if var.type == "Boolean":
                print(f"  {name:34s} {'true' if value else 'false':>12s}")
            elif unit == "rad":
                print(f"  {name:34s} {float(value):12.5g} rad ({np.degrees(float(value)):.2f} deg)")
            else:
                print(f"  {name:34s} {float(value):12.5g} {unit}")
    print("Extremes over the run:")
    for name in ["top_tension", "bottom_tension", "uav_tangential_displacement",
                 "uav_normal_displacement", "uav_x", "uav_y", "cable_on_ground_length",
                 "cable_lowest_height"]:
        if name in result.dtype.names:
            unit = variables[name].unit or ""
            y = np.asarray(result[name], dtype=float)
            i, j = int(np.argmin(y)), int(np.argmax(y))
            print(f"  {name:34s} min {y[i]:10.4g} {unit:2s} at {t[i]:7.2f} s   "
                  f"max {y[j]:10.4g} {unit:2s} at {t[j]:7.2f} s")
    if "cable_slack" in result.dtype.names:
        slack = np.asarray(result["cable_slack"], dtype=bool)
        print(f"  cable slack at {100.0 * slack.mean():.1f} % of the communication points")
    print(f"Wrote {csv} and {png}")
    finite = all(np.all(np.isfinite(np.asarray(result[n], dtype=float))) for n in outputs)
    if not finite:
        print("ERROR: non-finite outputs", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

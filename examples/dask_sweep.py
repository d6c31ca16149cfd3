#!/usr/bin/env python3
"""The `tuav sweep` parameter sweep, run by simulating the FMU with fmpy on a Dask cluster.

Each grid point is one co-simulation of ``target/fmu/TetheredUAV.fmu`` (built by
``scripts/build-fmu.sh``) on a ``dask.distributed`` worker: a LocalCluster of two worker processes
by default, or any running scheduler with ``--scheduler tcp://host:8786``. The gathered CSV has
the columns, rows and number format of ``tuav sweep``'s ``sweep.csv`` for the same grid, so a
study can move from one machine (``tuav sweep``) to a cluster without changing its post-processing.
The files are identical text except the last digits of the ``*_freq`` columns (numpy's FFT
against rustfft) and the ``status`` text of a failed run (the FMU reports its own error);
``tests/python/test_dask_sweep.py`` checks it.

    python examples/dask_sweep.py --param cable_length=100:280:10 --model galerkin \\
        --set allow_unphysical_statics=1 --out sweep.csv

``turbulence`` as the first argument runs ``tuav turbulence``'s Monte Carlo over seeds instead: one
FMU co-simulation per turbulence seed on the workers, the per-seed mean, σ, min and max of the wind
at the UAV, the top tension and the displacements after ``--transient``, in the columns and format
of ``tuav turbulence``'s ``turbulence_runs.csv``, and the pooled statistics (mean, σ, extremes, the
mean of the per-run maxima, P(exceed mean + kσ)) of its ``turbulence_stats.csv`` (without the unit
column):

    python examples/dask_sweep.py turbulence --preset suspended --set wind_shear_exponent=0.14 \\
        --intensity 0.15 --spectrum von_karman --seeds 16 --t-end 600 --out turbulence_runs.csv

The metrics repeat ``crates/tuav/src/metrics.rs`` and ``spectrum.rs``: min, max, mean, range and the
dominant frequency (Hann window, one-sided amplitude spectrum, parabolic peak refinement) of the
outputs sampled every ``--output-step`` seconds from t = 0 to ``--t-end``, and the static state
``static_*`` the FMU reports as calculated parameters. Values are given as numbers (selectors
by their number, Booleans as 0/1).
"""

from __future__ import annotations

import argparse
import math
import os
import sys
from pathlib import Path

import numpy as np

STATS = ["min", "max", "mean", "range", "freq"]
#: ``tuav sweep``'s default metric columns (crates/tuav/src/metrics.rs, DEFAULT_METRICS).
DEFAULT_METRICS = [
    "static_top_tension", "static_bottom_tension", "static_uav_x", "static_uav_y",
    "static_lowest_height", "static_physical",
    "top_tension_min", "top_tension_max",
    "uav_tangential_displacement_min", "uav_tangential_displacement_max",
    "uav_normal_displacement_min", "uav_normal_displacement_max",
    "uav_x_min", "uav_x_max", "uav_y_min", "uav_y_max",
    "top_tension_freq", "uav_tangential_displacement_freq", "uav_normal_displacement_freq",
]
#: The presets of ``tether_model::Preset::build``, as changes to the FMU's defaults.
PRESETS = {
    "paper-base": {},
    "paper-tunnel": {
        "cable_length": 14.0, "cable_diameter": 0.0055, "cable_linear_density": 0.07912,
        "cable_elastic_modulus": 4.217e8, "uav_mass": 4.9, "gust_period": 1.0,
    },
    "suspended": {f"rotor_speed_{i}": 555.0 for i in range(1, 5)},
}
ROTORS = [f"rotor_speed_{i}" for i in range(1, 5)]


# ----------------------------------------------------------------------------------------------
# Numbers and grids as tuav writes and reads them
# ----------------------------------------------------------------------------------------------

def rust_float(v: float) -> str:
    """A float as Rust's `{:?}` writes it (shortest round trip, `1e-5`, `1e16`, `NaN`)."""
    v = float(v)
    if math.isnan(v):
        return "NaN"
    text = repr(v)
    if "e" in text:
        mantissa, exponent = text.split("e")
        text = f"{mantissa}e{int(exponent)}"
    return text


def csv_field(text: str) -> str:
    """A text field, quoted as tuav quotes it."""
    if any(c in text for c in ',"\n\r'):
        return '"' + text.replace('"', '""') + '"'
    return text


def parse_value(text: str) -> float:
    lowered = text.strip().lower()
    if lowered in ("true", "false"):
        return 1.0 if lowered == "true" else 0.0
    return float(text)


def parse_axis(text: str) -> tuple[str, list[float]]:
    """`name=start:stop:step` (stop included, the tolerance of crates/tuav/src/grid.rs) or `name=v1,v2`."""
    name, _, spec = text.partition("=")
    name, spec = name.strip(), spec.strip()
    if not name or not spec:
        raise SystemExit(f"'{text}' is not of the form name=value")
    if ":" in spec:
        start, stop, step = (parse_value(p) for p in spec.split(":"))
        if not (step > 0 and stop >= start):
            raise SystemExit(f"{text} is not a range: expected start:stop:step with step > 0")
        intervals = math.floor((stop - start) / step * (1.0 + 1e-12) + 1e-9)
        return name, [start + i * step for i in range(intervals + 1)]
    return name, [parse_value(v) for v in spec.split(",")]


def product(axes: list[tuple[str, list[float]]]) -> list[list[float]]:
    """The grid, first axis slowest (as tuav)."""
    points: list[list[float]] = [[]]
    for _, values in axes:
        points = [p + [v] for p in points for v in values]
    return points


# ----------------------------------------------------------------------------------------------
# Metrics (crates/tuav/src/metrics.rs, spectrum.rs)
# ----------------------------------------------------------------------------------------------

def dominant_frequency(x: np.ndarray, dt: float) -> float:
    n = len(x)
    if n < 4 or not dt > 0:
        return math.nan
    mean = sequential_sum(x) / n
    window = 0.5 * (1.0 - np.cos(2.0 * math.pi * np.arange(n) / (n - 1)))
    amplitude = 2.0 * np.abs(np.fft.fft((x - mean) * window))[: n // 2 + 1] / window.sum()
    df = 1.0 / (n * dt)
    largest = amplitude[1:].max() if len(amplitude) > 1 else 0.0
    if not largest > 0:
        return math.nan
    best_k, best_a = None, -1.0
    for k in range(1, len(amplitude) - 1):
        a = amplitude[k]
        if a > amplitude[k - 1] and a >= amplitude[k + 1] and a > best_a:
            best_k, best_a = k, a
    if best_k is None:
        return math.nan
    a, b, c = amplitude[best_k - 1], amplitude[best_k], amplitude[best_k + 1]
    denominator = a - 2.0 * b + c
    offset = min(0.5, max(-0.5, 0.5 * (a - c) / denominator)) if denominator != 0 else 0.0
    return (best_k + offset) * df


def sequential_sum(x) -> float:
    total = 0.0
    for v in x:
        total += float(v)
    return total


def metric_value(name: str, series: dict[str, np.ndarray], statics: dict[str, float],
                 dt: float) -> float:
    if name in statics:
        return statics[name]
    output, _, stat = name.rpartition("_")
    x = series[output]
    if stat == "min":
        return float(x.min())
    if stat == "max":
        return float(x.max())
    if stat == "mean":
        return sequential_sum(x) / len(x)
    if stat == "range":
        return float(x.max()) - float(x.min())
    return dominant_frequency(x, dt)


def fmu_variables(md) -> tuple[list, list]:
    """The output variables and the calculated parameters (the static state ``static_*``) of a
    model description read by fmpy, in modelDescription.xml order: the metrics' names come from
    the FMU, not from a copy here."""
    outputs = [v for v in md.modelVariables if v.causality == "output"]
    statics = [v for v in md.modelVariables if v.causality == "calculatedParameter"]
    return outputs, statics


def check_metric(name: str, outputs: list[str], statics: list[str]) -> None:
    if name in statics:
        return
    output, _, stat = name.rpartition("_")
    if output not in outputs or stat not in STATS:
        raise SystemExit(f"unknown metric '{name}'")


# ----------------------------------------------------------------------------------------------
# One grid point: one FMU co-simulation (runs on a Dask worker)
# ----------------------------------------------------------------------------------------------

_EXTRACTED: dict[str, str] = {}


def simulate_point(fmu_path: str, settings: dict[str, float], t_end: float, output_step: float,
                   metrics: list[str]) -> tuple[str, list[float]]:
    """Simulates the FMU at `settings` (parameters and inputs by name); returns (status, metrics)."""
    status, statics, series = simulate_series(fmu_path, settings, t_end, output_step)
    if status != "ok":
        return status, [math.nan] * len(metrics)
    return "ok", [metric_value(m, series, statics, output_step) for m in metrics]


def simulate_series(fmu_path: str, settings: dict[str, float], t_end: float, output_step: float
                    ) -> tuple[str, dict[str, float], dict[str, np.ndarray]]:
    """Simulates the FMU at `settings`; returns (status, the static state, the output series with
    the sample times under "time")."""
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave

    if fmu_path not in _EXTRACTED:  # once per worker process
        _EXTRACTED[fmu_path] = extract(fmu_path)
    md = read_model_description(fmu_path)
    variables = {v.name: v for v in md.modelVariables}
    outputs, static_variables = fmu_variables(md)
    real_outputs = [v for v in outputs if v.type == "Real"]
    boolean_outputs = [v for v in outputs if v.type == "Boolean"]
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=_EXTRACTED[fmu_path],
                    modelIdentifier=md.coSimulation.modelIdentifier, instanceName="sweep")
    try:
        fmu.instantiate()
        fmu.setupExperiment(startTime=0.0)
        for name, value in settings.items():
            v = variables[name]
            if v.type == "Real":
                fmu.setReal([v.valueReference], [float(value)])
            elif v.type == "Boolean":
                fmu.setBoolean([v.valueReference], [bool(value)])
            else:  # Integer (selectors too)
                fmu.setInteger([v.valueReference], [int(value)])
        try:
            fmu.enterInitializationMode()
            fmu.exitInitializationMode()
        except Exception as e:  # the model refused the case (statics, range)
            return f"refused by the FMU: {e}", {}, {}
        statics = {}
        for v in static_variables:
            statics[v.name] = (float(fmu.getBoolean([v.valueReference])[0])
                               if v.type == "Boolean" else fmu.getReal([v.valueReference])[0])
        reals = [v.valueReference for v in real_outputs]
        booleans = [v.valueReference for v in boolean_outputs]
        intervals = max(1, math.ceil(t_end / output_step - 1e-9))
        rows = []
        t_prev = 0.0
        for k in range(intervals + 1):
            t = min(k * output_step, t_end)  # crates/tuav/src/record.rs, TimeArgs::sample_time
            if k > 0:
                try:
                    fmu.doStep(currentCommunicationPoint=t_prev, communicationStepSize=t - t_prev)
                except Exception as e:
                    return f"simulation failed at t = {t_prev} s: {e}", {}, {}
            values = [t] + list(fmu.getReal(reals)) + [float(b) for b in fmu.getBoolean(booleans)]
            rows.append(values)
            t_prev = t
        fmu.terminate()
    finally:
        fmu.freeInstance()
    table = np.array(rows)
    series = {v.name: table[:, i + 1] for i, v in enumerate(real_outputs + boolean_outputs)}
    series["time"] = table[:, 0]
    return "ok", statics, series


# ----------------------------------------------------------------------------------------------
# The sweep
# ----------------------------------------------------------------------------------------------

def base_settings(preset: str, sets: list[str], model: str | None) -> dict[str, float]:
    settings = dict(PRESETS[preset])
    for text in sets:
        name, _, value = text.partition("=")
        if not value:
            raise SystemExit(f"'{text}' is not of the form name=value")
        name = name.strip()
        if name == "rotor_speed":
            settings.update({r: parse_value(value) for r in ROTORS})
        else:
            settings[name] = parse_value(value)
    if model is not None:
        settings["tether_model"] = {"lumped": 1.0, "galerkin": 2.0}[model]
    return settings


def run_sweep(client, fmu: str, axes, base: dict[str, float], t_end: float, output_step: float,
              metrics: list[str]) -> list[tuple[list[float], str, list[float]]]:
    points = product(axes)
    jobs = []
    for point in points:
        settings = dict(base)
        for (name, _), value in zip(axes, point):
            if name == "rotor_speed":
                settings.update({r: value for r in ROTORS})
            else:
                settings[name] = value
        jobs.append(client.submit(simulate_point, fmu, settings, t_end, output_step, metrics,
                                  pure=False))
    results = client.gather(jobs)
    return [(p, status, values) for p, (status, values) in zip(points, results)]


def write_csv(path: Path, axes, metrics: list[str], rows) -> None:
    with open(path, "w", newline="") as f:
        f.write(",".join([name for name, _ in axes] + ["status"] + metrics) + "\n")
        for point, status, values in rows:
            fields = [rust_float(v) for v in point] + [csv_field(status)]
            fields += [rust_float(v) for v in values]
            f.write(",".join(fields) + "\n")


# ----------------------------------------------------------------------------------------------
# The Monte Carlo over turbulence seeds (crates/tuav/src/turbulence.rs)
# ----------------------------------------------------------------------------------------------

#: ``tuav turbulence``'s signals (crates/tuav/src/turbulence.rs, SIGNALS).
TURBULENCE_SIGNALS = ["total_wind_speed", "top_tension", "uav_tangential_displacement",
                      "uav_normal_displacement", "uav_vertical_wind"]
SPECTRA = {"dryden": 1.0, "von_karman": 2.0}


def moments(x) -> list[float]:
    """mean, σ (population), min, max in tuav's summation order."""
    n = max(len(x), 1)
    mean = sequential_sum(x) / n
    variance = sequential_sum((float(v) - mean) * (float(v) - mean) for v in x) / n
    return [mean, math.sqrt(variance), float(min(x)), float(max(x))]


def simulate_seed(fmu_path: str, settings: dict[str, float], t_end: float, output_step: float,
                  transient: float) -> tuple[str, list[list[float]]]:
    """One seed: (status, the signals after the transient)."""
    status, _, series = simulate_series(fmu_path, settings, t_end, output_step)
    if status != "ok":
        return status, []
    times = series["time"]
    start = next((i for i, t in enumerate(times) if t >= transient), 0)
    return "ok", [[float(v) for v in series[s][start:]] for s in TURBULENCE_SIGNALS]


def pooled_statistics(runs: list[list[list[float]]]) -> list[list[float]]:
    """Per signal: mean, σ, min, max, mean of the per-run maxima, P(> mean + kσ), k = 1, 2, 3."""
    rows = []
    for i, _ in enumerate(TURBULENCE_SIGNALS):
        pooled = [v for run in runs for v in run[i]]
        mean, sigma, lo, hi = moments(pooled)
        mean_max = sequential_sum(moments(run[i])[3] for run in runs) / len(runs)
        exceed = [sum(1 for v in pooled if v > mean + k * sigma) / len(pooled) for k in (1.0, 2.0, 3.0)]
        rows.append([mean, sigma, lo, hi, mean_max, *exceed])
    return rows


def main_turbulence(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(description="tuav turbulence's Monte Carlo over seeds on Dask")
    parser.add_argument("--fmu", default="target/fmu/TetheredUAV.fmu")
    parser.add_argument("--set", action="append", default=[], metavar="NAME=VALUE")
    parser.add_argument("--preset", choices=sorted(PRESETS), default="paper-base")
    parser.add_argument("--model", choices=["lumped", "galerkin"])
    parser.add_argument("--intensity", type=float, default=0.15)
    parser.add_argument("--length-scale", type=float)
    parser.add_argument("--spectrum", choices=sorted(SPECTRA))
    parser.add_argument("--seeds", type=int, default=8)
    parser.add_argument("--first-seed", type=int, default=1)
    parser.add_argument("--transient", type=float, default=30.0)
    parser.add_argument("--t-end", type=float, default=300.0)
    parser.add_argument("--output-step", type=float, default=0.05)
    parser.add_argument("--scheduler")
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--out", type=Path, default=Path("turbulence_runs.csv"),
                        help="per-seed rows; the pooled statistics go beside it (*_stats.csv)")
    args = parser.parse_args(argv)
    if not os.path.exists(args.fmu):
        raise SystemExit(f"{args.fmu} not found: build it with scripts/build-fmu.sh")
    if not args.intensity > 0:
        raise SystemExit(f"--intensity = {args.intensity} is out of range: allowed > 0 and <= 2")
    if not 0 <= args.transient < args.t_end:
        raise SystemExit(f"--transient = {args.transient} is out of range: allowed >= 0 and < --t-end")
    if args.seeds < 1:
        raise SystemExit(f"--seeds = {args.seeds} is out of range: allowed >= 1")
    base = base_settings(args.preset, args.set, args.model)
    # as tuav turbulence: the gust off unless asked for
    if not any(t.split("=")[0].strip() == "gust_amplitude" for t in args.set):
        base["gust_amplitude"] = 0.0
    base["turbulence_intensity"] = args.intensity
    if args.length_scale is not None:
        base["turbulence_length_scale"] = args.length_scale
    if args.spectrum is not None:
        base["turbulence_spectrum"] = SPECTRA[args.spectrum]
    seeds = list(range(args.first_seed, args.first_seed + args.seeds))
    fmu = str(Path(args.fmu).resolve())

    from dask.distributed import Client, LocalCluster

    if args.scheduler:
        client, cluster = Client(args.scheduler), None
    else:
        cluster = LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True,
                               dashboard_address=None)
        client = Client(cluster)
    try:
        jobs = [client.submit(simulate_seed, fmu, {**base, "turbulence_seed": float(seed)}, args.t_end,
                              args.output_step, args.transient, pure=False) for seed in seeds]
        results = client.gather(jobs)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    with open(args.out, "w", newline="") as f:
        header = ["seed", "status"] + [f"{s}_{m}" for s in TURBULENCE_SIGNALS for m in ("mean", "sigma", "min", "max")]
        f.write(",".join(header) + "\n")
        for seed, (status, signals) in zip(seeds, results):
            values = [v for x in signals for v in moments(x)] if status == "ok" else [math.nan] * 4 * len(TURBULENCE_SIGNALS)
            f.write(",".join([rust_float(seed), csv_field(status if status == "ok" else f"failed: {status}")]
                             + [rust_float(v) for v in values]) + "\n")
    ok = [signals for status, signals in results if status == "ok"]
    stats_path = args.out.with_name(args.out.stem + "_stats.csv")
    if ok:
        with open(stats_path, "w", newline="") as f:
            f.write("signal,mean,sigma,min,max,mean_run_max,p_exceed_1sigma,p_exceed_2sigma,p_exceed_3sigma\n")
            for name, row in zip(TURBULENCE_SIGNALS, pooled_statistics(ok)):
                f.write(",".join([name] + [rust_float(v) for v in row]) + "\n")
    print(f"{len(seeds)} seeds ({len(seeds) - len(ok)} failed); wrote {args.out} and {stats_path}")
    return 0 if ok else 1


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    if argv[:1] == ["turbulence"]:
        return main_turbulence(argv[1:])
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--fmu", default="target/fmu/TetheredUAV.fmu",
                        help="the FMU (scripts/build-fmu.sh builds it)")
    parser.add_argument("--param", action="append", required=True, metavar="NAME=GRID",
                        help="swept parameter: name=start:stop:step or name=v1,v2 (repeatable)")
    parser.add_argument("--set", action="append", default=[], metavar="NAME=VALUE")
    parser.add_argument("--preset", choices=sorted(PRESETS), default="paper-base")
    parser.add_argument("--model", choices=["lumped", "galerkin"])
    parser.add_argument("--metric", action="append", default=[], metavar="NAME")
    parser.add_argument("--t-end", type=float, default=300.0)
    parser.add_argument("--output-step", type=float, default=0.05)
    parser.add_argument("--scheduler", help="address of a running Dask scheduler "
                        "(default: a LocalCluster of --workers processes)")
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--out", type=Path, default=Path("sweep.csv"))
    args = parser.parse_args(argv)

    if not os.path.exists(args.fmu):
        raise SystemExit(f"{args.fmu} not found: build it with scripts/build-fmu.sh")
    metrics = args.metric or DEFAULT_METRICS
    from fmpy import read_model_description

    outputs, statics = fmu_variables(read_model_description(args.fmu))
    for m in metrics:
        check_metric(m, [v.name for v in outputs], [v.name for v in statics])
    axes = [parse_axis(p) for p in args.param]
    base = base_settings(args.preset, args.set, args.model)
    fmu = str(Path(args.fmu).resolve())

    from dask.distributed import Client, LocalCluster

    if args.scheduler:
        client, cluster = Client(args.scheduler), None
    else:
        cluster = LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True,
                               dashboard_address=None)
        client = Client(cluster)
    try:
        rows = run_sweep(client, fmu, axes, base, args.t_end, args.output_step, metrics)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    write_csv(args.out, axes, metrics, rows)
    failed = sum(1 for _, status, _ in rows if status != "ok")
    print(f"{len(rows)} runs ({failed} failed); wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

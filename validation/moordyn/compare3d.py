#!/usr/bin/env python3
"""The rigid-body UAV on the 3-D lumped tether against MoorDyn-C in three dimensions (issue 25).

MoorDyn is three-dimensional; `compare.py` compares the planar model in the vertical plane. Here
the Rust side is `uav_dynamics = 2` (the rigid body on the 3-D cable, docs/model.md §15, §17, run by
`cargo run --release -p tether-model --example spatial_case`), the wind from 0° (along x), and the
paper's gust arriving along the wind (`gust_direction = 0`) or across it (`gust_direction = 90°`,
a crosswind gust along +z). For each case the script

1. runs the Rust model (RK4 at dt), which writes its parameters, static state and time series;
2. builds the same MoorDyn line as `compare.py` (one line of N segments in air, buoyancy cancelled,
   the seabed as the frictionless ground, the UAV as a coupled point); our axes (x, y up, z) are
   MoorDyn's (X, Z − depth, Y);
3. integrates the UAV in this script by velocity Verlet in 3-D with the rigid body's loads at its trim
   attitude (roll 0, pitch −φ, yaw 0): eq (16) per rotor with the world wind W along the thrust axis
   n = (sin φ, cos φ, 0), body drag ½ ρ C_D A a|a| along body x = (cos φ, −sin φ, 0) and body y = +z
   separately (a the air relative to the UAV), the weight. With the tether at the centre of mass and
   equal rotor speeds nothing turns the rigid body (docs/model.md §15.4), so its attitude stays the
   trim's and these are its loads: the script checks the Rust run's roll and pitch stay there;
4. relaxes MoorDyn to its static state at the mean wind (as `compare.py`), runs the gust, and
   compares the static state, the top-tension extremes and the UAV-position extremes.

With `--bench` it also runs `cargo bench -p tether-model --bench lumped -- spatial` (RK4 at the same dt:
the 3-D cable alone, like for like with MoorDyn's line step, and the whole rigid-body system) and sets
both CPU times per step beside MoorDyn's own.

    .venv/bin/python validation/moordyn/compare3d.py --cases suspended --segments 20 --t-end 30
    validation/moordyn/run.sh          # runs this too and writes docs/validation.md
"""

import argparse
import json
import math
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import compare  # noqa: E402
from compare import DEPTH, REPO, Loads, moordyn_input, rel  # noqa: E402


def md_coords(r):
    """Our (x, y up, z) as MoorDyn's (X, Y, Z up) with the seabed at Z = -DEPTH."""
    return [r[0], r[2], r[1] - DEPTH]


def our_coords(m):
    return [m[0], m[2] + DEPTH, m[1]]


class Uav3:
    """The rigid body's loads at its trim attitude (yaw 0) in 3-D (crates/tether-model/src/spatial/body.rs
    with rotor_model = 1, eq 16)."""

    def __init__(self, p, rotor_speeds):
        self.p = p
        self.loads = Loads(p, rotor_speeds)
        self.rotor_speeds = rotor_speeds
        s, c = math.sin(p["pitch_angle"]), math.cos(p["pitch_angle"])
        self.n = np.array([s, c, 0.0])
        self.bx = np.array([c, -s, 0.0])
        self.by = np.array([0.0, 0.0, 1.0])

    def wind(self, t, height, gust=True):
        """The wind vector at time t and height: f(z) mean along x, the gust turned by gust_direction."""
        p = self.p
        g = self.loads.gust(t) if gust else 0.0
        psi = p["gust_direction"]
        along, across = (g, 0.0) if psi == 0.0 else (g * math.cos(psi), g * math.sin(psi))
        return np.array([self.loads.profile(height) * self.loads_mean + along, 0.0, across])

    def force(self, w, v):
        """Rotors, body drag and weight on the UAV moving at v in the wind w (world, N)."""
        p = self.p
        rho, area = p["air_density"], p["propeller_area"]
        lift = 0.0
        for omega in self.rotor_speeds:
            vh = math.sqrt(p["lift_coefficient"] * omega * omega / (2.0 * rho * area))
            rad = w @ w + vh * vh - 2.0 * vh * (w @ self.n)
            lift += 2.0 * rho * area * vh * math.sqrt(max(rad, 0.0))
        air = w - v
        ax, ay = air @ self.bx, air @ self.by
        k = 0.5 * rho * p["uav_drag_area"]
        f = lift * self.n + k * ax * abs(ax) * self.bx + k * ay * abs(ay) * self.by
        f[1] -= p["uav_mass"] * p["gravity"]
        return f


class MoorDyn3:
    """The MoorDyn line with the UAV integrated here, in 3-D."""

    def __init__(self, meta, dt, work):
        import moordyn

        self.md = moordyn
        p = meta["parameters"]
        self.p, self.dt = p, dt
        self.n = int(p["lumped_segments"])
        self.l0 = p["cable_length"] / self.n
        self.uav = Uav3(p, meta["rotor_speeds"])
        self.uav.loads_mean = meta["wind_speed"]
        s = meta["statics"]
        guess = (s["uav_x"], s["uav_y"])
        path = work / f"md3_N{self.n}_dt{dt:g}_{abs(hash(json.dumps(meta['rotor_speeds']))) % 10000}.txt"
        path.write_text(moordyn_input(p, self.n, dt, guess))
        self.system = moordyn.Create(str(path))
        self.r = np.array([s["uav_x"], s["uav_y"], s["uav_z"]])
        self.v = np.zeros(3)
        if moordyn.Init(self.system, md_coords(self.r), [0.0, 0.0, 0.0]) != 0:
            raise RuntimeError("MoorDyn Init failed")
        moordyn.ExternalWaveKinInit(self.system)
        self.nkin = len(moordyn.ExternalWaveKinGetCoordinates(self.system))
        self.zero_kin = [[0.0, 0.0, 0.0] for _ in range(self.nkin)]
        self.point = moordyn.GetPoint(self.system, 2)
        self.line = moordyn.GetLine(self.system, 1)
        self.mass = p["uav_mass"] + moordyn.GetPointM(self.point)[0][0]
        self.f_line = self._force(moordyn.GetPointForce(self.point))
        self.t = 0.0
        self.step_seconds, self.steps = 0.0, 0

    @staticmethod
    def _force(f):
        return np.array([f[0], f[2], f[1]])

    def set_wind(self, t, gust):
        if self.uav.loads.uniform():
            w = self.uav.wind(t, 0.0, gust)
            speeds = [[w[0], w[2], w[1]]] * self.nkin
        else:
            coords = self.md.ExternalWaveKinGetCoordinates(self.system)
            speeds = []
            for c in coords:
                w = self.uav.wind(t, c[2] + DEPTH, gust)
                speeds.append([w[0], w[2], w[1]])
        self.md.ExternalWaveKinSet(self.system, speeds, self.zero_kin, self.t)

    def accel(self, t, v, dashpot, gust):
        f = self.uav.force(self.uav.wind(t, self.r[1], gust), v)
        return (self.f_line + f - dashpot * v) / self.mass

    def step(self, t, dashpot=0.0, gust=True):
        """One velocity-Verlet step of the UAV around one MoorDyn step (as compare.py's)."""
        dt = self.dt
        a = self.accel(t, self.v, dashpot, gust)
        vh = self.v + 0.5 * dt * a
        self.set_wind(t + 0.5 * dt, gust)
        start = time.thread_time()
        f = self.md.Step(self.system, md_coords(self.r), [vh[0], vh[2], vh[1]], self.t, dt)
        self.step_seconds += time.thread_time() - start
        self.steps += 1
        self.f_line = self._force(f)
        self.r = self.r + dt * vh
        a = self.accel(t + dt, vh + 0.5 * dt * a, dashpot, gust)
        self.v = vh + 0.5 * dt * a
        self.t += dt
        return a

    def nodes(self):
        pos, vel = [], []
        for i in range(self.n + 1):
            pos.append(our_coords(self.md.GetLineNodePos(self.line, i)))
            v = self.md.GetLineNodeVel(self.line, i)
            vel.append([v[0], v[2], v[1]])
        return np.array(pos), np.array(vel)

    def relax(self, t_max=900.0):
        dashpot = 2.0 * self.mass * 0.15
        residual = math.inf
        while self.t < t_max:
            for _ in range(int(round(1.0 / self.dt))):
                self.step(0.0, dashpot, gust=False)
            _, vel = self.nodes()
            vmax = np.max(np.linalg.norm(vel, axis=1))
            residual = np.linalg.norm(self.f_line + self.uav.force(self.uav.wind(0.0, self.r[1], False), self.v))
            if vmax < 1e-8 and residual < 1e-7:
                break
        self.relax_time, self.relax_residual = self.t, residual
        pos, _ = self.nodes()
        return {"uav": self.r.copy(), "top_segment": top_segment(self.p, pos, self.l0)}

    def run_gust(self, t_end, sample):
        self.step_seconds, self.steps = 0.0, 0
        m = self.p["uav_mass"]
        rows = []
        every = int(round(sample / self.dt))

        def record(tg, a):
            f = self.uav.force(self.uav.wind(tg, self.r[1]), self.v)
            rows.append((tg, np.linalg.norm(m * a - f), *self.r))

        record(0.0, self.accel(0.0, self.v, 0.0, False))
        for k in range(int(round(t_end / self.dt))):
            a = self.step(k * self.dt)
            if (k + 1) % every == 0:
                record((k + 1) * self.dt, a)
        self.gust_us_per_step = 1e6 * self.step_seconds / max(self.steps, 1)
        substeps, calls = 40, 100
        start = time.thread_time()
        for _ in range(calls):
            self.md.Step(self.system, md_coords(self.r), [0.0, 0.0, 0.0], self.t, substeps * self.dt)
            self.t += substeps * self.dt
        self.internal_us_per_step = 1e6 * (time.thread_time() - start) / (calls * substeps)
        arr = np.array(rows)
        return {k: arr[:, i] for i, k in enumerate(["t", "top_tension", "uav_x", "uav_y", "uav_z"])}


def top_segment(p, pos, l0):
    """The top segment's axial force at rest, EA strain (both models)."""
    ea = p["cable_elastic_modulus"] * math.pi * p["cable_diameter"] ** 2 / 4.0
    strain = np.linalg.norm(pos[-1] - pos[-2]) / l0 - 1.0
    return max(ea * strain, 0.0)


def run_rust(preset, segments, dt, t_end, sample, work, settings):
    tag = f"{preset}_N{segments}_dt{dt:g}_{abs(hash(settings)) % 10000}"
    csv, js = work / f"rust3_{tag}.csv", work / f"rust3_{tag}.json"
    cmd = ["cargo", "run", "--release", "--quiet", "-p", "tether-model", "--example", "spatial_case", "--",
           "--preset", preset, "--segments", str(segments), "--dt", repr(dt), "--t-end", repr(t_end),
           "--sample", repr(sample), "--csv", str(csv), "--json", str(js)]
    for s in settings:
        cmd += ["--set", s]
    subprocess.run(cmd, cwd=REPO, check=True)
    return json.loads(js.read_text()), np.genfromtxt(csv, delimiter=",", names=True)


def extremes(d):
    return {"T_min": float(np.min(d["top_tension"])), "T_max": float(np.max(d["top_tension"])),
            "x_min": float(np.min(d["uav_x"])), "x_max": float(np.max(d["uav_x"])),
            "y_min": float(np.min(d["uav_y"])), "y_max": float(np.max(d["uav_y"])),
            "z_peak": float(np.max(np.abs(d["uav_z"])))}


def run_case(preset, segments, dt, t_end, sample, work, gust_direction_deg):
    settings = (f"gust_direction={math.radians(gust_direction_deg)!r}",)
    meta, rust = run_rust(preset, segments, dt, t_end, sample, work, settings)
    md = MoorDyn3(meta, dt, work)
    md_static = md.relax()
    series = md.run_gust(t_end, sample)
    l0 = meta["parameters"]["cable_length"] / segments
    nodes = np.array(meta["static_nodes"])
    rust_series = {k: rust[k] for k in ["t", "top_tension", "uav_x", "uav_y", "uav_z"]}
    s = meta["statics"]
    return {"preset": preset, "segments": segments, "dt": dt, "gust_direction": gust_direction_deg,
            "rust_static": {"uav": [s["uav_x"], s["uav_y"], s["uav_z"]],
                            "top_segment": top_segment(meta["parameters"], nodes, l0)},
            "md_static": {"uav": list(md_static["uav"]), "top_segment": md_static["top_segment"]},
            "rust": extremes(rust_series), "md": extremes(series),
            "attitude_drift": float(max(np.max(np.abs(rust["uav_roll"])),
                                        np.max(np.abs(rust["uav_pitch"] + meta["parameters"]["pitch_angle"])))),
            "md_internal_us_per_step": md.internal_us_per_step, "md_us_per_step": md.gust_us_per_step,
            "relax": (md.relax_time, md.relax_residual)}


KEYS = [("T_min", "top tension min (N)"), ("T_max", "top tension max (N)"),
        ("x_min", "UAV x min (m)"), ("x_max", "UAV x max (m)"), ("y_min", "UAV y min (m)"),
        ("y_max", "UAV y max (m)"), ("z_peak", "max abs UAV z (m)")]


def bench():
    """`cargo bench -p tether-model --bench lumped -- spatial`: its lines, {(preset, N): µs per step} of the
    whole system (`spatial` lines) and of the cable alone (`spatial-line` lines), one run."""
    out = subprocess.run(["cargo", "bench", "--quiet", "-p", "tether-model", "--bench", "lumped", "--", "spatial"],
                         cwd=REPO, check=True, capture_output=True, text=True).stdout
    lines = [line for line in out.splitlines() if line.startswith("spatial")]
    cpu = {"spatial": {}, "spatial-line": {}}
    for line in lines:
        m = re.match(r"(spatial|spatial-line) (\S+) .*N=(\d+) dt=\S+: ([0-9.]+) us/step CPU", line)
        if m:
            cpu[m.group(1)][(m.group(2), int(m.group(3)))] = float(m.group(4))
    return lines, cpu


def fmt_table(results, bench_lines, bench_cpu):
    out = ["Regenerate with `validation/moordyn/run.sh` (or `.venv/bin/python validation/moordyn/compare3d.py "
           "--write-doc`).\n", "### Static state, wind from 0° (MoorDyn: dynamic relaxation)\n",
           "| case | N | quantity | this model | MoorDyn | difference |", "|---|---|---|---|---|---|"]
    for r in results:
        if r["gust_direction"] != 0:
            continue
        a, b = r["rust_static"], r["md_static"]
        out.append(f"| {r['preset']} | {r['segments']} | top-segment tension (N) | {a['top_segment']:.5f} | "
                   f"{b['top_segment']:.5f} | {100 * rel(a['top_segment'], b['top_segment']):.4f} % |")
        d = math.dist(a["uav"], b["uav"])
        out.append(f"| {r['preset']} | {r['segments']} | UAV position (m) | ({a['uav'][0]:.4f}, {a['uav'][1]:.4f}, "
                   f"{a['uav'][2]:.4f}) | ({b['uav'][0]:.4f}, {b['uav'][1]:.4f}, {b['uav'][2]:.4f}) | {d:.2e} m |")
    out += ["", "### The paper's gust along the wind (0°) and across it (90°)\n",
            "| case | N | gust from | quantity | this model | MoorDyn | difference |", "|---|---|---|---|---|---|---|"]
    for r in results:
        for key, label in KEYS:
            a, b = r["rust"][key], r["md"][key]
            # along the wind nothing leaves the plane: |z| is zero in both
            difference = "-" if max(abs(a), abs(b)) < 1e-9 else f"{100 * rel(a, b):.3f} %"
            out.append(f"| {r['preset']} | {r['segments']} | {r['gust_direction']:g}° | {label} | {a:.4f} | {b:.4f} | "
                       f"{difference} |")
    drift = max(r["attitude_drift"] for r in results)
    out += ["", f"The rigid body's roll and pitch stay the trim's within {drift:.1e} rad in every run (nothing "
            "turns it: the tether at its centre of mass, equal rotor speeds), so the fixed-attitude loads the "
            "script integrates for MoorDyn's coupled point are the rigid body's.\n"]
    if bench_cpu:
        out += ["### CPU time per RK4 step (same machine, same run)\n",
                "This model, RK4 at dt = 0.0025 s, 120 s of the gust, `cargo bench -p tether-model --bench lumped -- "
                "spatial`, both in one run: the 3-D cable alone (`spatial-line`: the free nodes with the attachment "
                "point held at its static place, the kernel and the wind at the nodes; what MoorDyn's internal line "
                "step computes, like for like) and the whole system (`spatial`: cable, rigid body, rotors, the "
                "simulation's checks). MoorDyn-C: per internal RK4 step of the line alone (its coupled point held "
                "still) when one `moordyn.Step` call makes 40.\n",
                "| case | N | this model, cable alone (µs) | this model, whole system (µs) | MoorDyn per internal step (µs) "
                "| MoorDyn / cable alone | MoorDyn / whole system |",
                "|---|---|---|---|---|---|---|"]
        for r in results:
            key = (r["preset"], r["segments"])
            line, whole = bench_cpu["spatial-line"].get(key), bench_cpu["spatial"].get(key)
            if line is None or whole is None or r["gust_direction"] != 0:
                continue
            md = r["md_internal_us_per_step"]
            out.append(f"| {r['preset']} | {r['segments']} | {line:.2f} | {whole:.2f} | {md:.2f} | {md / line:.1f} | "
                       f"{md / whole:.1f} |")
        out += ["", "```", *bench_lines, "```"]
    return "\n".join(out) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--cases", default="suspended,paper-base")
    ap.add_argument("--segments", default="20,50")
    ap.add_argument("--directions", default="0,90", help="gust directions relative to the wind (degrees)")
    ap.add_argument("--dt", type=float, default=0.0025)
    ap.add_argument("--t-end", type=float, default=120.0)
    ap.add_argument("--sample", type=float, default=0.0)
    ap.add_argument("--bench", action="store_true")
    ap.add_argument("--write-doc", action="store_true")
    ap.add_argument("--json", help="write the results to this file")
    ap.add_argument("--from-json", help="take the results from this file (--json) instead of running the cases")
    args = ap.parse_args()
    results = []
    if args.from_json:
        results = json.loads(Path(args.from_json).read_text())
    with tempfile.TemporaryDirectory() as tmp:
        for preset in [] if args.from_json else args.cases.split(","):
            for n in [int(s) for s in args.segments.split(",")]:
                for psi in [float(s) for s in args.directions.split(",")]:
                    results.append(run_case(preset, n, args.dt, args.t_end, args.sample or args.dt, Path(tmp), psi))
                    print(f"done {preset} N={n} gust from {psi:g}°", file=sys.stderr)
    if args.json:
        Path(args.json).write_text(json.dumps(results, indent=1, default=float))
    lines, cpu = bench() if args.bench else ([], {})
    section = fmt_table(results, lines, cpu)
    print(section)
    if args.write_doc:
        compare.write_doc(section, "moordyn-3d")


if __name__ == "__main__":
    main()

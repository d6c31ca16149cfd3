"""The main job's script (examples/simulate_base_case.py, run by scripts/run-base-case.sh) on a
short run: it writes a CSV equal to fmpy's result, a PNG, and a summary with the static state; its
lumped tether resolves the ground contact (docs/model.md section 6.5)."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
from fmpy import simulate_fmu

from conftest import REPO, case_start_values, fmu_outputs


def test_base_case_script_writes_csv_png_and_summary(fmu_path, tmp_path):
    args = [sys.executable, str(REPO / "examples" / "simulate_base_case.py"), "--fmu", fmu_path,
            "--out", str(tmp_path), "--stop", "8", "--interval", "0.1"]
    for name, value in case_start_values().items():
        args += ["--set", f"{name}={value}"]
    proc = subprocess.run(args, capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert proc.stderr == "", proc.stderr
    out = proc.stdout
    assert "Static state" in out and "Extremes over the run" in out, out
    assert "top_tension" in out
    # 2 m segments on the 200 m cable, said in the output
    assert "lumped_segments = 100 (2 m segments" in out, out

    csv = np.genfromtxt(tmp_path / "base_case.csv", delimiter=",", names=True)
    assert len(csv) == 81
    for name in fmu_outputs():
        assert name in csv.dtype.names, name
        assert np.all(np.isfinite(csv[name])), name
    ref = simulate_fmu(fmu_path, start_values=case_start_values(lumped_segments=100), stop_time=8.0,
                       output_interval=0.1)
    for name in fmu_outputs():
        np.testing.assert_array_equal(csv[name], np.asarray(ref[name], dtype=float), err_msg=name)

    png = (tmp_path / "base_case.png").read_bytes()
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 20_000


def high_frequency_rms(time: np.ndarray, tension: np.ndarray, start: float, end: float) -> float:
    """The rms of the tension about its centred 1 s moving average over [start, end]."""
    dt = time[1] - time[0]
    half = int(round(0.5 / dt))
    kernel = np.ones(2 * half + 1) / (2 * half + 1)
    mean = np.convolve(tension, kernel, mode="same")
    window = (time >= start) & (time <= end)
    window[:half] = window[len(time) - half:] = False
    return float(np.sqrt(np.mean((tension[window] - mean[window]) ** 2)))


def test_the_main_job_tension_does_not_chatter(fmu_path, tmp_path):
    """Issue 30: the main job's top tension has a high-frequency rms under 0.1 N over 10-36 s, while
    the FMU's default 20 segments (the golden case) chatter at about 0.5 N as nodes touch down."""
    rms = {}
    for label, extra in (("main job", []), ("20 segments", ["--set", "lumped_segments=20"])):
        out = tmp_path / label.replace(" ", "_")
        args = [sys.executable, str(REPO / "examples" / "simulate_base_case.py"), "--fmu", fmu_path,
                "--out", str(out), "--stop", "40"] + extra
        proc = subprocess.run(args, capture_output=True, text=True, timeout=600)
        assert proc.returncode == 0, proc.stdout + proc.stderr
        csv = np.genfromtxt(out / "base_case.csv", delimiter=",", names=True)
        rms[label] = high_frequency_rms(csv["time"], csv["top_tension"], 10.0, 36.0)
        # the touchdowns happen: cable lies on the ground over the window
        window = (csv["time"] >= 10.0) & (csv["time"] <= 36.0)
        assert np.ptp(csv["cable_on_ground_length"][window]) > 40.0, label
    assert rms["main job"] < 0.1, rms
    assert rms["20 segments"] > 0.3, rms

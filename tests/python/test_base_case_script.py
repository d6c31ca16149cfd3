"""The main job's script (examples/simulate_base_case.py, run by scripts/run-base-case.sh) on a
short run: it writes a CSV equal to fmpy's result, a PNG, and a summary with the static state."""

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

    csv = np.genfromtxt(tmp_path / "base_case.csv", delimiter=",", names=True)
    assert len(csv) == 81
    for name in fmu_outputs():
        assert name in csv.dtype.names, name
        assert np.all(np.isfinite(csv[name])), name
    ref = simulate_fmu(fmu_path, start_values=case_start_values(), stop_time=8.0, output_interval=0.1)
    for name in fmu_outputs():
        np.testing.assert_array_equal(csv[name], np.asarray(ref[name], dtype=float), err_msg=name)

    png = (tmp_path / "base_case.png").read_bytes()
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 20_000

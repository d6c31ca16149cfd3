"""The README's examples work: its C program compiles against include/TetheredUAV.h, runs the FMU's
shared library and prints what fmpy computes; its Python snippet runs."""

from __future__ import annotations

import re
import shutil
import subprocess
import zipfile

import numpy as np
import pytest
from fmpy import simulate_fmu

from conftest import REPO

README = (REPO / "README.md").read_text()


def code_block(language: str) -> str:
    blocks = re.findall(rf"```{language}\n(.*?)```", README, flags=re.S)
    assert len(blocks) == 1, f"expected one ```{language} block in README.md, found {len(blocks)}"
    return blocks[0]


def test_readme_first_screen_has_the_two_commands():
    first_screen = "\n".join(README.splitlines()[:40])
    assert "./scripts/run-base-case.sh" in first_screen
    assert "./scripts/test.sh" in first_screen
    for fact in ["68.7 N", "56.9 N", "24.5 N", "not converged"]:
        assert fact in first_screen, fact
    assert "<!-- variables:begin -->" in README and "<!-- variables:end -->" in README


def test_readme_c_example_compiles_runs_and_matches_fmpy(fmu_path, tmp_path):
    gcc = shutil.which("gcc") or shutil.which("cc")
    assert gcc, "a C compiler is required"
    (tmp_path / "main.c").write_text(code_block("c"))
    with zipfile.ZipFile(fmu_path) as z:
        z.extract("binaries/linux64/TetheredUAV.so", tmp_path)
        description = z.read("modelDescription.xml").decode()
    guid = re.search(r'guid="([^"]+)"', description).group(1)
    lib = tmp_path / "binaries" / "linux64" / "TetheredUAV.so"
    build = subprocess.run(
        [gcc, "-std=c99", "-Wall", "-Wextra", "-Wno-unused-parameter", "-Werror",
         f"-I{REPO / 'include'}", "main.c", str(lib), f"-Wl,-rpath,{lib.parent}", "-o", "main"],
        cwd=tmp_path, capture_output=True, text=True,
    )
    assert build.returncode == 0, build.stderr
    run = subprocess.run([str(tmp_path / "main"), guid], capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stdout + run.stderr
    assert run.stderr == "", run.stderr  # the logger printed nothing: no error, no warning
    m = re.search(r"top tension (\S+) N, UAV height (\S+) m", run.stdout)
    assert m, run.stdout
    ref = simulate_fmu(fmu_path, stop_time=10.0, output_interval=0.01)
    assert float(m.group(1)) == pytest.approx(float(ref["top_tension"][-1]), abs=1e-3)
    assert float(m.group(2)) == pytest.approx(float(ref["uav_y"][-1]), abs=1e-3)

    # A wrong GUID is refused (the program's error path works too).
    bad = subprocess.run([str(tmp_path / "main"), "{not-the-guid}"], capture_output=True, text=True,
                         timeout=60)
    assert bad.returncode == 1 and "GUID" in bad.stderr


def test_readme_python_example_runs(fmu_path):
    code = code_block("python").replace('"target/fmu/TetheredUAV.fmu"', repr(fmu_path))
    namespace: dict = {}
    exec(compile(code, "README.md", "exec"), namespace)
    result = namespace["result"]
    assert result["time"][-1] == pytest.approx(10.0)
    assert np.all(np.isfinite(result["top_tension"]))


def test_readme_wind_example_runs(fmu_path):
    """The Wind section's example (a fence of its own, ```python wind) runs: a sheared turbulent
    field, so the horizontal wind at the UAV varies and is above the reference height's mean."""
    code = code_block("python wind").replace('"target/fmu/TetheredUAV.fmu"', repr(fmu_path))
    namespace: dict = {"simulate_fmu": simulate_fmu}
    exec(compile(code, "README.md", "exec"), namespace)
    result = namespace["result"]
    assert result["time"][-1] == pytest.approx(300.0)
    wind = result["total_wind_speed"]
    assert np.all(np.isfinite(result["top_tension"]))
    assert float(np.std(wind)) > 0.3, "turbulence reaches the UAV"
    assert float(np.mean(wind)) > 5.0, "the UAV flies above the 10 m reference height, in more wind"


def test_readme_numbers_are_the_fmus(fmu_path, capfd):
    """The first screen's numbers come from the FMU: the lift at rest, the lumped static state, and
    the rotor speed the Galerkin refusal asks for."""
    statics = ["static_uav_x", "static_uav_y", "static_on_ground_length"]
    r = simulate_fmu(fmu_path, stop_time=0.1, output_interval=0.1, output=["lift"] + statics)
    first_screen = "\n".join(README.splitlines()[:40])
    assert f"{float(r['lift'][0]):.1f} N of lift" in first_screen
    assert f"hovers {float(r['static_uav_y'][0]):.0f} m above" in first_screen
    assert f"{float(r['static_uav_x'][0]):.0f} m downwind" in first_screen
    assert f"{float(r['static_on_ground_length'][0]):.0f} m of the cable lie on the ground" in first_screen
    capfd.readouterr()
    with pytest.raises(Exception):
        simulate_fmu(fmu_path, start_values={"tether_model": 2}, stop_time=0.1)
    message = capfd.readouterr().out
    speed = re.search(r"rotor_speeds >= (\d+) rad/s", message)
    assert speed, message
    assert f"at least {speed.group(1)} rad/s" in first_screen

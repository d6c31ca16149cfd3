"""The lumped-mass tether against MoorDyn-C on the issue's two cases (N = 20, default dt, 120 s), and
Table 1 as printed in a sheared wind (issue 17).

Runs `cargo run --release -p tether-model --example lumped_case` and MoorDyn through validation/moordyn/compare.py
(about 10-20 s per case) and checks the issue's targets: static top-segment tension within 0.1 %,
static UAV position within 0.05 m, top-tension extremes and UAV peak displacements within 1 %.
"""

import json
import math
import sys
import tempfile
from pathlib import Path

import pytest

pytest.importorskip("moordyn")
sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "validation" / "moordyn"))
import compare  # noqa: E402


@pytest.mark.parametrize("preset", ["suspended", "paper-base"])
def test_lumped_model_agrees_with_moordyn(preset):
    with tempfile.TemporaryDirectory() as tmp:
        r = compare.run_case(preset, 20, 0.0025, 120.0, 0.0025, Path(tmp))
    a, b = r["rust_static"], r["md_static"]
    # MoorDyn really relaxed to rest (otherwise the static comparison means nothing)
    assert r["relax"][1] < 1e-6, r["relax"]
    assert compare.rel(a["top_segment"], b["top_segment"]) < 1e-3, (a, b)
    assert math.hypot(a["uav_x"] - b["uav_x"], a["uav_y"] - b["uav_y"]) < 0.05, (a, b)
    assert abs(a["on_ground"] - b["on_ground"]) < 0.5, (a, b)
    if preset == "paper-base":
        assert 110.0 < b["on_ground"] < 125.0, b
    # the gust moves the UAV by metres: the comparison is not of two resting systems
    assert r["md"]["u2_peak"] > 1.0 and r["md"]["T_max"] > 1.2 * r["md"]["T_min"], r["md"]
    for key in ["T_min", "T_max", "u1_peak", "u2_peak"]:
        assert compare.rel(r["rust"][key], r["md"][key]) < 1e-2, (key, r["rust"], r["md"])
    # `compare.py --json` writes these numbers (numpy values included) as plain JSON
    summary = json.loads(compare.summary_json([r]))[0]
    assert "rust_series" not in summary and "md_series" not in summary
    for key in ["T_min", "T_max", "u1_peak", "u2_peak"]:
        assert summary["md"][key] == float(r["md"][key]), (key, summary["md"])


def test_sheared_lumped_model_agrees_with_moordyn():
    """Table 1 as printed (partly on the ground) in a power-law profile, α = 0.14: MoorDyn gets the
    profile at every node's height (docs/model.md §14.1), the UAV loads the wind at the UAV's height.
    The static state and the gust response agree within 1 %: tension at both ends, UAV position and
    displacement, extremes over the gust."""
    shear = "wind_shear_exponent=0.14"
    with tempfile.TemporaryDirectory() as tmp:
        r = compare.run_case("paper-base", 20, 0.0025, 120.0, 0.0025, Path(tmp), (shear,))
    a, b = r["rust_static"], r["md_static"]
    assert r["relax"][1] < 1e-6, r["relax"]
    # the shear is on, and the harness's profile is the model's: the wind at the static UAV
    p = r["meta"]["parameters"]
    assert p["wind_shear_exponent"] == 0.14
    loads = compare.Loads(p, r["meta"]["rotor_speeds"])
    expected = loads.profile(a["uav_y"]) * r["meta"]["wind_speed"]
    assert abs(r["rust_wind"][0] - expected) < 1e-9, (r["rust_wind"][0], expected)
    assert expected > 1.3 * r["meta"]["wind_speed"]
    for key in ["top_segment", "bottom_tension"]:
        assert compare.rel(a[key], b[key]) < 1e-3, (key, a, b)
    assert math.hypot(a["uav_x"] - b["uav_x"], a["uav_y"] - b["uav_y"]) < 0.05, (a, b)
    assert abs(a["on_ground"] - b["on_ground"]) < 0.5, (a, b)
    assert r["md"]["u2_peak"] > 1.0 and r["md"]["T_max"] > 1.2 * r["md"]["T_min"], r["md"]
    for key in ["T_min", "T_max", "B_min", "B_max", "u1_peak", "u2_peak", "y_max", "x_min"]:
        assert compare.rel(r["rust"][key], r["md"][key]) < 1e-2, (key, r["rust"], r["md"])


def test_rigid_body_on_the_3d_tether_agrees_with_moordyn_in_a_crosswind_gust():
    """C139 (issue 25): the rigid body on the 3-D lumped tether (`uav_dynamics = 2`) against MoorDyn in
    3-D, N = 20, Table 1 at 555 rad/s: the static state in the wind from 0° and the paper's gust arriving
    from 90° (along +z). The UAV leaves the plane of the mean wind by metres; tension and UAV-position
    extremes agree within 1 %, and the rigid body keeps its trim attitude (the loads the script gives
    MoorDyn's coupled point are its loads)."""
    import compare3d

    with tempfile.TemporaryDirectory() as tmp:
        r = compare3d.run_case("suspended", 20, 0.0025, 120.0, 0.0025, Path(tmp), 90.0)
    a, b = r["rust_static"], r["md_static"]
    assert r["relax"][1] < 1e-6, r["relax"]
    assert compare.rel(a["top_segment"], b["top_segment"]) < 1e-3, (a, b)
    assert math.dist(a["uav"], b["uav"]) < 0.05, (a, b)
    assert abs(a["uav"][2]) < 1e-12, a  # the static state lies in the wind's vertical plane
    assert r["attitude_drift"] < 1e-9, r["attitude_drift"]
    assert r["md"]["z_peak"] > 10.0 and r["md"]["T_max"] > 1.2 * r["md"]["T_min"], r["md"]
    for key, _ in compare3d.KEYS:
        assert compare.rel(r["rust"][key], r["md"][key]) < 1e-2, (key, r["rust"], r["md"])

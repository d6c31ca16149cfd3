"""The FMI 3.0 FMUs (target/fmu/fmi3/, docs/model.md §13, checks C55-C59) in fmpy and the Rust
master: both validate;
they give the FMI 2.0 FMUs' trajectories on the same steps (base case, a Galerkin case, the closed
loop of the two FMUs); the cable-shape arrays cable_x, cable_y equal the library's own run bit for
bit, from the anchor to the UAV; the structural parameter cable_points sizes them."""

from __future__ import annotations

import subprocess
import zipfile

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi3 import FMU3Slave
from fmpy.validation import validate_fmu

from conftest import CONTROLLER_FMU, FMU, REPO

FMU3 = REPO / "target" / "fmu" / "fmi3" / "TetheredUAV.fmu"
CONTROLLER_FMU3 = REPO / "target" / "fmu" / "fmi3" / "TetherController.fmu"
GALERKIN = {"tether_model": 2, **{f"rotor_speed_{i}": 555.0 for i in range(1, 5)}}
SAME = 1e-12  # the bound; the runs below are in fact identical to the last bit


def scalar_outputs(path) -> list[str]:
    md = read_model_description(str(path))
    return [v.name for v in md.modelVariables if v.causality == "output" and not v.dimensions]


@pytest.mark.parametrize("path", [FMU3, CONTROLLER_FMU3], ids=["TetheredUAV", "TetherController"])
def test_fmi3_fmu_validates(path):
    assert path.is_file(), f"{path} is missing: run ./scripts/build-fmu.sh"
    assert validate_fmu(str(path)) == []
    md = read_model_description(str(path))
    assert md.fmiVersion == "3.0" and md.coSimulation is not None
    assert md.coSimulation.canHandleVariableCommunicationStepSize
    names = zipfile.ZipFile(path).namelist()
    assert f"binaries/x86_64-linux/{md.coSimulation.modelIdentifier}.so" in names, names
    assert not any(n.startswith("binaries/linux64") for n in names), "FMI 3.0 folder names only"


@pytest.mark.parametrize("fmi2,fmi3", [(FMU, FMU3), (CONTROLLER_FMU, CONTROLLER_FMU3)],
                         ids=["TetheredUAV", "TetherController"])
def test_fmi3_units_are_declared_types_with_the_fmi2_units(fmi2, fmi3):
    """Units come through <Float64Type name=".." unit=".."> and declaredType (docs/model.md §13.4):
    fmpy reports each Float64's unit as the FMI 2.0 description's, the type's name is its unit, and
    no variable carries a unit attribute of its own (which fmi-sim 0.7.0 refuses)."""
    two = {v.name: v for v in read_model_description(str(fmi2)).modelVariables}
    md = read_model_description(str(fmi3))
    assert {t.name: t.unit for t in md.typeDefinitions} == {t.unit: t.unit for t in md.typeDefinitions}
    checked = 0
    for v in md.modelVariables:
        if v.type != "Float64":
            continue
        assert v.unit is None, v.name
        unit = v.declaredType.unit if v.declaredType is not None else None
        if v.name in two:
            assert unit == two[v.name].unit, v.name
            checked += 1
    assert checked > 5
    assert next(v for v in md.modelVariables if v.name == "time").declaredType.unit == "s"
    if fmi3 == FMU3:
        assert next(v for v in md.modelVariables if v.name == "cable_x").declaredType.unit == "m"


@pytest.mark.parametrize("start", [{}, GALERKIN], ids=["lumped", "galerkin"])
def test_fmi3_gives_the_fmi2_trajectories(start):
    names = scalar_outputs(FMU)
    assert names == scalar_outputs(FMU3)
    a = simulate_fmu(str(FMU), start_values=start, stop_time=20.0, output_interval=0.05, output=names)
    b = simulate_fmu(str(FMU3), start_values=start, stop_time=20.0, output_interval=0.05, output=names)
    assert np.array_equal(a["time"], b["time"]) and len(a) == 401
    for name in names:
        diff = np.abs(a[name].astype(float) - b[name].astype(float))
        assert np.max(diff) <= SAME, name
    assert np.ptp(b["top_tension"]) > 1.0  # the gust moved it: not a trivial comparison


def library_run(reference_bin, out, start: dict, points: int, stop: float, step: float) -> np.ndarray:
    """The library's own run (crates/tether-model/examples/reference_run.rs) with the cable shape."""
    values = dict(start)
    rotor = values.pop("rotor_speed_1", 482.0)
    for i in range(2, 5):
        values.pop(f"rotor_speed_{i}", None)
    args = [str(reference_bin), "--out", str(out),
            "--stop", repr(stop), "--step", repr(step), "--rotor", repr(rotor),
            "--cable-points", str(points)]
    for name, value in values.items():
        args += ["--set", f"{name}={float(value)!r}"]
    subprocess.run(args, check=True)
    return np.genfromtxt(out, delimiter=",", names=True, dtype=np.float64)


# fmpy's recorder sizes an array from its dimension's start value, so cable_points keeps its default
# here; a non-default cable_points is read through fmpy's FMU3Slave in the next test.
@pytest.mark.parametrize("start,points", [({}, 21), (GALERKIN, 21)], ids=["lumped", "galerkin"])
def test_cable_shape_is_the_library_run_bit_for_bit(start, points, reference_bin, tmp_path):
    values = dict(start)
    if points != 21:
        values["cable_points"] = points  # a structural parameter, set before initialization
    r = simulate_fmu(str(FMU3), start_values=values, stop_time=8.0, output_interval=0.1,
                     output=["uav_x", "uav_y", "cable_x", "cable_y"])
    ref = library_run(reference_bin, tmp_path / "reference.csv", start, points, 8.0, 0.1)
    assert r["cable_x"].shape == (81, points)
    for axis in "xy":
        expected = np.column_stack([ref[f"cable_{axis}_{k}"] for k in range(points)])
        assert np.array_equal(r[f"cable_{axis}"], expected), axis
    assert np.all(r["cable_x"][:, 0] == 0.0) and np.all(r["cable_y"][:, 0] == 0.0)
    end = np.column_stack([r["cable_x"][:, -1], r["cable_y"][:, -1]])
    uav = np.column_stack([r["uav_x"], r["uav_y"]])
    assert np.array_equal(end, uav)  # lumped: the last node; Galerkin: the same end point and angle
    assert np.ptp(r["cable_y"][:, points // 2]) > 0.01  # the cable moves in the gust


def test_cable_points_is_structural_and_sizes_the_arrays(tmp_path):
    md = read_model_description(str(FMU3))
    vrs = {v.name: v.valueReference for v in md.modelVariables}
    fmu = FMU3Slave(guid=md.guid, unzipDirectory=extract(str(FMU3), str(tmp_path / "u")),
                    modelIdentifier=md.coSimulation.modelIdentifier, instanceName="u")
    fmu.instantiate()
    fmu.enterConfigurationMode()
    fmu.setUInt64([vrs["cable_points"]], [5])
    fmu.exitConfigurationMode()
    fmu.enterInitializationMode(startTime=0.0)
    fmu.exitInitializationMode()
    x = fmu.getFloat64([vrs["cable_x"]], nValues=5)
    assert len(x) == 5 and x[0] == 0.0 and x[-1] == fmu.getFloat64([vrs["uav_x"]])[0]
    with pytest.raises(Exception):
        fmu.getFloat64([vrs["cable_x"]], nValues=21)  # nValues must be the dimension
    with pytest.raises(Exception):
        fmu.setUInt64([vrs["cable_points"]], [9])  # not after initialization
    fmu.terminate()
    fmu.freeInstance()


def closed_loop(uav_path, controller_path, fmi3: bool, tmp_path, stop=20.0, h=0.01):
    """A Jacobi closed loop of the two FMUs through fmpy's low-level classes: uav_y, top_tension
    into the controller, its rotor speeds into the UAV, at every communication point."""
    slaves = []
    for name, path in (("uav", uav_path), ("ctrl", controller_path)):
        md = read_model_description(str(path))
        cls = FMU3Slave if fmi3 else FMU2Slave
        s = cls(guid=md.guid, unzipDirectory=extract(str(path), str(tmp_path / f"{name}{fmi3}")),
                modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
        s.instantiate()
        slaves.append((s, {v.name: v.valueReference for v in md.modelVariables}))
    (uav, u), (ctrl, c) = slaves
    get = (lambda s, vr: s.getFloat64(vr)) if fmi3 else (lambda s, vr: s.getReal(vr))
    put = (lambda s, vr, v: s.setFloat64(vr, v)) if fmi3 else (lambda s, vr, v: s.setReal(vr, v))
    for s in (uav, ctrl):
        if fmi3:
            s.enterInitializationMode(startTime=0.0, stopTime=stop)
        else:
            s.setupExperiment(startTime=0.0, stopTime=stop)
            s.enterInitializationMode()
    rotors = [f"rotor_speed_{i}" for i in range(1, 5)]
    put(ctrl, [c["height_setpoint"]], [get(uav, [u["static_uav_y"]])[0]])
    for s in (uav, ctrl):
        s.exitInitializationMode()
    rows = []
    n = int(round(stop / h))
    for k in range(n + 1):
        y, tension = get(uav, [u["uav_y"], u["top_tension"]])
        put(ctrl, [c["uav_height"], c["top_tension"]], [y, tension])
        command = get(ctrl, [c[r] for r in rotors])
        rows.append((k * h, y, tension, command[0]))
        if k == n:
            break
        put(uav, [u[r] for r in rotors], command)
        for s in (uav, ctrl):
            s.doStep(currentCommunicationPoint=k * h, communicationStepSize=h)
    for s, _ in slaves:
        s.terminate()
        s.freeInstance()
    return np.array(rows)


def test_closed_loop_fmi3_equals_fmi2(tmp_path):
    a = closed_loop(FMU, CONTROLLER_FMU, False, tmp_path)
    b = closed_loop(FMU3, CONTROLLER_FMU3, True, tmp_path)
    assert a.shape == b.shape == (2001, 4)
    assert np.max(np.abs(a - b)) <= SAME
    assert np.ptp(b[:, 3]) > 1.0  # the controller acted on the gust


def test_rust_master_runs_the_fmi3_closed_loop_as_fmi2(closed_loop_bin, tmp_path):
    """examples/closed_loop reads either standard's description: the closed loop of the two FMI 3.0
    FMUs writes the same CSV, to the last digit, as that of the two FMI 2.0 FMUs."""
    outputs = []
    for uav, controller, name in ((FMU, CONTROLLER_FMU, "fmi2"), (FMU3, CONTROLLER_FMU3, "fmi3")):
        out = tmp_path / f"{name}.csv"
        subprocess.run([str(closed_loop_bin), "--uav", str(uav), "--controller", str(controller),
                        "--stop", "20", "--out", str(out)], check=True, capture_output=True)
        outputs.append(out.read_text())
    assert outputs[0] == outputs[1]
    rows = np.genfromtxt(tmp_path / "fmi3.csv", delimiter=",", names=True)
    assert len(rows) == 2001 and np.ptp(rows["rotor_speed_1"]) > 1.0


def test_readme_fmi3_example_runs():
    """The README's FMI 3.0 example (its one ```py block) runs and gives what its comment says."""
    import re
    blocks = re.findall(r"```py\n(.*?)```", (REPO / "README.md").read_text(), flags=re.S)
    assert len(blocks) == 1
    code = blocks[0].replace('"target/fmu/fmi3/TetheredUAV.fmu"', repr(str(FMU3)))
    namespace: dict = {}
    exec(compile(code, "README.md", "exec"), namespace)
    assert namespace["r"]["cable_x"].shape == (201, 21)


@pytest.mark.parametrize("fmi2,fmi3", [(FMU, FMU3), (CONTROLLER_FMU, CONTROLLER_FMU3)],
                         ids=["TetheredUAV", "TetherController"])
def test_fmi3_fmu_carries_the_fmi2_library(fmi2, fmi3):
    """One library per model serves both standards (portable or native, whichever build-fmu.sh
    made): the FMI 3.0 archive's binary is the FMI 2.0 archive's, byte for byte."""
    name = read_model_description(str(fmi3)).coSimulation.modelIdentifier
    two = zipfile.ZipFile(fmi2).read(f"binaries/linux64/{name}.so")
    three = zipfile.ZipFile(fmi3).read(f"binaries/x86_64-linux/{name}.so")
    assert two == three and len(two) > 100_000

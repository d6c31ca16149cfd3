"""Runs in a pytest process of its own (scripts/test.sh): fmpy's native logger proxy keeps
process-wide state that these tests change with hostile callbacks, and a later test's FMU logging
through it crashed the interpreter (in fmpy, not in the FMU).

fmpy against the FMU's hardening: messages full of printf conversions (%s%n) reach fmpy's logger
as text through fmpy's native logger proxy (which formats the FMU's "%s" format with vsnprintf), a
refused instantiation (wrong GUID) raises cleanly, and a correct instance afterwards simulates.

The FMU is target/fmu/TetheredUAV.fmu from scripts/build-fmu.sh (built here if it is missing).
"""

from __future__ import annotations

import math
import os
import subprocess
from ctypes import byref
from pathlib import Path

import pytest

fmpy = pytest.importorskip("fmpy")
from fmpy import extract, read_model_description, simulate_fmu  # noqa: E402
from fmpy.fmi1 import FMICallException  # noqa: E402
from fmpy.fmi2 import (  # noqa: E402
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)

REPO = Path(__file__).resolve().parents[2]
TARGET = Path(os.environ.get("CARGO_TARGET_DIR", REPO / "target"))
FMU = TARGET / "fmu" / "TetheredUAV.fmu"


@pytest.fixture(scope="module")
def hardening_fmu(tmp_path_factory):
    if not FMU.exists():
        subprocess.run(["bash", str(REPO / "scripts" / "build-fmu.sh")], check=True, cwd=REPO)
    unzipdir = extract(str(FMU), str(tmp_path_factory.mktemp("fmu")))
    return unzipdir, read_model_description(str(FMU))


class Recorder:
    """A Python logger behind fmpy's native proxy, recording every message."""

    def __init__(self):
        self.records: list[tuple[str, int, str, str]] = []
        self.callbacks = fmi2CallbackFunctions()
        self.callbacks.logger = fmi2CallbackLoggerTYPE(self.log)
        self.callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(fmpy.calloc)
        self.callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(fmpy.free)
        from fmpy.logging import addLoggerProxy

        addLoggerProxy(byref(self.callbacks))

    def log(self, env, instance_name, status, category, message):
        self.records.append(
            (instance_name.decode(), status, category.decode(), message.decode())
        )

    def messages(self) -> str:
        return "\n".join(r[3] for r in self.records)


def slave(unzipdir, md, guid, name):
    return FMU2Slave(
        guid=guid,
        unzipDirectory=unzipdir,
        modelIdentifier=md.coSimulation.modelIdentifier,
        instanceName=name,
    )


def test_percent_messages_reach_fmpy_as_text_and_a_good_instance_runs(hardening_fmu):
    unzipdir, md = hardening_fmu
    rec = Recorder()

    wrong = slave(unzipdir, md, "%s%n%s%n-not-the-guid", "%s%n%x")
    with pytest.raises(Exception, match="instantiate"):
        wrong.instantiate(callbacks=rec.callbacks)
    assert "GUID '%s%n%s%n-not-the-guid'" in rec.messages(), rec.records
    assert all(r[0] == "%s%n%x" for r in rec.records), rec.records
    wrong.freeLibrary()

    good = slave(unzipdir, md, md.guid, "%n%n%s")
    good.instantiate(callbacks=rec.callbacks, loggingOn=True)
    rec.records.clear()
    with pytest.raises(FMICallException):
        good.setDebugLogging(True, ["%s%s%n%n"])
    assert "unknown log category '%s%s%n%n'" in rec.messages(), rec.records
    assert all(r[0] == "%n%n%s" for r in rec.records), rec.records

    good.setupExperiment(startTime=0.0)
    good.enterInitializationMode()
    good.exitInitializationMode()
    vrs = {v.name: v.valueReference for v in md.modelVariables}
    t = 0.0
    for _ in range(20):
        good.doStep(currentCommunicationPoint=t, communicationStepSize=0.05)
        t += 0.05
    values = good.getReal([vrs["top_tension"], vrs["uav_x"], vrs["uav_y"]])
    assert all(math.isfinite(v) for v in values), values
    with pytest.raises(FMICallException):
        good.setReal([vrs["wind_speed"]], [float("nan")])
    assert "wind_speed = NaN" in rec.messages(), rec.records[-3:]
    good.terminate()
    good.freeInstance()
    good.freeLibrary()


def test_fmpy_default_callbacks_survive_refusals(hardening_fmu):
    """fmpy's default callbacks with a hostile GUID and name. (fmpy's proxy keeps the Python logger
    it forwards to in one global, so which Python logger prints here depends on the tests before.)"""
    unzipdir, md = hardening_fmu
    wrong = slave(unzipdir, md, "%s%n%s%n", "%s%n")
    with pytest.raises(Exception, match="instantiate"):
        wrong.instantiate()
    wrong.freeLibrary()
    good = slave(unzipdir, md, md.guid, "%s%n")
    good.instantiate()
    good.setupExperiment(startTime=0.0)
    good.enterInitializationMode()
    good.exitInitializationMode()
    good.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.1)
    good.terminate()
    good.freeInstance()
    good.freeLibrary()


def test_simulate_fmu_with_debug_logging_through_the_proxy(hardening_fmu):
    rec = Recorder()
    result = simulate_fmu(
        str(FMU),
        stop_time=0.5,
        output_interval=0.05,
        debug_logging=True,
        logger=rec.log,
        output=["top_tension", "uav_x"],
    )
    assert len(result) >= 10
    assert all(math.isfinite(v) for row in result for v in (row[1], row[2]))
    # With debug logging on, every fmi2 call is logged: the messages went through the proxy.
    assert any(r[2] == "logFmiCalls" and r[3] == "fmi2DoStep" for r in rec.records), rec.records[:5]

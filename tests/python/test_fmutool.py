"""`fmutool -check` (fmu-manipulation-toolbox from PyPI): each FMU's modelDescription.xml validates
against the FMI 2.0 schema and passes its semantic checks."""

from __future__ import annotations

import re
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

from conftest import environment_for_tools

FMUTOOL = Path(sys.prefix) / "bin" / "fmutool"


def fmutool_check(fmu: str) -> subprocess.CompletedProcess:
    return subprocess.run(
        [str(FMUTOOL), "-input", fmu, "-check"],
        capture_output=True,
        text=True,
        env=environment_for_tools() | {"NO_COLOR": "1"},
        timeout=300,
    )


def _plain(text: str) -> str:
    return re.sub(r"\x1b\[[0-9;]*m", "", text)


@pytest.mark.parametrize("fmu_fixture", ["fmu_path", "controller_path"])
def test_fmutool_check_reports_compliant(fmu_fixture, request):
    proc = fmutool_check(request.getfixturevalue(fmu_fixture))
    out = _plain(proc.stdout + proc.stderr)
    assert proc.returncode == 0, out
    assert "compliant with FMI-2.0" in out, out
    bad = [line for line in out.splitlines() if line.startswith(("ERROR", "WARNING", "CRITICAL"))]
    assert not bad, "\n".join(bad)


def test_fmutool_check_rejects_a_broken_description(fmu_path, tmp_path):
    """The check is live: a misspelt causality (a schema violation) makes it fail with its
    documented exit code 7."""
    broken = tmp_path / "broken.fmu"
    with zipfile.ZipFile(fmu_path) as src, zipfile.ZipFile(broken, "w") as dst:
        for item in src.infolist():
            data = src.read(item.filename)
            if item.filename == "modelDescription.xml":
                text, n = re.subn(r'causality="input"', 'causality="inptu"', data.decode(), count=1)
                assert n == 1
                data = text.encode()
            dst.writestr(item, data)
    proc = fmutool_check(str(broken))
    assert proc.returncode == 7, _plain(proc.stdout + proc.stderr)

"""The portable Linux build (README, "Platforms"): the shared library inside each packaged `.fmu`
needs no glibc symbol above GLIBC_2.17 and no library beyond the manylinux2014 set, so it loads on
every Linux since 2014 (Ubuntu 14.04+, RHEL/CentOS 7+, SLES 12+); and it computes the same bits as
a build with the system's own linker, which is what `cargo test` and the library reference run.

The ELF facts come from binutils (`objdump -T`, `readelf -d`), which every gcc installation has.
"""

from __future__ import annotations

import os
import re
import subprocess
import sys
import zipfile
from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu

from conftest import CONTROLLER_FMU, FLIGHT_CONTROLLER_FMU, FMU, REPO

# manylinux2014 (PEP 599): the libraries a wheel may assume, and the newest symbol version of each
# namespace it may use.
ALLOWED_LIBRARIES = {
    "libc.so.6", "libm.so.6", "libpthread.so.0", "libdl.so.2", "librt.so.1", "libgcc_s.so.1",
    "ld-linux-x86-64.so.2",
}
NEWEST_VERSION = {"GLIBC": (2, 17), "GCC": (4, 8, 0)}
# What scripts/build-fmu.sh builds for (the suffix is the glibc version zig links against).
PORTABLE_TARGET = "x86_64-unknown-linux-gnu.2.17"

NATIVE_LIBRARIES = {
    FMU: REPO / "target" / "release" / "libtethered_uav_fmu.so",
    CONTROLLER_FMU: REPO / "target" / "release" / "libtether_controller.so",
}


def elf_dependencies(library: Path) -> tuple[list[str], list[str]]:
    """(NEEDED libraries, versioned undefined symbols as NAME@VERSION) of an ELF shared library."""
    dynamic = subprocess.run(["readelf", "-d", str(library)], capture_output=True, text=True, check=True)
    needed = re.findall(r"\(NEEDED\)\s+Shared library: \[([^\]]+)\]", dynamic.stdout)
    symbols = subprocess.run(["objdump", "-T", str(library)], capture_output=True, text=True, check=True)
    versioned = []
    for line in symbols.stdout.splitlines():
        # e.g. "0000000000000000      DF *UND*  0000000000000000 (GLIBC_2.34) pthread_key_create"
        m = re.search(r"\*UND\*\s+\S+\s+\(?([A-Z_]+_[0-9.]+|GLIBC_PRIVATE)\)?\s+(\S+)$", line)
        if m:
            versioned.append(f"{m.group(2)}@{m.group(1)}")
    return needed, versioned


def portability_problems(library: Path) -> list[str]:
    """What keeps `library` from loading on a manylinux2014 system (empty: nothing)."""
    needed, versioned = elf_dependencies(library)
    problems = [f"needs {lib}, outside the manylinux2014 set" for lib in needed
                if lib not in ALLOWED_LIBRARIES]
    for symbol in versioned:
        name, _, version = symbol.rpartition("@")
        namespace, _, number = version.rpartition("_")
        newest = NEWEST_VERSION.get(namespace)
        if newest is None or not re.fullmatch(r"[0-9.]+", number):
            problems.append(f"{symbol}: a symbol version manylinux2014 does not allow")
        elif tuple(int(x) for x in number.split(".")) > newest:
            problems.append(f"{symbol}: newer than {namespace}_{'.'.join(map(str, newest))}")
    return problems


def packaged_library(fmu: Path, tmp_path: Path) -> Path:
    md = read_model_description(str(fmu))
    name = f"binaries/linux64/{md.coSimulation.modelIdentifier}.so"
    with zipfile.ZipFile(fmu) as z:
        z.extract(name, tmp_path)
    return tmp_path / name


@pytest.mark.parametrize("fmu", [FMU, CONTROLLER_FMU, FLIGHT_CONTROLLER_FMU], ids=lambda p: p.stem)
def test_packaged_library_loads_on_every_manylinux2014_system(fmu, tmp_path):
    library = packaged_library(fmu, tmp_path)
    needed, versioned = elf_dependencies(library)
    assert "libc.so.6" in needed and versioned, "the ELF reading found the library's dependencies"
    assert portability_problems(library) == []


def test_the_check_catches_a_library_linked_against_this_machines_glibc():
    """The native build links against this machine's glibc (2.36 here): Rust std's
    pthread_key_create is pthread_key_create@GLIBC_2.34, which the check must name (this shows it
    can fail). (hypot@GLIBC_2.35 and pow@GLIBC_2.29 were the model's until it computed them with
    the pure-Rust libm, tether_model::numerics::math.)"""
    library = NATIVE_LIBRARIES[FMU]
    if not library.is_file():
        pytest.fail(f"{library} does not exist: scripts/build-fmu.sh builds it", pytrace=False)
    problems = portability_problems(library)
    glibc = subprocess.run(["ldd", "--version"], capture_output=True, text=True).stdout
    version = tuple(int(x) for x in re.search(r"(\d+)\.(\d+)", glibc).groups())
    if version >= (2, 34):
        assert any(p.startswith("pthread_key_create@GLIBC_2.34") for p in problems), problems


def native_fmu(fmu: Path, tmp_path: Path) -> Path:
    """`fmu` packaged again with the library cargo links with the system's linker."""
    packager = "package_fmu" if fmu == FMU else "package_controller_fmu"
    out = tmp_path / "native" / fmu.name
    subprocess.run([str(REPO / "target" / "release" / packager), str(NATIVE_LIBRARIES[fmu]), str(out)],
                   check=True)
    return out


def assert_bit_identical(a: np.ndarray, b: np.ndarray) -> None:
    assert a.dtype.names == b.dtype.names and len(a) == len(b)
    for name in a.dtype.names:
        x = np.ascontiguousarray(a[name], dtype=np.float64)
        y = np.ascontiguousarray(b[name], dtype=np.float64)
        assert np.array_equal(x.view(np.uint64), y.view(np.uint64)), f"{name} differs"


@pytest.mark.parametrize("start_values", [
    {},  # the base case: lumped, the paper's gust, 0-120 s
    {"tether_model": 2, "galerkin_modes": 8, **{f"rotor_speed_{i}": 555.0 for i in range(1, 5)}},
], ids=["lumped", "galerkin"])
def test_portable_and_native_builds_give_the_same_bits(tmp_path, start_values):
    native = native_fmu(FMU, tmp_path)
    runs = [simulate_fmu(str(f), start_values=start_values, stop_time=120.0, output_interval=0.05)
            for f in (FMU, native)]
    assert len(runs[0]) == 2401
    assert_bit_identical(*runs)


def test_portable_and_native_controllers_give_the_same_bits(tmp_path):
    native = native_fmu(CONTROLLER_FMU, tmp_path)
    t = np.arange(0.0, 20.0, 0.01)
    signals = np.zeros(len(t), dtype=[("time", float), ("uav_height", float), ("top_tension", float)])
    signals["time"] = t
    signals["uav_height"] = 40.0 + 3.0 * np.sin(0.7 * t)
    signals["top_tension"] = 20.0 + np.cos(1.3 * t)
    runs = [simulate_fmu(str(f), input=signals, stop_time=20.0, output_interval=0.01)
            for f in (CONTROLLER_FMU, native)]
    assert np.ptp(runs[0]["rotor_speed_1"]) > 10.0, "the controller acted"
    assert_bit_identical(*runs)


def test_a_panic_is_caught_in_code_linked_like_the_portable_build():
    """zig links its own unwinder instead of libgcc_s: the shell's boundary test that provokes a
    panic and catches it at the C boundary passes when zig links it for glibc 2.17 too (the FMUs
    themselves have no input that panics, so this is where unwinding is exercised)."""
    venv_bin = Path(sys.executable).parent
    env = dict(os.environ, PATH=f"{venv_bin}{os.pathsep}{os.environ['PATH']}")
    proc = subprocess.run(
        [str(venv_bin / "cargo-zigbuild"), "test", "--release", "--target", PORTABLE_TARGET,
         "-p", "fmi-shell", "--lib", "--", "a_panic_is_fatal_for_its_instance_only"],
        cwd=REPO, env=env, capture_output=True, text=True, timeout=1800,
    )
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    assert "test result: ok. 1 passed" in proc.stdout, proc.stdout

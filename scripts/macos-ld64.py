#!/usr/bin/env python3
"""The macOS linker of the cross builds (docs/platforms.md): LLVM's ld64.lld behind rustc's
cc-style link line.

zig's Mach-O linker (cargo-zigbuild) ignores the exported-symbols list rustc writes for a cdylib and
exports linker and std symbols beyond the FMI functions; ld64.lld honours it and signs arm64 images
ad hoc, as Apple's ld64 does. rustc calls the target's linker as a C compiler driver, so this
translates: `-Wl,a,b` → `a b`, `-dynamiclib` → `-dylib`, `-mmacosx-version-min=V` →
`-platform_version macos V SDK`, drops `-nodefaultlibs`, `-lc`, `-lm` (all in libSystem), and
links against the libSystem.tbd next to this file (zig's, its `arm64e.x1` targets renamed `arm64`
for lld 14 by scripts/setup-cross.sh, which installs both into the per-machine cache).
"""

import json
import os
import shutil
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


def main():
    lld = shutil.which("ld64.lld") or shutil.which("ld64.lld-14") or "/usr/lib/llvm-14/bin/ld64.lld"
    with open(os.path.join(HERE, "SDKSettings.json")) as f:
        sdk = json.load(f)["Version"]
    out = ["-L", HERE]
    args = iter(sys.argv[1:])
    for a in args:
        if a.startswith("-Wl,"):
            out += a[4:].split(",")
        elif a == "-dynamiclib":
            out.append("-dylib")
        elif a.startswith("-mmacosx-version-min="):
            out += ["-platform_version", "macos", a.split("=", 1)[1], sdk]
        elif a in ("-nodefaultlibs", "-lc", "-lm"):
            continue
        else:
            out.append(a)
    os.execv(lld, [lld] + out)


if __name__ == "__main__":
    main()

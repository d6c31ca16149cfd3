"""Checks that the FMU crates' dependency tree declares no rust-version newer than 1.85.

Usage: python3 msrv.py METADATA.json (the output of `cargo metadata --format-version 1 --locked`).
Debian 12's own rustc-web is 1.85 (its security updates bring newer ones, 1.96 in December 2026);
the cross builds must keep working with it (docs/platforms.md). Follows normal and build
dependencies of the four crates the cross builds compile (not dev-dependencies) and prints the
newest declared rust-version and the crates that declare none (unchecked); exits 1 if one is newer.
"""

import json
import sys

LIMIT = (1, 85)
ROOTS = ("tethered-uav-fmu", "tether-controller", "flight-controller", "boundary-probe")


def version(text):
    return tuple(int(x) for x in text.split(".")[:2])


def main():
    meta = json.load(open(sys.argv[1]))
    packages = {p["id"]: p for p in meta["packages"]}
    nodes = {n["id"]: n for n in meta["resolve"]["nodes"]}
    todo = [i for i, p in packages.items() if p["name"] in ROOTS]
    seen = set()
    while todo:
        i = todo.pop()
        if i in seen:
            continue
        seen.add(i)
        for dep in nodes[i]["deps"]:
            if any(k["kind"] in (None, "build") for k in dep["dep_kinds"]):
                todo.append(dep["pkg"])
    declared = [(version(packages[i]["rust_version"]), packages[i]["name"])
                for i in seen if packages[i].get("rust_version")]
    undeclared = sorted(packages[i]["name"] for i in seen if not packages[i].get("rust_version"))
    newest = max(declared)
    too_new = sorted(f"{n} ({'.'.join(map(str, v))})" for v, n in declared if v > LIMIT)
    print(f"{len(seen)} crates; newest rust-version {'.'.join(map(str, newest[0]))} ({newest[1]}); "
          f"{len(undeclared)} declare none: {', '.join(undeclared)}")
    if too_new:
        sys.exit(f"newer than {'.'.join(map(str, LIMIT))}: {', '.join(too_new)}")


if __name__ == "__main__":
    main()

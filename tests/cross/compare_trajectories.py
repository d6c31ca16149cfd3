"""Compares the harness's trajectories of a cross-built library with those of the x86-64 Linux one.

Usage: python3 compare_trajectories.py REFERENCE.txt OTHER.txt LABEL
Both files are the output of harness.c, closed_loop.c and step_fmu.c ("api case t a b c" lines,
%.17g, so equal text is equal bits). They must have the same rows (api, case, t) and every value must
be the same bits (checks C180, C181): the libraries are built from the same source by the same
compiler, Rust neither contracts nor reorders floating-point arithmetic, and the model's
transcendental functions are the pure-Rust libm crate's (tether_model::numerics::math), not the
platform's C library, whose last bits differ between glibc, mingw-w64/msvcrt and Apple's libm. Before
that routing the lumped base case under its adaptive integrator differed by 1.6e-5 under wine (a step
decision tipped on a last bit; docs/platforms.md, "The comparison with Linux, and libm").
Prints the largest difference of each run (of its column's largest magnitude) and whether the two
files are bit for bit equal; exits 1 on any difference.
"""

import sys
from collections import defaultdict

# Bit for bit: no difference is allowed.
TOLERANCE = 0.0


def rows(path):
    out = {}
    with open(path) as f:
        for line in f:
            parts = line.split()
            if len(parts) == 6 and parts[0] in ("fmi2", "fmi3"):
                out[(parts[0], parts[1], parts[2])] = [float(v) for v in parts[3:]]
    return out


def main():
    reference, other, label = sys.argv[1], sys.argv[2], sys.argv[3]
    ref, oth = rows(reference), rows(other)
    if not ref:
        sys.exit(f"{reference}: no trajectory rows")
    if ref.keys() != oth.keys():
        sys.exit(f"{label}: rows differ from {reference}: {sorted(ref.keys() ^ oth.keys())[:5]}")
    scale = defaultdict(lambda: [0.0, 0.0, 0.0])
    for (api, model, _), values in ref.items():
        s = scale[(api, model)]
        for i, v in enumerate(values):
            s[i] = max(s[i], abs(v))
    worst = defaultdict(float)
    shown = defaultdict(int)
    identical = True
    failed = False
    for key, values in ref.items():
        run = key[:2]
        for i, (a, b) in enumerate(zip(values, oth[key])):
            identical &= a == b
            rel = abs(a - b) / scale[run][i] if scale[run][i] > 0 else abs(a - b)
            worst[run] = max(worst[run], rel)
            if a != b:
                failed = True
                shown[run] += 1
                if shown[run] <= 3:  # the first ones say where it starts; the summary the rest
                    print(f"{label}: {' '.join(key)} column {i}: {b!r} vs {a!r} ({rel:.2e})")
    for run, rel in sorted(worst.items()):
        print(f"{label}: {' '.join(run)}: largest difference {rel:.2e} of the column's magnitude"
              f" (allowed {TOLERANCE:g}: bit for bit)"
              f"{f', {shown[run]} value(s) beyond it' if shown[run] else ''}")
    print(f"{label}: {'bit for bit identical' if identical else 'not bit for bit'} to {reference}")
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()

"""Compares the harness's trajectories of a cross-built library with those of the x86-64 Linux one.

Usage: python3 compare_trajectories.py REFERENCE.txt OTHER.txt LABEL
Both files are the output of harness.c and closed_loop.c ("api case t a b c" lines). They must have
the same rows (api, case, t) and every value must agree within 1e-9 of the largest magnitude of its
column in that run: the libraries are built from the same source by the same compiler, and what
differs is the platform's libm (exp, pow, sin, cos, atan2 of the wind and tether model), whose last
bit may differ from glibc's (docs/platforms.md).

One exception, with its reason: the lumped base case with its automatic integrator (`lumped`: the
variable-step BDF2 at relative_tolerance = 1e-4) is held to 1e-4 of the column's magnitude, its own
tolerance. Its step-size control takes discrete decisions (accept or reject a step), and a last-bit
difference can tip one: then the runs differ by about the integrator's error from there on. That is
the integrator's sensitivity, not the platform's: on x86-64 Linux alone, a mean wind one ulp above
5 m/s moves the same run by 7.8e-5 of the top tension's magnitude near 60 s, while the fixed-step
RK4 (`lumped-rk4`, held to 1e-9) moves by 4e-12 (docs/platforms.md, "The comparison with Linux").
Prints the largest difference of each run and whether the two are bit for bit equal; exits 1 on a
mismatch.
"""

import sys
from collections import defaultdict

TOLERANCE = 1e-9
# The exception above: the case's label and its tolerance.
CASE_TOLERANCE = {"lumped": 1e-4}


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
        tolerance = CASE_TOLERANCE.get(key[1], TOLERANCE)
        for i, (a, b) in enumerate(zip(values, oth[key])):
            identical &= a == b
            rel = abs(a - b) / scale[run][i] if scale[run][i] > 0 else abs(a - b)
            worst[run] = max(worst[run], rel)
            if rel > tolerance:
                failed = True
                shown[run] += 1
                if shown[run] <= 3:  # the first ones say where it starts; the summary the rest
                    print(f"{label}: {' '.join(key)} column {i}: {b!r} vs {a!r} ({rel:.2e} > {tolerance})")
    for run, rel in sorted(worst.items()):
        tolerance = CASE_TOLERANCE.get(run[1], TOLERANCE)
        print(f"{label}: {' '.join(run)}: largest difference {rel:.2e} of the column's magnitude"
              f" (allowed {tolerance:g})"
              f"{f', {shown[run]} value(s) beyond it' if shown[run] else ''}")
    print(f"{label}: {'bit for bit identical' if identical else 'not bit for bit'} to {reference}")
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()

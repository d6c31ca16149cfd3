"""Prints the value references of the named variables of a modelDescription.xml, comma-separated.

Usage: python3 vrs.py MODEL_DESCRIPTION NAME... (scripts/test-cross.sh, for tests/cross/closed_loop.c).
Exits 1 naming a variable the model description lacks.
"""

import sys
import xml.etree.ElementTree as ET


def main():
    root = ET.parse(sys.argv[1]).getroot()
    refs = {v.get("name"): v.get("valueReference") for v in root.iter() if v.get("valueReference")}
    missing = [n for n in sys.argv[2:] if n not in refs]
    if missing:
        sys.exit(f"{sys.argv[1]} has no variable {', '.join(missing)}")
    print(",".join(refs[n] for n in sys.argv[2:]))


if __name__ == "__main__":
    main()

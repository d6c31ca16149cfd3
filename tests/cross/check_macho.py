"""Checks a cross-built macOS dylib without a Mac (docs/platforms.md): it is a Mach-O dynamic
library of the expected architecture(s), exports exactly the given FMI functions (in its symbol
table and in dyld's export trie, which is what dlsym searches), links nothing
but libSystem, imports no transcendental function from it (C197: the model has its own, the
pure-Rust libm), its install name is the given one (not the build machine's path), and an arm64
image carries a code signature (arm64 macOS refuses unsigned code; the linker signs ad hoc).

Usage: python3 check_macho.py DYLIB ARCHS INSTALL_NAME SYMBOLS.txt
ARCHS: x86_64, arm64 or x86_64,arm64 (a universal dylib with exactly those slices).
SYMBOLS.txt: the exported names, one a line (the x86-64 Linux library's, from nm -D).
Prints one line per check; exits 1 if one fails.
"""

import re
import struct
import sys

CPU_TYPES = {0x01000007: "x86_64", 0x0100000C: "arm64"}
MH_MAGIC_64, FAT_MAGIC, MH_DYLIB = 0xFEEDFACF, 0xCAFEBABE, 6
LC_SYMTAB, LC_LOAD_DYLIB, LC_ID_DYLIB = 0x2, 0xC, 0xD
LC_LOAD_WEAK_DYLIB, LC_REEXPORT_DYLIB = 0x80000018, 0x8000001F
LC_DYLD_INFO_ONLY, LC_DYLD_EXPORTS_TRIE = 0x80000022, 0x80000033
LC_CODE_SIGNATURE = 0x1D
N_STAB, N_PEXT, N_TYPE, N_EXT, N_SECT, N_UNDF = 0xE0, 0x10, 0x0E, 0x01, 0x0E, 0x0
# The C library's transcendental functions (check C197; test-cross.sh has the same list): the model
# computes its own with the pure-Rust libm, so no dylib may import one from libSystem.
PLATFORM_LIBM = re.compile(
    r"_*(sin|cos|tan|asin|acos|atan|atan2|sinh|cosh|tanh|asinh|acosh|atanh|exp|exp2|expm1|exp10|"
    r"log|log10|log2|log1p|pow|hypot|cbrt|sincos|sincos_stret|fma|erf|erfc|lgamma|tgamma)f?"
)


def slices(data):
    """(architecture, bytes) of each thin image in a thin or universal file."""
    if struct.unpack_from(">I", data)[0] == FAT_MAGIC:
        (n,) = struct.unpack_from(">I", data, 4)
        out = []
        for i in range(n):
            cpu, _, offset, size, _ = struct.unpack_from(">iIIII", data, 8 + 20 * i)
            out.append((CPU_TYPES.get(cpu & 0xFFFFFFFF, hex(cpu)), data[offset : offset + size]))
        return out
    (cpu,) = struct.unpack_from("<I", data, 4)
    return [(CPU_TYPES.get(cpu, hex(cpu)), data)]


def uleb(data, at):
    """An unsigned LEB128 number at `at`: (value, the offset after it)."""
    value, shift = 0, 0
    while True:
        byte = data[at]
        at += 1
        value |= (byte & 0x7F) << shift
        shift += 7
        if byte < 0x80:
            return value, at


def trie_names(trie):
    """The names of dyld's export trie: what dyld (and dlsym) can find, whatever the symbol table says."""
    names, stack = set(), [(0, "")]
    while stack:
        at, prefix = stack.pop()
        terminal, at = uleb(trie, at)
        if terminal:
            names.add(prefix)
        at += terminal
        children = trie[at]
        at += 1
        for _ in range(children):
            end = trie.index(b"\0", at)
            edge = trie[at:end].decode()
            child, at = uleb(trie, end + 1)
            stack.append((child, prefix + edge))
    return {n[1:] if n.startswith("_") else n for n in names}


def inspect(image):
    magic, _, _, filetype, ncmds, _, _, _ = struct.unpack_from("<IiiIIIII", image)
    if magic != MH_MAGIC_64:
        return None
    install_name, needed, exported, trie, signed = None, [], set(), None, False
    imported = set()
    at = 32
    for _ in range(ncmds):
        cmd, size = struct.unpack_from("<II", image, at)
        if cmd in (LC_ID_DYLIB, LC_LOAD_DYLIB, LC_LOAD_WEAK_DYLIB, LC_REEXPORT_DYLIB):
            (name_at,) = struct.unpack_from("<I", image, at + 8)
            name = image[at + name_at : at + size].split(b"\0")[0].decode()
            if cmd == LC_ID_DYLIB:
                install_name = name
            else:
                needed.append(name)
        elif cmd == LC_CODE_SIGNATURE:
            signed = True
        elif cmd in (LC_DYLD_INFO_ONLY, LC_DYLD_EXPORTS_TRIE):
            off, n = struct.unpack_from("<II", image, at + (40 if cmd == LC_DYLD_INFO_ONLY else 8))
            trie = trie_names(image[off : off + n]) if n else set()
        elif cmd == LC_SYMTAB:
            symoff, nsyms, stroff, _ = struct.unpack_from("<IIII", image, at + 8)
            for i in range(nsyms):
                strx, ntype, _, _, _ = struct.unpack_from("<IBBHQ", image, symoff + 16 * i)
                # External, defined, and not private extern (N_PEXT: hidden by the linker).
                exported_bit = ntype & N_EXT and not ntype & N_PEXT
                if ntype & N_STAB == 0 and exported_bit and ntype & N_TYPE == N_SECT:
                    name = image[stroff + strx :].split(b"\0")[0].decode()
                    exported.add(name[1:] if name.startswith("_") else name)
                elif ntype & N_STAB == 0 and ntype & N_EXT and ntype & N_TYPE == N_UNDF:
                    name = image[stroff + strx :].split(b"\0")[0].decode()
                    imported.add(name[1:] if name.startswith("_") else name)
        at += size
    return filetype, install_name, needed, exported, trie, signed, imported


def main():
    path, archs, want_name, symbols_file = sys.argv[1:5]
    want_symbols = {line.strip() for line in open(symbols_file) if line.strip()}
    failures = 0

    def check(ok, what):
        nonlocal failures
        print(f"{'ok' if ok else 'FAILED'}: {path}: {what}")
        failures += not ok

    with open(path, "rb") as f:
        data = f.read()
    found = slices(data)
    check(sorted(a for a, _ in found) == sorted(archs.split(",")),
          f"architectures {[a for a, _ in found]}, expected {archs}")
    check(all(s.startswith(("fmi2", "fmi3")) for s in want_symbols) and len(want_symbols) > 40,
          f"the reference list holds {len(want_symbols)} FMI functions only")
    for arch, image in found:
        info = inspect(image)
        check(info is not None, f"{arch}: a 64-bit Mach-O image")
        if info is None:
            continue
        filetype, install_name, needed, exported, trie, signed, imported = info
        check(filetype == MH_DYLIB, f"{arch}: a dynamic library (MH_DYLIB), filetype {filetype}")
        check(install_name == want_name, f"{arch}: install name {install_name!r}")
        check(needed == ["/usr/lib/libSystem.B.dylib"], f"{arch}: links only libSystem: {needed}")
        check(exported == want_symbols,
              f"{arch}: exports the {len(want_symbols)} FMI functions and nothing else "
              f"(missing {sorted(want_symbols - exported)[:5]}, extra {sorted(exported - want_symbols)[:5]})")
        libm = sorted(n for n in imported if PLATFORM_LIBM.fullmatch(n))
        check(not libm and imported,
              f"{arch}: imports no transcendental function of libSystem (C197) of its "
              f"{len(imported)} imports{f': {libm}' if libm else ''}")
        if arch == "arm64":  # arm64 macOS loads only signed code (ad hoc suffices)
            check(signed, f"{arch}: carries a code signature (LC_CODE_SIGNATURE)")
        check(trie == want_symbols,
              f"{arch}: dyld's export trie holds the same {len(want_symbols)} names "
              + ("(no export trie)" if trie is None else
                 f"(missing {sorted(want_symbols - trie)[:5]}, extra {sorted(trie - want_symbols)[:5]})"))
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()

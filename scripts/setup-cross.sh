#!/usr/bin/env bash
# Sets up the cross toolchain of `scripts/build-fmu.sh --all-platforms` and `scripts/test-cross.sh`
# on a Debian 12 (bookworm) x86-64 machine (docs/platforms.md):
#   - apt: rustc-web and rust-web-src (a second rustc, /usr/bin/rustc, with its standard library's
#     source, so that cargo's -Zbuild-std compiles std for targets rustup cannot fetch here),
#     gcc-mingw-w64-x86-64 (the Windows linker and the test harness's compiler), wine64 (runs it),
#     qemu-user and libc6-arm64-cross (run the aarch64 Linux harness), lld (ld64.lld links macOS);
#   - rsbegin.o and rsend.o for x86_64-pc-windows-gnu, which rustc-web does not ship, compiled from
#     rust-web-src's library/rtstartup into rustc-web's sysroot;
#   - pip: ziglang and cargo-zigbuild (the versions of requirements-test.txt) in the ignored ./.venv
#     (scripts/setup-venv.sh): zig links the macOS and aarch64 Linux libraries.
#   - the macOS linker: scripts/macos-ld64.py (ld64.lld behind rustc's link line) and zig's
#     libSystem.tbd, into ~/.cache/tethered-uav-fmu/macos-ld (a path the same for every clone).
# Idempotent and quick once done (it only looks). Needs root (or sudo) the first time, for apt and
# the sysroot. Prints the venv's bin directory on the last line.
set -euo pipefail
cd "$(dirname "$0")/.."

apt_packages=(rustc-web rust-web-src gcc-mingw-w64-x86-64 wine64 qemu-user libc6-arm64-cross lld)
as_root() {
  if [ "$(id -u)" -eq 0 ]; then "$@"; else sudo "$@"; fi
}

missing=()
for p in "${apt_packages[@]}"; do
  if ! dpkg-query -W -f '${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup-cross.sh: installing ${missing[*]}" >&2
  as_root apt-get update -qq >&2
  as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
    "${missing[@]}" >&2
fi

# Windows: the startup objects every x86_64-pc-windows-gnu image is linked between. #![no_core]
# sources need the nightly features RUSTC_BOOTSTRAP=1 unlocks (as -Zbuild-std does).
sysroot=$(/usr/bin/rustc --print sysroot)
rtstartup="$sysroot/lib/rustlib/src/rust/library/rtstartup"
win_lib="$sysroot/lib/rustlib/x86_64-pc-windows-gnu/lib"
for obj in rsbegin rsend; do
  if [ ! -s "$win_lib/$obj.o" ] || [ "$rtstartup/$obj.rs" -nt "$win_lib/$obj.o" ]; then
    echo "setup-cross.sh: compiling $win_lib/$obj.o" >&2
    as_root mkdir -p "$win_lib"
    as_root env RUSTC_BOOTSTRAP=1 /usr/bin/rustc --target x86_64-pc-windows-gnu --emit=obj \
      -C panic=abort -C opt-level=2 -o "$win_lib/$obj.o" "$rtstartup/$obj.rs"
  fi
done

# zig and cargo-zigbuild: the versions requirements-test.txt pins, in ./.venv (scripts/setup-venv.sh,
# which the portable Linux build uses too).
python=$(./scripts/setup-venv.sh | tail -n 1)
venv_bin=$(dirname "$python")
for tool in cargo-zigbuild python; do
  [ -x "$venv_bin/$tool" ] || { echo "setup-cross.sh: $venv_bin/$tool missing" >&2; exit 1; }
done

# macOS: the linker wrapper and zig's libSystem.tbd (its arm64e.x1 targets, which lld 14 cannot
# parse, renamed arm64) in the per-machine cache, at a path that stays the same for every clone
# (cargo's fingerprints include the linker's path, so a per-clone path would rebuild std).
cache="${TUAV_TOOL_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/tethered-uav-fmu}"
macos_ld="$cache/macos-ld"
darwin=$("$python" -c 'import os, ziglang; print(os.path.join(os.path.dirname(ziglang.__file__), "lib", "libc", "darwin"))')
mkdir -p "$macos_ld"
sed 's/arm64e\.x1-macos/arm64-macos/g; s/arm64e\.x1-maccatalyst/arm64-maccatalyst/g' \
  "$darwin/libSystem.tbd" > "$macos_ld/libSystem.tbd.new"
cp "$darwin/SDKSettings.json" "$macos_ld/SDKSettings.json.new"
for f in libSystem.tbd SDKSettings.json; do
  if cmp -s "$macos_ld/$f.new" "$macos_ld/$f"; then rm "$macos_ld/$f.new"; else mv "$macos_ld/$f.new" "$macos_ld/$f"; fi
done
if ! cmp -s scripts/macos-ld64.py "$macos_ld/ld64.lld"; then
  cp scripts/macos-ld64.py "$macos_ld/ld64.lld"
  chmod +x "$macos_ld/ld64.lld"
fi
echo "$venv_bin"

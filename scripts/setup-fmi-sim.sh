#!/usr/bin/env bash
# Installs fmi-sim (rust-fmi's FMI 2.0 / 3.0 simulator, from crates.io) into the ignored ./.tools
# and prints the binary's path on the last line. Idempotent: a second run with the same version
# does nothing. fmi-sim's bindings need libclang: Debian's libclang-dev is installed with apt-get
# when it is missing (as root, or with sudo when that works without a password).
set -euo pipefail
cd "$(dirname "$0")/.."
version=0.7.0
root=.tools/fmi-sim-$version
bin="$root/bin/fmi-sim"
if [ ! -x "$bin" ]; then
  # bindgen loads libclang itself (libclang.so / libclang-N.so); libclang-cpp, which a fresh machine
  # may already have, is not it.
  if ! ls /usr/lib/llvm-*/lib/libclang.so* /usr/lib/x86_64-linux-gnu/libclang-[0-9]*.so* >/dev/null 2>&1; then
    sudo=""
    [ "$(id -u)" -ne 0 ] && sudo="sudo -n"
    $sudo apt-get install -y -q libclang-dev >&2 ||
      { $sudo apt-get update -q >&2 && $sudo apt-get install -y -q libclang-dev >&2; }
  fi
  cargo install fmi-sim --version "$version" --locked --root "$root" >&2
fi
echo "$PWD/$bin"

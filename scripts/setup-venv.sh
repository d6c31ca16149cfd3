#!/usr/bin/env bash
# Creates ./.venv (ignored by git) and installs requirements-test.txt into it. Idempotent: a second
# run with unchanged requirements does nothing. Prints the venv's python path on the last line.
set -euo pipefail
cd "$(dirname "$0")/.."
venv=.venv
if [ ! -x "$venv/bin/python" ]; then
  python3 -m venv "$venv" >&2
fi
stamp="$venv/.requirements.sha256"
want=$(sha256sum requirements-test.txt | cut -d' ' -f1)
if [ ! -f "$stamp" ] || [ "$(cat "$stamp")" != "$want" ]; then
  "$venv/bin/python" -m pip install --quiet --disable-pip-version-check --upgrade pip >&2
  "$venv/bin/python" -m pip install --quiet --disable-pip-version-check -r requirements-test.txt >&2
  echo "$want" > "$stamp"
fi
echo "$PWD/$venv/bin/python"

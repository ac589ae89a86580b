#!/usr/bin/env bash
# Creates the virtualenv that the real-client tests fly with: unmodified djitellopy 2.5.0 from PyPI and
# exactly the packages it imports (`av` and `numpy`, both at the top of tello.py). Its metadata also
# declares opencv-python and pillow, but no module of djitellopy 2.5.0 imports cv2 or PIL (checked in
# its source), so djitellopy is installed with --no-deps and those ~550 MB are skipped; nothing is stubbed.
# Usage: scripts/setup-python.sh [venv-dir]   (default .venv/tello, git-ignored)
# Idempotent: when the venv already imports djitellopy 2.5.0 it does nothing (well under a second).
# Prints the venv's python on stdout as its last line.
set -euo pipefail
cd "$(dirname "$0")/.."

VENV="${1:-.venv/tello}"
PY="$VENV/bin/python"

check() {
  [ -x "$PY" ] && "$PY" - <<'PYEOF' >/dev/null 2>&1
import importlib.metadata as m
assert m.version("djitellopy") == "2.5.0"
from djitellopy import Tello, TelloSwarm  # imports av and numpy
PYEOF
}

if check; then
  echo "setup-python: $VENV ready (djitellopy 2.5.0)" >&2
  echo "$PY"
  exit 0
fi

PYTHON="${PYTHON:-$(command -v python3 || command -v python)}"
if [ -z "$PYTHON" ]; then
  echo "setup-python: no python3 on PATH" >&2
  exit 1
fi
if [ ! -x "$PY" ]; then
  echo "setup-python: creating $VENV with $("$PYTHON" --version 2>&1)" >&2
  mkdir -p "$(dirname "$VENV")"
  "$PYTHON" -m venv "$VENV"
fi
echo "setup-python: installing djitellopy==2.5.0 (--no-deps), av, numpy" >&2
"$PY" -m pip install --quiet --disable-pip-version-check av numpy >&2
"$PY" -m pip install --quiet --disable-pip-version-check --no-deps djitellopy==2.5.0 >&2
if ! check; then
  echo "setup-python: $VENV still cannot import djitellopy 2.5.0" >&2
  exit 1
fi
echo "setup-python: $VENV ready (djitellopy 2.5.0)" >&2
echo "$PY"

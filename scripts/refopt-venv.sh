#!/bin/sh
# Create (idempotently) the virtual environment of the reference optimiser (scripts/reference_optimizer.py):
# build/refopt, on top of the system Python so that Debian's numpy, matplotlib and yaml are visible
# (python3-numpy, python3-matplotlib, python3-yaml), with casadi (IPOPT) and pytest from PyPI.
# Prints the path of the venv's python on stdout (everything else goes to stderr).
# Usage: scripts/refopt-venv.sh [VENV_DIR]   (default: build/refopt under the repository root)
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
venv=${1:-"$root/build/refopt"}
# the system interpreter: a pyenv/conda python3 earlier on PATH would not see Debian's packages
base=${REFOPT_PYTHON:-/usr/bin/python3}
[ -x "$base" ] || base=$(command -v python3)
py="$venv/bin/python"
if [ ! -x "$py" ]; then
    "$base" -m venv --system-site-packages "$venv" >&2
fi
if ! "$py" -c 'import casadi, pytest' >/dev/null 2>&1; then
    "$venv/bin/pip" install --quiet casadi pytest >&2
fi
for m in numpy yaml; do
    "$py" -c "import $m" >/dev/null 2>&1 || {
        echo "refopt-venv.sh: $py cannot import $m (install python3-numpy python3-yaml, or pip install it into $venv)" >&2
        exit 1
    }
done
echo "$py"

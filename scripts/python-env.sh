#!/usr/bin/env bash
# Builds the Python package once (a wheel in dist/) and installs it into
#   .venv        Debian's Python 3.11 with numpy 2.x and the test tools from PyPI
#   .venv-np1    the same Python seeing Debian's own numpy 1.24 and scipy 1.10
#                (what Debian's Blender runs), with pytest from PyPI
# Assumes scripts/install-deps.sh has run. Safe to run again (the build is
# incremental, in build/python).
set -euo pipefail
cd "$(dirname "$0")/.."
py=/usr/bin/python3   # Debian's: the one Blender embeds (not a pyenv or conda python3 on PATH)

[ -x .venv/bin/python ] || "$py" -m venv .venv
.venv/bin/pip install -q --disable-pip-version-check -r python/requirements-dev.txt
rm -f dist/posetween-*.whl
.venv/bin/pip wheel -q --disable-pip-version-check --no-build-isolation --no-deps -w dist .
wheel="$(ls dist/posetween-*.whl)"
.venv/bin/pip install -q --disable-pip-version-check --force-reinstall --no-deps "$wheel"

[ -x .venv-np1/bin/python ] || "$py" -m venv --system-site-packages .venv-np1
.venv-np1/bin/pip install -q --disable-pip-version-check pytest
.venv-np1/bin/pip install -q --disable-pip-version-check --force-reinstall --no-deps "$wheel"
echo "python-env.sh: $wheel in .venv ($(.venv/bin/python -c 'import numpy; print("numpy", numpy.__version__)')) and .venv-np1 ($(.venv-np1/bin/python -c 'import numpy; print("numpy", numpy.__version__)'))"

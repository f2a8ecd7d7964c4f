#!/usr/bin/env bash
# Builds the Python package once (one py3-none-<platform> wheel in dist/: pure
# Python over libposetween_c, for every CPython >= 3.9) and installs it into
#   .venv        Debian's Python 3.11 with numpy 2.x and the test tools from PyPI
#   .venv-np1    the same Python seeing Debian's own numpy 1.24 and scipy 1.10
#                (what Debian's Blender runs), with pytest from PyPI
#   .venv-py39   pyenv's CPython 3.9 (Rhino 8's), numpy, scipy and pytest from PyPI
#   .venv-py313  pyenv's CPython 3.13 (Blender 5.1's), the same
# The last two need pyenv's interpreters (this kind of machine and CI come with
# them; a plain Debian machine does not): without them they are skipped with
# a message, unless POSETWEEN_REQUIRE_PYENV=1 (CI sets it), which makes their
# absence an error. The environments made are listed in build/python-envs.txt
# (scripts/test.sh runs the tests in each).
# Assumes scripts/install-deps.sh has run. Safe to run again (the build is
# incremental, in build/python).
set -euo pipefail
cd "$(dirname "$0")/.."
py=/usr/bin/python3   # Debian's: the one Blender embeds (not a pyenv or conda python3 on PATH)
pip_quiet=(-q --disable-pip-version-check)

[ -x .venv/bin/python ] || "$py" -m venv .venv
.venv/bin/pip install "${pip_quiet[@]}" -r python/requirements-dev.txt
rm -f dist/posetween-*.whl
.venv/bin/pip wheel "${pip_quiet[@]}" --no-build-isolation --no-deps -w dist .
wheel="$(ls dist/posetween-*.whl)"
case "$wheel" in
  *-py3-none-linux_x86_64.whl) ;;
  *) echo "python-env.sh: $wheel is not a py3-none-linux_x86_64 wheel (one wheel for every Python)" >&2; exit 1 ;;
esac
.venv/bin/pip install "${pip_quiet[@]}" --force-reinstall --no-deps "$wheel"

[ -x .venv-np1/bin/python ] || "$py" -m venv --system-site-packages .venv-np1
.venv-np1/bin/pip install "${pip_quiet[@]}" pytest
.venv-np1/bin/pip install "${pip_quiet[@]}" --force-reinstall --no-deps "$wheel"

# The pyenv interpreters: the newest 3.9.x and 3.13.x under pyenv's root.
envs=(.venv .venv-np1)
pyenv_root="${PYENV_ROOT:-$HOME/.pyenv}"
for minor in 3.9 3.13; do
  interp="$(ls -d "$pyenv_root"/versions/"$minor".*/bin/python"$minor" 2>/dev/null | sort -V | tail -1 || true)"
  if [ -z "$interp" ]; then
    if [ "${POSETWEEN_REQUIRE_PYENV:-0}" = 1 ]; then
      echo "python-env.sh: no CPython $minor under $pyenv_root/versions (pyenv install $minor)" >&2
      exit 1
    fi
    echo "python-env.sh: no CPython $minor under $pyenv_root/versions: its environment is skipped"
    continue
  fi
  env=".venv-py${minor/./}"
  [ -x "$env/bin/python" ] || "$interp" -m venv "$env"
  "$env/bin/pip" install "${pip_quiet[@]}" numpy scipy pytest
  "$env/bin/pip" install "${pip_quiet[@]}" --force-reinstall --no-deps "$wheel"
  envs+=("$env")
done
mkdir -p build
printf '%s\n' "${envs[@]}" > build/python-envs.txt

for env in "${envs[@]}"; do
  echo "python-env.sh: $wheel in $env ($("$env/bin/python" -c 'import sys, numpy; print("Python %d.%d.%d" % sys.version_info[:3], "numpy", numpy.__version__)'))"
done

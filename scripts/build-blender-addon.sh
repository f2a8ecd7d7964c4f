#!/usr/bin/env bash
# Builds dist/posetween_blender.zip: the add-on (blender/posetween_blender)
# and, inside it (_vendor/posetween), the compiled posetween package built
# for the Python that Blender runs. Install it with Blender's Preferences >
# Add-ons > Install, or bpy.ops.preferences.addon_install(filepath=...).
#   scripts/build-blender-addon.sh [BLENDER]     (default: blender on PATH, or $BLENDER)
# Assumes scripts/install-deps.sh --render has run (Blender, the C++ dependencies).
set -euo pipefail
cd "$(dirname "$0")/.."
blender="${1:-${BLENDER:-blender}}"
command -v "$blender" >/dev/null || { echo "build-blender-addon.sh: '$blender' not found (install Blender or set BLENDER)" >&2; exit 1; }

# Ask Blender which Python it runs (Debian's Blender embeds the system Python 3.11).
version="$("$blender" -b --factory-startup --python-expr 'import sys; print("PYVERSION=%d.%d" % sys.version_info[:2])' 2>/dev/null |
           sed -n 's/^PYVERSION=//p')"
[ -n "$version" ] || { echo "build-blender-addon.sh: could not ask $blender for its Python version" >&2; exit 1; }
python="python$version"
command -v "$python" >/dev/null || { echo "build-blender-addon.sh: Blender runs Python $version, but $python is not installed here to build for it" >&2; exit 1; }

# The wheel for that Python: scripts/python-env.sh's (dist/) when it is for
# the same Python and as new as the sources, else built here.
env=build/blender-addon/venv
[ -x "$env/bin/python" ] || "$python" -m venv "$env"
rm -rf build/blender-addon/wheel build/blender-addon/stage
mkdir -p build/blender-addon/wheel
tag="cp${version/./}"
wheel="$(ls -t dist/posetween-*-"$tag"-*.whl 2>/dev/null | head -1 || true)"
if [ -n "$wheel" ] && [ -z "$(find scene python include CMakeLists.txt pyproject.toml -newer "$wheel" -type f | head -1)" ]; then
  cp "$wheel" build/blender-addon/wheel/
else
  "$env/bin/pip" install -q --disable-pip-version-check "pybind11>=2.12" "scikit-build-core>=0.10"
  "$env/bin/pip" wheel -q --disable-pip-version-check --no-build-isolation --no-deps -w build/blender-addon/wheel .
fi
stage=build/blender-addon/stage/posetween_blender
mkdir -p "$stage/_vendor"
cp blender/posetween_blender/*.py "$stage/"
"$env/bin/python" -m zipfile -e build/blender-addon/wheel/posetween-*.whl "$stage/_vendor"
rm -rf "$stage"/_vendor/posetween-*.dist-info
mkdir -p dist
rm -f dist/posetween_blender.zip
(cd build/blender-addon/stage && "$OLDPWD/$env/bin/python" -m zipfile -c "$OLDPWD/dist/posetween_blender.zip" posetween_blender)
echo "build-blender-addon.sh: dist/posetween_blender.zip (for Blender's Python $version)"

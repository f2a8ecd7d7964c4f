#!/usr/bin/env bash
# Builds dist/posetween_blender.zip: the add-on (blender/posetween_blender)
# with the posetween package inside it (_vendor/posetween: pure Python and
# the native library libposetween_c), so that the one zip works in every
# Blender whatever its Python: a legacy add-on for Blender 3.4 to 4.1
# (bl_info) and an extension for 4.2 and later (blender_manifest.toml, in
# the same single top-level folder). Install it with Preferences > Add-ons >
# Install (4.2+: Get Extensions > Install from Disk), or
# bpy.ops.preferences.addon_install(filepath=...).
#   scripts/build-blender-addon.sh [WHEEL]
# WHEEL: the package's py3-none wheel (default: scripts/python-env.sh's in
# dist/ when it is as new as the sources, else one built here).
# POSETWEEN_WINDOWS_DLL: posetween_c.dll to carry too (the manifest then lists
# windows-x64 as well).
# Assumes scripts/install-deps.sh has run (the C++ dependencies).
set -euo pipefail
cd "$(dirname "$0")/.."
wheel="${1:-}"
if [ -z "$wheel" ]; then
  wheel="$(ls -t dist/posetween-*-py3-none-*.whl 2>/dev/null | head -1 || true)"
  if [ -z "$wheel" ] || [ -n "$(find scene bindings python/posetween include viewer/dist CMakeLists.txt pyproject.toml \
                                     -newer "$wheel" -type f | head -1)" ]; then
    env=build/blender-addon/venv
    [ -x "$env/bin/python" ] || /usr/bin/python3 -m venv "$env"
    "$env/bin/pip" install -q --disable-pip-version-check "scikit-build-core>=1.2"
    rm -rf build/blender-addon/wheel
    "$env/bin/pip" wheel -q --disable-pip-version-check --no-build-isolation --no-deps -w build/blender-addon/wheel .
    wheel="$(ls build/blender-addon/wheel/posetween-*.whl)"
  fi
fi

stage=build/blender-addon/stage/posetween_blender
rm -rf build/blender-addon/stage
mkdir -p "$stage/_vendor"
cp blender/posetween_blender/*.py blender/posetween_blender/blender_manifest.toml "$stage/"
/usr/bin/python3 -m zipfile -e "$wheel" "$stage/_vendor"
rm -rf "$stage"/_vendor/posetween-*.dist-info
# The Windows library beside the Linux one (scripts/build-windows.sh sets it).
if [ -n "${POSETWEEN_WINDOWS_DLL:-}" ]; then cp "$POSETWEEN_WINDOWS_DLL" "$stage/_vendor/posetween/posetween_c.dll"; fi
printf '"""What the add-on carries: the posetween package and its native library."""\n' > "$stage/_vendor/__init__.py"

# The manifest's version is the project's; its platforms, the libraries carried.
version="$(sed -n 's/.*version_string() { return "\([0-9.]*\)".*/\1/p' include/posetween/version.hpp)"
platforms=()
[ -f "$stage/_vendor/posetween/libposetween_c.so" ] && platforms+=('"linux-x64"')
[ -f "$stage/_vendor/posetween/posetween_c.dll" ] && platforms+=('"windows-x64"')
[ ${#platforms[@]} -gt 0 ] || { echo "build-blender-addon.sh: $wheel holds no native library" >&2; exit 1; }
list="$(IFS=,; echo "${platforms[*]}" | sed 's/,/, /g')"
sed -i "s/^version = .*/version = \"$version\"/; s/^platforms = .*/platforms = [$list]/" "$stage/blender_manifest.toml"

mkdir -p dist
rm -f dist/posetween_blender.zip
(cd build/blender-addon/stage && /usr/bin/python3 -m zipfile -c "$OLDPWD/dist/posetween_blender.zip" posetween_blender)
echo "build-blender-addon.sh: dist/posetween_blender.zip (every Blender from 3.4: legacy add-on and extension; platforms $list)"

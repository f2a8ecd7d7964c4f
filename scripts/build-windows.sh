#!/usr/bin/env bash
# Cross-builds posetween for Windows x64 with Debian's mingw-w64 and writes
# dist/windows/: tween_cli.exe and posetween_c.dll, statically linked (each
# imports only Windows' own DLLs); and, from the Linux wheel, the
# py3-none-win_amd64 wheel, the Blender add-on zip with both libraries and
# Rhino 8's package (posetween-<version>-rh8-win.yak). The dependencies come from Debian's
# sources: OpenMesh's Core and tinygltf compiled into the build
# (POSETWEEN_SOURCE_DEPS), draco cross-built once into build/windows/deps
# (reused when present); the header-only ones (GLM, nlohmann-json, nanoflann,
# CLI11) through a folder of symlinks to just those headers, never the host's
# whole /usr/include.
#   scripts/build-windows.sh [--test]
# --test: then, under Wine (a prefix in build/windows/wineprefix, headless),
# the C ABI's tests (ctest, CMAKE_CROSSCOMPILING_EMULATOR) and
# tests/windows/test_windows.py: tween_cli.exe against the Linux build's
# tween_cli ($TWEEN_CLI, default build/test/tools/tween_cli) on jobs over
# every format and option, byte for byte, a non-ASCII user folder, and the
# same output written twice as a user who is not root.
# Assumes scripts/install-deps.sh --windows has run (mingw-w64, Wine, the
# source packages).
set -euo pipefail
cd "$(dirname "$0")/.."
root="$PWD"
win="$root/build/windows"
jobs="$(nproc)"
run_tests=0
[ "${1:-}" = "--test" ] && run_tests=1
command -v x86_64-w64-mingw32-g++-posix >/dev/null ||
  { echo "build-windows.sh: x86_64-w64-mingw32-g++-posix not found: run scripts/install-deps.sh --windows" >&2; exit 1; }

# Debian's sources of OpenMesh and draco.
mkdir -p "$win/src"
if ! ls -d "$win"/src/openmesh-*/ >/dev/null 2>&1 || ! ls -d "$win"/src/draco-*/ >/dev/null 2>&1; then
  (cd "$win/src" && apt-get source -qq openmesh draco >/dev/null 2>&1) ||
    { echo "build-windows.sh: 'apt-get source openmesh draco' failed: run scripts/install-deps.sh --windows (it enables Debian's source packages)" >&2; exit 1; }
fi
openmesh_src="$(ls -d "$win"/src/openmesh-*/ | head -n1)"
draco_src="$(ls -d "$win"/src/draco-*/ | head -n1)"

# draco's core, static, once.
prefix="$win/deps"
if [ ! -f "$win/draco-build/libdraco.a" ]; then
  cmake -S "$draco_src" -B "$win/draco-build" -DCMAKE_TOOLCHAIN_FILE="$root/cmake/mingw-w64.cmake" \
        -DCMAKE_BUILD_TYPE=Release -DBUILD_SHARED_LIBS=OFF -DDRACO_TESTS=OFF -DDRACO_TRANSCODER_SUPPORTED=OFF >/dev/null
  cmake --build "$win/draco-build" -j "$jobs" --target draco_static >/dev/null
fi

# The header-only dependencies: symlinks to just their headers, and a config
# for each that CMake's find_package takes (the cross build searches only
# the mingw sysroot and this prefix).
rm -rf "$prefix"
mkdir -p "$prefix/include" "$prefix/lib/cmake"
for h in glm nlohmann nanoflann.hpp CLI tiny_gltf.h; do ln -s "/usr/include/$h" "$prefix/include/$h"; done
config() {  # config NAME TARGET [LIBRARY] INCLUDE...
  local name="$1" target="$2" lib="$3"
  shift 3
  mkdir -p "$prefix/lib/cmake/$name"
  {
    echo "if(NOT TARGET $target)"
    if [ -n "$lib" ]; then
      echo "  add_library($target STATIC IMPORTED)"
      echo "  set_target_properties($target PROPERTIES IMPORTED_LOCATION \"$lib\")"
    else
      echo "  add_library($target INTERFACE IMPORTED)"
    fi
    echo "  set_target_properties($target PROPERTIES INTERFACE_INCLUDE_DIRECTORIES \"$*\")"
    echo "endif()"
  } > "$prefix/lib/cmake/$name/${name}Config.cmake"
}
config glm glm::glm "" "$prefix/include"
config nlohmann_json nlohmann_json::nlohmann_json "" "$prefix/include"
config nanoflann nanoflann::nanoflann "" "$prefix/include"
config CLI11 CLI11::CLI11 "" "$prefix/include"
config draco draco::draco "$win/draco-build/libdraco.a" "$draco_src/src;$win/draco-build"

# posetween itself.
cmake -S . -B "$win/posetween" -DCMAKE_TOOLCHAIN_FILE="$root/cmake/mingw-w64.cmake" \
      -DPOSETWEEN_WINDOWS_PREFIX="$prefix" -DCMAKE_BUILD_TYPE=Release -DPOSETWEEN_WERROR=ON \
      -DPOSETWEEN_SOURCE_DEPS=ON -DPOSETWEEN_OPENMESH_SOURCE="$openmesh_src" \
      -DPOSETWEEN_BUILD_TESTS=ON -DPOSETWEEN_BUILD_EXAMPLES=OFF -DPOSETWEEN_BUILD_BENCHMARKS=OFF \
      -DPOSETWEEN_BUILD_PYTHON=OFF -DPOSETWEEN_INSTALL=OFF >/dev/null
cmake --build "$win/posetween" -j "$jobs"
mkdir -p dist/windows
rm -f dist/windows/*
cp "$win/posetween/tools/tween_cli.exe" "$win/posetween/bindings/c/posetween_c.dll" dist/windows/

# The Python wheel for Windows (the Linux wheel's pure-Python package with the
# DLL: scripts/python-env.sh makes that one), the Blender add-on carrying
# both libraries, and Rhino 8's package.
linux_wheel="$(ls -t dist/posetween-*-py3-none-linux_x86_64.whl 2>/dev/null | head -1 || true)"
if [ -n "$linux_wheel" ]; then
  version="$(sed -n 's/.*version_string() { return "\([0-9.]*\)".*/\1/p' include/posetween/version.hpp)"
  /usr/bin/python3 scripts/windows_packages.py wheel "$linux_wheel" dist/windows/posetween_c.dll dist/windows >/dev/null
  win_wheel="$(ls dist/windows/posetween-*-py3-none-win_amd64.whl)"
  POSETWEEN_WINDOWS_DLL=dist/windows/posetween_c.dll bash scripts/build-blender-addon.sh "$linux_wheel" >/dev/null
  cp dist/posetween_blender.zip dist/windows/posetween_blender.zip
  /usr/bin/python3 scripts/windows_packages.py yak "$win_wheel" examples/grasshopper/tween_component.py "$version" \
    dist/windows >/dev/null
else
  echo "build-windows.sh: no dist/posetween-*-py3-none-linux_x86_64.whl (scripts/python-env.sh makes it): no wheel, add-on or Rhino package"
fi
if [ "$run_tests" -eq 1 ]; then
  export WINEPREFIX="${WINEPREFIX:-$win/wineprefix}" WINEDEBUG=-all
  ctest --test-dir "$win/posetween" --output-on-failure -j "$jobs"
  TWEEN_CLI="${TWEEN_CLI:-$root/build/test/tools/tween_cli}" TWEEN_CLI_EXE="$win/posetween/tools/tween_cli.exe" \
  DRACO_ENCODE="${DRACO_ENCODE:-$root/build/test/tests/cli/draco_encode}" \
    /usr/bin/python3 "$root/tests/windows/test_windows.py"
  [ -f dist/windows/posetween_blender.zip ] &&
    /usr/bin/python3 tests/blender/test_zip.py dist/windows/posetween_blender.zip include/posetween/version.hpp
  wineserver -k 2>/dev/null || true
fi
ls -l dist/windows

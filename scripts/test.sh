#!/usr/bin/env bash
# Builds posetween with warnings as errors and runs every test; then builds
# the tests again with AddressSanitizer and UBSan and runs them too; then
# builds the Python package and runs its tests with numpy 2.x and with
# Debian's numpy 1.24, and checks its type stubs with mypy.
# Assumes scripts/install-deps.sh has run.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="$(nproc)"
# Each stage's start, with the time (where CI's minutes go).
stage() { echo "test.sh: $(date +%T) $*"; }

stage "the RelWithDebInfo build and its tests"

cmake -S . -B build/test -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPOSETWEEN_WERROR=ON \
      -DPOSETWEEN_BUILD_BENCHMARKS=ON
cmake --build build/test -j "$jobs"
ctest --test-dir build/test --output-on-failure -j "$jobs"

stage "the sanitizer build and its tests"
san="-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"
cmake -S . -B build/sanitize -DCMAKE_BUILD_TYPE=Debug -DPOSETWEEN_WERROR=ON -DPOSETWEEN_BUILD_EXAMPLES=OFF \
      -DCMAKE_CXX_FLAGS="$san" -DCMAKE_EXE_LINKER_FLAGS="$san"
cmake --build build/sanitize -j "$jobs"
# The consumer projects (one builds posetween afresh without the flags), and the
# render tests run Blender and the browser tests Chromium: both run once
# above, not again here (the viewer's errors, label cli, do run here); Mono
# cannot load an ASan-instrumented library (the C# test, label dotnet).
ASAN_OPTIONS=detect_leaks=1 ctest --test-dir build/sanitize --output-on-failure -j "$jobs" \
      -LE "consumer|render|dotnet|browser"

# The Python package (scripts/python-env.sh: one py3-none wheel in Debian's 3.11 with numpy 2 and with
# numpy 1.24, and in pyenv's 3.9 and 3.13 where pyenv has them; CI requires them),
# its tests against tween_cli's own output and scipy, and its stubs.
stage "the Python package"
bash scripts/python-env.sh
mapfile -t venvs < build/python-envs.txt
for venv in "${venvs[@]}"; do
  echo "test.sh: the Python package's tests in $venv"
  TWEEN_CLI="$PWD/build/test/tools/tween_cli" "$venv/bin/python" -m pytest -q -p no:cacheprovider python/tests
done
.venv/bin/python -m mypy --strict --cache-dir=/dev/null examples/python/tween_poses.py
.venv/bin/python -m mypy --strict --cache-dir=/dev/null python/posetween   # the inline hints themselves
.venv/bin/python examples/python/tween_poses.py build/test/python-example

# The Blender add-on's one zip (the package's wheel inside): both formats
# checked (the extension's manifest, the legacy bl_info); then, when Blender
# is installed (CI installs it), installed as a user installs it, against
# tween_cli's frames; then undo and the panel under Xvfb (Blender's undo needs
# a window).
stage "the Blender add-on"
bash scripts/build-blender-addon.sh "$(ls dist/posetween-*-py3-none-*.whl)"
/usr/bin/python3 tests/blender/test_zip.py dist/posetween_blender.zip include/posetween/version.hpp
if command -v blender >/dev/null; then
  user_scripts="$(mktemp -d)"
  trap 'rm -rf "$user_scripts"' EXIT
  BLENDER_USER_SCRIPTS="$user_scripts" blender -b --factory-startup --python-exit-code 1 \
    -P tests/blender/test_addon.py -- dist/posetween_blender.zip build/test/tools/tween_cli build/test/blender-addon
  if command -v xvfb-run >/dev/null; then
    blender -b --factory-startup --python-expr \
      "import bpy; bpy.ops.wm.save_as_mainfile(filepath='$PWD/build/test/blender-ui.blend')" >/dev/null
    BLENDER_USER_SCRIPTS="$user_scripts" timeout 300 xvfb-run -a -s "-screen 0 1280x720x24" \
      blender --factory-startup --enable-event-simulate build/test/blender-ui.blend \
      -P tests/blender/test_ui.py -- dist/posetween_blender.zip build/test/blender-panel.png
  fi
fi

# The Windows cross build (scripts/install-deps.sh --windows: mingw-w64 and
# Wine; CI installs them): tween_cli.exe and posetween_c.dll, tested under
# Wine against this build.
if command -v x86_64-w64-mingw32-g++-posix >/dev/null && command -v wine >/dev/null; then
  stage "the Windows cross build under Wine"
  TWEEN_CLI="$PWD/build/test/tools/tween_cli" bash scripts/build-windows.sh --test
  bash scripts/windows-python.sh   # the Python package's tests in Windows CPython 3.9 and 3.11 under Wine
fi

# The farm script on a one-node Slurm cluster (started and stopped by the
# test, as root), when Slurm, munge and Blender are installed (CI installs them).
if command -v blender >/dev/null && command -v slurmctld >/dev/null && command -v munged >/dev/null &&
   [ "$(id -u)" -eq 0 ]; then
  stage "the farm script on Slurm"
  TWEEN_CLI="$PWD/build/test/tools/tween_cli" /usr/bin/python3 -m unittest -v tests/farm/test_farm.py
fi
stage "done"

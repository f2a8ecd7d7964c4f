#!/usr/bin/env bash
# One command from a fresh clone: installs every dependency (Debian packages,
# through sudo when not root), builds posetween and tween_cli, and runs the
# main job on the bundled example: the cube in examples/data turned and
# moved, written as an OBJ frame sequence, as an animated GLB and as a page
# that plays it (open out/cube.html in a browser) under out/; and the Python
# package into .venv.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/install-deps.sh "$@"
cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release -DPOSETWEEN_BUILD_TESTS=OFF
cmake --build build/release -j "$(nproc)"

cli=build/release/tools/tween_cli
"$cli" examples/data/cube_start.obj examples/data/cube_end.obj -n 48 -o out/frames/frame_%04d.obj
"$cli" examples/data/cube_start.obj examples/data/cube_end.obj -n 48 -o out/cube.glb --fps 24
"$cli" examples/data/cube_start.obj examples/data/cube_end.obj -n 48 -o out/cube.html --fps 24
# The Python package, built once and installed into .venv (numpy 2.x) and
# .venv-np1 (Debian's numpy 1.24, what Blender runs).
bash scripts/python-env.sh
echo "setup.sh: done. Frames in out/frames/, animation in out/cube.glb, a page that plays it in out/cube.html (open it in a browser); tween_cli is $cli; Python: .venv/bin/python -c 'import posetween'"

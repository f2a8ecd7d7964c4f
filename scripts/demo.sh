#!/usr/bin/env bash
# The seed's demo 1, end to end: generates the cube poses from scratch,
# interpolates them with tween_cli into an animated GLB, and renders it in
# Blender to out/demo/cube.gif (480x270, also copied to docs/demo.gif) and
# out/demo/cube.mp4 (1280x720). Needs scripts/install-deps.sh --render.
set -euo pipefail
cd "$(dirname "$0")/.."

if [ ! -x build/release/tools/tween_cli ]; then
  cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release -DPOSETWEEN_BUILD_TESTS=OFF
  cmake --build build/release -j "$(nproc)" --target tween_cli
fi
out=out/demo
mkdir -p "$out"
python3 examples/demos/make_cube_poses.py "$out"
build/release/tools/tween_cli "$out/cube_start.obj" "$out/cube_end.obj" -n 48 -o "$out/cube.glb" --fps 24

render() {
  if ! blender -b --factory-startup --python-exit-code 1 -P examples/blender/render.py -- "$@" >"$out/blender.log" 2>&1; then
    grep -h '^render.py' "$out/blender.log" >&2 || tail -n 20 "$out/blender.log" >&2
    echo "demo.sh: rendering $2 failed (log: $out/blender.log)" >&2
    exit 1
  fi
  grep -h '^render.py' "$out/blender.log"
}
render "$out/cube.glb" "$out/cube.gif" --resolution 480x270 --samples 24
render "$out/cube.glb" "$out/cube.mp4" --resolution 1280x720 --samples 12
cp "$out/cube.gif" docs/demo.gif
echo "demo.sh: wrote $out/cube.gif, $out/cube.mp4 and docs/demo.gif"

#!/usr/bin/env bash
# The README's two demos, end to end, from scratch. Needs
# scripts/install-deps.sh --render.
#   scripts/demo.sh          both
#   scripts/demo.sh cube     demo 1: the cube poses, interpolated into an animated GLB, rendered to
#                            out/demo/cube.gif (480x270, also docs/demo.gif) and out/demo/cube.mp4 (1280x720)
#   scripts/demo.sh sphere   demo 2: 64 boxes onto a sphere, then to a shuffled formation at x + 300,
#                            the camera on a path: out/demo/sphere.mp4 (1280x720, 30 fps, H.264) and
#                            out/demo/sphere.gif (400x224, 15 fps, also docs/demo2.gif)
set -euo pipefail
cd "$(dirname "$0")/.."
which="${1:-all}"
python="${PYTHON:-/usr/bin/python3}"  # Debian's, with numpy and scipy

if [ ! -x build/release/tools/tween_cli ]; then
  cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release -DPOSETWEEN_BUILD_TESTS=OFF
  cmake --build build/release -j "$(nproc)" --target tween_cli
fi
tween=build/release/tools/tween_cli
out=out/demo
mkdir -p "$out"

render() {
  if ! blender -b --factory-startup --python-exit-code 1 -P examples/blender/render.py -- "$@" >"$out/blender.log" 2>&1; then
    grep -h '^render.py' "$out/blender.log" >&2 || tail -n 20 "$out/blender.log" >&2
    echo "demo.sh: rendering $2 failed (log: $out/blender.log)" >&2
    exit 1
  fi
  grep -h '^render.py' "$out/blender.log"
}

if [ "$which" = all ] || [ "$which" = cube ]; then
  "$python" examples/demos/make_cube_poses.py "$out"
  "$tween" "$out/cube_start.obj" "$out/cube_end.obj" -n 48 -o "$out/cube.glb" --fps 24
  render "$out/cube.glb" "$out/cube.gif" --resolution 480x270 --samples 24
  render "$out/cube.glb" "$out/cube.mp4" --resolution 1280x720 --samples 12
  cp "$out/cube.gif" docs/demo.gif
  echo "demo.sh: wrote $out/cube.gif, $out/cube.mp4 and docs/demo.gif"
fi

if [ "$which" = all ] || [ "$which" = sphere ]; then
  "$python" examples/demos/make_sphere_demo.py "$out/sphere"
  s="$out/sphere"
  # Two eased processes (each box settles on the sphere, then at its slot),
  # parts matched by name (the names carry the shuffle).
  keys=("$s/grid.glb" "$s/sphere.glb" "$s/formation.glb")
  "$tween" "${keys[@]}" -n 180 --key-frames 0,90,179 --ease in-out --match-parts name -o "$s/anim.glb" --fps 30
  render "$s/anim.glb" "$out/sphere.mp4" --resolution 1280x720 --engine EEVEE --samples 16 --camera "path:$s/camera.json"
  # The GIF at half the frame rate: every other frame, the same motion.
  "$tween" "${keys[@]}" -n 90 --key-frames 0,45,89 --ease in-out --match-parts name -o "$s/anim15.glb" --fps 15
  "$python" - "$s/camera.json" "$s/camera15.json" <<'PY'
import json, sys
doc = json.load(open(sys.argv[1]))
for k in doc["frames"]:
    k["frame"] = k["frame"] * 89 / 179
json.dump(doc, open(sys.argv[2], "w"))
PY
  render "$s/anim15.glb" "$out/sphere.gif" --resolution 400x224 --engine EEVEE --samples 16 --camera "path:$s/camera15.json"
  cp "$out/sphere.gif" docs/demo2.gif
  echo "demo.sh: wrote $out/sphere.mp4, $out/sphere.gif and docs/demo2.gif"
fi

"""Run inside Blender: imports an animated glTF through Blender's own
importer and prints every object's world matrix at the given frames of the
animation, as JSON on the stdout line that starts with WORLD_MATRICES.

    blender -b --factory-startup --python-exit-code 1 -P world_matrices.py -- FILE FPS FRAME [FRAME ...]

Frame k is key k of the glTF (time k / FPS): Blender converts key times
with the scene's frame rate at import, so it is set first."""
import json
import sys

import bpy

args = sys.argv[sys.argv.index("--") + 1:]
path, fps, frames = args[0], float(args[1]), [int(f) for f in args[2:]]
bpy.ops.wm.read_factory_settings(use_empty=True)
scene = bpy.context.scene
scene.render.fps = int(round(fps))
scene.render.fps_base = scene.render.fps / fps
bpy.ops.import_scene.gltf(filepath=path, import_shading="SMOOTH")
animated = [o for o in bpy.data.objects if o.animation_data and o.animation_data.action]
start = min(int(round(o.animation_data.action.frame_range[0])) for o in animated)
out = {}
for k in frames:
    scene.frame_set(start + k)
    out[str(k)] = {o.name: [list(row) for row in o.matrix_world] for o in bpy.data.objects}
print("WORLD_MATRICES " + json.dumps(out))

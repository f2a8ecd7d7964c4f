"""Renders tween_cli's output headless in Blender: an animated glTF/GLB or an
OBJ frame sequence, to an MP4, a GIF or numbered PNG frames.

    blender -b --factory-startup --python-exit-code 1 \\
        -P examples/blender/render.py -- INPUT OUTPUT [options]

INPUT   anim.glb / anim.gltf written by tween_cli, or an OBJ frame pattern
        such as frames/frame_%04d.obj
OUTPUT  out.mp4 (H.264), out.gif, or a PNG pattern out/frame_####.png
        (or out/frame_%04d.png)

Run with --help after -- for the options. Written for Blender 3.4 (Debian 12);
it checks everything it relies on and exits non-zero with one line on error.
"""
import argparse
import glob
import json
import math
import os
import re
import shutil
import signal
import struct
import subprocess
import sys
import tempfile

import bpy
from mathutils import Vector


class render_error(Exception):
    pass


def parse_args(argv):
    p = argparse.ArgumentParser(prog="render.py", description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("input", help="animated .glb/.gltf, or an OBJ frame pattern (frames/frame_%%04d.obj)")
    p.add_argument("output", help="out.mp4, out.gif, or a PNG pattern (out/frame_####.png or %%04d)")
    p.add_argument("--resolution", default="1280x720", help="WxH (default 1280x720; MP4 sizes are rounded up to even)")
    p.add_argument("--fps", type=float, default=None, help="frames per second (default: the animation's, else 24)")
    p.add_argument("--samples", type=int, default=32, help="render samples (Cycles, EEVEE; default 32)")
    p.add_argument("--engine", default="CYCLES", choices=["CYCLES", "EEVEE", "WORKBENCH"], help="default CYCLES (CPU)")
    p.add_argument("--camera", default="auto",
                   help="auto: frame the whole motion from a fixed viewpoint; orbit: circle it once; "
                        "path:FILE.json: follow the camera keys in FILE (see the README)")
    p.add_argument("--frame-range", default=None, help="A:B, render only frames A to B (for render farms)")
    p.add_argument("--no-ground", action="store_true", help="no ground plane (and so no cast shadow)")
    return p.parse_args(argv)


def log(msg):
    print("render.py: " + msg, flush=True)


# --- input -------------------------------------------------------------------------

def gltf_animation_fps(path):
    """Frames per second of tween_cli's animation: keys at k / fps seconds, from
    the first key's time to the last (a tween_cli --frame-range slice starts
    at A / fps, not at 0). Returns (fps or None, first time, last time)."""
    try:
        if path.lower().endswith(".glb"):
            with open(path, "rb") as f:
                data = f.read()
            (jlen,) = struct.unpack_from("<I", data, 12)
            doc = json.loads(data[20:20 + jlen])
        else:
            with open(path) as f:
                doc = json.load(f)
    except (OSError, ValueError, struct.error) as e:
        raise render_error("%s: cannot read it as glTF: %s" % (path, e))
    anims = doc.get("animations") or []
    if not anims:
        raise render_error("%s: has no animation (write it with tween_cli -o anim.glb)" % path)
    acc = doc["accessors"][anims[0]["samplers"][0]["input"]]
    count, first, last = acc["count"], (acc.get("min") or [0])[0], (acc.get("max") or [0])[0]
    return ((count - 1) / (last - first) if count > 1 and last > first else None), first, last


def import_gltf(path):
    before = set(bpy.data.objects)
    try:
        res = bpy.ops.import_scene.gltf(filepath=path, import_shading="SMOOTH")
    except RuntimeError as e:
        raise render_error("%s: Blender's glTF importer failed: %s" % (path, str(e).strip().splitlines()[-1]))
    objs = [o for o in bpy.data.objects if o not in before]
    if "FINISHED" not in res or not any(o.type == "MESH" for o in objs):
        raise render_error("%s: the import produced no mesh" % path)
    animated = [o for o in objs if o.animation_data and o.animation_data.action]
    if not animated:
        raise render_error("%s: the imported scene has no animation" % path)
    start = min(int(round(o.animation_data.action.frame_range[0])) for o in animated)
    end = max(int(round(o.animation_data.action.frame_range[1])) for o in animated)
    return [o for o in objs if o.type == "MESH"], (start, end)


def obj_frames(pattern):
    """The files of an OBJ frame pattern (printf %d or ####), by frame number."""
    m = re.search(r"%0?(\d*)d|#+", pattern)
    if not m:
        raise render_error("%s: not a frame pattern (use frames/frame_%%04d.obj)" % pattern)
    prefix, suffix = pattern[:m.start()], pattern[m.end():]
    rx = re.compile(re.escape(os.path.basename(prefix)) + r"(-?\d+)" + re.escape(suffix) + "$")
    folder = os.path.dirname(prefix) or "."
    if not os.path.isdir(folder):
        raise render_error("%s: no such directory '%s'" % (pattern, folder))
    found = sorted((int(mm.group(1)), os.path.join(folder, f))
                   for f in os.listdir(folder) for mm in [rx.match(f)] if mm)
    if not found:
        raise render_error("%s: no files match the pattern" % pattern)
    return found


def import_obj_sequence(pattern):
    frames = obj_frames(pattern)
    numbers = [n for n, _ in frames]
    if numbers != list(range(numbers[0], numbers[0] + len(numbers))):
        raise render_error("%s: frame numbers are not consecutive (%d files from %d to %d)"
                           % (pattern, len(numbers), numbers[0], numbers[-1]))
    objs = []
    for n, path in frames:
        before = set(bpy.data.objects)
        # wm.obj_import keeps the vertex order; it returns FINISHED with no
        # objects for a missing or unreadable file, so check what it made.
        bpy.ops.wm.obj_import(filepath=path)
        new = [o for o in bpy.data.objects if o not in before and o.type == "MESH"]
        if not new:
            raise render_error("%s: the OBJ import produced no mesh" % path)
        for o in new:
            o["posetween_frame"] = n
            # Visible on its own frame only.
            for f, hidden in ((n - 1, True), (n, False), (n + 1, True)):
                o.hide_render = o.hide_viewport = hidden
                o.keyframe_insert("hide_render", frame=f)
                o.keyframe_insert("hide_viewport", frame=f)
        objs += new
    return objs, (numbers[0], numbers[-1])


# --- camera path -------------------------------------------------------------------

def natural_spline(xs, ys):
    """The natural cubic spline through (xs[i], ys[i]) (C2, zero curvature
    at the ends), as a function of x; clamped to the ends outside."""
    n = len(xs)
    if n == 2:
        return lambda x: ys[0] + (ys[1] - ys[0]) * min(1.0, max(0.0, (x - xs[0]) / (xs[1] - xs[0])))
    h = [xs[i + 1] - xs[i] for i in range(n - 1)]
    # Second derivatives m[i] from the tridiagonal system (Thomas algorithm).
    a, b, c, d = [0.0] * n, [1.0] * n, [0.0] * n, [0.0] * n
    for i in range(1, n - 1):
        a[i], b[i], c[i] = h[i - 1], 2 * (h[i - 1] + h[i]), h[i]
        d[i] = 6 * ((ys[i + 1] - ys[i]) / h[i] - (ys[i] - ys[i - 1]) / h[i - 1])
    for i in range(1, n):
        w = a[i] / b[i - 1]
        b[i] -= w * c[i - 1]
        d[i] -= w * d[i - 1]
    m = [0.0] * n
    m[n - 1] = d[n - 1] / b[n - 1]
    for i in range(n - 2, -1, -1):
        m[i] = (d[i] - c[i] * m[i + 1]) / b[i]

    def at(x):
        x = min(xs[-1], max(xs[0], x))
        i = max(0, min(n - 2, next((k for k in range(n - 1) if x < xs[k + 1]), n - 2)))
        t0, t1 = x - xs[i], xs[i + 1] - x
        return (m[i] * t1 ** 3 + m[i + 1] * t0 ** 3) / (6 * h[i]) + (ys[i] / h[i] - m[i] * h[i] / 6) * t1 + \
               (ys[i + 1] / h[i] - m[i + 1] * h[i] / 6) * t0
    return at


def read_camera_path(path):
    """The keys of a camera path file: {"frames": [{"frame": F, "position":
    [x, y, z], "look_at": [x, y, z]}, ...], "lens_mm": 35 or "yfov": radians},
    in the coordinates of the input files (glTF's, Y up)."""
    try:
        with open(path) as f:
            doc = json.load(f)
    except OSError as e:
        raise render_error("%s: cannot read the camera path: %s" % (path, e.strerror or e))
    except ValueError as e:
        raise render_error("%s: the camera path is not valid JSON: %s" % (path, e))
    keys = doc.get("frames") if isinstance(doc, dict) else None
    if not isinstance(keys, list) or len(keys) < 2:
        raise render_error("%s: a camera path needs a 'frames' list of at least 2 keys" % path)

    def number(v, what):
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            raise render_error("%s: %s is not a finite number" % (path, what))
        return float(v)

    out = []
    for i, k in enumerate(keys):
        if not isinstance(k, dict) or not all(f in k for f in ("frame", "position", "look_at")):
            raise render_error("%s: key %d needs 'frame', 'position' and 'look_at'" % (path, i))
        vecs = []
        for field in ("position", "look_at"):
            v = k[field]
            if not isinstance(v, list) or len(v) != 3:
                raise render_error("%s: key %d: '%s' is not [x, y, z]" % (path, i, field))
            vecs.append([number(c, "key %d's %s" % (i, field)) for c in v])
        frame = number(k["frame"], "key %d's frame" % i)
        if out and frame <= out[-1][0]:
            raise render_error("%s: key %d: frames must increase (%g after %g)" % (path, i, frame, out[-1][0]))
        out.append((frame, vecs[0], vecs[1]))
    lens = doc.get("lens_mm")
    yfov = doc.get("yfov")
    if lens is not None and (number(lens, "lens_mm") <= 0):
        raise render_error("%s: lens_mm must be > 0" % path)
    if yfov is not None and not 0 < number(yfov, "yfov") < math.pi:
        raise render_error("%s: yfov must be in (0, pi) radians" % path)
    return out, lens, yfov


def follow_camera_path(cam, target, path, frames):
    """Keys the camera and its look-at point on every frame, from natural
    cubic splines through the file's keys (no corners at the keys)."""
    keys, lens, yfov = read_camera_path(path)
    to_blender = lambda v: Vector((v[0], -v[2], v[1]))  # glTF Y up -> Blender Z up, as the importers do
    times = [k[0] for k in keys]
    pos = [natural_spline(times, [to_blender(k[1])[c] for k in keys]) for c in range(3)]
    look = [natural_spline(times, [to_blender(k[2])[c] for k in keys]) for c in range(3)]
    if yfov is not None:
        cam.data.sensor_fit = "VERTICAL"
        cam.data.angle_y = yfov
    elif lens is not None:
        cam.data.lens = lens
    cam.parent = None
    for f in range(frames[0], frames[1] + 1):
        cam.location = Vector([p(f) for p in pos])
        target.location = Vector([q(f) for q in look])
        cam.keyframe_insert("location", frame=f)
        target.keyframe_insert("location", frame=f)
    # Far enough for the ground plane's horizon; near enough for depth precision.
    far = max((Vector(k[1]) - Vector(k[2])).length for k in keys)
    cam.data.clip_start = max(far / 1000, 1e-4)
    cam.data.clip_end = far * 500


# --- scene -------------------------------------------------------------------------

def motion_bounds(objs, frames):
    """The world bounding box of the meshes over every frame of the motion."""
    scene = bpy.context.scene
    lo, hi = Vector((math.inf,) * 3), Vector((-math.inf,) * 3)
    for f in range(frames[0], frames[1] + 1):
        scene.frame_set(f)
        for o in objs:
            if "posetween_frame" in o and o["posetween_frame"] != f:
                continue
            for corner in o.bound_box:
                w = o.matrix_world @ Vector(corner)
                lo = Vector(map(min, lo, w))
                hi = Vector(map(max, hi, w))
    if not all(math.isfinite(c) for c in list(lo) + list(hi)):
        raise render_error("the meshes have no extent to frame")
    return lo, hi


def neutral_material():
    mat = bpy.data.materials.new("posetween neutral")
    mat.use_nodes = True
    bsdf = mat.node_tree.nodes.get("Principled BSDF")
    bsdf.inputs["Base Color"].default_value = (0.12, 0.22, 0.45, 1.0)  # a calm slate blue
    bsdf.inputs["Roughness"].default_value = 0.45
    return mat


def build_scene(objs, frames, args, width, height):
    scene = bpy.context.scene
    mat = None
    for o in objs:
        if not o.data.materials or all(m is None for m in o.data.materials):
            mat = mat or neutral_material()
            o.data.materials.clear()
            o.data.materials.append(mat)
    lo, hi = motion_bounds(objs, frames)
    center, size = (lo + hi) / 2, hi - lo
    radius = max(size.length / 2, 1e-6)

    if not args.no_ground:
        bpy.ops.mesh.primitive_plane_add(size=radius * 60, location=(center.x, center.y, lo.z))
        ground = bpy.context.active_object
        ground.name = "posetween ground"
        gm = bpy.data.materials.new("posetween ground")
        gm.use_nodes = True
        gm.node_tree.nodes.get("Principled BSDF").inputs["Base Color"].default_value = (0.5, 0.5, 0.52, 1.0)
        ground.data.materials.append(gm)

    # Key light (sun, soft shadow) and a soft fill from the world.
    sun = bpy.data.objects.new("posetween key", bpy.data.lights.new("posetween key", type="SUN"))
    sun.data.energy = 4.5
    sun.data.angle = math.radians(8)
    sun.rotation_euler = (math.radians(40), math.radians(10), math.radians(30))
    scene.collection.objects.link(sun)
    world = scene.world or bpy.data.worlds.new("World")
    scene.world = world
    world.use_nodes = True
    bg = world.node_tree.nodes.get("Background")
    bg.inputs["Color"].default_value = (0.7, 0.72, 0.75, 1.0)
    bg.inputs["Strength"].default_value = 0.35

    cam_data = bpy.data.cameras.new("posetween camera")
    cam = bpy.data.objects.new("posetween camera", cam_data)
    scene.collection.objects.link(cam)
    scene.camera = cam
    # The camera's angle spans the larger image side (sensor fit AUTO); the
    # bounding sphere of the whole motion must fit the smaller one.
    aspect = width / height
    half = math.atan(math.tan(cam_data.angle / 2) / max(aspect, 1 / aspect))
    distance = radius / math.tan(half) * 1.1
    cam_data.clip_start = distance / 1000
    cam_data.clip_end = distance * 10 + radius * 20
    target = bpy.data.objects.new("posetween target", None)
    target.location = center
    scene.collection.objects.link(target)
    direction = Vector((0.9, -1.5, 0.7)).normalized()
    cam.location = center + direction * distance
    track = cam.constraints.new(type="TRACK_TO")
    track.target = target
    track.track_axis = "TRACK_NEGATIVE_Z"
    track.up_axis = "UP_Y"
    if args.camera.startswith("path:"):
        follow_camera_path(cam, target, args.camera[5:], frames)
    elif args.camera == "orbit":
        # Circle once over the frame range: parent to the turning target.
        cam.parent = target
        cam.location = direction * distance
        target.rotation_euler = (0, 0, 0)
        target.keyframe_insert("rotation_euler", frame=frames[0])
        target.rotation_euler = (0, 0, 2 * math.pi)
        target.keyframe_insert("rotation_euler", frame=frames[1] + 1)
        for fc in target.animation_data.action.fcurves:
            for kp in fc.keyframe_points:
                kp.interpolation = "LINEAR"


def configure_render(args, width, height, fps):
    scene = bpy.context.scene
    r = scene.render
    r.resolution_x, r.resolution_y, r.resolution_percentage = width, height, 100
    r.fps = max(1, int(round(fps)))
    r.fps_base = r.fps / fps
    if args.engine == "CYCLES":
        r.engine = "CYCLES"
        scene.cycles.device = "CPU"
        scene.cycles.samples = args.samples
        scene.cycles.use_denoising = False  # Debian's Blender is built without OpenImageDenoise
    elif args.engine == "EEVEE":
        r.engine = "BLENDER_EEVEE"
        scene.eevee.taa_render_samples = args.samples
        scene.eevee.use_soft_shadows = True
    else:
        r.engine = "BLENDER_WORKBENCH"
        scene.display.shading.light = "STUDIO"
        scene.display.shading.show_shadows = True
    r.film_transparent = False
    scene.view_settings.view_transform = "Filmic"
    scene.view_settings.look = "Medium High Contrast"


# --- output ------------------------------------------------------------------------

def png_pattern(output):
    """Blender's '#' form of a PNG frame pattern."""
    m = re.search(r"%0?(\d*)d", output)
    if m:
        width = int(m.group(1) or 1)
        return output[:m.start()] + "#" * width + output[m.end():]
    if "#" in output:
        return output
    raise render_error("%s: a PNG output needs a frame pattern (out/frame_####.png)" % output)


def check_writable(path):
    """Creates the output's folder if needed and proves it can hold a file."""
    folder = os.path.dirname(os.path.abspath(path))
    try:
        os.makedirs(folder, exist_ok=True)
        with tempfile.TemporaryFile(dir=folder):
            pass
    except OSError as e:
        raise render_error("%s: cannot write to '%s': %s" % (path, folder, e.strerror or e))
    return folder


# --- signals ------------------------------------------------------------------------
# SIGINT and SIGTERM (a farm's scheduler cancelling or pre-empting the task)
# end the run with 130 or 143 and nothing half-written: every frame is
# rendered into a private folder and renamed into place once whole, movies
# move into place at the end, and the private folder goes with the run.
# Blender renders in C, so Python's handler runs at the next frame; the
# frame handlers below then clean up and end the process.

stop = {"signal": 0, "work": None}


def on_signal(signum, frame):
    stop["signal"] = signum


def stop_if_asked(*_):
    if stop["signal"]:
        if stop["work"]:
            shutil.rmtree(stop["work"], ignore_errors=True)
        name = {signal.SIGINT: "SIGINT", signal.SIGTERM: "SIGTERM"}.get(stop["signal"], str(stop["signal"]))
        print("render.py: interrupted by %s; nothing half-written is left" % name, file=sys.stderr, flush=True)
        os._exit(128 + stop["signal"])


def render_frames(pattern, finals=None):
    """Renders the scene's frame range to `pattern` (in the private folder);
    with `finals` (frame -> final path), each frame is moved there as soon as
    Blender has written it whole."""
    scene = bpy.context.scene
    scene.render.filepath = pattern

    def written(scene_, *_):
        if finals is not None:
            f = scene_.frame_current
            os.replace(scene_.render.frame_path(frame=f), finals(f))
        stop_if_asked()
    handlers = bpy.app.handlers
    handlers.frame_change_pre.append(stop_if_asked)
    handlers.render_write.append(written)
    try:
        bpy.ops.render.render(animation=True)
    finally:
        handlers.frame_change_pre.remove(stop_if_asked)
        handlers.render_write.remove(written)
    stop_if_asked()


def checked_output(args):
    """The output's size and extension from the options, refused before any
    work when wrong (H.264 gets even sizes, with a note)."""
    m = re.fullmatch(r"(\d+)x(\d+)", args.resolution)
    if not m or int(m.group(1)) < 2 or int(m.group(2)) < 2:
        raise render_error("--resolution: '%s' is not WxH" % args.resolution)
    width, height = int(m.group(1)), int(m.group(2))
    if args.camera not in ("auto", "orbit") and not args.camera.startswith("path:"):
        raise render_error("--camera: '%s' is not auto, orbit or path:FILE.json" % args.camera)
    if args.camera.startswith("path:"):
        read_camera_path(args.camera[5:])  # refuse a bad file before any work
    out_ext = os.path.splitext(args.output)[1].lower()
    if out_ext not in (".mp4", ".gif", ".png"):
        raise render_error("%s: the output must end in .mp4, .gif or .png" % args.output)
    if out_ext == ".mp4" and (width % 2 or height % 2):
        log("H.264 needs even sizes: rendering %dx%d instead of %dx%d" % (width + width % 2, height + height % 2, width, height))
        width, height = width + width % 2, height + height % 2
    if out_ext == ".png":
        png_pattern(args.output)
    if out_ext == ".gif" and not shutil.which("ffmpeg"):
        raise render_error("a GIF needs ffmpeg on PATH (apt-get install ffmpeg)")
    return width, height, out_ext


def load_input(args, width, height):
    """The animation's objects, frames and fps, into an empty scene."""
    for o in list(bpy.data.objects):  # factory startup has a cube, a light and a camera
        bpy.data.objects.remove(o, do_unlink=True)
    if args.input.lower().endswith((".glb", ".gltf")):
        if not os.path.isfile(args.input):
            raise render_error("%s: no such file" % args.input)
        anim_fps, first_time, last_time = gltf_animation_fps(args.input)
        if anim_fps:
            log("%s: keys from %g s to %g s: %g fps" % (args.input, first_time, last_time, anim_fps))
        fps = args.fps or anim_fps or 24.0
        # Keys land on whole frames when the scene runs at the animation's rate.
        configure_render(args, width, height, anim_fps or fps)
        objs, frames = import_gltf(args.input)
        configure_render(args, width, height, fps)
    elif args.input.lower().endswith(".obj"):
        fps = args.fps or 24.0
        configure_render(args, width, height, fps)
        objs, frames = import_obj_sequence(args.input)
    else:
        raise render_error("%s: the input must be a .glb/.gltf or an OBJ frame pattern" % args.input)
    return objs, frames, fps


def chosen_range(args, frames):
    """--frame-range A:B within the animation's frames, or all of them."""
    if not args.frame_range:
        return frames
    fr = re.fullmatch(r"(-?\d+):(-?\d+)", args.frame_range)
    if not fr or not frames[0] <= int(fr.group(1)) <= int(fr.group(2)) <= frames[1]:
        raise render_error("--frame-range: '%s' is not A:B within the animation's frames %d:%d"
                           % (args.frame_range, frames[0], frames[1]))
    return int(fr.group(1)), int(fr.group(2))


def write_output(args, out_ext, work, fps, render_range):
    """Renders the scene's frames in `work` and moves the result to the
    output: PNG frames, an H.264 movie, or a GIF made by ffmpeg."""
    scene = bpy.context.scene
    if out_ext == ".png":
        scene.render.image_settings.file_format = "PNG"
        final = png_pattern(args.output)
        render_frames(os.path.join(work, "frame_####.png"), lambda f: final_frame(final, f))
    elif out_ext == ".mp4":
        s = scene.render
        s.image_settings.file_format = "FFMPEG"
        s.ffmpeg.format = "MPEG4"
        s.ffmpeg.codec = "H264"
        s.ffmpeg.constant_rate_factor = "HIGH"
        s.ffmpeg.ffmpeg_preset = "GOOD"
        s.use_file_extension = False
        render_frames(os.path.join(work, "movie.mp4"))
        made = glob.glob(os.path.join(work, "movie*.mp4"))
        if len(made) != 1:
            raise render_error("%s: Blender's FFMPEG output wrote no movie" % args.output)
        os.replace(made[0], args.output)
    else:
        scene.render.image_settings.file_format = "PNG"
        render_frames(os.path.join(work, "frame_####"))
        cmd = ["ffmpeg", "-v", "error", "-y", "-framerate", "%g" % fps, "-start_number", str(render_range[0]),
               "-i", os.path.join(work, "frame_%04d.png"),
               "-vf", "split[a][b];[a]palettegen=stats_mode=diff[p];[b][p]paletteuse=dither=bayer",
               "-loop", "0", os.path.join(work, "out.gif")]
        p = subprocess.run(cmd, capture_output=True, text=True)
        if p.returncode != 0:
            raise render_error("%s: ffmpeg failed: %s" % (args.output, p.stderr.strip().splitlines()[-1:]))
        os.replace(os.path.join(work, "out.gif"), args.output)


def main():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    args = parse_args(argv)
    width, height, out_ext = checked_output(args)
    out_folder = check_writable(args.output)
    objs, frames, fps = load_input(args, width, height)
    render_range = chosen_range(args, frames)
    build_scene(objs, frames, args, width, height)
    scene = bpy.context.scene
    scene.frame_start, scene.frame_end = render_range
    log("%s: %d frames (%d to %d) at %g fps, %dx%d, %s" % (args.input, render_range[1] - render_range[0] + 1,
        render_range[0], render_range[1], fps, width, height, args.engine))
    work = tempfile.mkdtemp(prefix=".render-", dir=out_folder)
    stop["work"] = work
    try:
        write_output(args, out_ext, work, fps, render_range)
    finally:
        shutil.rmtree(work, ignore_errors=True)
    log("wrote " + args.output)


def final_frame(pattern, frame):
    """The path of `frame` in a '#' PNG pattern."""
    m = re.search(r"#+", pattern)
    return pattern[:m.start()] + "%0*d" % (len(m.group(0)), frame) + pattern[m.end():]


if __name__ == "__main__":
    signal.signal(signal.SIGINT, on_signal)
    signal.signal(signal.SIGTERM, on_signal)
    try:
        main()
    except render_error as e:
        print("render.py: error: %s" % e, file=sys.stderr, flush=True)
        sys.exit(1)

"""The add-on's work, apart from its UI: Blender data to arrays, a posetween
plan, and actions keyed from it. Every check is made before the scene is
touched, so that a failure leaves it as it was."""
import re

import bpy
import mathutils
import numpy as np

from ._vendor import posetween as pt  # the package and its library, inside the add-on (relative: an extension's rule)


class TweenError(Exception):
    """What the operator reports (tween_cli's text where posetween raised it; a hint
    names the panel's field, not the Python keyword)."""

    def __init__(self, text):
        super().__init__(text.replace("(tolerance= to relax)", "(Tolerance to relax)"))


def natural_key(name):
    """Cube, Cube.001, Cube.002, Cube.010 in that order; numbers compared as numbers."""
    return [int(p) if p.isdigit() else p for p in re.split(r"(\d+)", name)]


def base_name(name):
    """Blender's .001 suffixes stripped: Wheel.003 -> Wheel."""
    return re.sub(r"\.\d{3}$", "", name)


def as_array(matrix):
    return np.array([list(row) for row in matrix], dtype=np.float64)


def mesh_arrays(obj, depsgraph, world=None):
    """(world vertices (V, 3), face sizes, face corner indices) of the evaluated mesh;
    `world` replaces the object's matrix_world (the live slider's rest pose)."""
    ev = obj.evaluated_get(depsgraph)
    me = ev.to_mesh()
    try:
        co = np.empty(3 * len(me.vertices), dtype=np.float32)
        me.vertices.foreach_get("co", co)
        sizes = np.empty(len(me.polygons), dtype=np.int64)
        me.polygons.foreach_get("loop_total", sizes)
        starts = np.empty(len(me.polygons), dtype=np.int64)
        me.polygons.foreach_get("loop_start", starts)
        loops = np.empty(len(me.loops), dtype=np.int64)
        me.loops.foreach_get("vertex_index", loops)
    finally:
        ev.to_mesh_clear()
    if np.array_equal(starts, np.cumsum(sizes) - sizes):  # the usual layout: polygons' loops in order
        corners = loops[:int(sizes.sum())]
    else:
        corners = np.concatenate([loops[s:s + k] for s, k in zip(starts, sizes)]) if len(sizes) else loops[:0]
    m = as_array(world if world is not None else obj.matrix_world)
    return co.reshape(-1, 3).astype(np.float64) @ m[:3, :3].T + m[:3, 3], sizes, corners


def integers(text, name):
    text = text.strip()
    if not text:
        return None
    try:
        return [int(x) for x in text.split(",")]
    except ValueError:
        raise TweenError("%s: '%s' is not a comma-separated list of integers" % (name, text))


def motion_options(props, frame_start, frame_end):
    """The plan's motion keywords from the operator's or the panel's properties."""
    frames = frame_end - frame_start + 1
    keys = integers(props.key_frames, "key_frames")
    return dict(frames=frames, key_frames=None if keys is None else [k - frame_start for k in keys],
                interp=props.interp.lower(), ease=props.ease.lower().replace("_", "-"),
                turns=integers(props.turns, "turns"), motion=props.motion.lower(), tolerance=props.tolerance)


def plan_objects(start, keys, depsgraph, props, frame_start, frame_end, rest=None, two_poses=False):
    """The plan of START (the active object) through the key objects (two_poses: the
    live slider's pair, whose key frames are the range's ends and turns the first)."""
    scenes, names = [], []
    for i, obj in enumerate([start] + keys):
        v, sizes, corners = mesh_arrays(obj, depsgraph, rest if i == 0 else None)
        scenes.append(dict(vertices=v, face_sizes=sizes, face_indices=corners))
        names.append(obj.name)
    try:
        options = motion_options(props, frame_start, frame_end)
        if two_poses:
            options["key_frames"] = None
            options["turns"] = options["turns"][:1] if options["turns"] else None
        return pt.Plan.from_scenes(scenes, names=names, parts="whole", match=props.match.lower(),
                                   symmetry="error", **options)
    except pt.Error as e:
        raise TweenError(str(e))


def basis_of(world, obj, parent_world=None):
    """The matrix_basis that puts obj at `world` (a parent's world given, or the parent's current one)."""
    if obj.parent is None:
        return world
    pw = as_array(obj.parent.matrix_world) if parent_world is None else parent_world
    return np.linalg.inv(pw @ as_array(obj.matrix_parent_inverse)) @ world


def channels(bases):
    """location, rotation_quaternion (sign-continuous: Blender blends quaternion keys
    component-wise) and scale of each matrix_basis."""
    loc, rot, scale = [], [], []
    prev = None
    for b in bases:
        l, q, s = mathutils.Matrix(b.tolist()).decompose()
        q = np.array([q.w, q.x, q.y, q.z])
        if prev is not None and np.dot(q, prev) < 0:
            q = -q
        prev = q
        loc.append(list(l))
        rot.append(q)
        scale.append(list(s))
    return np.array(loc), np.array(rot), np.array(scale)


def key_object(obj, frames, bases, action_name):
    """One new action on obj, location/rotation_quaternion/scale keyed on every frame (linear)."""
    loc, rot, scale = channels(bases)
    obj.rotation_mode = "QUATERNION"
    action = bpy.data.actions.new(action_name)
    obj.animation_data_create()
    obj.animation_data.action = action
    linear = bpy.types.Keyframe.bl_rna.properties["interpolation"].enum_items["LINEAR"].value
    f = np.asarray(frames, dtype=np.float64)
    for path, values in (("location", loc), ("rotation_quaternion", rot), ("scale", scale)):
        for i in range(values.shape[1]):
            fc = action.fcurves.new(path, index=i, action_group="Object Transforms")
            fc.keyframe_points.add(len(f))
            co = np.empty(2 * len(f))
            co[0::2], co[1::2] = f, values[:, i]
            fc.keyframe_points.foreach_set("co", co)
            fc.keyframe_points.foreach_set("interpolation", [linear] * len(f))
            fc.update()
    return action


def frame_range(props, scene):
    """The operator's range (-1: the scene's), or the panel's (its Scene range ticked: the scene's)."""
    own = not getattr(props, "use_scene_range", False)
    start = props.frame_start if own and props.frame_start >= 0 else scene.frame_start
    end = props.frame_end if own and props.frame_end >= 0 else scene.frame_end
    if end <= start:
        raise TweenError("frame_end %d must come after frame_start %d" % (end, start))
    return start, end


def selected_poses(context):
    """START (the active object) and the other selected meshes (natural name order),
    or the reason they cannot be tweened."""
    start = context.active_object
    selected = [o for o in context.selected_objects if o.type == "MESH"]
    if context.mode != "OBJECT":
        return None, None, "works in Object mode"
    if start is None or start.type != "MESH" or start not in selected:
        return None, None, "make a selected mesh active: it is START"
    keys = sorted((o for o in selected if o != start), key=lambda o: natural_key(o.name))
    if not keys:
        return None, None, "select a second mesh: the pose START moves to"
    return start, keys, None


def collections_reason(start, keys):
    """Why tween_collections cannot run on these names (None: it can)."""
    if not start:
        return "pick the start collection"
    if not keys:
        return "pick a key collection"
    missing = [n for n in [start] + keys if n not in bpy.data.collections]
    if missing:
        return "no collection named '%s'" % missing[0]
    return None


def tween_selected(context, props):
    """The tween operator's work: returns a message; TweenError leaves the scene untouched."""
    start, keys, reason = selected_poses(context)
    if reason:
        raise TweenError("tween " + reason)
    fs, fe = frame_range(props, context.scene)
    plan = plan_objects(start, keys, context.evaluated_depsgraph_get(), props, fs, fe)
    w0 = as_array(start.matrix_world)
    frames = list(range(fs, fe + 1))
    bases = [basis_of(plan.pose(f - fs) @ w0, start) for f in frames]
    # Everything computed: now change the scene.
    key_object(start, frames, bases, start.name + " posetween")
    if props.hide_keys:
        for o in keys:
            o.hide_set(True)
            o.hide_render = True
    return "%s keyed on frames %d-%d through %d poses (rms %.3g)" % (start.name, fs, fe, len(keys) + 1, plan.rms)


def collection_scene(collection, depsgraph):
    """A collection's mesh objects (natural name order) as one scene of parts."""
    objs = sorted((o for o in collection.all_objects if o.type == "MESH"), key=lambda o: natural_key(o.name))
    if not objs:
        raise TweenError("collection '%s' has no mesh objects" % collection.name)
    verts, sizes, corners, parts, offset, faces = [], [], [], [], 0, 0
    for o in objs:
        v, s, c = mesh_arrays(o, depsgraph)
        parts.append((base_name(o.name), np.arange(offset, offset + len(v)), np.arange(faces, faces + len(s))))
        verts.append(v)
        sizes.append(s)
        corners.append(c + offset)
        offset += len(v)
        faces += len(s)
    return objs, dict(vertices=np.vstack(verts), face_sizes=np.concatenate(sizes),
                      face_indices=np.concatenate(corners), parts=parts)


def schedule_properties():
    """--schedule, as the collections operator's and the panel's properties."""
    from bpy.props import EnumProperty, FloatProperty
    items = [("TOGETHER", "Together", "every part over the whole range"),
             ("STAGGER", "Stagger", "each part Stagger frames after the one before (order: distance from the centre)"),
             ("COLLISION_FREE", "Collision-free", "timed, and led out where needed, so that no two parts touch")]
    return {"schedule": EnumProperty(name="Schedule", items=items, default="TOGETHER"),
            "stagger": FloatProperty(name="Stagger", default=5.0, min=0.0, description="frames between parts' starts"),
            "clearance": FloatProperty(name="Clearance", default=1e-3, min=1e-6, precision=5,
                                       description="closer than this (of the bounding-box diagonal) is contact")}


SCHEDULE_PROPERTIES = schedule_properties()


def schedule_text(props):
    """The schedule property as tween_cli's --schedule."""
    if props.schedule == "STAGGER":
        return "stagger:%r" % float(props.stagger)
    return "collision-free" if props.schedule == "COLLISION_FREE" else "together"


def tween_collections(context, props):
    """The collections operator's work: every mesh object of START's collection keyed."""
    if context.mode != "OBJECT":
        raise TweenError("tween_collections works in Object mode")
    names = [props.start] + [k.strip() for k in props.keys.split(",") if k.strip()]
    reason = collections_reason(names[0], names[1:])
    if reason:
        raise TweenError("tween_collections: " + reason)
    depsgraph = context.evaluated_depsgraph_get()
    built = [collection_scene(bpy.data.collections[n], depsgraph) for n in names]
    fs, fe = frame_range(props, context.scene)
    try:
        plan = pt.Plan.from_scenes([s for _, s in built], names=names, parts="auto",
                                   match_parts=props.match_parts.lower(), match=props.match.lower(),
                                   schedule=schedule_text(props), clearance=props.clearance,
                                   fps=context.scene.render.fps / context.scene.render.fps_base,
                                   **motion_options(props, fs, fe))
    except pt.Error as e:
        raise TweenError(str(e))
    objs = built[0][0]
    frames = list(range(fs, fe + 1))
    body = plan.part_bodies
    w0 = {o: as_array(o.matrix_world) for o in objs}
    worlds = {o: [plan.pose(f - fs, body[i]) @ w0[o] for f in frames] for i, o in enumerate(objs)}
    bases = {}
    for o in objs:  # a parent in the collection: keyed in its moving frame
        if o.parent in worlds:
            bases[o] = [basis_of(w, o, pw) for w, pw in zip(worlds[o], worlds[o.parent])]
        else:
            bases[o] = [basis_of(w, o) for w in worlds[o]]
    for o in objs:
        key_object(o, frames, bases[o], o.name + " posetween")
    if props.hide_keys:
        for objs_k, _ in built[1:]:
            for o in objs_k:
                o.hide_set(True)
                o.hide_render = True
    timing = plan.report.get("schedule")
    if timing:
        timing = "; %s: the shot is %.3gx one part's motion, %d not freed (%s)" % (
            timing["mode"], max(timing["shot_ratio"]), len(timing["not_freed"]), ", ".join(timing["not_freed"]) or "none")
    return "%d objects of '%s' keyed on frames %d-%d (%d rigid bodies; %s%s)" % (
        len(objs), names[0], fs, fe, plan.bodies, "; ".join(plan.notes) or "matched", timing or "")


class LiveSlider:
    """The panel's t: poses the active object between START and the first other
    selected pose without keys. The plan is cached for the pair and settings; the
    active object's rest matrix is kept in a custom property while it is moved."""

    def __init__(self):
        self.key = None
        self.plan = None

    def apply(self, context, props):
        start = context.active_object
        others = sorted((o for o in context.selected_objects if o.type == "MESH" and o != start),
                        key=lambda o: natural_key(o.name))
        if start is None or start.type != "MESH" or not others:
            return "select START (active) and a pose"
        if "posetween_rest" not in start:
            start["posetween_rest"] = [v for row in start.matrix_world for v in row]
        rest = mathutils.Matrix([start["posetween_rest"][4 * i:4 * i + 4] for i in range(4)])
        fs, fe = frame_range(props, context.scene)
        key = (start.name, others[0].name, fs, fe, props.interp, props.ease, props.motion, props.match,
               props.tolerance, props.turns, props.key_frames, tuple(rest.col[3]))
        if key != self.key:
            self.plan = None
            self.plan = plan_objects(start, others[:1], context.evaluated_depsgraph_get(), props, fs, fe, rest=rest,
                                     two_poses=True)
            self.key = key
        m = self.plan.pose(props.t * (fe - fs)) @ as_array(rest)
        start.matrix_world = mathutils.Matrix(m.tolist())
        if props.t == 0.0:
            del start["posetween_rest"]
        return None


slider = LiveSlider()

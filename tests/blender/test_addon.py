"""The Blender add-on in headless Blender, installed from its zip as a user
installs it, against tween_cli's own frames.

    blender -b --factory-startup --python-exit-code 1 -P tests/blender/test_addon.py -- \
        dist/posetween_blender.zip TWEEN_CLI WORK_FOLDER

Run by scripts/test.sh (BLENDER_USER_SCRIPTS in a temporary folder). Prints
"N passed, N failed" and exits 1 on a failure."""
import os
import subprocess
import sys
import time
import traceback

import bpy
import numpy as np

ZIP, TWEEN_CLI, WORK = sys.argv[sys.argv.index("--") + 1:][:3]
os.makedirs(WORK, exist_ok=True)
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.preferences.addon_install(filepath=os.path.abspath(ZIP), overwrite=True)
bpy.ops.preferences.addon_enable(module="posetween_blender")
import posetween_blender.core as core  # noqa: E402

RNG = np.random.default_rng(4)
results = {"passed": 0, "failed": 0}


def test(f):
    try:
        reset()
        f()
        results["passed"] += 1
        print("ok", f.__name__)
    except Exception:
        results["failed"] += 1
        print("FAILED", f.__name__)
        traceback.print_exc()
    return f


def reset():
    for o in list(bpy.data.objects):
        bpy.data.objects.remove(o)
    for a in list(bpy.data.actions):
        bpy.data.actions.remove(a)
    for c in list(bpy.data.collections):
        bpy.data.collections.remove(c)
    bpy.context.scene.frame_start, bpy.context.scene.frame_end = 1, 24


def rotation(axis, angle):
    axis = np.asarray(axis, float) / np.linalg.norm(axis)
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + np.sin(angle) * k + (1 - np.cos(angle)) * k @ k


def pose(axis, angle, t):
    m = np.eye(4)
    m[:3, :3], m[:3, 3] = rotation(axis, angle), t
    return m


def body(n=60, seed=1):
    rng = np.random.default_rng(seed)
    v = rng.normal(size=(n, 3)) * [3, 2, 1]
    return v, [(i, (i + 1) % n, (i + 7) % n) for i in range(n)]


def make(name, verts, faces, world=None, collection=None):
    me = bpy.data.meshes.new(name)
    me.from_pydata([tuple(map(float, p)) for p in verts], [], faces)
    obj = bpy.data.objects.new(name, me)
    (collection or bpy.context.scene.collection).objects.link(obj)
    if world is not None:
        obj.matrix_world = [list(r) for r in world]
    return obj


def world_vertices(obj):
    """What Blender shows: the evaluated mesh through the evaluated matrix_world."""
    dg = bpy.context.evaluated_depsgraph_get()
    return core.mesh_arrays(obj, dg)[0]


def select(active, others):
    for o in bpy.context.scene.objects:
        o.select_set(False)
    for o in [active] + others:
        o.select_set(True)
    bpy.context.view_layer.objects.active = active


def write_obj(path, v, faces):
    with open(path, "w") as f:
        for p in v:
            f.write("v %.17g %.17g %.17g\n" % tuple(p))
        for t in faces:
            f.write("f %s\n" % " ".join(str(i + 1) for i in t))


def read_obj_vertices(path):
    return np.array([[float(x) for x in line.split()[1:4]] for line in open(path) if line.startswith("v ")])


def cli(poses, faces, tag, *args):
    """tween_cli on the poses' world vertices as OBJ files: (exit, stderr, frames)."""
    paths = []
    for i, v in enumerate(poses):
        paths.append(os.path.join(WORK, "%s_%d.obj" % (tag, i)))
        write_obj(paths[-1], v, faces)
    out = os.path.join(WORK, tag, "f%03d.obj")
    p = subprocess.run([TWEEN_CLI, *paths, "-o", out, "--precision", "17", *map(str, args)],
                       capture_output=True, text=True)
    frames = []
    if p.returncode == 0:
        k = 0
        while os.path.exists(out % k):
            frames.append(read_obj_vertices(out % k))
            k += 1
    return p.returncode, p.stderr, frames, paths


def refused(**options):
    """Runs the tween operator that must fail: the text it reported (Blender raises
    RuntimeError for an operator that reports an error)."""
    try:
        result = bpy.ops.posetween.tween(**options)
    except RuntimeError as e:
        return str(e).replace("Error: ", "", 1).strip()
    raise AssertionError("not refused: %s" % result)


def scene_state():
    return (len(bpy.data.actions), [tuple(map(tuple, o.matrix_world)) for o in bpy.context.scene.objects],
            [o.hide_get() for o in bpy.context.scene.objects], [o.animation_data is not None for o in bpy.context.scene.objects])


@test
def tween_two_poses_as_tween_cli_does():
    v, faces = body()
    start = make("Part", v, faces, world=pose([1, 2, 3], 0.7, [1, -2, 0.5]))
    w0 = world_vertices(start)
    end_world = w0 @ rotation([0.3, -1, 0.2], 2.2).T + [6, 1, -3]
    end = make("Part.001", end_world, faces)  # a pose that differs only in its vertices
    select(start, [end])
    assert bpy.ops.posetween.tween(ease="IN_OUT", frame_start=1, frame_end=24) == {"FINISHED"}
    code, err, frames, _ = cli([w0, world_vertices(end)], faces, "two", "-n", 24, "--ease", "in-out")
    assert code == 0, err
    act = start.animation_data.action
    assert start.rotation_mode == "QUATERNION" and len(act.fcurves) == 10
    assert all(len(fc.keyframe_points) == 24 for fc in act.fcurves)
    diag = np.linalg.norm(w0.max(0) - w0.min(0))
    for f in range(1, 25):
        bpy.context.scene.frame_set(f)
        d = np.abs(world_vertices(start) - frames[f - 1]).max()
        assert d < 2e-6 * diag, (f, d)
    assert end.hide_get() and end.hide_render


@test
def three_poses_smooth_key_frames_turns():
    v, faces = body(40, 2)
    start = make("Body", v, faces)
    mid = make("Body.001", v @ rotation([0, 0, 1], 1.0).T + [4, 0, 0], faces)
    end = make("Body.002", v @ rotation([1, 1, 0], 2.0).T + [8, 3, 1], faces)
    poses = [world_vertices(o) for o in (start, mid, end)]  # before START is keyed
    select(start, [end, mid])  # selection order does not matter: name order
    assert bpy.ops.posetween.tween(interp="SMOOTH", key_frames="1,9,24", turns="1,0", frame_start=1,
                                   frame_end=24, hide_keys=False) == {"FINISHED"}
    code, err, frames, _ = cli(poses, faces, "three", "-n", 24,
                               "--interp", "smooth", "--key-frames", "0,8,23", "--turns", "1,0")
    assert code == 0, err
    for f in (1, 5, 9, 16, 24):
        bpy.context.scene.frame_set(f)
        assert np.abs(world_vertices(start) - frames[f - 1]).max() < 2e-5, f
    assert not mid.hide_get()


@test
def geometry_matching_of_a_shuffled_pose():
    v, faces = body(50, 3)
    perm = RNG.permutation(50)
    inv = np.argsort(perm)
    start = make("S", v, faces)
    moved = v @ rotation([1, 0, 0], 0.8).T + [0, 2, 0]
    end = make("S.001", moved[perm], [tuple(int(inv[i]) for i in t) for t in faces])
    select(start, [end])
    assert bpy.ops.posetween.tween(match="GEOMETRY", frame_start=1, frame_end=10) == {"FINISHED"}
    bpy.context.scene.frame_set(10)
    assert np.abs(world_vertices(start) - moved).max() < 1e-5


@test
def errors_leave_the_scene_as_it_was():
    v, faces = body(30, 5)
    a = make("A", v, faces)
    b = make("A.001", v[:29], [t for t in faces if max(t) < 29])
    select(a, [b])
    before = scene_state()
    assert refused(match="INDEX") == "A.001: has 29 vertices, A has 30: the poses must be the same mesh"
    assert scene_state() == before
    # the same text as tween_cli's, with object names for file names
    bent = v @ rotation([0, 1, 0], 1.0).T
    bent[0] += 1.0
    c = make("C", bent, faces)
    select(a, [c])
    before = scene_state()
    said = refused(match="INDEX")
    assert scene_state() == before
    code, err, _, paths = cli([world_vertices(a), world_vertices(c)], faces, "bent", "-n", 5, "--match", "index")
    assert code == 1
    expected = err.strip().replace("tween_cli: error: ", "").replace(paths[0], "A").replace(paths[1], "C")
    expected = expected.replace("(--tolerance to relax)", "(Tolerance to relax)")  # the hint names the panel's field
    assert said == expected, (said, expected)
    assert "not a rigid motion" in said
    # too few objects, a symmetric shape under geometry matching
    select(a, [])
    assert "select a second mesh: the pose START moves to" in refused()
    cube = [(x, y, z) for x in (0, 1) for y in (0, 1) for z in (0, 1)]
    cf = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    k0, k1 = make("Cube", cube, cf), make("Cube.001", np.array(cube) + 3, cf)
    select(k0, [k1])
    before = scene_state()
    assert "Cube is symmetric: 24 rigid motions map it onto this pose" in refused(match="GEOMETRY")
    assert scene_state() == before


@test
def operators_are_undoable():
    # Blender's undo needs a window (ed.undo cannot run in -b: tests/blender/test_undo.py
    # runs it under Xvfb); here: the operators register with REGISTER and UNDO.
    import posetween_blender.ui as ui
    for cls in (ui.POSETWEEN_OT_tween, ui.POSETWEEN_OT_tween_collections):
        assert {"REGISTER", "UNDO"} <= cls.bl_options, cls


@test
def collections_with_a_hierarchy():
    scene = bpy.context.scene
    s_col, k_col = bpy.data.collections.new("Start"), bpy.data.collections.new("Exploded")
    scene.collection.children.link(s_col)
    scene.collection.children.link(k_col)
    shapes = [body(20 + 5 * i, 10 + i) for i in range(4)]
    starts, ends = [], []
    for i, (v, f) in enumerate(shapes):
        starts.append(make("Piece%d" % i, v + [10 * i, 0, 0], f, collection=s_col))
    starts[3].parent = starts[0]  # a child, keyed in its parent's moving frame
    starts[3].matrix_parent_inverse = starts[0].matrix_world.inverted()
    for i in (2, 0, 3, 1):  # listed in another order, named with Blender's suffixes
        v, f = shapes[i]
        w = (v + [10 * i, 0, 0]) @ rotation([i, 1, 0.5], 0.3 * (i + 1)).T + [0, 0, 5 * i + 2]
        ends.append((i, make("Piece%d.001" % i, w, f, collection=k_col)))
    assert bpy.ops.posetween.tween_collections(start="Start", keys="Exploded", match_parts="NAME",
                                               frame_start=1, frame_end=12) == {"FINISHED"}
    scene.frame_set(12)
    for i, e in ends:
        assert np.abs(world_vertices(starts[i]) - world_vertices(e)).max() < 1e-4, i
    assert all(o.animation_data.action is not None for o in starts)
    # the child's world matrix comes through its parent's at every frame
    for f in (3, 7):
        scene.frame_set(f)
        child, parent = starts[3], starts[0]
        m = np.array(parent.matrix_world) @ np.array(child.matrix_parent_inverse) @ np.array(child.matrix_basis)
        assert np.allclose(m, np.array(child.matrix_world), atol=1e-6)


@test
def collections_scheduled_collision_free():
    """Two cubes whose paths cross: moving together they meet; --schedule collision-free
    keys them so that they never do (their world boxes, at every frame)."""
    scene = bpy.context.scene
    s_col, k_col = bpy.data.collections.new("CrossS"), bpy.data.collections.new("CrossK")
    scene.collection.children.link(s_col)
    scene.collection.children.link(k_col)
    cube = np.array([[x, y, z] for x in (-0.5, 0.5) for y in (-0.5, 0.5) for z in (-0.5, 0.5)])
    faces = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]
    east = make("East", cube + [-3, 0, 0], faces, collection=s_col)
    north = make("North", cube + [0, -3, 0], faces, collection=s_col)
    make("East.001", cube + [3, 0, 0], faces, collection=k_col)
    make("North.001", cube + [0, 3, 0], faces, collection=k_col)

    def least_gap():
        gaps = []
        for f in range(1, 42):
            scene.frame_set(f)
            a, b = world_vertices(east), world_vertices(north)
            gaps.append(max((a.min(0) - b.max(0)).max(), (b.min(0) - a.max(0)).max()))
        return min(gaps)

    assert bpy.ops.posetween.tween_collections(start="CrossS", keys="CrossK", match_parts="NAME", frame_start=1,
                                               frame_end=41, hide_keys=False) == {"FINISHED"}
    assert least_gap() < 0
    assert bpy.ops.posetween.tween_collections(start="CrossS", keys="CrossK", match_parts="NAME", frame_start=1,
                                               frame_end=41, schedule="COLLISION_FREE") == {"FINISHED"}
    assert least_gap() > 0
    scene.frame_set(41)
    assert np.abs(world_vertices(east) - (cube + [3, 0, 0])).max() < 1e-4


@test
def the_live_slider_agrees_with_the_keys():
    v, faces = body(30, 7)
    a = make("L", v, faces)
    b = make("L.001", v @ rotation([0, 0, 1], 2.5).T + [3, 3, 0], faces)
    select(a, [b])
    s = bpy.context.scene.posetween
    s.ease, s.frame_start, s.frame_end = "IN_OUT", 1, 21
    s.t = 0.5
    slid = np.array(a.matrix_world)
    s.t = 0.0
    assert np.allclose(np.array(a.matrix_world), np.eye(4), atol=1e-9)  # back at rest
    assert bpy.ops.posetween.tween(ease="IN_OUT", frame_start=1, frame_end=21) == {"FINISHED"}
    bpy.context.scene.frame_set(11)
    assert np.allclose(np.array(a.matrix_world), slid, atol=1e-5)


@test
def timings():
    v = RNG.normal(size=(100_000, 3))
    faces = [(i, i + 1, i + 2) for i in range(0, 99_998, 3)]
    a = make("Big", v, faces)
    b = make("Big.001", v @ rotation([1, 2, 3], 1.0).T + [1, 0, 0], faces)
    select(a, [b])
    t0 = time.perf_counter()
    assert bpy.ops.posetween.tween(frame_start=1, frame_end=24) == {"FINISHED"}
    t1 = time.perf_counter()
    scene = bpy.context.scene
    s_col, k_col = bpy.data.collections.new("S64"), bpy.data.collections.new("K64")
    scene.collection.children.link(s_col)
    scene.collection.children.link(k_col)
    box, bf = body(24, 99)
    for i in range(64):
        make("Box%02d" % i, box + [i % 8 * 10, i // 8 * 10, 0], bf, collection=s_col)
        make("Box%02d.001" % i, (box + [i % 8 * 10, i // 8 * 10, 0]) @ rotation([1, 0, i], 0.5).T + [0, 0, 20],
             bf, collection=k_col)
    t2 = time.perf_counter()
    assert bpy.ops.posetween.tween_collections(start="S64", keys="K64", match_parts="NAME", frame_start=1,
                                               frame_end=24) == {"FINISHED"}
    t3 = time.perf_counter()
    print("timing: tween of a 100k-vertex pair, 24 frames: %.3f s; tween_collections of 64 objects, 24 frames: %.3f s"
          % (t1 - t0, t3 - t2))


print("%d passed, %d failed" % (results["passed"], results["failed"]))
sys.exit(0 if results["failed"] == 0 else 1)

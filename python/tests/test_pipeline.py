"""The pipeline from Python against tween_cli itself: the same bytes, the
same reports, the same messages, over the combinations a user would try
(parts x keys x matching), and Ctrl-C."""
import filecmp
import json
import os
import signal
import subprocess
import sys
import textwrap

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

import meshfiles as mf
import posetween as pt
from conftest import ROOT, run_cli

RNG = np.random.default_rng(3)


def same_outputs(dir_a, dir_b):
    """Every file of two output folders, byte for byte."""
    names_a, names_b = sorted(os.listdir(dir_a)), sorted(os.listdir(dir_b))
    assert names_a == names_b and names_a
    match, mismatch, errors = filecmp.cmpfiles(dir_a, dir_b, names_a, shallow=False)
    assert not mismatch and not errors, mismatch
    return names_a


def without_timing_and_paths(report, here):
    text = json.dumps(report, sort_keys=True).replace(here, "HERE")
    r = json.loads(text)
    r.pop("seconds", None)
    r["outputs"] = [os.path.basename(o) for o in r.get("outputs", [])]
    return r


def body(n=60, seed=1):
    """An irregular closed-ish point body with triangles (no symmetry)."""
    rng = np.random.default_rng(seed)
    v = rng.normal(size=(n, 3)) * [3, 2, 1]
    faces = [(i, (i + 1) % n, (i + 7) % n) for i in range(n)]
    return v, faces


def scene_of_parts(tmp, name, offsets, rots, order=None):
    """An OBJ of three 'o' parts of different shapes, each moved."""
    lines = []
    base = 0
    parts = [body(20, 11), body(25, 12), body(30, 13)]
    idx = list(range(3)) if order is None else order
    for k in idx:
        v, f = parts[k]
        w = Rotation.from_rotvec(rots[k]).apply(v) + offsets[k]
        lines.append("o part%d" % k)
        lines += ["v %.17g %.17g %.17g" % tuple(p) for p in w]
        lines += ["f %d %d %d" % tuple(base + i + 1 for i in t) for t in f]
        base += len(v)
    path = os.path.join(tmp, name)
    with open(path, "w") as fh:
        fh.write("\n".join(lines) + "\n")
    return path


@pytest.fixture
def poses(tmp_path):
    v, f = body()
    paths = []
    for j, (rv, t) in enumerate([((0, 0, 0), (0, 0, 0)), ((0.3, 1.1, -0.2), (4, 1, 0)), ((1.0, 2.5, 0.7), (9, -2, 3))]):
        p = os.path.join(tmp_path, "p%d.obj" % j)
        mf.write_obj(p, Rotation.from_rotvec(rv).apply(v) + t, f)
        paths.append(p)
    return paths


CASES = [
    ("two poses, OBJ frames", 2, "f/f%03d.obj", dict(frames=9), ["-n", 9]),
    ("eased PLY frames, screw", 2, "f/f%03d.ply", dict(frames=7, ease="in-out", motion="screw"),
     ["-n", 7, "--ease", "in-out", "--motion", "screw"]),
    ("three keys, smooth, key frames, turns, GLB", 3, "a.glb",
     dict(frames=25, interp="smooth", key_frames=[0, 10, 24], turns=[1, 0], fps=30),
     ["-n", 25, "--interp", "smooth", "--key-frames", "0,10,24", "--turns", "1,0", "--fps", 30]),
    ("three keys, frame range, start number, precision", 3, "f/x%02d.stl",
     dict(frames=12, frame_range=(3, 7), start_number=100, precision=9),
     ["-n", 12, "--frame-range", "3:7", "--start-number", 100, "--precision", 9]),
    ("pivot origin, natural ends, OFF", 3, "f/f%d.off", dict(frames=8, pivot="origin", interp="smooth", end_condition="natural"),
     ["-n", 8, "--pivot", "origin", "--interp", "smooth", "--end-condition", "natural"]),
    ("pivot point, gltf", 2, "a.gltf", dict(frames=5, pivot=(1.0, 2.0, 3.0)), ["-n", 5, "--pivot", "1,2,3"]),
]


@pytest.mark.parametrize("name,keys,out,kw,args", CASES, ids=[c[0] for c in CASES])
def test_tween_writes_tween_clis_bytes(tween_cli, poses, tmp_path, name, keys, out, kw, args):
    ins = poses[:keys]
    a, b = tmp_path / "py", tmp_path / "cli"
    report = pt.tween(ins, str(a / out), **kw)
    code, stdout, _ = run_cli(tween_cli, *ins, "-o", b / out, "--json", "-q", *args)
    assert code == 0
    same_outputs(os.path.dirname(a / out), os.path.dirname(b / out))
    cli = json.loads(stdout)
    assert without_timing_and_paths(report, str(a)) == without_timing_and_paths(cli, str(b))


@pytest.mark.parametrize("match_parts,match", [("name", "index"), ("order", "auto"), ("nearest", "index"),
                                               ("name", "geometry"), ("auto", "auto")])
def test_scenes_of_parts_with_every_matching(tween_cli, tmp_path, match_parts, match):
    offs = [(0, 0, 0), (10, 0, 0), (0, 10, 0)]
    rots = [(0, 0, 0)] * 3
    start = scene_of_parts(str(tmp_path), "s.obj", offs, rots)
    # END: the parts moved apart and turned; listed in another order when pairing by name or nearest
    order = [2, 0, 1] if match_parts in ("name", "nearest") else None
    end = scene_of_parts(str(tmp_path), "e.obj", [(0, 0, 5), (15, 0, 0), (0, 14, 2)],
                         [(0.2, 0, 0), (0, 0.5, 0), (0.1, 0.1, 0.9)], order)
    mid = scene_of_parts(str(tmp_path), "m.obj", [(0, 0, 2), (12, 0, 0), (0, 12, 1)],
                         [(0.1, 0, 0), (0, 0.2, 0), (0.05, 0.05, 0.4)], order)
    kw = dict(frames=10, match_parts=match_parts, match=match, key_frames=[0, 3, 9], ease="out", precision=17)
    report = pt.tween([start, mid, end], str(tmp_path / "py" / "f%02d.obj"), **kw)
    code, stdout, err = run_cli(tween_cli, start, mid, end, "-o", tmp_path / "cli" / "f%02d.obj", "--json", "-q",
                                "-n", 10, "--match-parts", match_parts, "--match", match, "--key-frames", "0,3,9",
                                "--ease", "out", "--precision", 17)
    assert code == 0, err
    same_outputs(tmp_path / "py", tmp_path / "cli")
    assert len(report["parts"]) == 3 and report["bodies"] == 3
    assert without_timing_and_paths(report, str(tmp_path / "py")) == \
        without_timing_and_paths(json.loads(stdout), str(tmp_path / "cli"))


def test_vertices_in_another_order(tween_cli, tmp_path):
    v, f = body(80, 5)
    perm = RNG.permutation(len(v))
    moved = Rotation.from_rotvec([0.4, -0.2, 1.0]).apply(v) + [2, 3, 4]
    a, b = str(tmp_path / "a.obj"), str(tmp_path / "b.obj")
    mf.write_obj(a, v, f)
    inv = np.argsort(perm)
    mf.write_obj(b, moved[perm], [tuple(int(inv[i]) for i in t) for t in f])
    report = pt.tween([a, b], str(tmp_path / "py" / "f%d.obj"), frames=4, match="geometry")
    code, _, _ = run_cli(tween_cli, a, b, "-o", tmp_path / "cli" / "f%d.obj", "-n", 4, "--match", "geometry")
    assert code == 0 and report["rms"] < 1e-9
    same_outputs(tmp_path / "py", tmp_path / "cli")
    m = pt.match(v, moved[perm])
    assert np.array_equal(moved[perm][m.order], moved) and m.symmetries == 1 and m.rms < 1e-12


def test_animate_is_tween_clis_frames(tween_cli, poses, tmp_path):
    """animate's arrays are the vertices tween_cli writes at 17 digits."""
    keys = [mf.read_obj(p)[0] for p in poses]
    frames = pt.animate(keys, frames=11, key_frames=[0, 4, 10], interp="smooth", ease="in-out")
    code, _, err = run_cli(tween_cli, *poses, "-n", 11, "--key-frames", "0,4,10", "--interp", "smooth",
                           "--ease", "in-out", "--precision", 17, "-o", tmp_path / "f%02d.obj")
    assert code == 0, err
    assert frames.shape == (11, len(keys[0]), 3) and frames.dtype == np.float64
    for k in range(11):
        assert np.array_equal(frames[k], mf.read_obj(tmp_path / ("f%02d.obj" % k))[0])
    for j, k in enumerate([0, 4, 10]):
        assert np.array_equal(frames[k], keys[j])  # each key's own vertices, exactly


def test_animate_parts_labels_move_apart():
    a, _ = body(30, 2)
    b, _ = body(30, 3)
    both = np.vstack([a, b + 20])
    labels = np.r_[np.zeros(30, int), np.ones(30, int)]
    end = np.vstack([Rotation.from_rotvec([0, 0, 1]).apply(a), b + [20, 5, 0]])
    fr = pt.animate([both, end], frames=5, parts=labels)
    assert np.array_equal(fr[-1], end)
    # part 1 only translates: its shape at the middle frame is its start shape moved
    mid = fr[2][30:]
    assert np.allclose(mid - mid.mean(0), (b + 20) - (b + 20).mean(0), atol=1e-12)
    with pytest.raises(pt.InputError, match="not a rigid motion"):
        pt.animate([both, end], frames=5)  # one body: not rigid
    with pytest.raises(ValueError, match=r"parts: expected \(V,\) integer labels"):
        pt.animate([both, end], frames=5, parts=labels[:10])


def test_read_gives_arrays(cube):
    s = pt.read(cube[0])
    assert s.vertices.shape == (24, 3) and s.vertices.dtype == np.float64
    assert s.face_sizes.sum() == len(s.face_indices) and s.face_indices.max() < 24
    assert s.parts[0][0] == "cube_start" and len(s.parts[0][1]) == 24
    engine = "/usr/share/assimp/models/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb"
    if os.path.exists(engine):
        e = pt.read(engine)
        assert len(e.parts) > 50 and sum(len(p[1]) for p in e.parts) == len(e.vertices)


def test_errors_are_tween_clis_messages(tween_cli, cube, tmp_path):
    """Each error: the right class, and tween_cli's line without the program prefix."""
    bent = str(tmp_path / "bent.obj")
    v, _, _, f = mf.read_obj(cube[1])
    v[0] += 0.5
    mf.write_obj(bent, v, f)
    cases = [
        (pt.UsageError, [cube[0], cube[1]], dict(frames=1), ["-n", 1]),
        (pt.UsageError, [cube[0], cube[1]], dict(frames=5, ease="bogus"), ["-n", 5, "--ease", "bogus"]),
        (pt.UsageError, [cube[0], cube[1]], dict(frames=5, key_frames=[0, 9]), ["-n", 5, "--key-frames", "0,9"]),
        (pt.InputError, [cube[0], str(tmp_path / "missing.obj")], dict(frames=5), ["-n", 5]),
        (pt.InputError, [cube[0], bent], dict(frames=5), ["-n", 5]),
    ]
    for cls, ins, kw, args in cases:
        out = str(tmp_path / "o" / "f%d.obj")
        with pytest.raises(cls) as info:
            pt.tween(ins, out, **kw)
        assert isinstance(info.value, ValueError) and isinstance(info.value, pt.Error)
        code, _, err = run_cli(tween_cli, *ins, "-o", out, *args)
        line = err.strip().splitlines()[0]
        prefix = "tween_cli: usage: " if code == 2 else "tween_cli: error: "
        assert line == prefix + str(info.value)
        assert (code == 2) == (cls is pt.UsageError)
        assert not os.path.exists(tmp_path / "o")
    # an output that cannot be written
    blocker = tmp_path / "file"
    blocker.write_text("x")
    with pytest.raises(pt.OutputError) as info:
        pt.tween(list(cube), str(blocker / "f%d.obj"), frames=3)
    assert isinstance(info.value, OSError) and "is not a directory" in str(info.value)
    assert blocker.read_text() == "x"
    with pytest.raises(pt.UsageError, match="--match-parts: 'closest' is not auto, name, order or nearest"):
        pt.tween(list(cube), str(tmp_path / "o" / "f%d.obj"), frames=3, match_parts="closest")
    with pytest.raises(TypeError):
        pt.tween(list(cube), str(tmp_path / "o" / "f%d.obj"), frames=3, no_such_option=1)


def test_warnings_and_messages(tmp_path, capfd):
    line = np.outer(np.arange(6.0), [1, 2, 3])
    a, b = str(tmp_path / "l0.obj"), str(tmp_path / "l1.obj")
    mf.write_obj(a, line, [])
    mf.write_obj(b, line + 1, [])
    with pytest.warns(pt.PosetweenWarning, match="collinear"):
        report = pt.tween([a, b], str(tmp_path / "o" / "f%d.obj"), frames=3, verbose=True)
    assert report["status"] == "degenerate" and any("collinear" in w for w in report["warnings"])
    assert "posetween: wrote 3 frames" in capfd.readouterr().err
    done = []
    pt.tween([a, b], str(tmp_path / "p" / "f%d.obj"), frames=3, progress=lambda d, t: done.append((d, t)))
    assert done and done[-1] == (3, 3)


@pytest.mark.skipif(sys.platform == "win32", reason="sends SIGINT, which Windows cannot send to a process (Ctrl-C "
                    "is a console event there: tween_cli.exe's handler is SetConsoleCtrlHandler)")
def test_ctrl_c_stops_tween_and_leaves_nothing(tmp_path):
    """SIGINT during a long job: KeyboardInterrupt, no output on disk."""
    script = textwrap.dedent("""
        import os, signal, sys, time, numpy as np
        # Python keeps SIGINT ignored when it starts with it ignored (a
        # background job of a script): the test wants the default handler.
        signal.signal(signal.SIGINT, signal.default_int_handler)
        sys.path.insert(0, %r)
        import meshfiles as mf, posetween as pt
        tmp = %r
        rng = np.random.default_rng(0)
        v = rng.normal(size=(200000, 3))
        f = [(i, i + 1, i + 2) for i in range(0, 199998, 3)]
        mf.write_ply_binary(os.path.join(tmp, "a.ply"), v, f)
        mf.write_ply_binary(os.path.join(tmp, "b.ply"), v + 1, f)
        out = os.path.join(tmp, "out", "f%%04d.ply")
        def progress(done, total):
            if done > 0 and not os.path.exists(os.path.join(tmp, "go")):
                open(os.path.join(tmp, "go"), "w").close()
                print("writing", flush=True)
        try:
            pt.tween([os.path.join(tmp, "a.ply"), os.path.join(tmp, "b.ply")], out, frames=2000, progress=progress)
            print("finished")
        except KeyboardInterrupt:
            print("interrupted", os.path.exists(os.path.join(tmp, "out")))
    """) % (os.path.join(ROOT, "tests", "cli"), str(tmp_path))
    p = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, text=True)
    assert p.stdout.readline().strip() == "writing"
    p.send_signal(signal.SIGINT)
    rest, _ = p.communicate(timeout=60)
    assert rest.strip() == "interrupted False"
    assert p.returncode == 0
    assert sorted(os.listdir(tmp_path)) == ["a.ply", "b.ply", "go"]  # no output, no temporary file


def test_plan_at_any_time():
    a, _ = body(40, 8)
    rots = [Rotation.from_rotvec(v) for v in ([0, 0, 0], [0.5, 0.2, 0.1], [1.2, -0.4, 0.9])]
    keys = [r.apply(a) + t for r, t in zip(rots, ([0, 0, 0], [3, 1, 0], [5, -2, 4]))]
    plan = pt.Plan(keys, frames=21, key_frames=[0, 8, 20], interp="smooth", ease="in-out")
    assert plan.frames == 21 and plan.key_frames == [0, 8, 20] and plan.bodies == 1 and plan.rms < 1e-12
    for k, f in zip(keys, plan.key_frames):
        assert np.array_equal(plan.positions(f), k)
    frames = pt.animate(keys, frames=21, key_frames=[0, 8, 20], interp="smooth", ease="in-out")
    for f in (3, 11, 19):
        assert np.array_equal(plan.positions(f), frames[f])
    # between frames: the body's pose moves START onto the positions (no residual: exact poses)
    for t in (0.25, 7.5, 13.125):
        m = plan.pose(t)
        assert np.allclose(a @ m[:3, :3].T + m[:3, 3], plan.positions(t), atol=1e-9)
    with pytest.raises(ValueError, match="body: 1 is past the 1 bodies"):
        plan.pose(1.0, body=1)
    labels = np.r_[np.zeros(20, int), np.ones(20, int)]
    two = pt.Plan([keys[0], keys[1]], parts=labels)
    assert two.part_bodies == [0, 0] and two.bodies == 1  # parts that move together are one body

"""tween_cli end to end: runs the built executable on generated and bundled
meshes and checks the files it writes, its report and its exit codes.

Environment: TWEEN_CLI (the executable), GLTF_VALIDATE (tests/gltf/validate.js),
EXAMPLE_DATA (examples/data). References: scipy's Rotation, numpy."""
import json
import os
import resource
import shutil
import struct
import subprocess
import sys
import tempfile
import unittest

import numpy as np
from scipy.spatial.transform import Rotation

sys.path.insert(0, os.path.dirname(__file__))
import meshfiles as mf  # noqa: E402

CLI = os.environ["TWEEN_CLI"]
VALIDATE = os.environ.get("GLTF_VALIDATE")
DATA = os.environ.get("EXAMPLE_DATA")
FLOAT_TOL = 2e-6  # text and float32 outputs carry float precision (relative to size ~3)


def run(*args, env_prefix=None):
    cmd = [CLI] + [str(a) for a in args]
    if env_prefix:
        cmd = env_prefix + cmd
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    return p.returncode, p.stdout, p.stderr


def torus(n_major=16, n_minor=8):
    """An asymmetric torus-like ring (no symmetry, so the pose is unique),
    quads, with UVs."""
    v, uv, faces = [], [], []
    for i in range(n_major):
        a = 2 * np.pi * i / n_major
        for j in range(n_minor):
            b = 2 * np.pi * j / n_minor
            r = 0.3 + 0.1 * np.cos(a)
            v.append([(1.0 + r * np.cos(b)) * np.cos(a) * 1.5, (1.0 + r * np.cos(b)) * np.sin(a), r * np.sin(b) + 0.2 * np.sin(a)])
            uv.append([i / n_major, j / n_minor])
    for i in range(n_major):
        for j in range(n_minor):
            a, b = i * n_minor + j, ((i + 1) % n_major) * n_minor + j
            c, d = ((i + 1) % n_major) * n_minor + (j + 1) % n_minor, i * n_minor + (j + 1) % n_minor
            faces.append([a, b, c, d])
    return np.array(v), np.array(uv), faces


ROT = Rotation.from_rotvec(np.array([0.3, -0.8, 0.5]) / np.linalg.norm([0.3, -0.8, 0.5]) * 2.1)
TRANS = np.array([2.0, -1.0, 0.5])


def close(actual, desired, atol, msg=""):
    """Absolute comparison only (numpy's default rtol=1e-7 would hide a
    float-rounded coordinate)."""
    np.testing.assert_allclose(actual, desired, rtol=0, atol=atol, err_msg=msg)


def kabsch(a, b):
    """Best rotation and rms from a to b (scipy's align_vectors)."""
    ca, cb = a.mean(axis=0), b.mean(axis=0)
    r, _ = Rotation.align_vectors(b - cb, a - ca)
    rms = np.sqrt(np.mean(np.sum((r.apply(a - ca) + cb - b) ** 2, axis=1)))
    return r, rms


class cli_case(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix="tween_cli_test_")
        self.v, self.uv, self.faces = torus()
        self.start = os.path.join(self.dir, "start.obj")
        self.end = os.path.join(self.dir, "end.obj")
        mf.write_obj(self.start, self.v, self.faces, uv=self.uv)
        mf.write_obj(self.end, ROT.apply(self.v) + TRANS, self.faces, uv=self.uv)

    def tearDown(self):
        shutil.rmtree(self.dir, ignore_errors=True)

    def path(self, *parts):
        return os.path.join(self.dir, *parts)

    def files_under(self, sub=""):
        out = []
        for root, _, files in os.walk(self.path(sub)):
            out += [os.path.relpath(os.path.join(root, f), self.dir) for f in files]
        return sorted(out)

    def validate(self, *files):
        if not VALIDATE:
            self.skipTest("GLTF_VALIDATE not set")
        p = subprocess.run(["node", VALIDATE] + list(files), capture_output=True, text=True)
        self.assertEqual(p.returncode, 0, p.stdout + p.stderr)
        for line in p.stdout.splitlines():
            if not line.startswith(" "):
                self.assertIn(": 0 errors, 0 warnings", line)

    def fails_on(self, name, content, *says, code=1):
        p = self.path(name)
        with open(p, "wb") as f:
            f.write(content if isinstance(content, bytes) else content.encode())
        err = self.assert_fails(code, p, self.end, "-n", 3, "-o", self.path("out", "f%d.obj"), says=says)
        self.assertIn(name, err)
        self.assertEqual(len(err.strip().splitlines()), 1, "one clear line: " + err)
        return err


    def assert_ok(self, *args):
        rc, out, err = run(*args)
        self.assertEqual(rc, 0, "tween_cli failed: " + err)
        return out, err

    def assert_fails(self, code, *args, says=()):
        before = self.files_under()
        rc, out, err = run(*args)
        self.assertEqual(rc, code, "exit %d, expected %d; stderr: %s" % (rc, code, err))
        for s in says:
            self.assertIn(s, err)
        self.assertEqual(self.files_under(), before, "a failed run left files behind")
        return err


class frames(cli_case):
    def test_obj_frames_are_rigid_and_turn_linearly(self):
        n = 9
        self.assert_ok(self.start, self.end, "-n", n, "-o", self.path("out", "frame_%04d.obj"))
        names = sorted(os.listdir(self.path("out")))
        self.assertEqual(names, ["frame_%04d.obj" % k for k in range(n)])
        total = ROT.magnitude()
        centroids = []
        for k in range(n):
            t = k / (n - 1)
            v, vt, _, faces = mf.read_obj(self.path("out", names[k]))
            self.assertEqual(faces, self.faces)  # polygons kept, same order, same vertex order
            close(vt, self.uv, atol=1e-7)  # UVs unchanged
            r, rms = kabsch(self.v, v)
            self.assertLess(rms, FLOAT_TOL, "frame %d is not a rigid image of the start" % k)
            self.assertAlmostEqual(r.magnitude(), t * total, delta=2e-6)
            # Always about the same axis.
            if 0 < k:
                axis = r.as_rotvec() / r.magnitude()
                close(axis, ROT.as_rotvec() / total, atol=2e-6)
            centroids.append(v.mean(axis=0))
        # The centroid moves on a straight line at constant speed (decoupled).
        c0, c1 = self.v.mean(axis=0), (ROT.apply(self.v) + TRANS).mean(axis=0)
        for k, c in enumerate(centroids):
            close(c, c0 + (c1 - c0) * k / (n - 1), atol=FLOAT_TOL)
        # Endpoints exact (to the text's float precision).
        close(mf.read_obj(self.path("out", names[0]))[0], self.v, atol=1e-6)
        close(mf.read_obj(self.path("out", names[-1]))[0], ROT.apply(self.v) + TRANS, atol=1e-6)

    def test_noisy_end_pose_is_reached_exactly(self):
        rng = np.random.default_rng(7)
        noisy = ROT.apply(self.v) + TRANS + rng.normal(0, 1e-5, self.v.shape)
        mf.write_obj(self.end, noisy, self.faces, uv=self.uv)
        self.assert_ok(self.start, self.end, "-n", 5, "-o", self.path("f_%d.obj"), "--precision", 17)
        close(mf.read_obj(self.path("f_0.obj"))[0], self.v, atol=1e-15)
        close(mf.read_obj(self.path("f_4.obj"))[0], noisy, atol=1e-15)

    def test_non_manifold_interleaved_obj_keeps_its_vertices(self):
        # Four triangles on one edge (non-manifold), vertices and faces
        # interleaved as multi-object exports write them: the frames list
        # the file's own vertices and faces, in order.
        text = ("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nf 1 2 3\nf 1 2 4\n"
                "v 0 0 1\nv 0 0 -1\nv 5 5 5\nf 1 2 5\nf 1 2 6\nf 7 1 2\n")
        with open(self.start, "w") as f:
            f.write(text)
        v = mf.read_obj(self.start)[0]
        faces = [[0, 1, 2], [0, 1, 3], [0, 1, 4], [0, 1, 5], [6, 0, 1]]
        mf.write_obj(self.end, ROT.apply(v) + TRANS, faces)
        self.assert_ok(self.start, self.end, "-n", 3, "-o", self.path("nm", "f%d.obj"))
        for k in range(3):
            got, _, _, got_faces = mf.read_obj(self.path("nm", "f%d.obj" % k))
            self.assertEqual(got_faces, faces)
            self.assertEqual(len(got), 7)
        close(mf.read_obj(self.path("nm", "f0.obj"))[0], v, 1e-7)
        # The same mesh as OFF goes through OpenMesh, which duplicates the
        # vertices of the faces it cannot add; they are merged back.
        def off(path, pts):
            with open(path, "w") as f:
                f.write("OFF\n%d %d 0\n" % (len(pts), len(faces)))
                for p in pts:
                    f.write("%.17g %.17g %.17g\n" % tuple(p))
                for face in faces:
                    f.write("3 %s\n" % " ".join(map(str, face)))
        off(self.path("s.off"), v)
        off(self.path("e.off"), ROT.apply(v) + TRANS)
        _, err = self.assert_ok(self.path("s.off"), self.path("e.off"), "-n", 3, "-o", self.path("no", "f%d.obj"))
        self.assertIn("merged back", err)
        for k in range(3):
            got, _, _, got_faces = mf.read_obj(self.path("no", "f%d.obj" % k))
            self.assertEqual(got_faces, faces)
            self.assertEqual(len(got), 7)

    def test_malformed_obj_faces_are_errors_not_crashes(self):
        # OpenMesh 9's OBJ reader asserted (abort, exit 134) on tokens like these.
        for name, face, said in (("bad1.obj", "f 1 2 x", "is not a face corner"),
                                 ("bad2.obj", "f 1/2/3/4 2 3", "is not a face corner"),
                                 ("bad3.obj", "f 1 2 9", "refers to vertex 9"),
                                 ("bad4.obj", "f 1 -7 2", "refers to vertex -7"),
                                 ("bad5.obj", "f 1/5 2/1 3/1", "refers to texture coordinate 5")):
            self.fails_on(name, "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\n" + face + "\n", said)
        # Negative (relative) indices are fine.
        open(self.path("rel.obj"), "w").write("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\n")
        open(self.path("rel2.obj"), "w").write("v 1 0 0\nv 2 0 0\nv 1 1 0\nf -3 -2 -1\n")
        self.assert_ok(self.path("rel.obj"), self.path("rel2.obj"), "-n", 2, "-o", self.path("r", "f%d.obj"))
        self.assertEqual(mf.read_obj(self.path("r", "f1.obj"))[3], [[0, 1, 2]])

    def test_uv_seams_survive_in_obj(self):
        # Per-corner UVs (each face its own 'vt'), as DCC tools write seams.
        corner_uv = np.random.default_rng(3).uniform(0, 1, (sum(len(f) for f in self.faces), 2))
        mf.write_obj_corner_uv(self.start, self.v, self.faces, corner_uv)
        mf.write_obj_corner_uv(self.end, ROT.apply(self.v) + TRANS, self.faces, corner_uv)
        self.assert_ok(self.start, self.end, "-n", 3, "-o", self.path("uv", "f%d.obj"))
        for k in range(3):
            close(mf.read_obj_corner_uv(self.path("uv", "f%d.obj" % k)), corner_uv, 1e-7)
        self.assertEqual(mf.read_obj(self.path("uv", "f1.obj"))[3], self.faces)
        # glTF holds one UV per vertex: seams split vertices, UVs and positions stay right.
        self.assert_ok(self.start, self.end, "-n", 3, "-o", self.path("uv.glb"))
        if VALIDATE:
            p = subprocess.run(["node", VALIDATE, self.path("uv.glb")], capture_output=True, text=True)
            self.assertEqual(p.returncode, 0, p.stdout)
        doc, binary = mf.read_glb(self.path("uv.glb"))
        prim = doc["meshes"][0]["primitives"][0]
        uv = mf.accessor(doc, binary, prim["attributes"]["TEXCOORD_0"])
        local = mf.accessor(doc, binary, prim["attributes"]["POSITION"]).astype(float)
        idx = mf.accessor(doc, binary, prim["indices"]).reshape(-1, 3)
        want_uv, want_pos, k = [], [], 0
        for face in self.faces:
            corners = list(range(k, k + len(face)))
            for j in range(1, len(face) - 1):  # fan triangulation
                for c in (corners[0], corners[j], corners[j + 1]):
                    want_uv.append(corner_uv[c])
                    want_pos.append(self.v[face[c - k]] - self.v.mean(axis=0))
            k += len(face)
        close(uv[idx.ravel()], np.array(want_uv), 1e-7)
        close(local[idx.ravel()], np.array(want_pos), 1e-6)

    def test_ply_off_stl_sequences(self):
        self.assert_ok(self.start, self.end, "-n", 3, "-o", self.path("p", "f%02d.ply"))
        self.assert_ok(self.start, self.end, "-n", 3, "-o", self.path("o", "f%02d.off"))
        self.assert_ok(self.start, self.end, "-n", 3, "-o", self.path("s", "f%02d.stl"))
        mid = ROT.from_rotvec(ROT.as_rotvec() / 2)
        c0 = self.v.mean(axis=0)
        want = mid.apply(self.v - c0) + c0 + ((ROT.apply(self.v) + TRANS).mean(axis=0) - c0) / 2
        v, faces, cols = mf.read_ply_binary(self.path("p", "f01.ply"))
        close(v, want, atol=FLOAT_TOL)
        self.assertEqual(faces, self.faces)
        close(np.stack([cols["u"], cols["v"]], axis=1), self.uv, atol=1e-7)
        v, faces = mf.read_off(self.path("o", "f01.off"))
        close(v, want, atol=FLOAT_TOL)
        self.assertEqual(faces, self.faces)
        tris = mf.read_stl_binary(self.path("s", "f01.stl"))
        self.assertEqual(len(tris), 2 * len(self.faces))  # quads fan-split
        close(tris[0], want[[self.faces[0][0], self.faces[0][1], self.faces[0][2]]], atol=FLOAT_TOL)
        # STL in: no texture coordinates or vertex normals come out of it (OpenMesh's
        # reader once handed back the requested properties, uninitialised: "vt inf inf")
        self.assert_ok(self.path("s", "f00.stl"), self.path("s", "f02.stl"), "-n", 2, "-o", self.path("so", "f%d.obj"))
        lines = open(self.path("so", "f1.obj")).read().splitlines()
        self.assertFalse([l for l in lines if l.startswith(("vt", "vn"))], "an STL gave texcoords or normals")
        self.assertTrue([l for l in lines if l.startswith("v ")])

    def test_ply_faces_of_more_than_255_corners(self):
        # A 300-gon: its corner count does not fit PLY's usual uchar.
        a = np.linspace(0, 2 * np.pi, 300, endpoint=False)
        v = np.stack([np.cos(a), np.sin(a) * 0.5, 0.1 * np.sin(3 * a)], axis=1)
        mf.write_obj(self.start, v, [list(range(300))])
        mf.write_obj(self.end, ROT.apply(v) + TRANS, [list(range(300))])
        self.assert_ok(self.start, self.end, "-n", 2, "-o", self.path("big", "f%d.ply"))
        got, faces, _ = mf.read_ply_binary(self.path("big", "f1.ply"))
        self.assertEqual(faces, [list(range(300))])
        close(got, ROT.apply(v) + TRANS, FLOAT_TOL)

    def test_outputs_read_back_as_inputs(self):
        # What tween_cli writes, it reads: PLY, OFF and GLB frames as poses.
        for ext in ("ply", "off", "glb"):
            self.assert_ok(self.start, self.end, "-n", 2, "-o", self.path(ext, "f%d." + ext))
            out, _ = self.assert_ok(self.path(ext, "f0." + ext), self.path(ext, "f1." + ext), "-n", 2,
                                    "-o", self.path(ext + "2", "g%d.obj"), "--json")
            rep = json.loads(out)
            r = Rotation.from_quat(rep["transform"]["rotation"])
            self.assertLess((r.inv() * ROT).magnitude(), 1e-6, ext)

    def test_start_number_and_frame_range_match_full_run(self):
        self.assert_ok(self.start, self.end, "-n", 12, "-o", self.path("full", "f_%03d.obj"), "--start-number", 100)
        self.assertEqual(sorted(os.listdir(self.path("full")))[0], "f_100.obj")
        self.assert_ok(self.start, self.end, "-n", 12, "-o", self.path("part", "f_%03d.obj"), "--start-number", 100,
                       "--frame-range", "4:7")
        part = sorted(os.listdir(self.path("part")))
        self.assertEqual(part, ["f_%03d.obj" % k for k in range(104, 108)])
        for name in part:
            with open(self.path("full", name), "rb") as a, open(self.path("part", name), "rb") as b:
                self.assertEqual(a.read(), b.read(), name)

    def test_screw_motion_keeps_the_axis_fixed(self):
        # A pure rotation about an axis through (3, 0, 0): the screw keeps
        # that axis fixed, and every frame is rigid.
        axis = np.array([0.0, 0.0, 1.0])
        center = np.array([3.0, 0.0, 0.0])
        r = Rotation.from_rotvec(axis * 1.7)
        mf.write_obj(self.end, r.apply(self.v - center) + center, self.faces, uv=self.uv)
        probe = np.vstack([self.v, [center, center + axis]])
        # Add the axis points as loose vertices to watch them.
        mf.write_obj(self.start, probe, self.faces, uv=np.vstack([self.uv, [[0, 0], [0, 0]]]))
        mf.write_obj(self.end, r.apply(probe - center) + center, self.faces, uv=np.vstack([self.uv, [[0, 0], [0, 0]]]))
        self.assert_ok(self.start, self.end, "-n", 5, "-o", self.path("s", "f%d.obj"), "--motion", "screw")
        for k in range(5):
            v = mf.read_obj(self.path("s", "f%d.obj" % k))[0]
            close(v[-2:], probe[-2:], atol=FLOAT_TOL)
            self.assertAlmostEqual(kabsch(probe, v)[0].magnitude(), 1.7 * k / 4, delta=2e-6)

    def test_pivot_options(self):
        for pivot, c in (("origin", np.zeros(3)), ("1,2,3", np.array([1.0, 2.0, 3.0]))):
            self.assert_ok(self.start, self.end, "-n", 3, "-o", self.path(pivot, "f%d.obj"), "--pivot", pivot)
            v = mf.read_obj(self.path(pivot, "f1.obj"))[0]
            # The pivot point's image moves straight: X_half(c) = (c + X(c)) / 2.
            r, _ = kabsch(self.v, v)
            image = r.apply(c - self.v.mean(axis=0)) + v.mean(axis=0)
            close(image, (c + ROT.apply(c) + TRANS) / 2, atol=1e-5)

    def test_bundled_example(self):
        self.assert_ok(os.path.join(DATA, "cube_start.obj"), os.path.join(DATA, "cube_end.obj"), "-n", 4,
                       "-o", self.path("cube", "f%d.obj"))
        v, vt, vn, faces = mf.read_obj(self.path("cube", "f2.obj"))
        self.assertEqual(len(v), 24)
        self.assertEqual(len(faces), 6)
        self.assertTrue(all(len(f) == 4 for f in faces))
        self.assertEqual(len(vn), 24)
        close(np.linalg.norm(vn, axis=1), 1, atol=1e-6)

    def test_memory_does_not_grow_with_frames(self):
        v, uv, faces = torus(200, 100)  # 20k vertices
        mf.write_obj(self.start, v, faces, uv=uv)
        mf.write_obj(self.end, ROT.apply(v) + TRANS, faces, uv=uv)

        def peak_kib(n):
            code = ("import resource, subprocess, sys; subprocess.run(sys.argv[1:], check=True, capture_output=True);"
                    "print(resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss)")
            out = subprocess.run([sys.executable, "-c", code, CLI, self.start, self.end, "-n", str(n),
                                  "-o", self.path("m%d" % n, "f%03d.obj"), "--threads", "2"],
                                 capture_output=True, text=True, check=True).stdout
            return int(out)

        small, large = peak_kib(10), peak_kib(60)
        self.assertLess(large, small * 1.10, "peak RSS %d KiB for 60 frames vs %d KiB for 10" % (large, small))


class gltf(cli_case):
    def test_the_validator_catches_errors(self):
        # The check below is only worth something if the validator can fail.
        if not VALIDATE:
            self.skipTest("GLTF_VALIDATE not set")
        mf.write_gltf(self.path("bad.gltf"), self.v, [f[:3] for f in self.faces])
        doc = json.load(open(self.path("bad.gltf")))
        del doc["accessors"][0]["min"]  # required on POSITION
        doc["accessors"][1]["count"] += 3  # indices past the buffer
        json.dump(doc, open(self.path("bad.gltf"), "w"))
        p = subprocess.run(["node", VALIDATE, self.path("bad.gltf")], capture_output=True, text=True)
        self.assertEqual(p.returncode, 1, p.stdout + p.stderr)

    def test_animated_glb_is_valid_and_matches_obj_frames(self):
        # A noisy end pose (6 digits, as from a DCC tool): the residual
        # travels in a morph target, so every key matches the OBJ frame.
        mf.write_obj(self.end, ROT.apply(self.v) + TRANS, self.faces, uv=self.uv, digits=6)
        n, fps = 13, 30
        self.assert_ok(self.start, self.end, "-n", n, "-o", self.path("anim.glb"), "--fps", fps)
        self.assert_ok(self.start, self.end, "-n", n, "-o", self.path("obj", "f%02d.obj"))
        self.validate(self.path("anim.glb"))
        doc, binary = mf.read_glb(self.path("anim.glb"))
        self.assertEqual(len(doc["nodes"]), 1)
        self.assertEqual(len(doc["meshes"]), 1)
        anim = doc["animations"][0]
        self.assertEqual({c["target"]["path"] for c in anim["channels"]}, {"translation", "rotation", "weights"})
        for s in anim["samplers"]:
            self.assertEqual(s["interpolation"], "LINEAR")
        times = mf.accessor(doc, binary, anim["samplers"][0]["input"])
        close(times, np.arange(n) / fps, atol=1e-7)  # one key per frame at k / fps
        chan = {c["target"]["path"]: anim["samplers"][c["sampler"]]["output"] for c in anim["channels"]}
        tr = mf.accessor(doc, binary, chan["translation"])
        ro = mf.accessor(doc, binary, chan["rotation"])
        prim = doc["meshes"][0]["primitives"][0]
        self.assertEqual(prim["mode"], 4)
        local = mf.accessor(doc, binary, prim["attributes"]["POSITION"]).astype(float)
        self.assertEqual(len(prim["targets"]), 1)
        disp = mf.accessor(doc, binary, prim["targets"][0]["POSITION"]).astype(float)
        self.assertGreater(np.abs(disp).max(), 1e-8)
        weights = mf.accessor(doc, binary, chan["weights"])
        close(weights, np.arange(n) / (n - 1), 1e-7)
        for k in range(n):
            world = Rotation.from_quat(ro[k]).apply(local + weights[k] * disp) + tr[k]
            obj = mf.read_obj(self.path("obj", "f%02d.obj" % k))[0]
            close(world, obj, 1e-5, "key %d" % k)
            if k:
                self.assertGreaterEqual(float(np.dot(ro[k], ro[k - 1])), 0)  # keys in one hemisphere

    def test_gltf_text_output_and_static_glb_frames(self):
        self.assert_ok(self.start, self.end, "-n", 4, "-o", self.path("anim.gltf"))
        # Exact poses: no residual, so no morph target.
        doc = json.load(open(self.path("anim.gltf")))
        self.assertNotIn("targets", doc["meshes"][0]["primitives"][0])
        self.assert_ok(self.start, self.end, "-n", 3, "-o", self.path("g", "f%d.glb"))
        self.validate(self.path("anim.gltf"), self.path("g", "f0.glb"), self.path("g", "f2.glb"))
        doc, binary = mf.read_glb(self.path("g", "f2.glb"))
        pos = mf.accessor(doc, binary, doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"])
        close(pos, ROT.apply(self.v) + TRANS, atol=FLOAT_TOL)

    def test_large_buffers_go_to_the_file_in_pieces(self):
        # A grid of 360,000 vertices with a noisy END (a morph target): the
        # buffer (over 12 MB) is written from where it lies, in GLB's BIN
        # chunk and in the .gltf's data URI (base64 in 3 MiB pieces). Read
        # back with Python's base64 and struct: the same buffer both ways,
        # START's vertices and faces in it, and the validator's approval.
        n = 600
        x, y = np.meshgrid(np.arange(n, dtype=float), np.arange(n, dtype=float))
        v = np.stack([x.ravel(), y.ravel(), np.sin(x.ravel() / 40) * 9], 1)
        i = np.arange(n * n).reshape(n, n)
        a, b, c, d = i[:-1, :-1].ravel(), i[:-1, 1:].ravel(), i[1:, 1:].ravel(), i[1:, :-1].ravel()
        tris = np.concatenate([np.stack([a, b, c], 1), np.stack([a, c, d], 1)])
        noise = np.random.default_rng(3).normal(0, 1e-3, v.shape)
        mf.write_ply_binary(self.path("a.ply"), v, tris)
        mf.write_ply_binary(self.path("b.ply"), ROT.apply(v) + TRANS + noise, tris)
        self.assert_ok(self.path("a.ply"), self.path("b.ply"), "-n", 3, "-o", self.path("anim.glb"), "-q")
        self.assert_ok(self.path("a.ply"), self.path("b.ply"), "-n", 3, "-o", self.path("anim.gltf"), "-q")
        self.validate(self.path("anim.glb"), self.path("anim.gltf"))
        glb, glb_buffers = mf.load_gltf(self.path("anim.glb"))
        text, text_buffers = mf.load_gltf(self.path("anim.gltf"))
        self.assertGreater(len(glb_buffers[0]), 12 << 20)
        self.assertEqual(glb_buffers[0], text_buffers[0])
        self.assertEqual(glb["buffers"][0]["byteLength"], len(glb_buffers[0]))
        self.assertEqual(os.path.getsize(self.path("anim.glb")) % 4, 0)
        prim = glb["meshes"][0]["primitives"][0]
        self.assertEqual(len(prim["targets"]), 1)
        local = mf.accessor_of(glb, glb_buffers, prim["attributes"]["POSITION"])
        close(local + glb["nodes"][0]["translation"], v, atol=1e-3)  # key 0: no rotation, the pivot's translation
        close(mf.accessor_of(glb, glb_buffers, prim["indices"]).reshape(-1, 3), tris, atol=0)

    def test_gltf_input_applies_node_transforms(self):
        tri = [f[:3] for f in self.faces] + [[f[0], f[2], f[3]] for f in self.faces]
        q = Rotation.from_rotvec([0.2, 0.1, -0.4])
        # The start pose is stored in local coordinates under a node transform.
        mf.write_gltf(self.path("a.gltf"), q.inv().apply(self.v - [1, 2, 3]), tri, translation=[0, 0, 0],
                      rotation=q.as_quat(), parent_translation=[1, 2, 3])
        mf.write_obj(self.path("b.obj"), ROT.apply(self.v) + TRANS, tri)
        out, _ = self.assert_ok(self.path("a.gltf"), self.path("b.obj"), "-n", 2, "-o", self.path("x", "f%d.obj"), "--json")
        rep = json.loads(out)
        self.assertLess(rep["rms"], 1e-5)
        self.assertLess((Rotation.from_quat(rep["transform"]["rotation"]).inv() * ROT).magnitude(), 1e-6)
        close(mf.read_obj(self.path("x", "f0.obj"))[0], self.v, atol=1e-5)


    # KHR_draco_mesh_compression (issue 23): files compressed by Debian's
    # libdraco encoder (tests/tools/draco_encode), decoded by tween_cli.
    def draco_tris(self):
        return [[f[0], f[i], f[i + 1]] for f in self.faces for i in range(1, len(f) - 1)]

    def assert_same_triangles(self, got_v, got_faces, want_v, want_tris, atol):
        """The same surface up to the order of vertices and triangles (Draco
        reorders both): every vertex within `atol` of its nearest wanted
        one, and the triangles, named by those nearest vertices and turned
        to start at their least, the same set with the same windings."""
        from scipy.spatial import cKDTree
        dist, near = cKDTree(want_v).query(got_v)
        self.assertLessEqual(dist.max(), atol)
        self.assertEqual(len(set(near)), len(want_v))
        def canonical(t):
            k = int(np.argmin(t))
            return tuple(t[k:]) + tuple(t[:k])
        got = sorted(canonical([int(near[i]) for i in f]) for f in got_faces)
        self.assertEqual(got, sorted(canonical(list(t)) for t in want_tris))

    def test_draco_compressed_gltf_reads_as_its_mesh(self):
        # Two parts (a torus with normals, a smaller one beside it), END the
        # same two turned and moved apart; lossless (float32 positions kept).
        encoder = os.environ["DRACO_ENCODE"]
        tris = self.draco_tris()
        normals = self.v / np.linalg.norm(self.v, axis=1)[:, None]
        box_v, _, box_faces = torus(8, 4)
        box_v = box_v * 0.5 + [5, 0, 0]
        box_tris = [[f[0], f[i], f[i + 1]] for f in box_faces for i in range(1, len(f) - 1)]
        moved = rigid_motion([0.3, -0.2, 0.9], [0, 4, 1])
        for binary in (False, True):
            ext = ".glb" if binary else ".gltf"
            a, b = self.path("a" + ext), self.path("b" + ext)
            box_n = np.tile([0.0, 0.0, 1.0], (len(box_v), 1))
            start, infos = mf.write_draco_gltf(a, encoder, [(self.v, tris, normals, 0), (box_v, box_tris, box_n, 0)], binary)
            mf.write_draco_gltf(b, encoder, [(ROT.apply(self.v) + TRANS, tris, ROT.apply(normals), 0),
                                             (apply(moved, box_v), box_tris, apply(moved, box_n) - moved[:3, 3], 0)], binary)
            self.assertEqual([i["triangles"] for i in infos], [len(tris), len(box_tris)])
            self.assert_ok(a, b, "-n", 4, "-o", self.path("f" + ext, "f%d.obj"))
            n = infos[0]["points"]
            for k, want in ((0, (self.v, box_v)), (3, (ROT.apply(self.v) + TRANS, apply(moved, box_v)))):
                v, _, vn, faces = mf.read_obj(self.path("f" + ext, "f%d.obj" % k))
                self.assert_same_triangles(v[:n], [f for f in faces if max(f) < n], want[0], tris, FLOAT_TOL)
                self.assert_same_triangles(v[n:], [[i - n for i in f] for f in faces if min(f) >= n], want[1], box_tris,
                                           FLOAT_TOL)
            # the normals come through too (the torus' unit radial vectors)
            v, _, vn, _ = mf.read_obj(self.path("f" + ext, "f0.obj"))
            self.assertEqual(len(vn), len(v))
            close(vn[:n], v[:n] / np.linalg.norm(v[:n], axis=1)[:, None], 1e-5)
            # The animated glTF is START's document: its compressed bytes as
            # they were, the extension still required; the animation moves
            # each node onto END.
            out = self.path("anim" + ext)
            self.assert_ok(a, b, "-n", 5, "-o", out)
            self.validate(out)
            doc, buffers = mf.load_gltf(out)
            _, start_buffers = mf.load_gltf(a)
            self.assertEqual(doc["extensionsRequired"], ["KHR_draco_mesh_compression"])
            self.assertEqual(doc["meshes"], start["meshes"])
            self.assertEqual(buffers[0][:len(start_buffers[0])], start_buffers[0])
            anim = doc["animations"][0]
            last = {(c["target"]["node"], c["target"]["path"]):
                    mf.accessor_of(doc, buffers, anim["samplers"][c["sampler"]]["output"])[-1] for c in anim["channels"]}
            close(Rotation.from_quat(last[(0, "rotation")]).apply(self.v) + last[(0, "translation")],
                  ROT.apply(self.v) + TRANS, 1e-5)
            close(Rotation.from_quat(last[(1, "rotation")]).apply(box_v) + last[(1, "translation")],
                  apply(moved, box_v), 1e-5)

    def test_quantized_draco_is_read_within_its_step(self):
        # 11 bits over the extent of a torus with one vertex pulled out (no
        # symmetry): each coordinate within one step.
        encoder = os.environ["DRACO_ENCODE"]
        tris = self.draco_tris()
        v0 = self.v.copy()
        v0[5] *= 1.3
        mf.write_draco_gltf(self.path("a.gltf"), encoder, [(v0, tris, None, 11)])
        out, _ = self.assert_ok(self.path("a.gltf"), self.path("a.gltf"), "-n", 2, "-o", self.path("f", "f%d.obj"), "--json")
        self.assertEqual(json.loads(out)["parts"][0]["vertices"], len(v0))
        v, _, _, faces = mf.read_obj(self.path("f", "f1.obj"))
        step = np.ptp(v0, axis=0).max() / (2 ** 11 - 1)
        self.assert_same_triangles(v, faces, v0, tris, np.sqrt(3) * step)
        # An uncompressed END of the same mesh is 3.0e-4 of the diagonal away
        # in rms (the quantization): refused at the default tolerance, which
        # the message says; paired by geometry and moved onto it at 1e-3.
        mf.write_obj(self.path("end.obj"), ROT.apply(v0) + TRANS, tris)
        self.assert_fails(1, self.path("a.gltf"), self.path("end.obj"), "--match", "geometry", "-n", 2,
                          "-o", self.path("g", "f%d.obj"), says=["over the tolerance"])
        out, _ = self.assert_ok(self.path("a.gltf"), self.path("end.obj"), "--match", "geometry", "--tolerance", "1e-3", "-n", 2,
                                "-o", self.path("g", "f%d.obj"), "--json")
        v, _, _, faces = mf.read_obj(self.path("g", "f1.obj"))
        self.assert_same_triangles(v, faces, ROT.apply(v0) + TRANS, tris, 2 * step)

    def test_draco_engine_reads_as_its_uncompressed_twin(self):
        # Khronos' 2CylinderEngine from Debian's assimp-testmodels, Draco-
        # compressed and as a GLB: the same 67 parts, each the same surface
        # to within Draco's quantization.
        base = "/usr/share/assimp/models/glTF2/"
        packed, plain = base + "draco/2CylinderEngine.gltf", base + "2CylinderEngine-glTF-Binary/2CylinderEngine.glb"
        if not (os.path.exists(packed) and os.path.exists(plain)):
            self.skipTest("assimp-testmodels is not installed")
        from scipy.spatial import cKDTree
        parts, frames = [], []
        for name, f in (("packed", packed), ("plain", plain)):
            out, _ = self.assert_ok(f, f, "-n", 2, "-o", self.path(name, "f%d.obj"), "--json")
            parts.append(json.loads(out)["parts"])
            frames.append(mf.read_obj(self.path(name, "f0.obj"))[0])
        self.assertEqual(len(parts[0]), 67)
        self.assertEqual([p["name"] for p in parts[0]], [p["name"] for p in parts[1]])
        diag = np.linalg.norm(np.ptp(frames[1], axis=0))
        at = [np.cumsum([0] + [p["vertices"] for p in ps]) for ps in parts]
        worst = 0.0
        for i in range(67):
            got = frames[0][at[0][i]:at[0][i + 1]]
            want = frames[1][at[1][i]:at[1][i + 1]]
            worst = max(worst, cKDTree(want).query(got)[0].max(), cKDTree(got).query(want)[0].max())
        self.assertLess(worst, 1e-3 * diag)


class report_and_usage(cli_case):
    def test_json_report(self):
        out, err = self.assert_ok(self.start, self.end, "-n", 7, "-o", self.path("j", "f%d.obj"), "--json")
        rep = json.loads(out)
        self.assertEqual(rep["status"], "ok")
        self.assertEqual(rep["warnings"], [])
        self.assertEqual(rep["frames"], 7)
        self.assertEqual(len(rep["outputs"]), 7)
        self.assertTrue(all(os.path.exists(p) for p in rep["outputs"]))
        self.assertLess(rep["rms"], 1e-14)
        self.assertLessEqual(rep["rms"], rep["max_error"] + 1e-300)
        r = Rotation.from_quat(rep["transform"]["rotation"])
        self.assertLess((r.inv() * ROT).magnitude(), 1e-12)
        c = self.v.mean(axis=0)
        close(rep["transform"]["translation"], TRANS, atol=1e-12)
        close(rep["pivot"], c, atol=1e-12)
        self.assertIn("wrote 7 frames", err)  # human messages go to stderr

    def test_quiet_help_version(self):
        _, err = self.assert_ok(self.start, self.end, "-n", 2, "-o", self.path("q", "f%d.obj"), "-q")
        self.assertEqual(err, "")
        rc, out, _ = run("--help")
        self.assertEqual(rc, 0)
        for opt in ("--frames", "--output", "--motion", "--pivot", "--tolerance", "--fps", "--start-number",
                    "--frame-range", "--precision", "--json", "--quiet"):
            self.assertIn(opt, out)
        rc, out, _ = run("--version")
        self.assertEqual(rc, 0)
        self.assertRegex(out, r"tween_cli \(posetween\) \d+\.\d+\.\d+")

    def test_usage_errors_exit_2(self):
        o = self.path("u", "f%d.obj")
        self.assert_fails(2, self.start, self.end, "-n", 1, "-o", o, says=["at least 2 frames"])
        self.assert_fails(2, self.start, self.end, "-o", o)
        self.assert_fails(2, self.start, "-n", 3, "-o", o)
        self.assert_fails(2, self.start, self.end, "-n", 3, "-o", self.path("anim.obj"), says=["frame pattern"])
        self.assert_fails(2, self.start, self.end, "-n", 3, "-o", self.path("f%d_%d.obj"), says=["more than one"])
        self.assert_fails(2, self.start, self.end, "-n", 3, "-o", self.path("f%s.obj"))
        self.assert_fails(2, self.start, self.end, "-n", 3, "-o", self.path("f%d.xyz"), says=["unsupported output"])
        self.assert_fails(2, self.start, self.end, "-n", 3, "-o", o, "--frame-range", "2:5", says=["--frame-range"])
        self.assert_fails(2, self.start, self.end, "-n", 3, "-o", o, "--frame-range", "x")
        self.assert_fails(2, self.start, self.end, "-n", 3, "-o", o, "--motion", "wobble")
        self.assert_fails(2, self.start, self.end, "-n", 3, "-o", o, "--pivot", "1,2")
        self.assert_fails(2, self.start, self.end, "-n", 3, "-o", o, "--bogus")
        self.assert_fails(2, self.start, self.end, self.end, "-n", 2, "-o", o, says=["fewer frames than the 3 key poses"])

    def test_never_overwrites_an_input(self):
        shutil.copy(self.start, self.path("f0.obj"))
        before = open(self.path("f0.obj"), "rb").read()
        err = self.assert_fails(2, self.path("f0.obj"), self.end, "-n", 3, "-o", self.path("f%d.obj"),
                                says=["refusing to overwrite"])
        self.assertIn("f0.obj", err)
        self.assertEqual(open(self.path("f0.obj"), "rb").read(), before)


class bad_input(cli_case):
    def test_missing_unsupported_empty_garbage(self):
        self.assert_fails(1, self.path("nope.obj"), self.end, "-n", 3, "-o", self.path("o", "f%d.obj"), says=["nope.obj", "no such file"])
        self.fails_on("mesh.xyz", "v 0 0 0\n", "unsupported format")
        self.fails_on("empty.obj", "", "empty file")
        self.fails_on("garbage.obj", "this is not a mesh\n\x00\x01\x02", "no vertices")
        self.fails_on("garbage.ply", "not a ply", "not a PLY file")
        self.fails_on("garbage.stl", "xx", "not an STL")
        self.fails_on("garbage.glb", b"glTF\x02\x00\x00\x00\x10\x00\x00\x00junk", "not a valid GLB")
        os.mkdir(self.path("dir.obj"))
        self.assert_fails(1, self.path("dir.obj"), self.end, "-n", 3, "-o", self.path("o", "f%d.obj"), says=["is a directory"])

    def test_truncated_and_absurd_headers(self):
        mf.write_ply_ascii(self.path("good.ply"), self.v, self.faces)
        text = open(self.path("good.ply")).read()
        self.fails_on("truncated.ply", text[: len(text) // 2], "truncated")
        header = text[: text.index("end_header")].replace("element vertex %d" % len(self.v), "element vertex 4000000000")
        self.fails_on("absurd.ply", header + "end_header\n0 0 0\n", "vertices")
        self.fails_on("absurd.off", "OFF\n900000000 900000000 0\n0 0 0\n", "header declares 900000000 vertices")
        self.fails_on("short.stl", b"\x00" * 80 + (1000).to_bytes(4, "little") + b"\x00" * 100, "truncated or corrupt binary STL")

    def test_non_finite_coordinates(self):
        v = self.v.copy()
        v[5, 1] = np.nan
        mf.write_obj(self.path("nan.obj"), v, self.faces)
        self.assert_fails(1, self.path("nan.obj"), self.end, "-n", 3, "-o", self.path("o", "f%d.obj"), says=["non-finite", "nan.obj"])
        v[5, 1] = np.inf
        mf.write_ply_ascii(self.path("inf.ply"), v, self.faces)
        self.assert_fails(1, self.path("inf.ply"), self.end, "-n", 3, "-o", self.path("o", "f%d.obj"), says=["non-finite"])

    def test_different_meshes(self):
        mf.write_obj(self.path("fewer.obj"), self.v[:-1], [f for f in self.faces if max(f) < len(self.v) - 1])
        self.assert_fails(1, self.start, self.path("fewer.obj"), "-n", 3, "-o", self.path("o", "f%d.obj"),
                          says=["fewer.obj", "vertices", "same mesh"])
        faces = [list(reversed(f)) if i == 3 else f for i, f in enumerate(self.faces)]
        mf.write_obj(self.path("faces.obj"), ROT.apply(self.v) + TRANS, faces, uv=self.uv)
        self.assert_fails(1, self.start, self.path("faces.obj"), "-n", 3, "-o", self.path("o", "f%d.obj"),
                          says=["faces differ", "face 3"])

    def test_non_rigid_poses(self):
        bent = ROT.apply(self.v * [1.0, 1.0, 1.3]) + TRANS
        mf.write_obj(self.path("bent.obj"), bent, self.faces, uv=self.uv)
        err = self.assert_fails(1, self.start, self.path("bent.obj"), "-n", 3, "-o", self.path("o", "f%d.obj"),
                                says=["not a rigid motion", "rms", "tolerance"])
        # Shuffled vertex order is caught the same way.
        perm = np.random.default_rng(1).permutation(len(self.v))
        mf.write_obj(self.path("shuffled.obj"), (ROT.apply(self.v) + TRANS)[perm], self.faces, uv=self.uv)
        self.assert_fails(1, self.start, self.path("shuffled.obj"), "-n", 3, "-o", self.path("o", "f%d.obj"),
                          says=["vertices", "orders"])
        # --tolerance relaxes the check.
        self.assert_ok(self.start, self.path("bent.obj"), "-n", 3, "-o", self.path("o", "f%d.obj"), "--tolerance", "1")

    def test_collinear_mesh_warns_and_proceeds(self):
        line = np.array([[0, 0, 0], [1, 0, 0], [2, 0, 0], [3, 0, 0]], float)
        mf.write_obj(self.path("l0.obj"), line, [])
        mf.write_obj(self.path("l1.obj"), ROT.apply(line) + TRANS, [])
        out, err = self.assert_ok(self.path("l0.obj"), self.path("l1.obj"), "-n", 3, "-o", self.path("l", "f%d.obj"), "--json")
        self.assertIn("warning", err)
        self.assertIn("collinear", err)
        rep = json.loads(out)
        self.assertEqual(rep["status"], "degenerate")
        self.assertEqual(len(rep["warnings"]), 1)
        self.assertIn("collinear", rep["warnings"][0])
        close(mf.read_obj(self.path("l", "f2.obj"))[0], ROT.apply(line) + TRANS, atol=1e-6)

    def test_nearly_collinear_mesh_warns(self):
        x = np.linspace(0, 1, 20)
        v = np.stack([x, 1e-5 * np.sin(7 * x), 1e-5 * np.cos(5 * x)], axis=1)
        mf.write_obj(self.path("n0.obj"), v, [])
        mf.write_obj(self.path("n1.obj"), ROT.apply(v) + TRANS, [])
        out, err = self.assert_ok(self.path("n0.obj"), self.path("n1.obj"), "-n", 2, "-o", self.path("n", "f%d.obj"), "--json")
        rep = json.loads(out)
        self.assertEqual(rep["status"], "ok")
        self.assertLess(rep["uniqueness"], 1e-6)
        self.assertIn("barely determined", err)

    def test_interrupt_leaves_nothing(self):
        # SIGINT or SIGTERM while frames are being written: exit 130 or 143
        # (128 + the signal) within a second, every temporary file and the
        # created directory removed. The signal is sent once the first
        # temporary frame exists, long before 2000 frames of 20k vertices end.
        import signal
        import time
        v, uv, faces = torus(200, 100)
        mf.write_obj(self.start, v, faces, uv=uv)
        mf.write_obj(self.end, ROT.apply(v) + TRANS, faces, uv=uv)
        before = self.files_under()
        for sig, code, name in ((signal.SIGINT, 130, "SIGINT"), (signal.SIGTERM, 143, "SIGTERM")):
            out_dir = self.path("intr")
            p = subprocess.Popen([CLI, self.start, self.end, "-n", "2000", "-o", os.path.join(out_dir, "f%04d.obj"),
                                  "--threads", "1"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
            deadline = time.time() + 60
            while time.time() < deadline and not (os.path.isdir(out_dir) and os.listdir(out_dir)):
                time.sleep(0.005)
            sent = time.time()
            p.send_signal(sig)
            _, err = p.communicate(timeout=120)
            self.assertLess(time.time() - sent, 1.0)
            self.assertEqual(p.returncode, code, err)
            self.assertIn("interrupted by " + name, err)
            self.assertFalse(os.path.exists(out_dir))
            self.assertEqual(self.files_under(), before)

    def test_write_failures_leave_nothing(self):
        # A file where a directory should be.
        open(self.path("plain"), "w").close()
        self.assert_fails(1, self.start, self.end, "-n", 3, "-o", self.path("plain", "f%d.obj"), says=["not a directory"])
        # A directory that cannot be created (even by root).
        rc, _, err = run(self.start, self.end, "-n", 3, "-o", "/proc/posetween_test/f%d.obj")
        self.assertEqual(rc, 1, err)
        self.assertIn("cannot create directory", err)
        # A full disk: a file-size limit makes the writes fail part way.
        before = self.files_under()
        rc, _, err = run(self.start, self.end, "-n", 20, "-o", self.path("full", "f%02d.obj"),
                         env_prefix=["bash", "-c", 'ulimit -f 4; exec "$@"', "limit"])
        self.assertEqual(rc, 1, err)
        self.assertIn("write failed", err)
        self.assertEqual(self.files_under(), before, "a failed run left files behind")


ROT2 = Rotation.from_rotvec([0.9, 0.4, -1.1])
TRANS2 = np.array([-1.0, 3.0, 2.0])



class hostile(cli_case):
    """Inputs no one should send, which someone will (issue 11): each is read
    or refused with exit 1 and one line naming the file, in bounded time."""

    def refused(self, path, *says, timeout=30):
        before = self.files_under()
        p = subprocess.run([CLI, path, self.end, "-n", "3", "-o", self.path("out", "f%d.obj")],
                           capture_output=True, text=True, timeout=timeout)
        self.assertEqual(p.returncode, 1, p.stderr)
        self.assertEqual(len(p.stderr.strip().splitlines()), 1, "one clear line: " + p.stderr)
        self.assertIn(path, p.stderr)
        for s in says:
            self.assertIn(s, p.stderr)
        self.assertEqual(self.files_under(), before)
        return p.stderr

    def tris(self):
        return [[f[0], f[i], f[i + 1]] for f in self.faces for i in range(1, len(f) - 1)]

    def gltf_doc(self):
        mf.write_gltf(self.path("base.gltf"), self.v, self.tris())
        with open(self.path("base.gltf")) as f:
            return json.load(f)

    def write_doc(self, name, doc):
        with open(self.path(name), "w") as f:
            json.dump(doc, f)
        return self.path(name)

    def test_not_regular_files(self):
        os.mkfifo(self.path("fifo.obj"))  # opening it would block until a writer comes
        self.refused(self.path("fifo.obj"), "FIFO", timeout=10)
        for dev in ("/dev/zero", "/dev/urandom"):
            link = self.path(os.path.basename(dev) + ".stl")
            os.symlink(dev, link)
            self.refused(link, "is a device", timeout=10)

    def test_ply_element_without_properties(self):
        # Found by the fuzzer (fuzz/regressions/read_ply): an element with no
        # properties takes no bytes however large its count; skipping it
        # looped 4e9 times, for seconds. Now read at once.
        body = b"".join(struct.pack("<fff", *p) for p in self.v)
        head = ("ply\nformat binary_little_endian 1.0\nelement junk 4000000000\nelement vertex %d\n"
                "property float x\nproperty float y\nproperty float z\nend_header\n" % len(self.v)).encode()
        with open(self.path("junk.ply"), "wb") as f:
            f.write(head + body)
        mf.write_obj(self.path("still.obj"), self.v.astype(np.float32).astype(float), [])
        p = subprocess.run([CLI, self.path("junk.ply"), self.path("still.obj"), "-n", "2", "-o", self.path("j", "f%d.obj"),
                            "--json"], capture_output=True, text=True, timeout=10)
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertLess(json.loads(p.stdout)["rms"], 1e-12)

    def test_ply_vertex_element_twice(self):
        # Found by the fuzzer (fuzz/regressions/read_ply): a second vertex
        # element resized the positions, not the first one's normals.
        head = ("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\n"
                "property float nx\nproperty float ny\nproperty float nz\nelement vertex 3\nproperty float x\n"
                "property float y\nproperty float z\nend_header\n0 0 0 0 0 1\n0 0 0\n1 0 0\n0 1 0\n")
        with open(self.path("twice.ply"), "w") as f:
            f.write(head)
        self.refused(self.path("twice.ply"), "declares the vertex element twice")

    def test_ply_float_index_past_int64(self):
        # Found by the CI's fuzz gate (fuzz/regressions/read_ply): a float
        # index list's 4.44444e28 was converted to int64 for the message
        # (undefined behaviour). Refused, with the value as the file has it.
        head = ("ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                "property float z\nelement face 1\nproperty list uchar float vertex_indices\nend_header\n").encode()
        body = b"".join(struct.pack("<fff", *p) for p in [(0, 0, 0), (1, 0, 0), (0, 1, 0)])
        with open(self.path("huge.ply"), "wb") as f:
            f.write(head + body + struct.pack("<Bfff", 3, 0, 1, 4.44444e28))
        self.refused(self.path("huge.ply"), "refers to vertex 4.44444e+28, past the last vertex (3 vertices)")

    def test_file_growing_while_read(self):
        # A writer appends vertices while tween_cli reads: the file is read
        # once, to the size it had, so the run ends (read or refused) within
        # the timeout. The writer keeps to about 8 MB/s: flat out it
        # appends a GB/s, and the run then only measures how fast
        # tween_cli reads the gigabytes there were when it opened the file
        # (65 million vertices, 25 s, at 0.5 s).
        import threading
        import time
        grow = self.path("grow.obj")
        shutil.copy(self.start, grow)
        stop = threading.Event()

        def append():
            with open(grow, "a") as f:
                while not stop.is_set():
                    f.write("v 1 2 3\n" * 1000)
                    f.flush()
                    time.sleep(0.001)
        t = threading.Thread(target=append)
        t.start()
        try:
            p = subprocess.run([CLI, grow, self.end, "-n", "3", "-o", self.path("g", "f%d.obj")],
                               capture_output=True, text=True, timeout=60)
        finally:
            stop.set()
            t.join()
        self.assertIn(p.returncode, (0, 1), p.stderr)
        if p.returncode == 1:
            self.assertIn("grow.obj", p.stderr)

    def test_interrupt_while_reading(self):
        # SIGTERM during the reading of a large file (no output planned yet):
        # exit 143 within a second, nothing written.
        import signal
        import time
        rng = np.random.default_rng(3)
        big = self.path("big.obj")
        with open(big, "w") as f:
            f.write("".join("v %.6f %.6f %.6f\n" % tuple(p) for p in rng.random((400000, 3))) * 8)
        shutil.copy(big, self.path("big2.obj"))
        before = self.files_under()
        p = subprocess.Popen([CLI, big, self.path("big2.obj"), "-n", "3", "-o", self.path("r", "f%d.obj")],
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        time.sleep(0.15)
        sent = time.time()
        p.send_signal(signal.SIGTERM)
        _, err = p.communicate(timeout=60)
        self.assertLess(time.time() - sent, 1.0)
        self.assertEqual(p.returncode, 143, err)
        self.assertIn("interrupted by SIGTERM", err)
        self.assertNotIn("rotation", err, "the signal should have come while reading")
        self.assertEqual(self.files_under(), before)

    def test_deeply_nested_json(self):
        # tinygltf converts `extras` recursively: 100,000 levels overflowed its stack.
        doc = self.gltf_doc()
        text = json.dumps(doc)
        deep = text[:-1] + ', "extras": ' + "[" * 100000 + "]" * 100000 + "}"
        with open(self.path("deep.gltf"), "w") as f:
            f.write(deep)
        self.refused(self.path("deep.gltf"), "nests deeper than 64 levels")
        # the same inside a GLB's JSON chunk
        body = deep.encode()
        body += b" " * (-len(body) % 4)
        glb = struct.pack("<III", 0x46546C67, 2, 12 + 8 + len(body)) + struct.pack("<II", len(body), 0x4E4F534A) + body
        with open(self.path("deep.glb"), "wb") as f:
            f.write(glb)
        self.refused(self.path("deep.glb"), "nests deeper")

    def test_node_chains_cycles_and_shared_children(self):
        doc = self.gltf_doc()
        # A chain of 100,000 nodes, each moving 1e-3 along x: valid, and read.
        n = 100000
        doc["nodes"] = [{"children": [i + 1], "translation": [1e-3, 0, 0]} for i in range(n - 1)] + [{"mesh": 0}]
        doc["scenes"] = [{"nodes": [0]}]
        doc["scene"] = 0
        chain = self.write_doc("chain.gltf", doc)
        mf.write_obj(self.path("moved.obj"), self.v + [1e-3 * (n - 1), 0, 0], self.tris())
        out, _ = self.assert_ok(chain, self.path("moved.obj"), "-n", 2, "-o", self.path("c", "f%d.obj"), "--json")
        self.assertLess(json.loads(out)["rms"], 1e-6)
        # A cycle, and a node with two parents (doubling at every level would
        # be 2^40 visits).
        doc["nodes"] = [{"children": [1]}, {"children": [0], "mesh": 0}]
        doc["scenes"] = [{"nodes": [0]}]
        self.refused(self.write_doc("cycle.gltf", doc), "cycle")
        doc["nodes"] = [{"children": [i + 1, i + 1]} for i in range(40)] + [{"mesh": 0}]
        self.refused(self.write_doc("diamond.gltf", doc), "two parents")

    def test_accessors_indices_buffers_and_uris(self):
        doc = self.gltf_doc()
        bad = json.loads(json.dumps(doc))
        bad["accessors"][0]["count"] = 10 ** 9
        self.refused(self.write_doc("past.gltf", bad), "past the end")
        bad = json.loads(json.dumps(doc))
        bad["accessors"][1]["componentType"] = 5126  # float indices (the fuzzer's -2.00002)
        bad["accessors"][1]["count"] = len(self.tris()) * 3 // 2
        self.refused(self.write_doc("float_indices.gltf", bad), "unsigned integers")
        bad = json.loads(json.dumps(doc))
        bad["buffers"][0]["uri"] = "data:application/octet-stream;base64,%%%%not base64!!"
        self.refused(self.write_doc("garbage_uri.gltf", bad), "not a valid glTF")
        for target in ("/dev/zero", "fifo.bin"):
            if target == "fifo.bin":
                os.mkfifo(self.path("fifo.bin"))
            bad = json.loads(json.dumps(doc))
            bad["buffers"][0]["uri"] = target
            self.refused(self.write_doc("external.gltf", bad), "not a valid glTF", timeout=10)
            os.unlink(self.path("external.gltf"))

    def test_instancing_bomb(self):
        # 30,000 nodes sharing one mesh: 30,000 copies of its vertices from a
        # file of a few megabytes; refused before they are made.
        v, uv, faces = torus(100, 50)
        mf.write_gltf(self.path("one.gltf"), v, faces)
        with open(self.path("one.gltf")) as f:
            doc = json.load(f)
        doc["nodes"] = [{"mesh": 0} for _ in range(30000)]
        doc["scenes"] = [{"nodes": list(range(30000))}]
        doc["scene"] = 0
        self.refused(self.write_doc("bomb.gltf", doc), "instance more than")

    def test_broken_draco_primitives(self):
        # Each defect of a compressed primitive refused by name: the Draco
        # bytes cut short or zeroed, a bufferView or attribute id that is not
        # there, a mode the extension does not compress, no bufferView; and a
        # view past its buffer (which tinygltf refuses first).
        import base64
        doc, _ = mf.write_draco_gltf(self.path("ok.gltf"), os.environ["DRACO_ENCODE"], [(self.v, self.tris(), None, 0)])
        uri = doc["buffers"][0]["uri"]
        blob = base64.b64decode(uri.split(",", 1)[1])
        def variant(name, change):
            d = json.loads(json.dumps(doc))
            change(d, d["meshes"][0]["primitives"][0], d["meshes"][0]["primitives"][0]["extensions"]["KHR_draco_mesh_compression"])
            return self.write_doc(name, d)
        def cut(d, p, e): d["bufferViews"][0]["byteLength"] //= 2
        def zeros(d, p, e): d["buffers"][0]["uri"] = uri.split(",", 1)[0] + "," + base64.b64encode(bytes(len(blob))).decode()
        def view(d, p, e): e["bufferView"] = 7
        def attribute(d, p, e): e["attributes"]["POSITION"] = 9
        def lines(d, p, e): p["mode"] = 1
        def no_view(d, p, e): del e["bufferView"]
        def past(d, p, e): d["bufferViews"][0]["byteLength"] = len(blob) + 64
        self.refused(variant("cut.gltf", cut), "mesh 0: its Draco data (bufferView 0) cannot be decoded")
        self.refused(variant("zeros.gltf", zeros), "mesh 0: its Draco data (bufferView 0) cannot be decoded")
        self.refused(variant("view.gltf", view), "(bufferView 7) is not a bufferView of the file")
        self.refused(variant("attribute.gltf", attribute), "its Draco data has no attribute 9 (for POSITION)")
        self.refused(variant("lines.gltf", lines), "compresses triangles and triangle strips only, not primitive mode 1")
        self.refused(variant("no_view.gltf", no_view), "needs an integer 'bufferView'")
        self.refused(variant("past.gltf", past))
        # the intact file is read (so each refusal above is its defect's)
        self.assert_ok(self.path("ok.gltf"), self.path("ok.gltf"), "-n", 2, "-o", self.path("ok", "f%d.obj"))


def frame_rotations(paths, v):
    """The rotation of each written frame relative to v (scipy's Kabsch)."""
    return [kabsch(v, mf.read_obj(p)[0])[0] for p in paths]


def step_rates(rotations):
    """The rotation vector of each step between consecutive frames, in the world frame."""
    return np.array([(rotations[k + 1] * rotations[k].inv()).as_rotvec() for k in range(len(rotations) - 1)])


class keys(cli_case):
    """Three or more key poses: --interp, --key-frames, --ease, --turns."""

    def setUp(self):
        super().setUp()
        self.mid = self.path("mid.obj")
        self.v2 = ROT2.apply(ROT.apply(self.v) + TRANS) + TRANS2
        mf.write_obj(self.mid, ROT.apply(self.v) + TRANS, self.faces, uv=self.uv)
        self.end2 = self.path("end2.obj")
        mf.write_obj(self.end2, self.v2, self.faces, uv=self.uv)

    def frames(self, sub, n):
        return [self.path(sub, "f%03d.obj" % k) for k in range(n)]

    def test_three_poses_land_on_each_key_exactly(self):
        # The middle pose at its key frame, to the last bit (17 digits).
        n = 31
        out, _ = self.assert_ok(self.start, self.mid, self.end2, "-n", n, "-o", self.path("a", "f%03d.obj"),
                                "--key-frames", "0,12,30", "--precision", 17, "--json", "-q")
        for k, want in ((0, self.v), (12, ROT.apply(self.v) + TRANS), (30, self.v2)):
            got = mf.read_obj(self.path("a", "f%03d.obj" % k))[0]
            close(got, mf.read_obj([self.start, self.mid, self.end2][[0, 12, 30].index(k)])[0], 0, "frame %d" % k)
            close(got, want, 1e-12, "frame %d" % k)
        report = json.loads(out)
        self.assertEqual([k["frame"] for k in report["keys"]], [0, 12, 30])
        self.assertEqual([k["file"] for k in report["keys"]], [self.start, self.mid, self.end2])
        for k, (r, t) in zip(report["keys"][1:], ((ROT, TRANS), (ROT2 * ROT, ROT2.apply(TRANS) + TRANS2))):
            self.assertLess((Rotation.from_quat(k["rotation"]).inv() * r).magnitude(), 1e-12)
            close(k["translation"], t, 1e-12)
            self.assertLess(k["rms"], 1e-12)
        # Between keys, every frame is rigid and the linear motion turns at
        # constant speed within each segment.
        rots = frame_rotations(self.frames("a", n), self.v)
        steps = np.linalg.norm(step_rates(rots), axis=1)
        close(steps[:12], np.full(12, steps[0]), 1e-9)
        close(steps[12:], np.full(18, steps[12]), 1e-9)

    def test_default_key_frames_are_evenly_spaced(self):
        out, _ = self.assert_ok(self.start, self.mid, self.end2, "-n", 9, "-o", self.path("d", "f%03d.obj"), "--json", "-q")
        self.assertEqual([k["frame"] for k in json.loads(out)["keys"]], [0, 4, 8])
        close(mf.read_obj(self.path("d", "f004.obj"))[0], ROT.apply(self.v) + TRANS, 2e-6)

    def test_smooth_has_no_jump_in_angular_velocity_at_the_middle_key(self):
        n, key = 121, 60
        for interp in ("linear", "smooth"):
            self.assert_ok(self.start, self.mid, self.end2, "-n", n, "-o", self.path(interp, "f%03d.obj"),
                           "--interp", interp, "--precision", 17)
        # w[k] is the rotation vector of the step from frame k to k+1, so
        # dw[k] = w[k+1] - w[k] is h^2 times the angular acceleration, and a
        # jump J of the angular velocity at the key shows as an outlier of
        # size J h in dw there: its distance from the mean of its neighbours.
        outlier = {}
        for interp in ("linear", "smooth"):
            w = step_rates(frame_rotations(self.frames(interp, n), self.v))
            dw = np.diff(w, axis=0)
            at = key - 1  # dw between the steps just before and just after the key
            outlier[interp] = np.linalg.norm(dw[at] - (dw[at - 1] + dw[at + 1]) / 2)
        # (A C2 path still has a jump of the jerk at the key, which leaves an
        # outlier of order jerk h^3: measured 2.6e-5 here, against 5e-2 for
        # the velocity jump of the linear path.)
        self.assertGreater(outlier["linear"], 1e-2)  # the rate jumps at the key
        self.assertLess(outlier["smooth"], 2e-3 * outlier["linear"], "smooth: the rate jumps at the middle key")

    def test_turns_add_full_turns(self):
        n = 61
        self.assert_ok(self.start, self.end, "-n", n, "-o", self.path("t", "f%03d.obj"), "--turns", 1, "--precision", 17)
        steps = step_rates(frame_rotations(self.frames("t", n), self.v))
        theta = ROT.magnitude()
        self.assertAlmostEqual(np.linalg.norm(steps, axis=1).sum(), theta + 2 * np.pi, delta=1e-9)
        # The long way round: 2 pi - theta the other way.
        self.assert_ok(self.start, self.end, "-n", n, "-o", self.path("l", "f%03d.obj"), "--turns=-1", "--precision", 17)
        steps = step_rates(frame_rotations(self.frames("l", n), self.v))
        self.assertAlmostEqual(np.linalg.norm(steps, axis=1).sum(), 2 * np.pi - theta, delta=1e-9)
        self.assertLess(np.dot(steps[0], ROT.as_rotvec()), 0)
        close(mf.read_obj(self.path("l", "f%03d.obj" % (n - 1)))[0], ROT.apply(self.v) + TRANS, 1e-12)

    def test_ease_in_out_starts_and_stops_at_each_key(self):
        n = 41
        self.assert_ok(self.start, self.mid, self.end2, "-n", n, "-o", self.path("e", "f%03d.obj"),
                       "--ease", "in-out", "--key-frames", "0,20,40", "--precision", 17)
        steps = np.linalg.norm(step_rates(frame_rotations(self.frames("e", n), self.v)), axis=1)
        for first, last, mid in ((0, 19, 10), (20, 39, 30)):
            self.assertLess(steps[first], 0.1 * steps[mid])
            self.assertLess(steps[last], 0.1 * steps[mid])
        close(mf.read_obj(self.path("e", "f020.obj"))[0], ROT.apply(self.v) + TRANS, 1e-12)
        # cubic-bezier: the same curve as the keyword
        self.assert_ok(self.start, self.mid, self.end2, "-n", n, "-o", self.path("b", "f%03d.obj"),
                       "--ease", "cubic-bezier:0.42,0,0.58,1", "--key-frames", "0,20,40", "--precision", 17)
        for k in (5, 27):
            self.assertEqual(open(self.path("b", "f%03d.obj" % k)).read(), open(self.path("e", "f%03d.obj" % k)).read())

    def test_animated_glb_through_noisy_keys_matches_the_frames(self):
        mf.write_obj(self.mid, ROT.apply(self.v) + TRANS, self.faces, uv=self.uv, digits=6)
        mf.write_obj(self.end2, self.v2, self.faces, uv=self.uv, digits=6)
        n = 25
        for interp in ("linear", "smooth"):
            anim = self.path(interp + ".glb")
            self.assert_ok(self.start, self.mid, self.end2, "-n", n, "-o", anim, "--interp", interp,
                           "--key-frames", "0,9,24", "--ease", "ease")
            self.assert_ok(self.start, self.mid, self.end2, "-n", n, "-o", self.path(interp, "f%03d.obj"),
                           "--interp", interp, "--key-frames", "0,9,24", "--ease", "ease")
            self.validate(anim)
            doc, binary = mf.read_glb(anim)
            a = doc["animations"][0]
            chan = {c["target"]["path"]: a["samplers"][c["sampler"]]["output"] for c in a["channels"]}
            tr = mf.accessor(doc, binary, chan["translation"])
            ro = mf.accessor(doc, binary, chan["rotation"])
            prim = doc["meshes"][0]["primitives"][0]
            local = mf.accessor(doc, binary, prim["attributes"]["POSITION"]).astype(float)
            self.assertEqual(len(prim["targets"]), 2)  # one residual per key after the first
            disp = [mf.accessor(doc, binary, t["POSITION"]).astype(float) for t in prim["targets"]]
            weights = mf.accessor(doc, binary, chan["weights"]).reshape(n, 2)
            for k in range(n):
                world = Rotation.from_quat(ro[k]).apply(local + weights[k, 0] * disp[0] + weights[k, 1] * disp[1]) + tr[k]
                close(world, mf.read_obj(self.path(interp, "f%03d.obj" % k))[0], 2e-5, "%s key %d" % (interp, k))

    def test_frame_range_with_keys_matches_the_full_run(self):
        args = [self.start, self.mid, self.end2, "-n", 30, "--interp", "smooth", "--key-frames", "0,7,29", "--turns", "0,1"]
        self.assert_ok(*args, "-o", self.path("full", "f%03d.obj"))
        self.assert_ok(*args, "-o", self.path("part", "f%03d.obj"), "--frame-range", "5:12")
        for k in range(5, 13):
            self.assertEqual(open(self.path("full", "f%03d.obj" % k), "rb").read(),
                             open(self.path("part", "f%03d.obj" % k), "rb").read())

    def test_bad_keys_and_options(self):
        o = self.path("bad", "f%d.obj")
        three = (self.start, self.mid, self.end2)
        self.assert_fails(2, *three, "-n", 10, "-o", o, "--key-frames", "0,9", says=["--key-frames: 2 frames for 3"])
        self.assert_fails(2, *three, "-n", 10, "-o", o, "--key-frames", "0,9,9", says=["increase strictly"])
        self.assert_fails(2, *three, "-n", 10, "-o", o, "--key-frames", "0,5,12", says=["last at frame N - 1 = 9"])
        self.assert_fails(2, *three, "-n", 10, "-o", o, "--key-frames", "1,5,9", says=["first key is at frame 0"])
        self.assert_fails(2, *three, "-n", 10, "-o", o, "--key-frames", "0,a,9", says=["--key-frames"])
        self.assert_fails(2, *three, "-n", 10, "-o", o, "--turns", "1", says=["--turns: 1 values for 2 segments"])
        self.assert_fails(2, *three, "-n", 10, "-o", o, "--turns", "1,x", says=["--turns"])
        self.assert_fails(2, *three, "-n", 10, "-o", o, "--ease", "wobbly", says=["--ease"])
        self.assert_fails(2, *three, "-n", 10, "-o", o, "--ease", "cubic-bezier:1.5,0,0.5,1", says=["X1 and X2"])
        self.assert_fails(2, *three, "-n", 10, "-o", o, "--ease", "cubic-bezier:0.1,0.2", says=["--ease"])
        self.assert_fails(2, *three, "-n", 10, "-o", o, "--interp", "cubic")
        self.assert_fails(2, *three, "-n", 10, "-o", o, "--interp", "smooth", "--motion", "screw", says=["--motion screw"])
        # A middle pose that is not the same mesh, or not rigid: exit 1 naming it.
        bent = self.path("bent.obj")
        mf.write_obj(bent, (ROT.apply(self.v) + TRANS) * [1.3, 1, 1], self.faces, uv=self.uv)
        err = self.assert_fails(1, self.start, bent, self.end2, "-n", 10, "-o", o, says=["not a rigid motion"])
        self.assertIn(bent + ": not a rigid motion of " + self.start, err)
        other = self.path("other.obj")
        mf.write_obj(other, self.v[:-1], [f for f in self.faces if max(f) < len(self.v) - 1])
        self.assert_fails(1, self.start, self.mid, other, "-n", 10, "-o", o, says=[other + ": has 127 vertices"])
        # Extra turns where nothing turns: no axis to turn about.
        self.assert_fails(1, self.start, self.start, "-n", 10, "-o", o, "--turns", "1", says=["no axis to turn about"])


def rigid_motion(rotvec, translation):
    m = np.eye(4)
    m[:3, :3] = Rotation.from_rotvec(rotvec).as_matrix()
    m[:3, 3] = translation
    return m


def apply(m, v):
    return np.asarray(v) @ m[:3, :3].T + m[:3, 3]


class scenes(cli_case):
    """Scenes of parts: --parts, --match-parts, materials and hierarchy kept."""

    def boxes(self, n=6):
        """n boxes of different sizes, each with its own motion."""
        rng = np.random.default_rng(5)
        out = []
        for i in range(n):
            v, f = mf.box((1 + 0.1 * i, 1.5, 0.7 + 0.05 * i))
            start = rigid_motion(rng.normal(size=3), [3.0 * i, 0, 0])
            move = rigid_motion(rng.normal(size=3), rng.normal(size=3) * 4)
            out.append((v, f, start, move))
        return out

    def write_boxes_gltf(self, path, boxes, moved, order=None, names=True, binary=False, materials=True):
        from scipy.spatial.transform import Rotation as R
        order = order or list(range(len(boxes)))
        nodes, meshes = [], []
        for slot, i in enumerate(order):
            v, f, start, move = boxes[i]
            m = move @ start if moved else start
            meshes.append((v, f, i % 3 if materials else None, None))
            node = {"mesh": slot, "translation": m[:3, 3].tolist(), "rotation": R.from_matrix(m[:3, :3]).as_quat().tolist()}
            if names:
                node["name"] = "box%d" % i
            nodes.append(node)
        mats = [{"name": c, "pbrMetallicRoughness": {"baseColorFactor": rgb + [1]}}
                for c, rgb in (("red", [1, 0, 0]), ("green", [0, 1, 0]), ("blue", [0, 0, 1]))]
        mf.write_gltf_scene(path, nodes, list(range(len(nodes))), meshes, materials=mats if materials else (), binary=binary)

    def check_parts_move_rigidly(self, frames, boxes, n):
        """Each box's vertices in each OBJ frame: rigid, on its own motion, the
        centroid on a straight line, landing exactly on its end pose."""
        offsets = np.cumsum([0] + [len(b[0]) for b in boxes])
        for k in range(n):
            v = mf.read_obj(frames[k])[0]
            for i, (bv, _, start, move) in enumerate(boxes):
                part = v[offsets[i]:offsets[i + 1]]
                s0, s1 = apply(start, bv), apply(move @ start, bv)
                _, rms = kabsch(s0, part)
                self.assertLess(rms, 1e-5, "box %d frame %d not rigid" % (i, k))
                t = k / (n - 1)
                close(part.mean(axis=0), (1 - t) * s0.mean(axis=0) + t * s1.mean(axis=0), 2e-5, "box %d frame %d" % (i, k))

    def test_boxes_matched_by_name_move_on_their_own(self):
        boxes = self.boxes()
        self.write_boxes_gltf(self.path("s.gltf"), boxes, False)
        self.write_boxes_gltf(self.path("e.gltf"), boxes, True, order=[3, 1, 5, 0, 2, 4])  # shuffled
        n = 9
        out, err = self.assert_ok(self.path("s.gltf"), self.path("e.gltf"), "-n", n, "-o", self.path("f", "f%d.obj"), "--json")
        self.assertIn("6 parts, matched by name", err)
        report = json.loads(out)
        self.assertEqual(report["bodies"], 6)
        self.assertEqual([p["name"] for p in report["parts"]], ["box%d" % i for i in range(6)])
        for p, (_, _, _, move) in zip(report["parts"], boxes):
            self.assertEqual(p["vertices"], 24)
            self.assertLess(p["rms"], 1e-5)
            self.assertLess((Rotation.from_quat(p["rotation"]).inv() * Rotation.from_matrix(move[:3, :3])).magnitude(), 1e-6)
        self.check_parts_move_rigidly([self.path("f", "f%d.obj" % k) for k in range(n)], boxes, n)

    def test_nearest_pairs_unnamed_reordered_parts(self):
        boxes = self.boxes(5)
        for b in range(5):  # small moves, so that the least travel is the truth
            boxes[b] = boxes[b][:3] + (rigid_motion([0.1 * b, 0, 0.2], [0.3, 0.2 * b, 0]),)
        self.write_boxes_gltf(self.path("s.gltf"), boxes, False, names=False)
        self.write_boxes_gltf(self.path("e.gltf"), boxes, True, order=[4, 2, 0, 3, 1], names=False)
        n = 5
        _, err = self.assert_ok(self.path("s.gltf"), self.path("e.gltf"), "-n", n, "-o", self.path("f", "f%d.obj"),
                                "--match-parts", "nearest")
        self.check_parts_move_rigidly([self.path("f", "f%d.obj" % k) for k in range(n)], boxes, n)
        # By order they do not match: not a rigid motion, naming the part.
        self.assert_fails(1, self.path("s.gltf"), self.path("e.gltf"), "-n", n, "-o", self.path("g", "f%d.obj"),
                          "--match-parts", "order", says=["part '", "is not a rigid motion"])

    def test_nearest_pairs_each_of_several_poses(self):
        # START and two poses, each reordered its own way: the poses are
        # paired at once (a thread each), and each part lands on both keys.
        # A pose with a part out of shape is refused, naming that pose.
        boxes = self.boxes(5)
        for b in range(5):
            boxes[b] = boxes[b][:3] + (rigid_motion([0.1 * b, 0, 0.2], [0.3, 0.2 * b, 0]),)
        second = [(v, f, move @ start, rigid_motion([0, 0.05 * b, -0.1], [0.1, 0, 0.2 * b])) for b, (v, f, start, move)
                  in enumerate(boxes)]
        self.write_boxes_gltf(self.path("s.gltf"), boxes, False, names=False)
        self.write_boxes_gltf(self.path("p1.gltf"), boxes, True, order=[4, 2, 0, 3, 1], names=False)
        self.write_boxes_gltf(self.path("p2.gltf"), second, True, order=[1, 3, 4, 0, 2], names=False)
        n = 5
        self.assert_ok(self.path("s.gltf"), self.path("p1.gltf"), self.path("p2.gltf"), "-n", n,
                       "-o", self.path("f", "f%d.obj"), "--match-parts", "nearest")
        offsets = np.cumsum([0] + [len(b[0]) for b in boxes])
        for k, pose in ((0, lambda b: boxes[b][2]), (2, lambda b: second[b][2]), (4, lambda b: second[b][3] @ second[b][2])):
            v = mf.read_obj(self.path("f", "f%d.obj" % k))[0]
            for b in range(5):
                close(v[offsets[b]:offsets[b + 1]], apply(pose(b), boxes[b][0]), 1e-5, "box %d key frame %d" % (b, k))
        bent = list(second)
        bent[3] = (bent[3][0] * [1, 1.5, 1], bent[3][1], bent[3][2], bent[3][3])
        self.write_boxes_gltf(self.path("p2b.gltf"), bent, True, order=[1, 3, 4, 0, 2], names=False)
        self.assert_fails(1, self.path("s.gltf"), self.path("p1.gltf"), self.path("p2b.gltf"), "-n", n,
                          "-o", self.path("g", "f%d.obj"), "--match-parts", "nearest", says=[self.path("p2b.gltf")])

    def test_animated_glb_keeps_the_scene(self):
        boxes = self.boxes()
        for binary in (False, True):
            ext = ".glb" if binary else ".gltf"
            self.write_boxes_gltf(self.path("s" + ext), boxes, False, binary=binary)
            self.write_boxes_gltf(self.path("e" + ext), boxes, True, binary=binary)
            for out in ("anim.glb", "anim.gltf"):
                target = self.path("out" + ext, out)
                n, fps = 7, 12
                self.assert_ok(self.path("s" + ext), self.path("e" + ext), "-n", n, "-o", target, "--fps", fps)
                self.validate(target)
                doc, buffers = mf.load_gltf(target)
                start, _ = mf.load_gltf(self.path("s" + ext))
                self.assertEqual(doc["materials"], start["materials"])
                self.assertEqual(doc["meshes"], start["meshes"])
                self.assertEqual([n_.get("name") for n_ in doc["nodes"]], [n_.get("name") for n_ in start["nodes"]])
                anim = doc["animations"][0]
                self.assertEqual(len(anim["channels"]), 12)  # translation and rotation of 6 nodes
                inputs = {s_["input"] for s_ in anim["samplers"]}
                self.assertEqual(len(inputs), 1)  # one shared time accessor
                close(mf.accessor_of(doc, buffers, inputs.pop()), np.arange(n) / fps, 1e-7)
                for c in anim["channels"]:
                    self.assertEqual(anim["samplers"][c["sampler"]]["interpolation"], "LINEAR")
                # The last key puts every box on its end pose.
                chan = {(c["target"]["node"], c["target"]["path"]): anim["samplers"][c["sampler"]]["output"]
                        for c in anim["channels"]}
                for i, (_, _, st, move) in enumerate(boxes):
                    t = mf.accessor_of(doc, buffers, chan[(i, "translation")])[-1]
                    r = mf.accessor_of(doc, buffers, chan[(i, "rotation")])[-1]
                    want = move @ st
                    close(t, want[:3, 3], 2e-5)
                    self.assertLess((Rotation.from_quat(r).inv() * Rotation.from_matrix(want[:3, :3])).magnitude(), 1e-5)

    def test_parent_and_child_both_move_and_textures_are_kept(self):
        from scipy.spatial.transform import Rotation as R
        v, f = mf.box((1, 2, 0.5))
        uv = np.tile([[0, 0], [1, 0], [1, 1], [0, 1]], (6, 1))
        png = bytes.fromhex("89504e470d0a1a0a0000000d4948445200000001000000010806000000"
                            "1f15c4890000000d49444154789c63f8cfc0f01f0005000201a3ae3b2d0000000049454e44ae426082")
        os.makedirs(self.path("in", "tex"))
        open(self.path("in", "tex", "wood.png"), "wb").write(png)
        images = [{"uri": "tex/wood.png"}]
        textures = [{"source": 0, "sampler": 0}]
        mats = [{"name": "wood", "pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}]
        q = lambda rv: R.from_rotvec(rv).as_quat().tolist()
        def nodes(moved):
            return [{"name": "arm", "mesh": 0, "children": [1], "translation": [0, 0, 0] if not moved else [1, 2, 0],
                     "rotation": q([0, 0, 0] if not moved else [0, 0, 1.2])},
                    {"name": "hand", "mesh": 0, "translation": [0, 3, 0], "rotation": q([0, 0, 0] if not moved else [0.8, 0, 0])}]
        for name, moved in (("s.gltf", False), ("e.gltf", True)):
            mf.write_gltf_scene(self.path("in", name), nodes(moved), [0], [(v, f, 0, uv), (v, f, 0, uv)],
                                materials=mats, images=images, textures=textures)
        target = self.path("elsewhere", "anim.gltf")
        self.assert_ok(self.path("in", "s.gltf"), self.path("in", "e.gltf"), "-n", 5, "-o", target)
        self.validate(target)
        doc = json.load(open(target))
        uri = doc["images"][0]["uri"]
        self.assertEqual(open(os.path.join(self.path("elsewhere"), uri), "rb").read(), png)  # resolves, unchanged
        self.assertNotIn(os.path.join("elsewhere", "tex"), self.files_under())  # not copied: referenced
        # The hand is animated in the arm's frame and lands on its end pose.
        doc_e, _ = mf.load_gltf(self.path("in", "e.gltf"))
        want = mf.node_world_matrices(doc_e)
        d, buffers = mf.load_gltf(target)
        anim = d["animations"][0]
        last = {}
        for c in anim["channels"]:
            last[(c["target"]["node"], c["target"]["path"])] = mf.accessor_of(d, buffers, anim["samplers"][c["sampler"]]["output"])[-1]
        local = {}
        for i in (0, 1):
            m = np.eye(4)
            m[:3, :3] = Rotation.from_quat(last[(i, "rotation")]).as_matrix()
            m[:3, 3] = last[(i, "translation")]
            local[i] = m
        got = mf.node_world_matrices(d, local)
        for i in (0, 1):
            close(got[i], want[i], 2e-5, "node %d" % i)

    def arm_and_hand(self, hand_turn, arm_turn=1.4, hand_scale=1.0, group=False):
        """An arm (a long box) turning about z, a hand at its tip turning in
        the arm's frame; with `group`, both under an empty node that moves."""
        from scipy.spatial.transform import Rotation as R
        v, f = mf.box((0.5, 3, 0.5))
        hv, hf = mf.box((1, 0.6, 0.3))
        q = lambda rv: R.from_rotvec(rv).as_quat().tolist()
        def nodes(moved):
            arm = {"name": "arm", "mesh": 0, "children": [1], "rotation": q([0, 0, arm_turn if moved else 0])}
            hand = {"name": "hand", "mesh": 1, "translation": [0.5, 1.8, 0],
                    "rotation": q([hand_turn if moved else 0, 0, 0]), "scale": [hand_scale if moved else 1] * 3}
            if not group:
                return [arm, hand]
            return [arm, hand, {"name": "group", "children": [0], "translation": [4, 0, 0] if moved else [0, 0, 0],
                                "rotation": q([0, 0.7 if moved else 0, 0])}]
        roots = [2] if group else [0]
        for name, moved in (("s.gltf", False), ("e.gltf", True)):
            mf.write_gltf_scene(self.path(name), nodes(moved), roots, [(v, f, None, None), (hv, hf, None, None)])
        return len(v)

    def test_a_child_moves_in_its_parents_frame(self):
        n_arm = self.arm_and_hand(1.2)
        n = 9
        _, err = self.assert_ok(self.path("s.gltf"), self.path("e.gltf"), "-n", n, "-o", self.path("f", "f%d.obj"),
                                "--precision", 17)
        self.assertIn("moved through their node hierarchy", err)
        frames = [mf.read_obj(self.path("f", "f%d.obj" % k))[0] for k in range(n)]
        # The hand's centroid, seen from the arm, moves on a straight line:
        # it turns with the arm instead of cutting across in the world.
        arm0 = frames[0][:n_arm]
        seen = []
        for w in frames:
            r, _ = kabsch(arm0, w[:n_arm])
            seen.append(r.inv().apply(w[n_arm:].mean(axis=0) - w[:n_arm].mean(axis=0)))
        for k in range(n):
            close(seen[k], seen[0] + (seen[-1] - seen[0]) * k / (n - 1), 1e-9, "frame %d" % k)
        # The animated glTF animates each node in its parent's frame.
        self.assert_ok(self.path("s.gltf"), self.path("e.gltf"), "-n", n, "-o", self.path("anim.glb"))
        self.validate(self.path("anim.glb"))
        doc, _ = mf.read_glb(self.path("anim.glb"))
        self.assertEqual(sorted({c["target"]["node"] for c in doc["animations"][0]["channels"]}), [0, 1])

    def test_a_moving_empty_group_carries_its_parts(self):
        n_arm = self.arm_and_hand(0.0, arm_turn=0.0, group=True)
        self.assert_ok(self.path("s.gltf"), self.path("e.gltf"), "-n", 5, "-o", self.path("anim.gltf"))
        self.validate(self.path("anim.gltf"))
        doc = json.load(open(self.path("anim.gltf")))
        self.assertEqual({c["target"]["node"] for c in doc["animations"][0]["channels"]}, {2})  # only the group
        self.assert_ok(self.path("s.gltf"), self.path("e.gltf"), "-n", 5, "-o", self.path("f", "f%d.obj"))
        start = mf.read_obj(self.path("f", "f0.obj"))[0]
        for k in range(5):
            w = mf.read_obj(self.path("f", "f%d.obj" % k))[0]
            _, rms = kabsch(start, w)  # arm and hand move as one rigid body
            self.assertLess(rms, 1e-5)

    def test_a_node_whose_scale_changes_is_refused(self):
        self.arm_and_hand(0.5, hand_scale=1.5)
        self.assert_fails(1, self.path("s.gltf"), self.path("e.gltf"), "-n", 5, "-o", self.path("f", "f%d.obj"),
                          says=["node 'hand' changes its scale", "not a rigid motion"])

    def test_exploded_view_of_an_outside_model(self):
        # Khronos' 2CylinderEngine from Debian's assimp-testmodels: 82 nodes,
        # 34 materials; every part pushed out and turned.
        engine = "/usr/share/assimp/models/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb"
        if not os.path.exists(engine):
            self.skipTest("assimp-testmodels is not installed")
        make = os.path.join(os.path.dirname(__file__), "..", "..", "examples", "demos", "make_exploded_engine.py")
        subprocess.run([sys.executable, make, engine, self.path("end.glb")], check=True)
        n = 12
        out, _ = self.assert_ok(engine, self.path("end.glb"), "-n", n, "-o", self.path("exploded.glb"), "--json")
        self.assertEqual(len(json.loads(out)["parts"]), 67)
        self.validate(self.path("exploded.glb"))
        doc, buffers = mf.load_gltf(self.path("exploded.glb"))
        start, start_buffers = mf.load_gltf(engine)
        self.assertEqual(len(doc["materials"]), 34)
        self.assertEqual(doc["materials"], start["materials"])
        self.assertEqual(doc["meshes"], start["meshes"])
        self.assertEqual(buffers[0][:len(start_buffers[0])], start_buffers[0])  # START's bytes, then the animation's
        a = doc["animations"][0]
        samples = {(c["target"]["node"], c["target"]["path"]): mf.accessor_of(doc, buffers, a["samplers"][c["sampler"]]["output"])
                   for c in a["channels"]}
        local = {}
        for i, node in enumerate(doc["nodes"]):
            if (i, "rotation") in samples:
                m = np.eye(4)
                m[:3, :3] = Rotation.from_quat(samples[(i, "rotation")][-1]).as_matrix() * np.array(node.get("scale", [1, 1, 1]))
                m[:3, 3] = samples[(i, "translation")][-1]
                local[i] = m
        got = mf.node_world_matrices(doc, local)
        want = mf.node_world_matrices(mf.read_glb(self.path("end.glb"))[0])
        size = max(np.abs(w[:3, 3]).max() for w in want.values())
        for i in want:
            close(got[i], want[i], 1e-5 * size + 1e-6, "node %d" % i)

    def test_obj_objects_that_move_together_stay_together(self):
        rng = np.random.default_rng(3)
        v, f = mf.box()
        offsets = [np.array([0, 0, 0]), np.array([1.5, 0, 0]), np.array([6, 0, 0])]
        together = rigid_motion([0, 0, 2.5], [1, 4, 0])
        alone = rigid_motion([2.0, 0, 0], [-3, 0, 1])
        def write(path, moved):
            with open(path, "w") as out:
                out.write("mtllib boxes.mtl\n")
                for i, o in enumerate(offsets):
                    p = v + o
                    if moved:
                        p = apply(together if i < 2 else alone, p)
                    out.write("o part%d\nusemtl m%d\n" % (i, i))
                    for x in p:
                        out.write("v %.17g %.17g %.17g\n" % tuple(x))
                    for tri in f:
                        out.write("f %s\n" % " ".join(str(24 * i + t + 1) for t in tri))
        write(self.path("s.obj"), False)
        write(self.path("e.obj"), True)
        n = 11
        out, _ = self.assert_ok(self.path("s.obj"), self.path("e.obj"), "-n", n, "-o", self.path("f", "f%02d.obj"), "--json")
        report = json.loads(out)
        self.assertEqual(report["bodies"], 2)
        self.assertEqual([p["body"] for p in report["parts"]], [0, 0, 1])
        for k in range(n):
            w = mf.read_obj(self.path("f", "f%02d.obj" % k))[0]
            a, b = w[:24], w[24:48]
            # The two halves of the pair turn about one pivot: the gap between them is kept.
            close(np.linalg.norm(a.mean(axis=0) - b.mean(axis=0)), 1.5, 1e-5, "frame %d" % k)
        # --parts whole: the same frames as the same mesh without its o, mtllib and usemtl lines.
        plain = [l for l in open(self.path("s.obj")) if not l.startswith(("o ", "mtllib", "usemtl"))]
        open(self.path("s_plain.obj"), "w").writelines(plain)
        moved_whole = [l for l in open(self.path("s.obj"))]
        with open(self.path("e_whole.obj"), "w") as out_f:  # one rigid motion for everything
            for l in moved_whole:
                if l.startswith("v "):
                    x = np.array([float(t) for t in l.split()[1:4]])
                    out_f.write("v %.17g %.17g %.17g\n" % tuple(apply(together, x)))
                else:
                    out_f.write(l)
        self.assert_ok(self.path("s.obj"), self.path("e_whole.obj"), "-n", 4, "-o", self.path("w", "f%d.obj"), "--parts", "whole")
        self.assert_ok(self.path("s_plain.obj"), self.path("e_whole.obj"), "-n", 4, "-o", self.path("p", "f%d.obj"))
        for k in range(4):
            self.assertEqual(open(self.path("w", "f%d.obj" % k), "rb").read(), open(self.path("p", "f%d.obj" % k), "rb").read())
        # Without parts the scene is not one rigid body.
        self.assert_fails(1, self.path("s.obj"), self.path("e.obj"), "-n", 4, "-o", self.path("x", "f%d.obj"),
                          "--parts", "whole", says=["not a rigid motion"])

    def test_obj_frames_keep_the_start_file_and_its_materials(self):
        v, f = mf.box()
        os.makedirs(self.path("in"))
        open(self.path("in", "boxes.mtl"), "w").write("newmtl red\nKd 1 0 0\nmap_Kd red.png\nnewmtl blue\nKd 0 0 1\n")
        moves = [rigid_motion([0, 0, 1.0], [1, 2, 3]), rigid_motion([1.0, 0, 0], [0, -2, 0])]
        def write(path, moved):
            with open(path, "w") as out:
                out.write("# two boxes\nmtllib boxes.mtl\n")
                for i in range(2):
                    p = v + [3 * i, 0, 0]
                    p = apply(moves[i], p) if moved else p
                    out.write("o box%d\n" % i)
                    for x in p:
                        out.write("v %.17g %.17g %.17g\n" % tuple(x))
                    out.write("vn 0 0 1\nvt 0.5 0.5\nusemtl %s\ns off\n" % ("red", "blue")[i])
                    for tri in f:
                        out.write("f %s\n" % " ".join("%d/%d/%d" % (24 * i + t + 1, i + 1, i + 1) for t in tri))
        write(self.path("in", "s.obj"), False)
        write(self.path("in", "e.obj"), True)
        self.assert_ok(self.path("in", "s.obj"), self.path("in", "e.obj"), "-n", 5, "-o", self.path("out", "f%d.obj"))
        start = open(self.path("in", "s.obj")).read().splitlines()
        for k in range(5):
            lines = open(self.path("out", "f%d.obj" % k)).read().splitlines()
            self.assertEqual(len(lines), len(start))
            for a, b in zip(start, lines):
                if a.startswith("mtllib"):
                    self.assertEqual(b, "mtllib ../in/boxes.mtl")  # resolves from the frames' folder
                    self.assertTrue(os.path.exists(os.path.join(self.path("out"), b.split()[1])))
                elif not a.startswith(("v ", "vn ")):
                    self.assertEqual(a, b)
            # Each box's normal turned with it.
            normals = [list(map(float, l.split()[1:])) for l in lines if l.startswith("vn ")]
            t = k / 4
            for i in range(2):
                want = Rotation.from_rotvec(Rotation.from_matrix(moves[i][:3, :3]).as_rotvec() * t).apply([0, 0, 1])
                close(normals[i], want, 2e-6, "frame %d normal %d" % (k, i))
        close(mf.read_obj(self.path("out", "f4.obj"))[0], mf.read_obj(self.path("in", "e.obj"))[0], 2e-6)
        # --parts whole writes plain frames, as one body (here: not rigid).
        self.assert_fails(1, self.path("in", "s.obj"), self.path("in", "e.obj"), "-n", 5, "-o", self.path("w", "f%d.obj"),
                          "--parts", "whole", says=["not a rigid motion"])

    def test_obj_line_and_point_elements_stay_in_obj_frames(self):
        """'l' and 'p' elements (a wireframe, a marker) with no o, g or mtllib:
        OBJ frames copy them; other outputs say that they cannot hold them."""
        v, f = mf.box()
        move = rigid_motion([0, 0, 1.0], [1, 2, 3])
        def write(path, p):
            with open(path, "w") as out:
                for x in p:
                    out.write("v %.17g %.17g %.17g\n" % tuple(x))
                for tri in f:
                    out.write("f %s\n" % " ".join(str(t + 1) for t in tri))
                out.write("l 1 2 3 4\nl 5 6\np 7\n")
        write(self.path("s.obj"), v)
        write(self.path("e.obj"), apply(move, v))
        out, err = self.assert_ok(self.path("s.obj"), self.path("e.obj"), "-n", 3, "-o", self.path("o", "f%d.obj"))
        self.assertNotIn("warning", err)
        for k in range(3):
            lines = open(self.path("o", "f%d.obj" % k)).read().splitlines()
            self.assertEqual([l for l in lines if l[:2] in ("l ", "p ")], ["l 1 2 3 4", "l 5 6", "p 7"])
        close(mf.read_obj(self.path("o", "f2.obj"))[0], apply(move, v), 2e-6)
        for target, where in (("f%d.stl", "STL frames (faces only)"), ("anim.glb", "the animated GLB (faces only)"),
                              ("w%d.obj", "OBJ frames of --parts whole (plain frames)")):
            extra = ("--parts", "whole") if target.startswith("w") else ()
            _, err = self.assert_ok(self.path("s.obj"), self.path("e.obj"), "-n", 3, "-o", self.path("x", target), *extra)
            self.assertIn("warning: %s: its 2 'l' (line) elements and 1 'p' (point) element are not in %s" %
                          (self.path("s.obj"), where), err)
        self.assertFalse(any(l.startswith(("l ", "p ")) for l in open(self.path("x", "w0.obj"))))
        # The warning is in the report too.
        out, _ = self.assert_ok(self.path("s.obj"), self.path("e.obj"), "-n", 3, "-o", self.path("y", "f%d.stl"), "--json")
        self.assertTrue(any("'p' (point) element" in w for w in json.loads(out)["warnings"]))

    def test_gltf_lines_and_points_reach_obj_frames(self):
        """glTF line strips and point clouds (a wireframe, a scan) beside a
        box: OBJ frames write them as 'l' and 'p' on the moved vertices;
        STL frames say they cannot; the animated GLB (START's document)
        keeps their primitives as they are."""
        rng = np.random.default_rng(5)
        wire = np.cumsum(rng.normal(size=(6, 3)), axis=0)
        scan = rng.normal(size=(6, 3)) + [5, 0, 0]
        box_v, box_f = mf.box()
        motions = [rigid_motion([0, 0, 0.7], [1, 0, 0]), rigid_motion([0.4, 0, 0], [0, 2, 0]), rigid_motion([0, 0.3, 0], [0, 0, 1])]
        def write(path, moved):
            meshes = [(apply(m, v) if moved else v, f, None, None)
                      for m, (v, f) in zip(motions, ((wire, [[0, 1, 2], [3, 4, 5]]), (scan, [[0, 1, 2], [3, 4, 5]]), (box_v, box_f)))]
            mf.write_gltf_scene(path, [{"name": n, "mesh": i} for i, n in enumerate(("wire", "scan", "box"))], [0, 1, 2], meshes)
            doc = json.load(open(path))
            doc["meshes"][0]["primitives"][0]["mode"] = 3  # a line strip through the six
            doc["meshes"][1]["primitives"][0]["mode"] = 0  # six points
            with open(path, "w") as f:
                json.dump(doc, f)
        write(self.path("s.gltf"), False)
        write(self.path("e.gltf"), True)
        _, err = self.assert_ok(self.path("s.gltf"), self.path("e.gltf"), "-n", 3, "-o", self.path("o", "f%d.obj"))
        self.assertNotIn("warning", err)
        lines = open(self.path("o", "f2.obj")).read().splitlines()
        self.assertEqual([l for l in lines if l.startswith(("l ", "p "))], ["l 1 2 3 4 5 6", "p 7 8 9 10 11 12"])
        v = mf.read_obj(self.path("o", "f2.obj"))[0]
        close(v[:6], apply(motions[0], wire), 2e-6)
        close(v[6:12], apply(motions[1], scan), 2e-6)
        _, err = self.assert_ok(self.path("s.gltf"), self.path("e.gltf"), "-n", 3, "-o", self.path("x", "f%d.stl"))
        self.assertIn("warning: %s: its 1 polyline and 6 points (glTF line and point primitives) are not in STL frames "
                      "(faces only); OBJ frames keep them" % self.path("s.gltf"), err)
        _, err = self.assert_ok(self.path("s.gltf"), self.path("e.gltf"), "-n", 3, "-o", self.path("anim.glb"))
        self.assertNotIn("warning", err)
        self.validate(self.path("anim.glb"))
        doc = mf.read_glb(self.path("anim.glb"))[0]
        self.assertEqual([m["primitives"][0]["mode"] for m in doc["meshes"]], [3, 0, 4])

    def test_utf16_obj_start_gives_utf8_obj_frames(self):
        """A UTF-16 OBJ START (as assimp's box_UTF16BE.obj; Windows tools
        write them) with two named objects: read, and its OBJ frames copy
        its lines as UTF-8, non-ASCII names included."""
        v, f = mf.box()
        move = rigid_motion([0, 0.5, 1.0], [1, 2, 3])
        def write(path, p, encoding):
            text = ""
            for o, name in enumerate(("W\u00fcrfel", "\u7bb1")):
                text += "o %s\n" % name
                text += "".join("v %.17g %.17g %.17g\n" % tuple(x + [3 * o, 0, 0]) for x in p)
                text += "".join("f %s\n" % " ".join(str(24 * o + t + 1) for t in tri) for tri in f)
            with open(path, "wb") as out:
                out.write(text.encode(encoding))  # "utf-16" writes a byte-order mark
        write(self.path("s.obj"), v, "utf-16")
        write(self.path("e.obj"), apply(move, v), "utf-16")
        out, _ = self.assert_ok(self.path("s.obj"), self.path("e.obj"), "-n", 3, "-o", self.path("o", "f%d.obj"), "--json")
        self.assertEqual([p["name"] for p in json.loads(out)["parts"]], ["W\u00fcrfel", "\u7bb1"])
        text = open(self.path("o", "f2.obj"), encoding="utf-8").read()
        self.assertIn("o W\u00fcrfel\n", text)
        self.assertIn("o \u7bb1\n", text)
        got = mf.read_obj(self.path("o", "f2.obj"))[0]
        close(got, np.vstack([apply(move, v), apply(move, v) + [3, 0, 0]]), 2e-6)  # END as written

    def test_components_split_single_mesh_formats(self):
        v, f = mf.box()
        a = rigid_motion([0, 1.0, 0], [0, 0, 3])
        b = rigid_motion([0, 0, -1.5], [2, 0, 0])
        both = np.vstack([v, v + [4, 0, 0]])
        faces = f + [[i + 24 for i in t] for t in f]
        mf.write_ply_ascii(self.path("s.ply"), both, faces)
        mf.write_ply_ascii(self.path("e.ply"), np.vstack([apply(a, v), apply(b, v + [4, 0, 0])]), faces)
        out, _ = self.assert_ok(self.path("s.ply"), self.path("e.ply"), "-n", 5, "-o", self.path("f", "f%d.obj"),
                                "--parts", "components", "--json")
        report = json.loads(out)
        self.assertEqual([p["vertices"] for p in report["parts"]], [24, 24])
        self.assertEqual(report["bodies"], 2)
        self.assert_fails(1, self.path("s.ply"), self.path("e.ply"), "-n", 5, "-o", self.path("g", "f%d.obj"),
                          says=["not a rigid motion"])

    def test_scene_through_three_keys(self):
        boxes = self.boxes(4)
        self.write_boxes_gltf(self.path("a.glb"), boxes, False, binary=True)
        self.write_boxes_gltf(self.path("c.glb"), boxes, True, binary=True)
        mid = [(v, f, st, rigid_motion([0, 0, 0.5], [0, 5, 0])) for v, f, st, _ in boxes]
        self.write_boxes_gltf(self.path("b.glb"), mid, True, binary=True)
        out, _ = self.assert_ok(self.path("a.glb"), self.path("b.glb"), self.path("c.glb"), "-n", 21,
                                "-o", self.path("f", "f%02d.obj"), "--interp", "smooth", "--key-frames", "0,8,20",
                                "--precision", 17, "--json")
        self.assertEqual(len(json.loads(out)["parts"][0]["keys"]), 3)
        for k, key in ((8, mid), (20, boxes)):
            w = mf.read_obj(self.path("f", "f%02d.obj" % k))[0]
            for i, (v, _, st, mv) in enumerate(key):
                close(w[24 * i:24 * i + 24], apply(mv @ st, v), 1e-6, "frame %d box %d" % (k, i))
        self.assert_ok(self.path("a.glb"), self.path("b.glb"), self.path("c.glb"), "-n", 21, "-o", self.path("anim.glb"),
                       "--interp", "smooth", "--key-frames", "0,8,20")
        self.validate(self.path("anim.glb"))

    def test_part_errors_name_the_parts(self):
        boxes = self.boxes(3)
        self.write_boxes_gltf(self.path("s.gltf"), boxes, False)
        self.write_boxes_gltf(self.path("e.gltf"), boxes[:2], True)
        self.assert_fails(1, self.path("s.gltf"), self.path("e.gltf"), "-n", 3, "-o", self.path("f", "f%d.obj"),
                          "--match-parts", "name", says=["missing here: box2"])
        self.assert_fails(1, self.path("s.gltf"), self.path("e.gltf"), "-n", 3, "-o", self.path("f", "f%d.obj"),
                          "--match-parts", "order", says=["has 2 parts", "has 3"])
        big = [(v * 1.0, f, st, mv) for v, f, st, mv in boxes]
        vb, fb = mf.box((2, 2, 2))
        big[1] = (np.vstack([vb, vb[:1]]), fb, big[1][2], big[1][3])
        self.write_boxes_gltf(self.path("e2.gltf"), big, True)
        self.assert_fails(1, self.path("s.gltf"), self.path("e2.gltf"), "-n", 3, "-o", self.path("f", "f%d.obj"),
                          says=["part 'box1' has 25 vertices, 'box1' of"])
        self.assert_fails(2, self.path("s.gltf"), self.path("e.gltf"), "-n", 3, "-o", self.path("f", "f%d.obj"),
                          "--parts", "bits")


class matching(cli_case):
    """--match geometry and --symmetry: the correspondence from the shapes."""

    def test_permuted_vertices_are_matched_exactly(self):
        # The test torus has one symmetry (a half turn about x): the matcher
        # finds it (below). Bumped at random, it has none.
        bumpy = self.v + np.random.default_rng(9).normal(0, 0.02, self.v.shape)
        mf.write_obj(self.start, bumpy, self.faces, uv=self.uv)
        mf.write_obj(self.end, ROT.apply(bumpy) + TRANS, self.faces, uv=self.uv)
        perm = np.random.default_rng(4).permutation(len(self.v))
        inverse = np.argsort(perm)
        moved = ROT.apply(bumpy) + TRANS
        faces = [[int(inverse[i]) for i in f] for f in self.faces]  # the faces renumbered with the vertices
        mf.write_obj(self.path("perm.obj"), moved[perm], faces)
        self.assert_ok(self.start, self.end, "-n", 5, "-o", self.path("ref", "f%d.obj"), "--precision", 17)
        for how in ("geometry", "auto", None):  # None: the default, auto
            args = ["--match", how] if how else []
            name = how or "default"
            _, err = self.assert_ok(self.start, self.path("perm.obj"), "-n", 5, "-o", self.path(name, "f%d.obj"),
                                    "--precision", 17, *args)
            if how != "geometry":
                self.assertIn("vertices matched by geometry", err)
            for k in range(5):  # START's order and faces, the same frames as the unpermuted run
                self.assertEqual(open(self.path(name, "f%d.obj" % k)).read(), open(self.path("ref", "f%d.obj" % k)).read())
        # By index the renumbered faces do not match.
        self.assert_fails(1, self.start, self.path("perm.obj"), "-n", 5, "-o", self.path("x", "f%d.obj"),
                          "--match", "index", says=["faces differ"])
        # Files in the same order: auto is index, byte for byte.
        self.assert_ok(self.start, self.end, "-n", 5, "-o", self.path("idx", "f%d.obj"), "--precision", 17, "--match", "index")
        for k in range(5):
            self.assertEqual(open(self.path("idx", "f%d.obj" % k)).read(), open(self.path("ref", "f%d.obj" % k)).read())

    def write_stl(self, path, v, tris):
        with open(path, "wb") as f:
            f.write(b"\0" * 80 + struct.pack("<I", len(tris)))
            for t in tris:
                f.write(struct.pack("<3f", 0, 0, 0) + b"".join(struct.pack("<3f", *v[i]) for i in t) + b"\0\0")

    def test_welded_vertices_soup_against_stl(self):
        # The same model as a triangle soup OBJ (three vertices per triangle,
        # as exporters split vertices at UV seams and flat normals) and as
        # STL (whose reader keeps one vertex per position), its triangles in
        # another order: welded, matched, and the frames keep START's
        # topology, landing on END's vertices.
        bumpy = self.v + np.random.default_rng(9).normal(0, 0.02, self.v.shape)
        tris = [[f[0], f[i], f[i + 1]] for f in self.faces for i in range(1, len(f) - 1)]
        bumpy = bumpy.astype(np.float32).astype(float)
        soup = bumpy[np.array(tris).ravel()]
        mf.write_obj(self.start, soup, [[3 * k, 3 * k + 1, 3 * k + 2] for k in range(len(tris))])
        moved = (ROT.apply(bumpy) + TRANS).astype(np.float32).astype(float)
        order = np.random.default_rng(2).permutation(len(tris))
        self.write_stl(self.path("end.stl"), moved, [tris[k] for k in order])
        for how in ("geometry", "auto"):
            _, err = self.assert_ok(self.start, self.path("end.stl"), "-n", 3, "-o", self.path(how, "f%d.obj"),
                                    "--match", how, "--precision", 9)
            self.assertIn("(%s: %d -> %d)" % (self.start, len(soup), len(bumpy)), err)
            last = mf.read_obj(self.path(how, "f2.obj"))[0]
            self.assertEqual(len(last), len(soup))  # START's topology
            expected = moved[np.array(tris).ravel()]
            self.assertLess(np.abs(last - expected).max(), 1e-6)  # END's vertices, in START's order
        # Vertex sets that differ even after welding, with no faces to
        # compare: refused, saying so.
        mf.write_obj(self.path("fewer.obj"), moved[:-5], [])
        self.assert_fails(1, self.start, self.path("fewer.obj"), "-n", 3, "-o", self.path("x", "f%d.obj"),
                          "--match", "geometry", says=["distinct", "without faces on both sides"])

    def test_quads_against_a_remeshed_surface(self):
        # START as quads; END the same surface re-meshed (four triangles per
        # quad about a new centre vertex), moved, its vertices shuffled: no
        # vertex set to match, so the motion comes from the surfaces; the
        # frames keep START's quads and land START on END's surface.
        bumpy = self.v + np.random.default_rng(9).normal(0, 0.01, self.v.shape)
        mf.write_obj(self.start, bumpy, self.faces)
        verts, tris = list(bumpy), []
        for f in self.faces:
            c = len(verts)
            verts.append(np.mean(bumpy[f], axis=0))
            tris += [[f[k], f[(k + 1) % len(f)], c] for k in range(len(f))]
        verts = ROT.apply(np.array(verts)) + TRANS
        perm = np.random.default_rng(6).permutation(len(verts))
        inverse = np.argsort(perm)
        mf.write_obj(self.path("remeshed.obj"), verts[perm], [[int(inverse[i]) for i in t] for t in tris])
        self.assert_fails(1, self.start, self.path("remeshed.obj"), "-n", 3, "-o", self.path("x", "f%d.obj"),
                          "--match", "index")
        _, err = self.assert_ok(self.start, self.path("remeshed.obj"), "-n", 3, "-o", self.path("r", "f%d.obj"),
                                "--precision", 17)
        self.assertIn("registered by surface", err)
        last, _, _, faces = mf.read_obj(self.path("r", "f2.obj"))
        self.assertEqual(faces, [list(f) for f in self.faces])  # START's quads
        self.assertEqual(len(last), len(bumpy))
        self.assertLess(np.abs(last - (ROT.apply(bumpy) + TRANS)).max(), 1e-7)

    def test_scene_with_nodes_and_vertices_in_another_order(self):
        # A glTF scene of three asymmetric parts, written again with its
        # nodes in another order and each mesh's vertices shuffled (faces
        # renumbered): parts paired by name, each matched by geometry; every
        # node's last frame is its END pose.
        rng = np.random.default_rng(21)
        blobs, meshes_a, meshes_b, motions = [], [], [], []
        for k in range(3):
            v = rng.normal(0, 1, (40 + 10 * k, 3)) * [1, 0.6, 0.3] + [4 * k, 0, 0]
            tris = [[i, i + 1, i + 2] for i in range(0, len(v) - 2, 3)]
            x = Rotation.from_rotvec(rng.normal(0, 1, 3))
            t = rng.normal(0, 2, 3)
            moved = x.apply(v) + t
            perm = rng.permutation(len(v))
            inverse = np.argsort(perm)
            meshes_a.append((v, tris, None, None))
            meshes_b.append((moved[perm], [[int(inverse[i]) for i in f] for f in tris], None, None))
            motions.append((x, t))
        names = ["arm", "base", "lid"]
        mf.write_gltf_scene(self.path("a.glb"), [{"name": n, "mesh": k} for k, n in enumerate(names)], [0, 1, 2], meshes_a,
                            binary=True)
        order = [2, 0, 1]
        mf.write_gltf_scene(self.path("b.glb"), [{"name": names[k], "mesh": i} for i, k in enumerate(order)], [0, 1, 2],
                            [meshes_b[k] for k in order], binary=True)
        self.assert_fails(1, self.path("a.glb"), self.path("b.glb"), "-n", 3, "-o", self.path("i", "f%d.obj"),
                          "--match", "index")
        for how in (None, "geometry"):
            args = ["--match", how] if how else []
            _, err = self.assert_ok(self.path("a.glb"), self.path("b.glb"), "-n", 3, "-o", self.path(how or "auto", "f%d.obj"),
                                    "--precision", 9, *args)
            if not how:
                self.assertIn("matched by geometry", err)
            last = mf.read_obj(self.path(how or "auto", "f2.obj"))[0]
            expected = np.concatenate([motions[k][0].apply(meshes_a[k][0].astype(np.float32)) + motions[k][1] for k in range(3)])
            self.assertLess(np.abs(last - expected).max(), 1e-4)
        self.assert_fails(2, self.path("a.glb"), self.path("b.glb"), "-n", 3, "-o", self.path("n", "f%d.obj"),
                          "--match", "geometry", "--match-parts", "nearest", says=["by name or order"])

    def test_six_decimal_text_matches(self):
        # Blender and most exporters write OBJ with 6 decimals: the match
        # follows the rigidity tolerance, not float's precision.
        bumpy = self.v + np.random.default_rng(9).normal(0, 0.02, self.v.shape)
        perm = np.random.default_rng(4).permutation(len(self.v))
        mf.write_obj(self.start, bumpy, self.faces, digits=6)
        moved = ROT.apply(bumpy) + TRANS
        inverse = np.argsort(perm)
        mf.write_obj(self.path("perm6.obj"), moved[perm], [[int(inverse[i]) for i in f] for f in self.faces], digits=6)
        out, _ = self.assert_ok(self.start, self.path("perm6.obj"), "-n", 2, "-o", self.path("six", "f%d.obj"), "--json")
        rep = json.loads(out)
        self.assertLess(rep["rms"], 1e-5)

    def test_symmetric_shapes_are_counted_not_guessed(self):
        cube_s, cube_e = os.path.join(DATA, "cube_start.obj"), os.path.join(DATA, "cube_end.obj")
        self.assert_fails(1, cube_s, cube_e, "-n", 4, "-o", self.path("c", "f_%02d.stl"), "--match", "geometry",
                          says=["is symmetric: 24 rigid motions", "--symmetry smallest"])
        _, err = self.assert_ok(cube_s, cube_e, "-n", 4, "-o", self.path("c", "f_%02d.stl"), "--match", "geometry",
                                "--symmetry", "smallest")
        self.assertIn("24 symmetries", err)
        end = mf.read_obj(cube_e)[0]
        last = mf.read_stl_binary(self.path("c", "f_03.stl"))
        # Every corner of the last frame is a corner of END (float32 STL).
        for p in last.reshape(-1, 3):
            self.assertLess(np.min(np.linalg.norm(end - p, axis=1)), 1e-5)
        v, f = mf.box((1, 2, 3))
        mf.write_obj(self.path("b0.obj"), v, f)
        mf.write_obj(self.path("b1.obj"), ROT.apply(v) + TRANS, f)
        self.assert_fails(1, self.path("b0.obj"), self.path("b1.obj"), "-n", 3, "-o", self.path("b", "f%d.obj"),
                          "--match", "geometry", says=["4 rigid motions"])
        # The test torus: (x, y, z) -> (x, -y, -z) maps its vertex grid onto itself.
        self.assert_fails(1, self.start, self.end, "-n", 3, "-o", self.path("t", "f%d.obj"), "--match", "geometry",
                          says=["2 rigid motions"])

    def test_symmetry_groups_of_known_order(self):
        # The proper symmetry groups: regular tetrahedron 12 (A4), n-sided
        # prism 2n (D_n), n-sided pyramid n (C_n); each vertex set moved by a
        # rotation and translation, its order shuffled.
        rng = np.random.default_rng(11)

        def ngon(n, z, r=1.0):
            a = 2 * np.pi * np.arange(n) / n
            return np.stack([r * np.cos(a), r * np.sin(a), np.full(n, z)], 1)
        shapes = {"tetrahedron": (np.array([[1, 1, 1], [1, -1, -1], [-1, 1, -1], [-1, -1, 1]], float), 12)}
        for n in (5, 6, 7):
            shapes["prism%d" % n] = (np.concatenate([ngon(n, -0.7), ngon(n, 0.7)]), 2 * n)
            shapes["pyramid%d" % n] = (np.concatenate([ngon(n, 0.0), [[0, 0, 1.3]]]), n)
        for name, (v, order) in shapes.items():
            faces = [[0, 1, 2]]
            moved = ROT.apply(v) + TRANS
            perm = rng.permutation(len(v))
            inverse = np.argsort(perm)
            mf.write_obj(self.path(name + "0.obj"), v, faces)
            mf.write_obj(self.path(name + "1.obj"), moved[perm], [[int(inverse[i]) for i in f] for f in faces])
            self.assert_fails(1, self.path(name + "0.obj"), self.path(name + "1.obj"), "-n", 3, "-o",
                              self.path(name, "f%d.obj"), "--match", "geometry",
                              says=["is symmetric: %d rigid motions" % order])

    def test_mirrored_scaled_and_unrelated_shapes_say_so(self):
        mirrored = self.v * [-1, 1, 1]
        mf.write_obj(self.path("mirror.obj"), ROT.apply(mirrored) + TRANS, self.faces)
        self.assert_fails(1, self.start, self.path("mirror.obj"), "-n", 3, "-o", self.path("o", "f%d.obj"),
                          "--match", "geometry", says=["mirror image"])
        mf.write_obj(self.path("big.obj"), ROT.apply(self.v * 1.5) + TRANS, self.faces)
        self.assert_fails(1, self.start, self.path("big.obj"), "-n", 3, "-o", self.path("o", "f%d.obj"),
                          "--match", "geometry", says=["scaled by 1.5"])
        other = self.v + np.random.default_rng(2).normal(0, 0.05, self.v.shape)
        mf.write_obj(self.path("other.obj"), other, self.faces)
        err = self.assert_fails(1, self.start, self.path("other.obj"), "-n", 3, "-o", self.path("o", "f%d.obj"),
                                "--match", "geometry", says=["no rigid motion maps", "at rms", "over the tolerance"])
        # The best rms found: the noise moved each vertex by 0.05 per axis
        # (0.087 in all); the best frame cannot do better than about that.
        import re
        rms = float(re.search(r"at rms ([0-9.e+-]+)", err).group(1))
        self.assertTrue(0.02 < rms < 0.2, err)
        self.assert_fails(2, self.start, self.end, "-n", 3, "-o", self.path("o", "f%d.obj"), "--match", "shape")
        self.assert_fails(2, self.start, self.end, "-n", 3, "-o", self.path("o", "f%d.obj"), "--symmetry", "any")


if __name__ == "__main__":
    unittest.main(verbosity=2)

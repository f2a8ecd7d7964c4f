"""tween_cli -o anim.html in a real browser: Debian's headless Chromium, driven
by probe.js (npm's playwright-core), opens the page from file:// and poses it
through its test hook; the world positions of every vertex it draws are
compared with tween_cli's own OBJ frames of the same job.

Environment: TWEEN_CLI, PROBE (probe.js), EXAMPLE_DATA (examples/data),
ENGINE (2CylinderEngine.glb of Debian's assimp-testmodels), EXPLODE
(examples/demos/make_exploded_engine.py), VIEWER_BUILD (viewer/build.sh),
SCREENSHOTS (optional: a folder where the tests keep the page's screenshots,
viewer-ring.png and viewer-engine.png, as docs/ shows them)."""
import base64
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import unittest

import numpy as np
from scipy.spatial import cKDTree
from scipy.spatial.transform import Rotation

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "cli"))
import meshfiles as mf  # noqa: E402

CLI = os.environ["TWEEN_CLI"]
PROBE = os.environ["PROBE"]
DATA = os.environ["EXAMPLE_DATA"]
POSE_TOL = 1e-5  # of the bounding-box diagonal, as the issue asks


def tween(*args):
    p = subprocess.run([CLI] + [str(a) for a in args], capture_output=True, text=True, timeout=600)
    return p.returncode, p.stdout, p.stderr


def embedded_glb(page_path):
    text = open(page_path, encoding="utf-8").read()
    m = re.search(r'<script type="application/octet-stream" id="posetween-glb">([A-Za-z0-9+/=]*)</script>', text)
    return base64.b64decode(m.group(1)), text


class case(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix="tween_viewer_test_")

    def tearDown(self):
        shutil.rmtree(self.dir, ignore_errors=True)

    def path(self, *p):
        return os.path.join(self.dir, *p)

    def ok(self, *args):
        rc, out, err = tween(*args)
        self.assertEqual(rc, 0, err)
        return out, err

    def probe(self, page, steps, hash=None, init=None):
        """probe.js on `page`; fails on any request, console or page error."""
        with open(self.path("steps.json"), "w") as f:
            json.dump(steps, f)
        env = dict(os.environ, PROBE_INIT=init) if init else None
        p = subprocess.run(["node", PROBE, page, self.path("steps.json")] + ([hash] if hash else []), capture_output=True,
                           text=True, timeout=600, env=env)
        self.assertEqual(p.returncode, 0, p.stderr)
        r = json.loads(p.stdout)
        self.assertEqual(r["requests"], [], "the page asked for something beyond itself")
        self.assertEqual(r["consoleErrors"], [])
        self.assertEqual(r["pageErrors"], [])
        self.assertEqual(r["hookErrors"], [])
        self.assertEqual(len(r["results"]), len(steps))
        return r

    def page_and_frames(self, inputs, n, *options):
        """The job as a page, as a GLB and as OBJ frames; checks that the page
        holds exactly the GLB's bytes. Returns the page's path and the frames."""
        page = self.path("anim.html")
        self.ok(*inputs, "-n", n, "-o", page, *options)
        self.ok(*inputs, "-n", n, "-o", self.path("anim.glb"), *options)
        glb, _ = embedded_glb(page)
        self.assertEqual(glb, open(self.path("anim.glb"), "rb").read(), "the page's GLB is -o anim.glb's, byte for byte")
        self.ok(*inputs, "-n", n, "-o", self.path("f", "f%04d.obj"), "--precision", 17, *options)
        return page

    def frame(self, k):
        return mf.read_obj(self.path("f", "f%04d.obj" % k))[0]

    def assert_poses(self, page, frames, extra_steps=()):
        """At each frame in `frames` (frame 0 first), every vertex the page
        draws is where tween_cli's OBJ frame puts it. Page vertices are tied
        to OBJ vertices at frame 0 by position (vertices that coincide there
        are interchangeable: glTF splits a vertex where its normals differ)."""
        steps = [{"do": "setFrame", "frame": k, "positions": True, "matrices": True} for k in frames]
        r = self.probe(page, steps + list(extra_steps))
        obj0 = self.frame(frames[0])
        diag = np.linalg.norm(obj0.max(axis=0) - obj0.min(axis=0))
        tree = cKDTree(obj0)
        seen = [np.concatenate([np.reshape(m["positions"], (-1, 3)) for m in s["positions"]]) for s in r["results"][:len(frames)]]
        candidates = tree.query_ball_point(seen[0], 1e-6 * diag)
        self.assertTrue(all(candidates), "a vertex the page draws at frame %d is not in the OBJ frame" % frames[0])
        covered = set(i for c in candidates for i in c)
        self.assertEqual(len(covered), len(obj0), "every OBJ vertex is drawn by the page")
        worst = 0.0
        for k, at in zip(frames, seen):
            self.assertAlmostEqual(r["results"][frames.index(k)]["frame"], k)
            obj = self.frame(k)
            err = np.array([min(np.linalg.norm(obj[c] - p, axis=1)) for c, p in zip(candidates, at)])
            worst = max(worst, err.max() / diag)
            self.assertLessEqual(err.max(), POSE_TOL * diag, "frame %d: the page's vertices are off by %.3g of the diagonal"
                                 % (k, err.max() / diag))
        return r, worst


class poses(case):
    """The page's poses against tween_cli's OBJ frames at t = 0, 0.5, 1 and at every key."""

    def test_cube(self):
        start, end = os.path.join(DATA, "cube_start.obj"), os.path.join(DATA, "cube_end.obj")
        page = self.page_and_frames([start, end], 49)
        r, _ = self.assert_poses(page, [0, 24, 48], [{"do": "info"}, {"do": "setT", "t": 0.5, "matrices": True}])
        info = r["results"][3]
        self.assertEqual(info["job"]["frames"], 49)
        self.assertEqual(info["job"]["keys"], [0, 48])
        self.assertEqual(info["keyMarks"], 2)
        self.assertEqual(r["results"][4]["frame"], 24)  # t 0.5 is frame 24 of 49
        # One node: its world matrix at t = 0.5 is the fitted motion halfway,
        # about the cube's centroid (the default pivot), from scipy.
        a, b = mf.read_obj(start)[0], mf.read_obj(end)[0]
        rot, _ = Rotation.align_vectors(b - b.mean(axis=0), a - a.mean(axis=0))
        half = Rotation.from_rotvec(rot.as_rotvec() / 2)
        m = np.array(r["results"][4]["matrices"][0])
        np.testing.assert_allclose(m[:3, :3], half.as_matrix(), atol=1e-5)
        # A browser without Uint8Array.fromBase64 (before Chrome 140, Firefox
        # 133, Safari 18.2) decodes the GLB with atob: the same page.
        old = self.probe(page, [{"do": "setFrame", "frame": 24, "positions": True}], init="delete Uint8Array.fromBase64")
        self.assertEqual(old["results"][0]["positions"], r["results"][1]["positions"])
        # Decoupled: the centroid halfway along the straight line.
        np.testing.assert_allclose(m[:3, 3], (a.mean(axis=0) + b.mean(axis=0)) / 2, atol=1e-5)
        np.testing.assert_allclose(m[3], [0, 0, 0, 1])

    def test_three_keys_smooth_eased(self):
        v, _, faces = torus_like()
        # Noise at the keys (below the tolerance): the GLB carries it as
        # morph targets, which the page must blend as tween_cli's frames do.
        noise = np.random.default_rng(7).normal(scale=2e-4, size=(2,) + v.shape)
        poses = [v, Rotation.from_rotvec([0.4, 1.1, -0.2]).apply(v + noise[0]) + [2, 0.5, -1],
                 Rotation.from_rotvec([-0.9, 0.3, 1.7]).apply(v + noise[1]) + [4, -1, 0.5]]
        names = []
        for i, p in enumerate(poses):
            names.append(self.path("k%d.obj" % i))
            mf.write_obj(names[-1], p, faces)
        page = self.page_and_frames(names, 31, "--interp", "smooth", "--ease", "in-out", "--key-frames", "0,11,30",
                                    "--fps", 30)
        doc, _ = mf.read_glb(self.path("anim.glb"))
        self.assertEqual(len(doc["meshes"][0]["primitives"][0]["targets"]), 2)
        r, _ = self.assert_poses(page, [0, 5, 11, 15, 30], [{"do": "info"}])
        self.assertEqual(r["results"][5]["job"]["keys"], [0, 11, 30])
        self.assertEqual(r["results"][5]["job"]["fps"], 30)

    def test_parts_with_a_hierarchy(self):
        v, f = mf.box((0.5, 3, 0.5))
        hv, hf = mf.box((1, 0.6, 0.3))
        q = lambda rv: Rotation.from_rotvec(rv).as_quat().tolist()  # noqa: E731

        def nodes(moved):
            return [{"name": "arm", "mesh": 0, "children": [1], "rotation": q([0, 0, 1.1 if moved else 0])},
                    {"name": "hand <b>&</b>", "mesh": 1, "translation": [0.5, 1.8, 0], "rotation": q([0.8 if moved else 0, 0, 0])},
                    {"name": "group", "children": [0], "translation": [4, 0, 0] if moved else [0, 0, 0],
                     "rotation": q([0, 0.7 if moved else 0, 0])}]
        for name, moved in (("s.gltf", False), ("e.gltf", True)):
            mf.write_gltf_scene(self.path(name), nodes(moved), [2], [(v, f, None, None), (hv, hf, None, None)])
        page = self.page_and_frames([self.path("s.gltf"), self.path("e.gltf")], 9, "--frame-range", "2:8")
        r, _ = self.assert_poses(page, [2, 4, 8], [{"do": "info"}, {"do": "hover", "node": 1}])
        info = r["results"][3]
        self.assertEqual(r["results"][4]["tip"], "hand <b>&</b>")  # the part's name under the pointer, as text
        self.assertEqual(info["names"], ["arm", "hand <b>&</b>", "group"])  # the document's names, not three.js's
        self.assertEqual([info["job"]["first"], info["job"]["last"], info["job"]["frames"]], [2, 8, 9])
        self.assertEqual(info["keyMarks"], 1, "only END's key is in the frames 2:8")
        # The page around a GLB alone (posetween.view of a .glb) takes the
        # frames and their rate from the animation's key times.
        _, text = embedded_glb(page)
        alone = self.path("alone.html")
        with open(alone, "w", encoding="utf-8") as f:
            f.write(re.sub(r'(id="posetween-meta">)[^<]*(</script>)', r'\1{"title": "alone"}\2', text))
        job = self.probe(alone, [{"do": "info"}])["results"][0]["job"]
        self.assertEqual(job, {"fps": 24, "first": 2, "last": 8, "frames": 9, "keys": [8], "title": "alone"})

    def test_draco_start_with_an_external_buffer(self):
        """Debian's Draco-compressed 2CylinderEngine.gltf, whose buffer is a
        file beside it: the page holds the buffer and three.js's decoder."""
        src = os.path.dirname(os.environ["ENGINE_DRACO"])
        for f in os.listdir(src):
            shutil.copy(os.path.join(src, f), self.path(f))
        start = self.path(os.path.basename(os.environ["ENGINE_DRACO"]))
        doc = json.load(open(start))
        for i, n in enumerate(doc["nodes"]):
            if "mesh" in n and "matrix" in n:
                n["matrix"][12:15] = [n["matrix"][12] + 40 * (i % 3), n["matrix"][13] + 25 * (i % 4), n["matrix"][14]]
        end = self.path("moved.gltf")
        json.dump(doc, open(end, "w"))
        page = self.path("anim.html")
        self.ok(start, end, "-n", 5, "-o", page)
        glb, text = embedded_glb(page)
        self.assertIn('id="posetween-draco-wasm"', text)
        self.assertEqual([b.get("uri") for b in json.loads(glb[20:20 + int.from_bytes(glb[12:16], "little")])["buffers"]], [None])
        self.ok(start, end, "-n", 5, "-o", self.path("f", "f%04d.obj"), "--precision", 17)
        r, _ = self.assert_poses(page, [0, 2, 4])
        self.assertTrue(any(u.startswith("blob:") for u in r["memoryRequests"]))  # the decoder's worker

    def test_textures_beside_a_gltf_go_into_the_page(self):
        v, f = mf.box((1, 2, 0.5))
        uv = np.tile([[0, 0], [1, 0], [1, 1], [0, 1]], (6, 1))
        png = png_of([[(200, 120, 40, 255), (90, 60, 20, 255)], [(90, 60, 20, 255), (200, 120, 40, 255)]])
        os.makedirs(self.path("in", "tex dir"))
        open(self.path("in", "tex dir", "wood.png"), "wb").write(png)
        mats = [{"name": "wood", "pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}]
        nodes = lambda x: [{"name": "a", "mesh": 0, "translation": [x, 0, 0]}, {"name": "b", "mesh": 1}]  # noqa: E731
        for name, x in (("s.gltf", 0), ("e.gltf", 3)):
            mf.write_gltf_scene(self.path("in", name), nodes(x), [0, 1], [(v, f, 0, uv), (v + [0, 3, 0], f, 0, uv)],
                                materials=mats, images=[{"uri": "tex%20dir/wood.png"}],
                                textures=[{"source": 0, "sampler": 0}])
        page = self.path("out", "anim.html")
        self.ok(self.path("in", "s.gltf"), self.path("in", "e.gltf"), "-n", 3, "-o", page)
        glb, _ = embedded_glb(page)
        doc = json.loads(glb[20:20 + int.from_bytes(glb[12:16], "little")])
        self.assertEqual(doc["images"], [{"bufferView": doc["images"][0]["bufferView"], "mimeType": "image/png"}])
        view = doc["bufferViews"][doc["images"][0]["bufferView"]]
        bin_start = 20 + int.from_bytes(glb[12:16], "little") + 8
        self.assertEqual(glb[bin_start + view.get("byteOffset", 0):][:view["byteLength"]], png)
        r = self.probe(page, [{"do": "setT", "t": 1, "matrices": True}])
        self.assertAlmostEqual(r["results"][0]["matrices"][0][0][3], 3, delta=1e-6)  # node a at its END x (float keys)
        # -o anim.glb still names the file (relocated), as before.
        self.ok(self.path("in", "s.gltf"), self.path("in", "e.gltf"), "-n", 3, "-o", self.path("out", "anim.glb"))
        doc, _ = mf.read_glb(self.path("out", "anim.glb"))
        self.assertEqual(doc["images"], [{"uri": "../in/tex%20dir/wood.png"}])

    def test_demo_2_boxes_drawn_as_instances(self):
        """The assignment's second demo (64 boxes, 4 shared meshes, named
        nodes in three poses): each shared mesh is drawn as one InstancedMesh,
        and the instances are where tween_cli's frames put the boxes."""
        subprocess.run([sys.executable, os.environ["SPHERE_DEMO"], self.dir], check=True, stdout=subprocess.DEVNULL)
        poses = [self.path(p) for p in ("grid.glb", "sphere.glb", "formation.glb")]
        page = self.page_and_frames(poses, 31, "--key-frames", "0,15,30", "--match-parts", "name", "--ease", "in-out")
        r, _ = self.assert_poses(page, [0, 7, 15, 23, 30], [{"do": "info"}])
        self.assertEqual(r["results"][5]["instanced"], [16, 16, 16, 16])
        self.assertEqual(r["results"][5]["job"]["keys"], [0, 15, 30])

    def test_exploded_engine(self):
        engine = os.environ["ENGINE"]
        end = self.path("exploded.glb")
        subprocess.run([sys.executable, os.environ["EXPLODE"], engine, end], check=True)
        page = self.page_and_frames([engine, end], 21)
        shot = screenshot_path("viewer-engine.png") or self.path("engine.png")
        r, worst = self.assert_poses(page, [0, 10, 20], [{"do": "info"}, {"do": "environment"}, {"do": "setT", "t": 0.5},
                                                        {"do": "screenshot", "path": shot}])
        self.assertEqual(len(r["results"][3]["names"]), len(mf.read_glb(engine)[0]["nodes"]))


class controls(case):
    """The slider, play, the keys on the track, the keyboard, the picture."""

    def test_slider_play_keys_and_picture(self):
        v, _, faces = torus_like()
        names = []
        for i, (rv, tr) in enumerate((([0, 0, 0], [0, 0, 0]), ([0, 1.2, 0], [2, 0, 0]), ([0.5, 2.0, 0.3], [3, 1, 0]))):
            names.append(self.path("k%d.obj" % i))
            mf.write_obj(names[-1], Rotation.from_rotvec(rv).apply(v) + tr, faces)
        page = self.path("anim.html")
        self.ok(*names, "-n", 41, "-o", page, "--key-frames", "0,13,40", "--fps", 20)
        shot = screenshot_path("viewer-ring.png") or self.path("shot.png")
        steps = [
            {"do": "info"},
            {"do": "clickKey", "index": 1},                       # 1: the middle key's marker
            {"do": "press", "key": "ArrowRight"},                 # 2: one frame on
            {"do": "press", "key": "ArrowLeft"},                  # 3
            {"do": "press", "key": "ArrowLeft"},                  # 4
            {"do": "slider", "x": 0.75},                          # 5: a click on the track
            {"do": "press", "key": "End"},                        # 6
            {"do": "press", "key": "Space"},                      # 7: at the end, play starts over
            {"do": "wait", "ms": 600},                            # 8
            {"do": "press", "key": "Space"},                      # 9: pause
            {"do": "wait", "ms": 300},                            # 10
            {"do": "clickPlay"},                                  # 11
            {"do": "wait", "ms": 400},                            # 12
            {"do": "clickPlay"},                                  # 13
            {"do": "environment"},                                # 14
            {"do": "setT", "t": 0},                               # 15
            {"do": "pixels", "w": 160, "h": 100},                 # 16
            {"do": "setT", "t": 0.5},                             # 17
            {"do": "pixels", "w": 160, "h": 100},                 # 18
            {"do": "screenshot", "path": shot},                   # 19
            {"do": "clickPlay"},                                  # 20: the Play button has the focus
            {"do": "press", "key": "Space"},                      # 21: Space pauses, once (no click on keyup)
            {"do": "wait", "ms": 300},                            # 22
        ]
        r = self.probe(page, steps, hash="environment")  # the prefiltered environment, even in software
        res = r["results"]
        self.assertEqual(res[0]["keyMarks"], 3)
        self.assertEqual(res[0]["lights"], "a default light")
        self.assertEqual(res[1]["frame"], 13)
        self.assertAlmostEqual(res[1]["t"], 13 / 40)
        self.assertEqual([res[2]["frame"], res[3]["frame"], res[4]["frame"]], [14, 13, 12])
        self.assertAlmostEqual(res[5]["t"], 0.75, delta=0.03)
        self.assertEqual(res[6]["frame"], 40)
        self.assertTrue(res[7]["playing"])
        self.assertTrue(0 < res[8]["frame"] < 40, res[8])   # restarted from frame 0 and moving
        self.assertFalse(res[9]["playing"])
        self.assertEqual(res[10]["frame"], res[9]["frame"])  # paused stays
        self.assertTrue(res[11]["playing"])
        self.assertGreater(res[12]["frame"], res[10]["frame"])
        self.assertFalse(res[13]["playing"])
        self.assertTrue(res[20]["playing"])
        self.assertFalse(res[21]["playing"])
        self.assertFalse(res[22]["playing"])
        # The picture: the object covers a plausible share of the canvas and
        # moves between t = 0 and t = 0.5.
        a = np.reshape(res[16]["pixels"], (100, 160, 4))[:, :, :3].astype(float)
        b = np.reshape(res[18]["pixels"], (100, 160, 4))[:, :, :3].astype(float)
        background = a[0, 0]
        for img in (a, b):
            covered = np.mean(np.abs(img - background).sum(axis=2) > 24)
            self.assertTrue(0.01 < covered < 0.6, "object covers %.3f of the canvas" % covered)
        self.assertGreater(np.mean(np.abs(a - b).sum(axis=2) > 24), 0.01, "t 0 and t 0.5 look the same")
        self.assertGreater(os.path.getsize(shot), 5000)


class errors(case):
    """-o anim.html fails as -o anim.glb fails, and leaves no file."""

    def test_bad_input_fails_as_glb_does(self):
        start = os.path.join(DATA, "cube_start.obj")
        bad = self.path("bad.obj")
        open(bad, "w").write("v 0 0 0\nv 1 0 0\nf 1 2 9\n")
        v, _, faces = torus_like()
        mf.write_obj(self.path("bent.obj"), v * [1, 2, 1], faces)
        mf.write_obj(self.path("t.obj"), v, faces)
        for args in ([bad, start], [self.path("t.obj"), self.path("bent.obj")], [start, self.path("missing.obj")],
                     [start, start, "--fps", "0"]):
            glb = tween(*args, "-n", 5, "-o", self.path("anim.glb"))
            html = tween(*args, "-n", 5, "-o", self.path("anim.html"))
            self.assertNotEqual(glb[0], 0)
            self.assertEqual(html[0], glb[0], html[2])
            self.assertEqual(html[2].replace("anim.html", "anim.glb"), glb[2])
            self.assertFalse(os.path.exists(self.path("anim.html")))
        self.assertEqual(sorted(os.listdir(self.dir)), ["bad.obj", "bent.obj", "t.obj"])

    def test_a_file_a_gltf_start_names_that_a_page_cannot_hold(self):
        """-o anim.glb names START's files; a page must hold them: a missing
        image or one of no image type fails naming START and the file."""
        v, f = mf.box()
        uv = np.tile([[0, 0], [1, 0], [1, 1], [0, 1]], (6, 1))
        mats = [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}]
        for name, x in (("s.gltf", 0), ("e.gltf", 2)):
            mf.write_gltf_scene(self.path(name), [{"name": "a", "mesh": 0, "translation": [x, 0, 0]}, {"name": "b", "mesh": 0}],
                                [0, 1], [(v, f, 0, uv)], materials=mats, images=[{"uri": "skin.tga"}],
                                textures=[{"source": 0}])
        open(self.path("skin.tga"), "wb").write(b"\0\0\x02" + bytes(40))
        args = [self.path("s.gltf"), self.path("e.gltf"), "-n", 3, "-o"]
        self.ok(*args, self.path("anim.glb"))
        rc, _, err = tween(*args, self.path("anim.html"))
        self.assertEqual(rc, 1)
        self.assertIn("s.gltf: image 'skin.tga' is not PNG, JPEG, WebP or KTX2", err)
        os.remove(self.path("skin.tga"))
        rc, _, err = tween(*args, self.path("anim.html"))
        self.assertEqual(rc, 1)
        self.assertIn("s.gltf: cannot read 'skin.tga', which it names", err)
        self.assertFalse(os.path.exists(self.path("anim.html")))

    def test_a_page_takes_no_frame_pattern(self):
        start, end = os.path.join(DATA, "cube_start.obj"), os.path.join(DATA, "cube_end.obj")
        rc, _, err = tween(start, end, "-n", 5, "-o", self.path("f%04d.html"))
        self.assertEqual(rc, 2)
        self.assertIn("an HTML page holds the whole animation", err)
        self.assertEqual(os.listdir(self.dir), [])

    def test_an_existing_page_is_replaced_whole_and_an_input_never(self):
        start, end = os.path.join(DATA, "cube_start.obj"), os.path.join(DATA, "cube_end.obj")
        page = self.path("Anim.HTM")
        open(page, "w").write("old")
        self.ok(start, end, "-n", 5, "-o", page)
        glb, text = embedded_glb(page)
        self.assertTrue(text.startswith("<!DOCTYPE html>"))
        self.assertEqual(glb[:4], b"glTF")
        shutil.copy(page, self.path("in.html"))
        rc, _, err = tween(start, end, "-n", 5, "-o", self.path("in.html"), "--json")
        self.assertEqual(rc, 0, err)  # an .html is never an input, so it is an output like any other


class bundle(unittest.TestCase):
    def test_the_committed_bundle_is_what_the_lock_file_makes(self):
        p = subprocess.run(["bash", os.environ["VIEWER_BUILD"], "--check"], capture_output=True, text=True, timeout=300)
        self.assertEqual(p.returncode, 0, p.stdout + p.stderr)


def png_of(rows):
    """A PNG (RGBA, 8 bits) of rows of (r, g, b, a) pixels."""
    import struct
    import zlib

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))
    raw = b"".join(b"\0" + bytes(c for px in row for c in px) for row in rows)
    head = struct.pack(">IIBBBBB", len(rows[0]), len(rows), 8, 6, 0, 0, 0)
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", head) + chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b"")


def screenshot_path(name):
    folder = os.environ.get("SCREENSHOTS")
    if not folder:
        return None
    os.makedirs(folder, exist_ok=True)
    return os.path.join(folder, name)


def torus_like(n_major=14, n_minor=7):
    """An asymmetric ring (no symmetry: its pose is unique)."""
    v, faces = [], []
    for i in range(n_major):
        a = 2 * np.pi * i / n_major
        for j in range(n_minor):
            b = 2 * np.pi * j / n_minor
            r = 0.3 + 0.1 * np.cos(a)
            v.append([(1 + r * np.cos(b)) * np.cos(a) * 1.5, (1 + r * np.cos(b)) * np.sin(a), r * np.sin(b) + 0.2 * np.sin(a)])
    for i in range(n_major):
        for j in range(n_minor):
            a, b = i * n_minor + j, ((i + 1) % n_major) * n_minor + j
            c, d = ((i + 1) % n_major) * n_minor + (j + 1) % n_minor, i * n_minor + (j + 1) % n_minor
            faces.append([a, b, c, d])
    return np.array(v), None, faces


if __name__ == "__main__":
    unittest.main()

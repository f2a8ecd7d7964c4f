"""examples/blender/render.py end to end: tween_cli makes a tiny animation,
Blender renders it headless, ffprobe and ffmpeg check the result.

Environment: TWEEN_CLI, RENDER_SCRIPT, EXAMPLE_DATA; blender, ffmpeg and
ffprobe on PATH."""
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

import numpy as np

CLI = os.environ["TWEEN_CLI"]
SCRIPT = os.environ["RENDER_SCRIPT"]
DATA = os.environ["EXAMPLE_DATA"]
FRAMES = 12


def blender(*args):
    cmd = ["blender", "-b", "--factory-startup", "--python-exit-code", "1", "-P", SCRIPT, "--"] + [str(a) for a in args]
    return subprocess.run(cmd, capture_output=True, text=True, timeout=600)


def frame_count(path):
    out = subprocess.run(["ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries",
                          "stream=nb_read_frames", "-of", "csv=p=0", path], capture_output=True, text=True, check=True)
    return int(out.stdout.strip().split(",")[0])


def decode(path, size=64):
    """The frames of a movie or image as floats; size is the side of a
    square, or (height, width)."""
    h, w = (size, size) if isinstance(size, int) else size
    raw = subprocess.run(["ffmpeg", "-v", "error", "-i", path, "-f", "rawvideo", "-pix_fmt", "rgb24", "-"],
                         capture_output=True, check=True).stdout
    return np.frombuffer(raw, np.uint8).reshape(-1, h, w, 3).astype(float)


class sphere_demo(unittest.TestCase):
    """The README's second demo (examples/demos/make_sphere_demo.py) at 64x36
    and 12 frames: the movie's frames and rate, the camera path, and the
    boxes where the key files put them, through Blender's own importer."""

    @classmethod
    def setUpClass(cls):
        import json
        cls.dir = tempfile.mkdtemp(prefix="posetween_sphere_")
        make = os.path.join(os.path.dirname(__file__), "..", "..", "examples", "demos", "make_sphere_demo.py")
        subprocess.run([sys.executable, make, cls.dir], check=True)
        cls.keys = [os.path.join(cls.dir, n + ".glb") for n in ("grid", "sphere", "formation")]
        cls.anim = os.path.join(cls.dir, "anim.glb")
        subprocess.run([CLI] + cls.keys + ["-n", "12", "--key-frames", "0,6,11", "--ease", "in-out", "--match-parts",
                        "name", "-o", cls.anim, "--fps", "30", "-q"], check=True)
        cam = json.load(open(os.path.join(cls.dir, "camera.json")))
        for k in cam["frames"]:
            k["frame"] = k["frame"] * 11 / 179
        cls.camera = os.path.join(cls.dir, "camera12.json")
        json.dump(cam, open(cls.camera, "w"))

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.dir, ignore_errors=True)

    def test_movie_frames_rate_and_a_moving_camera(self):
        movie = os.path.join(self.dir, "sphere.mp4")
        p = blender(self.anim, movie, "--resolution", "64x36", "--engine", "WORKBENCH", "--camera", "path:" + self.camera)
        self.assertEqual(p.returncode, 0, p.stdout[-2000:] + p.stderr[-2000:])
        self.assertEqual(frame_count(movie), 12)
        rate = subprocess.run(["ffprobe", "-v", "error", "-select_streams", "v:0", "-show_entries", "stream=r_frame_rate,codec_name",
                               "-of", "csv=p=0", movie], capture_output=True, text=True, check=True).stdout.strip()
        self.assertEqual(rate, "h264,30/1")
        # A still scene (the grid twice) seen from the path: the camera moves.
        still = os.path.join(self.dir, "still.glb")
        subprocess.run([CLI, self.keys[0], self.keys[0], "-n", "12", "-o", still, "--fps", "30", "-q"], check=True)
        frames = os.path.join(self.dir, "still", "f_####.png")
        p = blender(still, frames, "--resolution", "64x36", "--engine", "WORKBENCH", "--camera", "path:" + self.camera)
        self.assertEqual(p.returncode, 0, p.stdout[-2000:] + p.stderr[-2000:])
        first = decode(os.path.join(self.dir, "still", "f_0000.png"), (36, 64))
        last = decode(os.path.join(self.dir, "still", "f_0011.png"), (36, 64))
        self.assertGreater(np.abs(first - last).mean(), 5)

    def test_boxes_land_on_the_key_files(self):
        import json
        sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "cli"))
        import meshfiles as mf
        script = os.path.join(os.path.dirname(__file__), "world_matrices.py")
        p = subprocess.run(["blender", "-b", "--factory-startup", "--python-exit-code", "1", "-P", script, "--",
                            self.anim, "30", "0", "6", "11"], capture_output=True, text=True, timeout=600)
        self.assertEqual(p.returncode, 0, p.stdout[-2000:] + p.stderr[-2000:])
        got = json.loads([l for l in p.stdout.splitlines() if l.startswith("WORLD_MATRICES ")][0].split(" ", 1)[1])
        size = 0
        for frame, key in (("0", self.keys[0]), ("6", self.keys[1]), ("11", self.keys[2])):
            doc, _ = mf.read_glb(key)
            world = mf.node_world_matrices(doc)
            for i, node in enumerate(doc["nodes"]):
                size = max(size, np.abs(world[i][:3, 3]).max())
            for i, node in enumerate(doc["nodes"]):
                t = world[i][:3, 3]
                want = np.array([t[0], -t[2], t[1]])  # glTF Y up -> Blender Z up
                have = np.array(got[frame][node["name"]])[:3, 3]
                np.testing.assert_allclose(have, want, rtol=0, atol=1e-4 * 2 * size, err_msg="%s at frame %s" % (node["name"], frame))

    def test_camera_path_errors(self):
        bad = {
            "nojson": "{frames: [",
            "short": '{"frames": [{"frame": 0, "position": [0, 0, 5], "look_at": [0, 0, 0]}]}',
            "order": '{"frames": [{"frame": 5, "position": [0, 0, 5], "look_at": [0, 0, 0]},'
                     ' {"frame": 5, "position": [1, 0, 5], "look_at": [0, 0, 0]}]}',
            "nan": '{"frames": [{"frame": 0, "position": [0, NaN, 5], "look_at": [0, 0, 0]},'
                   ' {"frame": 5, "position": [1, 0, 5], "look_at": [0, 0, 0]}]}',
            "field": '{"frames": [{"frame": 0, "position": [0, 5], "look_at": [0, 0, 0]},'
                     ' {"frame": 5, "position": [1, 0, 5], "look_at": [0, 0, 0]}]}',
        }
        says = {"nojson": "not valid JSON", "short": "at least 2 keys", "order": "frames must increase",
                "nan": "not a finite number", "field": "is not [x, y, z]"}
        for name, text in bad.items():
            path = os.path.join(self.dir, name + ".json")
            open(path, "w").write(text)
            p = blender(self.anim, os.path.join(self.dir, "x.mp4"), "--resolution", "64x36", "--engine", "WORKBENCH",
                        "--camera", "path:" + path)
            self.assertEqual(p.returncode, 1, name + ": " + p.stdout[-1000:] + p.stderr[-1000:])
            errors = [l for l in p.stderr.splitlines() if l.startswith("render.py: error:")]
            self.assertEqual(len(errors), 1, p.stderr)
            self.assertIn(path, errors[0])
            self.assertIn(says[name], errors[0])
            self.assertFalse(os.path.exists(os.path.join(self.dir, "x.mp4")))
        p = blender(self.anim, os.path.join(self.dir, "x.mp4"), "--camera", "sideways")
        self.assertEqual(p.returncode, 1)
        self.assertIn("render.py: error: --camera", p.stderr)


class scene_import(unittest.TestCase):
    """A scene of parts (an arm with a hand on it, and a box on its own)
    through tween_cli, imported by Blender's own glTF importer: every
    object's world matrix at a few frames is the pose the animation says."""

    def test_world_matrices_in_blender(self):
        import json
        import sys
        sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "cli"))
        import meshfiles as mf
        from scipy.spatial.transform import Rotation as R

        d = tempfile.mkdtemp(prefix="posetween_scene_")
        try:
            v, f = mf.box((0.5, 3, 0.5))
            q = lambda rv: R.from_rotvec(rv).as_quat().tolist()
            def nodes(moved):
                return [{"name": "arm", "mesh": 0, "children": [1], "rotation": q([0, 0, 1.3 if moved else 0])},
                        {"name": "hand", "mesh": 0, "translation": [0, 2, 0], "rotation": q([0.9 if moved else 0, 0, 0])},
                        {"name": "box", "mesh": 0, "translation": [4, 0, 0] if not moved else [2, 3, -1],
                         "rotation": q([0, 2.0 if moved else 0, 0])}]
            for name, moved in (("s.gltf", False), ("e.gltf", True)):
                mf.write_gltf_scene(os.path.join(d, name), nodes(moved), [0, 2], [(v, f, None, None)])
            anim, fps, n = os.path.join(d, "anim.glb"), 24, 9
            subprocess.run([CLI, os.path.join(d, "s.gltf"), os.path.join(d, "e.gltf"), "-n", str(n), "-o", anim,
                            "--fps", str(fps), "-q"], check=True)
            frames = [0, 4, 8]
            script = os.path.join(os.path.dirname(__file__), "world_matrices.py")
            p = subprocess.run(["blender", "-b", "--factory-startup", "--python-exit-code", "1", "-P", script, "--",
                                anim, str(fps)] + [str(k) for k in frames], capture_output=True, text=True, timeout=600)
            self.assertEqual(p.returncode, 0, p.stdout[-2000:] + p.stderr[-2000:])
            got = json.loads([l for l in p.stdout.splitlines() if l.startswith("WORLD_MATRICES ")][0].split(" ", 1)[1])
            doc, buffers = mf.load_gltf(anim)
            a = doc["animations"][0]
            samples = {}
            for c in a["channels"]:
                samples[(c["target"]["node"], c["target"]["path"])] = mf.accessor_of(doc, buffers, a["samplers"][c["sampler"]]["output"])
            c = np.array([[1, 0, 0, 0], [0, 0, -1, 0], [0, 1, 0, 0], [0, 0, 0, 1]], float)  # glTF Y-up -> Blender Z-up
            for k in frames:
                local = {}
                for i, node in enumerate(doc["nodes"]):
                    if (i, "rotation") not in samples:
                        continue
                    m = np.eye(4)
                    m[:3, :3] = R.from_quat(samples[(i, "rotation")][k]).as_matrix() * np.array(node.get("scale", [1, 1, 1]))
                    m[:3, 3] = samples[(i, "translation")][k]
                    local[i] = m
                want = mf.node_world_matrices(doc, local)
                for i, node in enumerate(doc["nodes"]):
                    blender_m = np.array(got[str(k)][node["name"]])
                    np.testing.assert_allclose(blender_m, c @ want[i] @ c.T, rtol=0, atol=1e-4 * 6,
                                               err_msg="%s at frame %d" % (node["name"], k))
            # And the motion is real: the hand is elsewhere at the last frame.
            self.assertGreater(np.abs(np.array(got["8"]["hand"]) - np.array(got["0"]["hand"])).max(), 0.5)
        finally:
            shutil.rmtree(d, ignore_errors=True)


class render(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.mkdtemp(prefix="posetween_render_")
        start, end = os.path.join(DATA, "cube_start.obj"), os.path.join(DATA, "cube_end.obj")
        for out in ("anim.glb", os.path.join("obj", "frame_%04d.obj")):
            subprocess.run([CLI, start, end, "-n", str(FRAMES), "-o", os.path.join(cls.dir, out), "-q"], check=True)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.dir, ignore_errors=True)

    def path(self, *p):
        return os.path.join(self.dir, *p)

    def render_ok(self, inp, out):
        p = blender(inp, out, "--resolution", "64x64", "--samples", "4")
        self.assertEqual(p.returncode, 0, p.stdout[-2000:] + p.stderr[-2000:])
        self.assertTrue(os.path.isfile(out), out)
        leftovers = [f for f in os.listdir(os.path.dirname(out)) if f.startswith(".render-")]
        self.assertEqual(leftovers, [], "temporary render folder left behind")

    def check_moves(self, movie):
        self.assertEqual(frame_count(movie), FRAMES)
        frames = decode(movie)
        self.assertEqual(len(frames), FRAMES)
        self.assertGreater(frames[0].std(), 2, "the first frame is blank")
        # The object moved: first and last frames differ clearly (PSNR well below identical).
        mse = np.mean((frames[0] - frames[-1]) ** 2)
        psnr = 10 * np.log10(255.0 ** 2 / mse) if mse > 0 else np.inf
        self.assertLess(psnr, 35, "first and last frames look alike (PSNR %.1f dB)" % psnr)
        # And it moved gradually: neighbours are closer than the ends.
        self.assertLess(np.mean((frames[5] - frames[6]) ** 2), mse)

    def test_glb_to_mp4_and_gif(self):
        self.render_ok(self.path("anim.glb"), self.path("glb.mp4"))
        self.check_moves(self.path("glb.mp4"))
        self.render_ok(self.path("anim.glb"), self.path("glb.gif"))
        self.check_moves(self.path("glb.gif"))

    def test_obj_sequence_to_mp4(self):
        self.render_ok(self.path("obj", "frame_%04d.obj"), self.path("obj.mp4"))
        self.check_moves(self.path("obj.mp4"))

    def test_png_frames_and_frame_range(self):
        p = blender(self.path("anim.glb"), self.path("png", "f_####.png"), "--resolution", "64x64", "--samples", "2",
                    "--engine", "WORKBENCH", "--frame-range", "3:5")
        self.assertEqual(p.returncode, 0, p.stderr[-2000:])
        self.assertEqual(sorted(os.listdir(self.path("png"))), ["f_0003.png", "f_0004.png", "f_0005.png"])

    def test_a_tween_cli_frame_range_slice(self):
        # tween_cli --frame-range 6:11 of 24 writes keys at 6/24 .. 11/24 s: render.py takes the
        # rate from the first and the last key and renders those frames with their numbers.
        subprocess.run([CLI, os.path.join(DATA, "cube_start.obj"), os.path.join(DATA, "cube_end.obj"), "-n", "24",
                        "--frame-range", "6:11", "-o", self.path("slice.glb"), "-q"], check=True)
        p = blender(self.path("slice.glb"), self.path("slice", "f_####.png"), "--resolution", "32x32",
                    "--engine", "WORKBENCH", "--frame-range", "6:11")
        self.assertEqual(p.returncode, 0, p.stderr[-2000:])
        self.assertIn("keys from 0.25 s to 0.458333 s: 24 fps", p.stdout)
        self.assertEqual(sorted(os.listdir(self.path("slice"))), ["f_%04d.png" % k for k in range(6, 12)])

    def test_sigterm_leaves_only_whole_frames(self):
        import signal
        import time
        subprocess.run([CLI, os.path.join(DATA, "cube_start.obj"), os.path.join(DATA, "cube_end.obj"), "-n", "400",
                        "-o", self.path("long.glb"), "-q"], check=True)
        out = self.path("term")
        cmd = ["blender", "-b", "--factory-startup", "--python-exit-code", "1", "-P", SCRIPT, "--",
               self.path("long.glb"), os.path.join(out, "f_####.png"), "--resolution", "32x32", "--engine", "WORKBENCH"]
        p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        deadline = time.time() + 300
        while time.time() < deadline and not (os.path.isdir(out) and any(f.endswith(".png") for f in os.listdir(out))):
            time.sleep(0.1)
        p.send_signal(signal.SIGTERM)
        _, err = p.communicate(timeout=120)
        self.assertEqual(p.returncode, 143, err[-1000:])
        self.assertIn("interrupted by SIGTERM", err)
        names = sorted(os.listdir(out))
        self.assertTrue(0 < len(names) < 400, names[:5])
        self.assertEqual(names, ["f_%04d.png" % k for k in range(len(names))])  # no temporary file or folder
        for n in names:  # every frame whole
            with open(os.path.join(out, n), "rb") as f:
                self.assertTrue(f.read().endswith(b"IEND\xaeB\x60\x82"), n)

    def test_errors_exit_non_zero_with_one_line(self):
        cases = [
            ((self.path("missing.glb"), self.path("x.mp4")), "no such file"),
            ((self.path("obj", "nothing_%04d.obj"), self.path("x.mp4")), "no files match"),
            ((self.path("anim.glb"), self.path("x.avi")), "must end in"),
            ((self.path("anim.glb"), "/proc/posetween/x.mp4"), "cannot write"),
            ((self.path("anim.glb"), self.path("x.mp4"), "--resolution", "big"), "--resolution"),
        ]
        # A static GLB has no animation to render.
        subprocess.run([CLI, os.path.join(DATA, "cube_start.obj"), os.path.join(DATA, "cube_end.obj"), "-n", "2",
                        "-o", self.path("static", "s%d.glb"), "-q"], check=True)
        cases.append(((self.path("static", "s0.glb"), self.path("x.mp4")), "no animation"))
        for args, says in cases:
            p = blender(*args)
            self.assertEqual(p.returncode, 1, (args, p.stderr[-1000:]))
            errors = [l for l in p.stderr.splitlines() if l.startswith("render.py: error:")]
            self.assertEqual(len(errors), 1, p.stderr)
            self.assertIn(says, errors[0])
            self.assertFalse(os.path.exists(self.path("x.mp4")))


if __name__ == "__main__":
    unittest.main(verbosity=2)

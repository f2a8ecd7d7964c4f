"""examples/blender/render.py end to end: tween_cli makes a tiny animation,
Blender renders it headless, ffprobe and ffmpeg check the result.

Environment: TWEEN_CLI, RENDER_SCRIPT, EXAMPLE_DATA; blender, ffmpeg and
ffprobe on PATH."""
import os
import shutil
import subprocess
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
    raw = subprocess.run(["ffmpeg", "-v", "error", "-i", path, "-f", "rawvideo", "-pix_fmt", "rgb24", "-"],
                         capture_output=True, check=True).stdout
    return np.frombuffer(raw, np.uint8).reshape(-1, size, size, 3).astype(float)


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

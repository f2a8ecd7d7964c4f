"""examples/farm/slurm_render.sh on a one-node Slurm cluster (cluster.sh)
with the real tween_cli and Blender (Workbench, 64x36).

Environment: TWEEN_CLI; blender, ffmpeg, ffprobe, Slurm and munge on PATH.
Run as root (the test cluster's daemons run as root)."""
import os
import shutil
import signal
import subprocess
import tempfile
import time
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))
FARM = os.path.join(ROOT, "examples", "farm", "slurm_render.sh")
DATA = os.path.join(ROOT, "examples", "data")
POSES = [os.path.join(DATA, "cube_start.obj"), os.path.join(DATA, "cube_end.obj")]
CLI = os.environ["TWEEN_CLI"]
RENDER = "--engine WORKBENCH --resolution 64x36"


def frame_count(path):
    out = subprocess.run(["ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries",
                          "stream=nb_read_frames", "-of", "csv=p=0", path], capture_output=True, text=True, check=True)
    return int(out.stdout.strip())


def pixels(path):
    return subprocess.run(["ffmpeg", "-v", "error", "-i", path, "-f", "rawvideo", "-pix_fmt", "rgb24", "-"],
                          capture_output=True, check=True).stdout


def whole_png(path):
    with open(path, "rb") as f:
        return f.read().endswith(b"IEND\xaeB\x60\x82")


class farm(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.mkdtemp(prefix="posetween_farm_")
        cls.cluster = os.path.join(cls.dir, "cluster")
        cls.addClassCleanup(lambda: shutil.rmtree(cls.dir, ignore_errors=True))
        cls.addClassCleanup(lambda: subprocess.run(["bash", os.path.join(HERE, "cluster.sh"), "stop", cls.cluster]))
        out = subprocess.run(["bash", os.path.join(HERE, "cluster.sh"), "start", cls.cluster], capture_output=True,
                             text=True, check=True).stdout
        cls.env = dict(os.environ, SLURM_CONF=out.strip().split("=", 1)[1], TWEEN_CLI=CLI)

    def farm(self, out, frames, *options, env=None, tween=("--", "--ease", "in-out")):
        cmd = ["bash", FARM, *options, "--render", RENDER, out, str(frames), *POSES, *tween]
        return subprocess.run(cmd, capture_output=True, text=True, env=env or self.env, timeout=600)

    def wrapper(self, name, body):
        """A BLENDER that misbehaves as `body` says, then runs the real one."""
        path = os.path.join(self.dir, name)
        with open(path, "w") as f:
            f.write("#!/usr/bin/env bash\n%s\nexec %s \"$@\"\n" % (body, shutil.which("blender")))
        os.chmod(path, 0o755)
        return dict(self.env, BLENDER=path)

    def frames_of(self, out):
        folder = out[:-4] + ".frames"
        return sorted(os.listdir(folder)) if os.path.isdir(folder) else []

    def test_1_a_shot_renders_every_frame_once(self):
        out = os.path.join(self.dir, "shot", "shot.mp4")
        t0 = time.time()
        p = self.farm(out, 48, "--chunk", "12", "--wait")
        farm_s = time.time() - t0
        self.assertEqual(p.returncode, 0, p.stdout + p.stderr)
        self.assertIn("4 tasks of up to 12 frames", p.stdout)
        self.assertEqual(self.frames_of(out), ["frame_%04d.png" % k for k in range(48)])
        self.assertEqual(frame_count(out), 48)
        # the same frames as one Blender process rendering the whole shot
        one = os.path.join(self.dir, "one")
        t0 = time.time()
        subprocess.run([CLI, *POSES, "-n", "48", "--ease", "in-out", "-o", os.path.join(one, "anim.glb"), "-q"], check=True)
        subprocess.run(["blender", "-b", "--factory-startup", "--python-exit-code", "1", "-P",
                        os.path.join(ROOT, "examples", "blender", "render.py"), "--", os.path.join(one, "anim.glb"),
                        os.path.join(one, "one.mp4"), *RENDER.split()], check=True, capture_output=True)
        one_s = time.time() - t0
        subprocess.run(["blender", "-b", "--factory-startup", "--python-exit-code", "1", "-P",
                        os.path.join(ROOT, "examples", "blender", "render.py"), "--", os.path.join(one, "anim.glb"),
                        os.path.join(one, "f", "frame_####.png"), *RENDER.split()], check=True, capture_output=True)
        for k in (0, 11, 12, 30, 47):
            self.assertEqual(pixels(os.path.join(out[:-4] + ".frames", "frame_%04d.png" % k)),
                             pixels(os.path.join(one, "f", "frame_%04d.png" % k)), k)
        print("\ntiming: 48 frames on the one-node cluster %.1f s; in one process %.1f s" % (farm_s, one_s))

    def test_2_a_failure_is_retried_in_the_task(self):
        marker = os.path.join(self.dir, "failed_once")
        env = self.wrapper("flaky_blender", 'if [[ " $* " == *" --frame-range 12:23 "* ]] && [ ! -f %s ]; then '
                                            'touch %s; exit 1; fi' % (marker, marker))
        out = os.path.join(self.dir, "retry", "retry.mp4")
        p = self.farm(out, 36, "--chunk", "12", "--wait", env=env)
        self.assertEqual(p.returncode, 0, p.stdout + p.stderr)
        self.assertTrue(os.path.exists(marker))
        logs = os.path.join(self.dir, "retry", "retry.farm")
        task1 = []
        for f in os.listdir(logs):
            if f.startswith("task_") and f.endswith("_1.log"):
                with open(os.path.join(logs, f)) as fh:
                    task1.append(fh.read())
        self.assertTrue(any("attempt 1 of 3 failed" in t and "rendered (attempt 2)" in t for t in task1), task1)
        self.assertEqual(frame_count(out), 36)

    def test_3_a_permanent_failure_is_reported_then_a_rerun_renders_only_it(self):
        env = self.wrapper("broken_blender", 'if [[ " $* " == *" --frame-range 24:35 "* ]]; then exit 1; fi')
        out = os.path.join(self.dir, "broken", "broken.mp4")
        p = self.farm(out, 48, "--chunk", "12", "--retries", "1", "--wait", env=env)
        self.assertNotEqual(p.returncode, 0)
        self.assertIn("frames 24:35 are missing", p.stderr)
        self.assertFalse(os.path.exists(out))
        have = self.frames_of(out)
        self.assertEqual(len(have), 36)
        folder = out[:-4] + ".frames"
        before = {f: os.stat(os.path.join(folder, f)).st_mtime_ns for f in have}
        p = self.farm(out, 48, "--chunk", "12", "--wait")
        self.assertEqual(p.returncode, 0, p.stdout + p.stderr)
        self.assertIn("1 tasks of up to 12 frames", p.stdout)
        self.assertEqual(frame_count(out), 48)
        self.assertEqual({f: os.stat(os.path.join(folder, f)).st_mtime_ns for f in have}, before)  # not rendered again

    def test_4_scancel_leaves_nothing_half_written(self):
        out = os.path.join(self.dir, "cancel", "cancel.mp4")
        p = self.farm(out, 400, "--chunk", "200", tween=("--",))
        self.assertEqual(p.returncode, 0, p.stderr)
        array = p.stdout.split("job array ")[1].split(":")[0]
        farm_dir = out[:-4] + ".farm"
        deadline = time.time() + 120
        rendering = False
        while time.time() < deadline and not rendering:  # until Blender is writing frames in a task's work folder
            works = [os.path.join(farm_dir, w) for w in os.listdir(farm_dir) if w.startswith("work.")]
            rendering = any(f.endswith(".png") for w in works for _, _, fs in os.walk(w) for f in fs)
            time.sleep(0.2)
        self.assertTrue(rendering, "no task got to rendering")
        subprocess.run(["scancel", array], env=self.env, check=True)
        while subprocess.run(["squeue", "-h", "-j", array], env=self.env, capture_output=True, text=True).stdout.strip():
            time.sleep(0.5)
        time.sleep(1)
        self.assertEqual([w for w in os.listdir(farm_dir) if w.startswith("work.")], [])
        folder = out[:-4] + ".frames"
        self.assertEqual([f for f in os.listdir(folder) if not f.startswith("frame_")], [])
        self.assertTrue(all(whole_png(os.path.join(folder, f)) for f in os.listdir(folder)))
        self.assertFalse(os.path.exists(out))
        logs = ""
        for f in os.listdir(farm_dir):
            if f.startswith("task_"):
                with open(os.path.join(farm_dir, f)) as fh:
                    logs += fh.read()
        self.assertIn("interrupted", logs)


if __name__ == "__main__":
    unittest.main()

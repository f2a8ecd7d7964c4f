"""tween_cli.exe (the mingw-w64 cross build) under Wine against tween_cli on
Linux: the same jobs, the same exit codes, the same messages, the same
--json report (less its timings) and every output file identical byte for
byte; then what only Windows has: a user whose name is not ASCII, and the
same output written twice by a user who is not an administrator.

    TWEEN_CLI=build/test/tools/tween_cli TWEEN_CLI_EXE=build/windows/posetween/tools/tween_cli.exe \\
    [DRACO_ENCODE=build/test/tests/tools/draco_encode] WINEPREFIX=... python3 tests/windows/test_windows.py

(scripts/build-windows.sh --test runs it.)"""
import filecmp
import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "tests", "cli"))
import meshfiles as mf  # noqa: E402

LINUX = os.path.abspath(os.environ["TWEEN_CLI"])
EXE = os.path.abspath(os.environ["TWEEN_CLI_EXE"])
WINE = shutil.which("wine") or shutil.which("wine64")
DATA = os.path.join(ROOT, "examples", "data")


def run(command, cwd, env=None):
    # A Windows program under Wine dies when its stdout or stderr is a regular
    # file: pipes, and no stdin.
    p = subprocess.run([str(c) for c in command], cwd=cwd, stdin=subprocess.DEVNULL, capture_output=True, timeout=300,
                       env=env)
    return p.returncode, p.stdout.decode("utf-8", "replace"), p.stderr.decode("utf-8", "replace")


def without_timings(report):
    if isinstance(report, dict):
        return {k: without_timings(v) for k, v in report.items() if k != "seconds"}
    if isinstance(report, list):
        return [without_timings(v) for v in report]
    return report


def rotation(axis, angle):
    axis = np.asarray(axis, float) / np.linalg.norm(axis)
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + np.sin(angle) * k + (1 - np.cos(angle)) * k @ k


class SameAsLinux(unittest.TestCase):
    """Each job in its own folder, run by both builds with relative paths (the
    messages then name the same files)."""

    @classmethod
    def setUpClass(cls):
        cls.work = tempfile.mkdtemp(prefix="pt-windows-")
        cls.inputs = os.path.join(cls.work, "in")
        os.makedirs(cls.inputs)
        for name in ("cube_start.obj", "cube_end.obj"):
            shutil.copy(os.path.join(DATA, name), cls.inputs)
        v, f = mf.box((2.0, 1.0, 0.5))
        rng = np.random.default_rng(3)
        r1, r2 = rotation([0.2, 1, 0.3], 0.9), rotation([1, -0.4, 0.2], 2.1)
        keys = [v, v @ r1.T + [3, -1, 2], v @ r2.T + [-2, 4, 1]]
        for i, k in enumerate(keys):
            mf.write_ply_binary(os.path.join(cls.inputs, "box%d.ply" % i), k, f)
            mf.write_ply_ascii(os.path.join(cls.inputs, "boxa%d.ply" % i), k, f)
        order = rng.permutation(len(v))
        shuffled = np.empty_like(v)
        shuffled[order] = keys[1]
        remap = {int(i): int(order[i]) for i in range(len(v))}
        mf.write_obj(os.path.join(cls.inputs, "shuffled.obj"), shuffled, [[remap[i] for i in t] for t in f])
        mf.write_obj(os.path.join(cls.inputs, "box0.obj"), v, f)
        # a scene of parts with a hierarchy (glTF and GLB), moved apart
        nodes0 = [{"name": "base", "mesh": 0, "children": [1]}, {"name": "arm", "mesh": 1, "translation": [0, 2, 0]},
                  {"name": "wheel", "mesh": 2, "translation": [3, 0, 0]}]
        nodes1 = [{"name": "base", "mesh": 0, "translation": [1, 0, 0], "children": [1]},
                  {"name": "arm", "mesh": 1, "translation": [0, 2, 1], "rotation": [0, 0, 0.3826834, 0.9238795]},
                  {"name": "wheel", "mesh": 2, "translation": [5, 0, 2]}]
        meshes = [(v, f, None, None), (v * 0.5, f, None, None), (v * [0.3, 1, 1], f, None, None)]
        for binary, ext in ((False, "gltf"), (True, "glb")):
            mf.write_gltf_scene(os.path.join(cls.inputs, "scene0." + ext), nodes0, [0, 2], meshes, binary=binary)
            mf.write_gltf_scene(os.path.join(cls.inputs, "scene1." + ext), nodes1, [0, 2], meshes, binary=binary)
        cls.draco = False
        encoder = os.path.abspath(os.environ["DRACO_ENCODE"]) if os.environ.get("DRACO_ENCODE") else None
        if encoder and os.path.exists(encoder):
            for i, k in enumerate(keys[:2]):
                mf.write_draco_gltf(os.path.join(cls.inputs, "draco%d.glb" % i), encoder, [(k, f, None, 0)], binary=True)
            cls.draco = True
        cls.compared = 0

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.work, ignore_errors=True)
        print("compared %d jobs byte for byte" % cls.compared, file=sys.stderr)

    def job(self, name, *args, json_report=False):
        outputs = {}
        for side, command in (("linux", [LINUX]), ("windows", [WINE, EXE])):
            folder = os.path.join(self.work, name, side)
            shutil.copytree(self.inputs, folder)
            before = set(os.listdir(folder))
            code, out, err = run(command + [str(a) for a in args], folder)
            made = {}
            for dirpath, _, files in os.walk(folder):
                for fn in files:
                    rel = os.path.relpath(os.path.join(dirpath, fn), folder)
                    if rel not in before:
                        made[rel] = os.path.join(dirpath, fn)
            outputs[side] = (code, out, err, made)
        (lc, lo, le, lm), (wc, wo, we, wm) = outputs["linux"], outputs["windows"]
        self.assertEqual(wc, lc, "%s: exit code\nlinux: %s\nwindows: %s" % (name, le, we))
        self.assertEqual(we.replace("\r\n", "\n"), le, name + ": messages")
        if json_report:
            self.assertEqual(without_timings(json.loads(wo)), without_timings(json.loads(lo)), name + ": report")
        else:
            self.assertEqual(wo.replace("\r\n", "\n"), lo, name + ": stdout")
        self.assertEqual(sorted(wm), sorted(lm), name + ": the files written")
        for rel in lm:
            self.assertTrue(filecmp.cmp(lm[rel], wm[rel], shallow=False), "%s: %s differs" % (name, rel))
        type(self).compared += 1
        return lc, lm

    def test_formats_in_and_out(self):
        for out in ("f_%03d.obj", "f_%03d.ply", "f_%03d.stl", "f_%03d.off", "anim.glb", "anim.gltf", "anim.html"):
            code, made = self.job("cube-" + out.split(".")[-1], "cube_start.obj", "cube_end.obj", "-n", 6, "-o",
                                  os.path.join("out", out), "-q")
            self.assertEqual(code, 0)
            self.assertTrue(made)
        for a, b in (("box0.ply", "box1.ply"), ("boxa0.ply", "boxa1.ply")):
            self.assertEqual(self.job("ply-" + a, a, b, "-n", 5, "-o", "o/f%d.stl", "-q")[0], 0)

    def test_read_what_it_wrote(self):
        # STL and OFF in: the frames of one job are the poses of the next
        for ext in ("stl", "off"):
            self.assertEqual(self.job("from-" + ext, "box0.ply", "box1.ply", "-n", 2, "-o", "k/p%d." + ext, "-q")[0], 0)
        for side in ("linux", "windows"):
            for ext in ("stl", "off"):
                for i in (0, 1):
                    shutil.copy(os.path.join(self.work, "from-" + ext, side, "k", "p%d.%s" % (i, ext)),
                                os.path.join(self.inputs, "p%d.%s" % (i, ext)))
        for ext in ("stl", "off"):
            self.assertEqual(self.job("read-" + ext, "p0." + ext, "p1." + ext, "-n", 4, "-o", "o/f%d.obj", "-q")[0], 0)

    def test_keys_smooth_eased_and_ranges(self):
        self.job("smooth", "box0.ply", "box1.ply", "box2.ply", "-n", 20, "--interp", "smooth", "--ease", "in-out",
                 "--key-frames", "0,7,19", "--turns", "0,1", "-o", "o/f%02d.obj", "-q")
        self.job("range", "box0.ply", "box1.ply", "-n", 30, "--frame-range", "10:14", "--start-number", 100,
                 "-o", "o/f%04d.ply", "-q")
        self.job("screw", "box0.ply", "box1.ply", "-n", 8, "--motion", "screw", "--pivot", "origin", "-o",
                 "o/anim.glb", "--fps", 30, "-q")
        self.job("json", "box0.ply", "box1.ply", "-n", 4, "-o", "o/f%d.obj", "--json", json_report=True)

    def test_scenes_and_matching(self):
        for ext in ("gltf", "glb"):
            self.job("scene-" + ext, "scene0." + ext, "scene1." + ext, "-n", 6, "-o", "o/anim.glb", "-q")
            self.job("scene-frames-" + ext, "scene0." + ext, "scene1." + ext, "-n", 4, "-o", "o/f%d.obj",
                     "--match-parts", "nearest", "-q")
        self.job("geometry", "box0.obj", "shuffled.obj", "-n", 5, "--match", "geometry", "-o", "o/f%d.obj", "-q")
        if self.draco:
            self.job("draco", "draco0.glb", "draco1.glb", "-n", 4, "-o", "o/anim.glb", "-q")

    def test_errors(self):
        self.assertEqual(self.job("usage", "cube_start.obj", "cube_end.obj", "-n", 1, "-o", "o/f%d.obj")[0], 2)
        self.assertEqual(self.job("option", "cube_start.obj", "cube_end.obj", "-n", 4, "-o", "o/f%d.obj",
                                  "--motion", "spiral")[0], 2)
        self.assertEqual(self.job("missing", "cube_start.obj", "nothere.obj", "-n", 4, "-o", "o/f%d.obj")[0], 1)
        self.assertEqual(self.job("different", "cube_start.obj", "box1.ply", "-n", 4, "-o", "o/f%d.obj",
                                  "--match", "index")[0], 1)
        self.assertEqual(self.job("format", "cube_start.obj", "cube_end.obj", "-n", 4, "-o", "o/f%d.xyz")[0], 2)


class OnlyWindows(unittest.TestCase):
    def test_a_user_whose_name_is_not_ascii(self):
        """C:\\Users\\Jérôme\\... for input and output: Wine's code page is 1252, as a Western Windows's."""
        work = tempfile.mkdtemp(prefix="pt-utf8-")
        try:
            home = os.path.join(work, "Jérôme", "Modèles 3D")
            os.makedirs(home)
            shutil.copy(os.path.join(DATA, "cube_start.obj"), os.path.join(home, "début.obj"))
            shutil.copy(os.path.join(DATA, "cube_end.obj"), os.path.join(home, "fin.obj"))
            out = os.path.join(home, "sortie ñ", "cadre_%02d.obj")
            code, _, err = run([WINE, EXE, os.path.join(home, "début.obj"), os.path.join(home, "fin.obj"), "-n", 3,
                                "-o", out], work)
            self.assertEqual(code, 0, err)
            self.assertIn("wrote 3 frames", err)
            ref = os.path.join(work, "ref")
            subprocess.run([LINUX, os.path.join(DATA, "cube_start.obj"), os.path.join(DATA, "cube_end.obj"), "-n", "3",
                            "-o", os.path.join(ref, "f%02d.obj"), "-q"], check=True)
            for k in range(3):
                self.assertTrue(filecmp.cmp(out % k, os.path.join(ref, "f%02d.obj" % k), shallow=False))
            code, _, err = run([WINE, EXE, os.path.join(home, "début.obj"), os.path.join(home, "absent é.obj"), "-n", 3,
                                "-o", out], work)
            self.assertEqual(code, 1)
            self.assertIn("absent é.obj: no such file", err)
        finally:
            shutil.rmtree(work, ignore_errors=True)

    def test_backslashes_and_drive_letters(self):
        """Paths as a Windows user types them: a drive letter, backslashes, a frame pattern with a
        backslash, and a --frame-range: the frames land where asked, as Linux's."""
        work = tempfile.mkdtemp(prefix="pt-drive-")
        try:
            for name in ("cube_start.obj", "cube_end.obj"):
                shutil.copy(os.path.join(DATA, name), work)
            drive = "Z:" + work.replace("/", "\\")
            code, _, err = run([WINE, EXE, drive + "\\cube_start.obj", drive + "\\cube_end.obj", "-n", 12,
                                "--frame-range", "3:5", "-o", drive + "\\out dir\\f_%03d.obj"], work)
            self.assertEqual(code, 0, err)
            self.assertEqual(sorted(os.listdir(os.path.join(work, "out dir"))), ["f_003.obj", "f_004.obj", "f_005.obj"])
            code, _, err = run([WINE, EXE, "cube_start.obj", "cube_end.obj", "-n", 12, "-o", "rel\\sub\\anim.glb"], work)
            self.assertEqual(code, 0, err)
            ref = os.path.join(work, "ref")
            subprocess.run([LINUX, os.path.join(work, "cube_start.obj"), os.path.join(work, "cube_end.obj"), "-n", "12",
                            "--frame-range", "3:5", "-o", os.path.join(ref, "f_%03d.obj"), "-q"], check=True)
            subprocess.run([LINUX, os.path.join(work, "cube_start.obj"), os.path.join(work, "cube_end.obj"), "-n", "12",
                            "-o", os.path.join(ref, "anim.glb"), "-q"], check=True)
            for k in (3, 4, 5):
                self.assertTrue(filecmp.cmp(os.path.join(work, "out dir", "f_%03d.obj" % k),
                                            os.path.join(ref, "f_%03d.obj" % k), shallow=False))
            self.assertTrue(filecmp.cmp(os.path.join(work, "rel", "sub", "anim.glb"), os.path.join(ref, "anim.glb"),
                                        shallow=False))
        finally:
            shutil.rmtree(work, ignore_errors=True)

    @unittest.skipUnless(hasattr(os, "geteuid") and os.geteuid() == 0 and shutil.which("runuser"),
                         "needs root to run as another user")
    def test_the_same_output_twice_as_a_user(self):
        """tinygltf 2.7 on mingw makes the files it writes read-only: a second write must still work
        for a user who is not an administrator (Wine run as root would hide it)."""
        work = tempfile.mkdtemp(prefix="pt-user-")
        try:
            import pwd
            nobody = pwd.getpwnam("nobody")
            for name in ("cube_start.obj", "cube_end.obj"):
                shutil.copy(os.path.join(DATA, name), work)
            exe = os.path.join(work, "tween_cli.exe")
            shutil.copy(EXE, exe)
            for f in [work] + [os.path.join(work, n) for n in os.listdir(work)]:
                os.chown(f, nobody.pw_uid, nobody.pw_gid)  # Wine wants its prefix's parent to be the user's
            env = dict(os.environ, WINEPREFIX=os.path.join(work, "prefix"), HOME=work, WINEDEBUG="-all")
            for out in ("anim.glb", "anim.gltf", "f%d.obj", "anim.html"):
                for attempt in (1, 2):
                    code, _, err = run(["runuser", "-u", "nobody", "--", WINE, exe, "cube_start.obj", "cube_end.obj",
                                        "-n", 3, "-o", out, "-q"], work, env)
                    self.assertEqual(code, 0, "%s, write %d: %s" % (out, attempt, err))
                first = out % 0 if "%" in out else out
                self.assertTrue(os.stat(os.path.join(work, first)).st_mode & 0o200, first + " is read-only")
        finally:
            subprocess.run(["wineserver", "-k"], env=dict(os.environ, WINEPREFIX=os.path.join(work, "prefix")),
                           stdin=subprocess.DEVNULL, capture_output=True)
            shutil.rmtree(work, ignore_errors=True)


class Packages(unittest.TestCase):
    """The wheel, the add-on zip and Rhino's package that scripts/build-windows.sh writes."""
    DIST = os.path.join(ROOT, "dist", "windows")

    def wheel(self):
        found = [f for f in os.listdir(self.DIST) if f.endswith("-py3-none-win_amd64.whl")]
        self.assertEqual(len(found), 1, found)
        return os.path.join(self.DIST, found[0])

    def test_one_wheel_for_every_windows_python(self):
        import base64
        import hashlib
        import zipfile
        with zipfile.ZipFile(self.wheel()) as z:
            names = z.namelist()
            self.assertIn("posetween/posetween_c.dll", names)
            self.assertFalse([n for n in names if n.endswith((".so", ".pyd"))])
            record = [l.split(",") for l in z.read(next(n for n in names if n.endswith("RECORD"))).decode().split()]
            for name, digest, size in record:
                if not digest:
                    continue
                data = z.read(name)
                want = "sha256=" + base64.urlsafe_b64encode(hashlib.sha256(data).digest()).rstrip(b"=").decode()
                self.assertEqual((digest, int(size)), (want, len(data)), name)
            self.assertIn("Tag: py3-none-win_amd64", z.read(next(n for n in names if n.endswith("/WHEEL"))).decode())
        # pip takes it for any Windows CPython >= 3.9 (and refuses it here, on Linux)
        for version in ("3.9", "3.11", "3.13"):
            target = tempfile.mkdtemp(prefix="pt-wheel-")
            try:
                p = subprocess.run([sys.executable, "-m", "pip", "install", "-q", "--no-deps", "--platform", "win_amd64",
                                    "--python-version", version, "--only-binary=:all:", "--target", target,
                                    self.wheel()], capture_output=True, text=True)
                self.assertEqual(p.returncode, 0, p.stderr)
                self.assertTrue(os.path.exists(os.path.join(target, "posetween", "posetween_c.dll")))
            finally:
                shutil.rmtree(target, ignore_errors=True)

    def test_rhino_package(self):
        import zipfile
        found = [f for f in os.listdir(self.DIST) if f.endswith("-rh8-win.yak")]
        self.assertEqual(len(found), 1, found)
        with zipfile.ZipFile(os.path.join(self.DIST, found[0])) as z:
            names = z.namelist()
            manifest = z.read("manifest.yml").decode()
            for field in ("name: posetween", "version: ", "authors:", "description:", "url:", "keywords:"):
                self.assertIn(field, manifest)
            self.assertIn(os.path.basename(self.wheel()), names)
            self.assertIn("tween_component.py", names)
            self.assertIn("version: " + found[0].split("-")[1] + "\n", manifest)


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0], "-v"])

"""--schedule end to end: tween_cli on scenes of parts that must wait for
each other, leave along an axis (drawn out of a deep well first), cannot be freed, or tunnel through a wall
between two frames. The frames it writes are checked independently: the
boxes never rotate, so two of them overlap exactly when their bounding
boxes do (numpy), and the rings and pegs are checked against START.

Environment: TWEEN_CLI."""
import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

import numpy as np

sys.path.insert(0, os.path.dirname(__file__))
import meshfiles as mf  # noqa: E402
import schedule_scenes as sc  # noqa: E402

CLI = os.environ["TWEEN_CLI"]
QUICK = os.environ.get("SCHEDULE_QUICK") == "1"  # an unoptimised (sanitizer) build: no 64 boxes, no engine
ENGINE = "/usr/share/assimp/models/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb"  # assimp-testmodels
EXPLODE = os.path.join(os.path.dirname(__file__), "..", "..", "examples", "demos", "make_exploded_engine.py")


def run(*args):
    p = subprocess.run([CLI] + [str(a) for a in args], capture_output=True, text=True, timeout=600)
    return p.returncode, p.stdout, p.stderr


def frames_of(folder, n, read=None):
    """The frames written to folder (of n), or only those numbered in `read`."""
    return [mf.read_obj(os.path.join(folder, "f%03d.obj" % k))[0] for k in (range(n) if read is None else read)]


def box_gaps(frame, count, per=8):
    """The least separation (along the best axis) between any two of
    `count` axis-aligned boxes of `per` vertices each; negative: overlap."""
    lo = frame[: count * per].reshape(count, per, 3).min(1)
    hi = frame[: count * per].reshape(count, per, 3).max(1)
    gap = np.maximum(lo[:, None, :] - hi[None, :, :], lo[None, :, :] - hi[:, None, :]).max(2)
    np.fill_diagonal(gap, np.inf)
    return gap.min()


class schedule_case(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix="tween_schedule_test_")

    def tearDown(self):
        shutil.rmtree(self.dir, ignore_errors=True)

    def scene(self, make, *args):
        folder = os.path.join(self.dir, make.__name__)
        os.makedirs(folder, exist_ok=True)
        return make(folder, *args)

    def tween(self, keys, n, *options, out="frames", read=None):
        folder = os.path.join(self.dir, out)
        rc, stdout, err = run(*keys, "-n", n, "-o", os.path.join(folder, "f%03d.obj"), "--json", *options)
        self.assertEqual(rc, 0, err)
        return json.loads(stdout), frames_of(folder, n, read), err

    def assert_keys_exact(self, keys, frames):
        first = mf.read_obj(keys[0])[0]
        last = mf.read_obj(keys[-1])[0]
        diagonal = np.linalg.norm(first.max(0) - first.min(0))
        np.testing.assert_allclose(frames[0], first, rtol=0, atol=1e-6 * diagonal)
        np.testing.assert_allclose(frames[-1], last, rtol=0, atol=1e-6 * diagonal)


class waiting(schedule_case):
    def test_crossing_boxes_wait_no_longer_than_needed(self):
        keys = self.scene(sc.cross)
        _, together, _ = self.tween(keys, 61, out="together")
        self.assertLess(min(box_gaps(f, 2) for f in together), 0, "moving together, the boxes meet")
        report, frames, err = self.tween(keys, 61, "--schedule", "collision-free")
        s = report["schedule"]
        self.assertEqual(s["mode"], "collision-free")
        self.assertEqual(s["contacts"], [])
        self.assertEqual(s["contact_frames"], 0)
        self.assertEqual(s["together"]["contact_pairs"], 1)
        self.assertGreater(s["together"]["contact_frames"], 0)
        self.assertGreater(min(box_gaps(f, 2) for f in frames), 0)
        # One box waits until the other has crossed: the second starts once
        # the first's far face has passed (x = 1 at t = 1/3 of 6 units, plus
        # the clearance), so the shot is about 4/3 of one motion, no more.
        self.assertGreater(s["shot_ratio"][0], 4 / 3)
        self.assertLess(s["shot_ratio"][0], 4 / 3 + 0.05)
        self.assertFalse(any(p["lead_out"] for p in s["parts"]))
        self.assert_keys_exact(keys, frames)
        self.assertIn("--schedule collision-free: the shot is", err)

    def test_boxes_swapping_places_sidestep_in_one_motion(self):
        keys = self.scene(sc.swap)
        report, frames, _ = self.tween(keys, 61, "--schedule", "collision-free")
        s = report["schedule"]
        self.assertEqual(s["contacts"], [])
        self.assertEqual(s["shot_ratio"], [1.0])
        self.assertEqual(sum(p["lead_out"] for p in s["parts"]), 1)
        self.assertGreater(min(box_gaps(f, 2) for f in frames), 0)
        self.assert_keys_exact(keys, frames)

    def test_three_keys_every_key_exact(self):
        folder = os.path.join(self.dir, "three")
        os.makedirs(folder)
        a, f = sc.box((-3, 0, 0))
        b, _ = sc.box((0, -3, 0))
        keys = sc.keys(folder, [[("east", a, f), ("north", b, f)],
                                [("east", a + [6, 0, 0], f), ("north", b + [0, 6, 0], f)],
                                [("east", a, f), ("north", b, f)]])
        report, frames, _ = self.tween(keys, 61, "--schedule", "collision-free")
        s = report["schedule"]
        self.assertEqual(len(s["shot_ratio"]), 2)
        self.assertEqual(s["contact_frames"], 0)
        self.assertGreater(min(box_gaps(fr, 2) for fr in frames), 0)
        for k, frame in zip((0, 30, 60), keys):
            np.testing.assert_allclose(frames[k], mf.read_obj(frame)[0], rtol=0, atol=1e-9)
        for p in s["parts"]:
            self.assertEqual(len(p["start"]), 2)
            self.assertGreaterEqual(p["start"][1], 30)
            self.assertLessEqual(p["end"][0], 30)


class leaving(schedule_case):
    def test_peg_leaves_its_hole_along_its_axis(self):
        keys = self.scene(sc.peg, False)
        report, frames, _ = self.tween(keys, 31, "--schedule", "collision-free")
        s = report["schedule"]
        self.assertEqual(s["contacts"], [])
        self.assertEqual(s["shot_ratio"], [1.0])
        self.assertFalse(any(p["lead_out"] for p in s["parts"]))
        self.assertEqual(s["together"]["contact_pairs"], 0)

    def test_peg_that_turns_is_led_out_first(self):
        keys = self.scene(sc.peg, True)
        start = mf.read_obj(keys[0])[0]
        report, frames, _ = self.tween(keys, 41, "--schedule", "collision-free")
        s = report["schedule"]
        peg = next(p for p in s["parts"] if p["name"] == "peg")
        self.assertTrue(peg["lead_out"])
        self.assertEqual(s["contacts"], [])
        self.assertEqual(s["together"]["contact_pairs"], 1, "turning in place, it cuts the block")
        # During its lead-out the peg only slides: the same shape, moved.
        peg_start = start[96:]  # after the block's 96 vertices
        for k in range(1, 5):  # the lead-out takes the first quarter of the peg's window
            d = frames[k][96:] - peg_start
            np.testing.assert_allclose(d, np.broadcast_to(d[0], d.shape), rtol=0, atol=1e-5)  # floats
            self.assertGreater(np.linalg.norm(d[0]), 0.01, "it has started to slide")
        self.assert_keys_exact(keys, frames)

    def test_box_deep_in_a_well_is_drawn_out_before_it_turns(self):
        keys = self.scene(sc.well)
        report, frames, _ = self.tween(keys, 41, "--schedule", "collision-free")
        s = report["schedule"]
        box = next(p for p in s["parts"] if p["name"] == "box")
        self.assertTrue(box["lead_out"])
        self.assertEqual(s["not_freed"], [])
        self.assertEqual(s["contacts"], [])
        self.assertGreater(s["together"]["contact_pairs"], 0, "turning on its way out, it cuts the wall")
        # While any of it is below the rim (8 up), it is unturned in the
        # hole (radius 0.8); and it gets above the rim before it goes.
        wall = len(mf.read_obj(keys[0])[0]) - 8  # the box's 8 vertices come last
        for f in frames:
            b = f[wall:]
            if b[:, 2].min() < 8.0:
                self.assertLess(np.hypot(b[:, 0], b[:, 1]).max(), 0.8)
        self.assertTrue(any(f[wall:, 2].min() >= 8.0 for f in frames))
        self.assert_keys_exact(keys, frames)


class not_freed(schedule_case):
    def test_interlocked_rings_stay_and_are_named(self):
        keys = self.scene(sc.rings)
        start = mf.read_obj(keys[0])[0]
        report, frames, err = self.tween(keys, 11, "--schedule", "collision-free")
        s = report["schedule"]
        self.assertEqual(sorted(s["not_freed"]), ["ring_a", "ring_b"])
        blockers = {p["name"]: p["blockers"] for p in s["parts"]}
        self.assertEqual(blockers, {"ring_a": ["ring_b"], "ring_b": ["ring_a"]})
        for frame in frames:  # written as floats
            np.testing.assert_allclose(frame, start, rtol=0, atol=1e-6)
        self.assertIn("part 'ring_a' cannot move", err)
        self.assertIn("'ring_b'", err)
        self.assertEqual(len(report["warnings"]), 2)

    def test_strict_exits_1_and_writes_nothing(self):
        keys = self.scene(sc.rings)
        out = os.path.join(self.dir, "strict")
        rc, _, err = run(*keys, "-n", 11, "-o", os.path.join(out, "f%03d.obj"), "--schedule", "collision-free:strict")
        self.assertEqual(rc, 1)
        self.assertIn("ring_a", err)
        self.assertIn("collision-free:strict", err)
        self.assertFalse(os.path.exists(out) and os.listdir(out))


class certified(schedule_case):
    def test_tunnelling_box_is_caught_between_frames(self):
        keys = self.scene(sc.tunnel)
        # Two frames: the start and the end are clear of the wall, so a
        # check at the frames alone sees nothing.
        report, frames, _ = self.tween(keys, 2, "--schedule", "collision-free")
        self.assertGreater(min(box_gaps(f, 2) for f in frames), 0)
        s = report["schedule"]
        self.assertEqual(s["together"]["contact_frames"], 0)
        self.assertEqual(s["together"]["contact_pairs"], 1, "the certified check finds it between the frames")
        self.assertTrue(next(p for p in s["parts"] if p["name"] == "box")["lead_out"])
        self.assertEqual(s["contacts"], [])
        # Drawn densely, the planned motion keeps clear of the wall.
        _, dense, _ = self.tween(keys, 121, "--schedule", "collision-free", out="dense")
        self.assertGreater(min(box_gaps(f, 2) for f in dense), 0)

    @unittest.skipIf(QUICK, "minutes in an unoptimised build; the optimised build runs it")
    def test_64_boxes_grid_to_sphere(self):
        keys = self.scene(sc.grid_to_sphere, 64, 2.6)  # gaps of 1.6 between unit boxes
        _, together, _ = self.tween(keys, 41, out="together")
        self.assertLess(min(box_gaps(f, 64) for f in together), 0)
        report, frames, _ = self.tween(keys, 41, "--schedule", "collision-free")
        s = report["schedule"]
        self.assertEqual(s["contacts"], [])
        self.assertEqual(s["not_freed"], [])
        self.assertGreater(s["together"]["contact_frames"], 0)
        self.assertGreater(min(box_gaps(f, 64) for f in frames), 0)
        # 1.91 (asked: 2); 2.43 while a travel bound within a chord was the
        # whole chord's (a pair passing closer than that waited).
        self.assertLessEqual(s["shot_ratio"][0], 2.0)
        self.assert_keys_exact(keys, frames)


class exempt_depth(schedule_case):
    """A pair touching in a key pose may keep touching while one of them is
    still in that pose, but not get deeper: a unit box resting on a slab
    that stays (the box's 8 vertices come after the slab's 8)."""

    def test_box_pushed_into_the_slab_stays_and_is_named(self):
        keys = self.scene(sc.sink, "in")
        start = mf.read_obj(keys[0])[0]
        report, frames, err = self.tween(keys, 21, "--schedule", "collision-free")
        s = report["schedule"]
        # Moving at once, the box sinks into the slab it touched: contact,
        # between the frames and at them.
        self.assertEqual(s["together"]["contact_pairs"], 1)
        self.assertGreater(s["together"]["contact_frames"], 0)
        self.assertEqual([sorted(e["parts"]) for e in s["exempt"]["start"]], [["box", "slab"]])
        self.assertEqual(s["not_freed"], ["box"])
        self.assertEqual({p["name"]: p["blockers"] for p in s["parts"]}["box"], ["slab"])
        self.assertIn("part 'box' cannot move", err)
        for frame in frames:
            np.testing.assert_allclose(frame, start, rtol=0, atol=1e-6)
        self.assertEqual(s["contacts"], [])

    def test_box_slid_along_the_slab_or_lifted_off_it_moves_at_once(self):
        for how in ("along", "up"):
            keys = self.scene(sc.sink, how)
            report, frames, _ = self.tween(keys, 21, "--schedule", "collision-free", out=how)
            s = report["schedule"]
            self.assertEqual(s["together"]["contact_pairs"], 0, how)
            self.assertEqual((s["contacts"], s["not_freed"], s["shot_ratio"]), ([], [], [1.0]), how)
            self.assertFalse(any(p["lead_out"] for p in s["parts"]), how)
            if how == "along":  # on the slab all the way (its plain motion, no lift)
                for frame in frames:
                    self.assertAlmostEqual(frame[8:, 2].min(), 0.0, places=5)
            self.assert_keys_exact(keys, frames)


class engine(schedule_case):
    @unittest.skipIf(QUICK or not os.path.exists(ENGINE), "a minute unoptimised; needs Debian's assimp-testmodels")
    def test_exploded_engine_never_touches_and_keeps_its_keys(self):
        end = os.path.join(self.dir, "exploded.glb")
        subprocess.run([sys.executable, EXPLODE, ENGINE, end], check=True)
        # 11 frames, only the first and the last read (a quarter of a million
        # vertices each).
        report, frames, _ = self.tween([ENGINE, end], 11, "--schedule", "collision-free", read=(0, 10))
        s = report["schedule"]
        self.assertEqual((s["contacts"], s["contact_frames"]), ([], 0))
        self.assertGreater(s["together"]["contact_frames"], 7)
        self.assertGreater(len(s["exempt"]["start"]), 100, "an assembly's parts touch")
        self.assertLessEqual(s["shot_ratio"][0], 3.0)
        self.assertTrue(any(p["lead_out"] for p in s["parts"]))
        # Every part at its key pose in the first and the last frame, as the
        # unscheduled motion has them (exact there); in the last, a part not
        # freed is still at START (the frames are one mesh: by vertex).
        _, together, _ = self.tween([ENGINE, end], 11, out="together", read=(0, 10))
        diagonal = np.linalg.norm(together[0].max(0) - together[0].min(0))
        np.testing.assert_allclose(frames[0], together[0], rtol=0, atol=1e-6 * diagonal)
        to_end = np.linalg.norm(frames[-1] - together[-1], axis=1)
        to_start = np.linalg.norm(frames[-1] - together[0], axis=1)
        self.assertLess(np.minimum(to_end, to_start).max(), 1e-6 * diagonal)
        self.assertGreater((to_end < 1e-6 * diagonal).mean(), 0.5)
        self.assertEqual((to_end > 1e-6 * diagonal).any(), bool(s["not_freed"]))


class stagger_and_errors(schedule_case):
    def test_stagger_frames_and_seconds(self):
        keys = self.scene(sc.cross)
        report, frames, _ = self.tween(keys, 31, "--schedule", "stagger:10", "--order", "name")
        parts = {p["name"]: p for p in report["schedule"]["parts"]}
        self.assertEqual((parts["east"]["start"], parts["east"]["end"]), ([0.0], [20.0]))
        self.assertEqual((parts["north"]["start"], parts["north"]["end"]), ([10.0], [30.0]))
        self.assert_keys_exact(keys, frames)
        seconds, _, _ = self.tween(keys, 31, "--schedule", "stagger:0.5s", "--fps", 20, "--order", "name", out="s")
        self.assertEqual(seconds["schedule"]["parts"], report["schedule"]["parts"])
        order = os.path.join(self.dir, "order.txt")
        with open(order, "w") as f:
            f.write("# north first\nnorth\n\neast\n")
        by_file, _, _ = self.tween(keys, 31, "--schedule", "stagger:10", "--order", order, out="o")
        self.assertEqual(next(p for p in by_file["schedule"]["parts"] if p["name"] == "north")["start"], [0.0])

    def test_together_is_byte_for_byte_todays(self):
        # The default and --schedule together write the same bytes, and
        # that is today's motion: every part at once over the whole shot
        # (the crossing boxes translate, so frame k is START + k / 19 of
        # the way, exactly, for every part at every frame).
        keys = self.scene(sc.cross)
        outs = []
        for i, extra in enumerate(([], ["--schedule", "together"])):
            path = os.path.join(self.dir, "a%d.glb" % i)
            rc, _, err = run(*keys, "-n", 20, "-o", path, *extra)
            self.assertEqual(rc, 0, err)
            outs.append(open(path, "rb").read())
        self.assertEqual(outs[0], outs[1])
        folder = os.path.join(self.dir, "together")
        rc, _, err = run(*keys, "-n", 20, "-o", os.path.join(folder, "f%03d.obj"), "--schedule", "together")
        self.assertEqual(rc, 0, err)
        first, last = mf.read_obj(keys[0])[0], mf.read_obj(keys[1])[0]
        for k, frame in enumerate(frames_of(folder, 20)):
            np.testing.assert_allclose(frame, first + (last - first) * k / 19, rtol=0, atol=1e-5)

    def fails(self, code, keys, *options, says=()):
        out = os.path.join(self.dir, "bad")
        rc, stdout, err = run(*keys, "-n", 31, "-o", os.path.join(out, "f%03d.obj"), *options)
        self.assertEqual(rc, code, err)
        for s in says:
            self.assertIn(s, err)
        said = [line for line in err.splitlines() if line.startswith(("tween_cli: error", "tween_cli: usage"))]
        self.assertEqual(len(said), 1, err)  # one reason (after any progress lines)
        self.assertFalse(os.path.exists(out) and os.listdir(out), "no output")

    def test_errors(self):
        keys = self.scene(sc.cross)
        single = os.path.join(self.dir, "single")
        os.makedirs(single)
        v, f = sc.box((0, 0, 0))
        one = sc.keys(single, [[("only", v, f)], [("only", v + 1, f)]])
        self.fails(2, one, "--schedule", "collision-free", says=["is one part", "key0.obj"])
        self.fails(2, one, "--schedule", "stagger:2", "--parts", "whole", says=["is one part"])
        self.fails(2, keys, "--schedule", "sideways", says=["--schedule: 'sideways' is not together"])
        self.fails(2, keys, "--schedule", "stagger:-1", says=["--schedule"])
        self.fails(2, keys, "--schedule", "stagger:30", says=["raise -n or lower the delay"])
        self.fails(2, keys, "--schedule", "collision-free", "--clearance", "-1", says=["--clearance"])
        self.fails(2, keys, "--schedule", "collision-free", "--clearance", "0", says=["--clearance must be", "> 0"])
        missing = os.path.join(self.dir, "no_such_order.txt")
        self.fails(1, keys, "--schedule", "stagger:1", "--order", missing, says=[missing])
        partial = os.path.join(self.dir, "partial.txt")
        with open(partial, "w") as fh:
            fh.write("east\nwest\n")
        self.fails(2, keys, "--schedule", "stagger:1", "--order", partial, says=["no part is named 'west'"])
        with open(partial, "w") as fh:
            fh.write("east\n")
        self.fails(2, keys, "--schedule", "stagger:1", "--order", partial, says=["part 'north' is not listed"])


if __name__ == "__main__":
    unittest.main()

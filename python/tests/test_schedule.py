"""--schedule from Python: tween's, Plan's and Plan.from_scenes' schedule keywords,
against tween_cli's report and an independent check of the poses (axis-aligned
boxes that never turn overlap exactly when their bounding boxes do)."""
import os
import sys

import numpy as np
import pytest

import posetween as pt
from conftest import ROOT, run_cli

sys.path.insert(0, os.path.join(ROOT, "tests", "cli"))
import schedule_scenes as sc  # noqa: E402

# Debian has no Windows FCL: the Windows build refuses stagger and collision-free
# (test_windows_says_why); everything else here needs them.
windows = sys.platform == "win32"
needs_fcl = pytest.mark.skipif(windows, reason="the Windows build has no FCL (docs/schedule.md)")


def gaps(frames, count=2, per=8):
    """The least separation of `count` boxes of `per` vertices, per frame."""
    f = frames[:, : count * per].reshape(len(frames), count, per, 3)
    lo, hi = f.min(2), f.max(2)
    g = np.maximum(lo[:, :, None] - hi[:, None, :], lo[:, None, :] - hi[:, :, None]).max(3)
    g[:, np.arange(count), np.arange(count)] = np.inf
    return g.min((1, 2))


def crossing_poses():
    a, f = sc.box((-3, 0, 0))
    b, _ = sc.box((0, -3, 0))
    start = np.concatenate([a, b])
    end = np.concatenate([a + [6, 0, 0], b + [0, 6, 0]])
    faces = np.array(f + [[i + 8 for i in t] for t in f])
    return start, end, faces


@needs_fcl
def test_plan_collision_free_keeps_boxes_apart():
    start, end, _ = crossing_poses()
    labels = np.repeat([0, 1], 8)
    together = pt.Plan([start, end], frames=61, parts=labels)
    assert "schedule" not in together.report
    assert gaps(together.positions_at(np.arange(61.0))).min() < 0
    plan = pt.Plan([start, end], frames=61, parts=labels, schedule="collision-free")
    s = plan.report["schedule"]
    assert s["contacts"] == [] and s["together"]["contact_pairs"] == 1
    # Densely, between the frames too: the schedule is certified, not sampled.
    assert gaps(plan.positions_at(np.linspace(0, 60, 601))).min() > 0
    np.testing.assert_allclose(plan.positions_at([0.0, 60.0]), [start, end], rtol=0, atol=1e-12)
    assert 4 / 3 < s["shot_ratio"][0] < 4 / 3 + 0.05


@needs_fcl
def test_from_scenes_and_tween_agree(tmp_path, tween_cli):
    start, end, faces = crossing_poses()
    scenes = [{"vertices": v, "face_sizes": np.full(len(faces), 3), "face_indices": faces.reshape(-1),
               "parts": [("east", np.arange(8), np.arange(12)), ("north", np.arange(8, 16), np.arange(12, 24))]}
              for v in (start, end)]
    plan = pt.Plan.from_scenes(scenes, frames=31, schedule="stagger:10", order="name")
    timing = {p["name"]: (p["start"], p["end"]) for p in plan.report["schedule"]["parts"]}
    assert timing == {"east": ([0.0], [20.0]), "north": ([10.0], [30.0])}
    keys = sc.cross(str(tmp_path))
    report = pt.tween(keys, str(tmp_path / "f%02d.obj"), frames=31, schedule="stagger:10", order="name")
    assert report["schedule"]["parts"] == plan.report["schedule"]["parts"]
    code, _, err = run_cli(tween_cli, *keys, "-n", 31, "-o", tmp_path / "c%02d.obj", "--schedule", "stagger:10",
                           "--order", "name")
    assert code == 0, err
    for k in (0, 15, 30):
        assert (tmp_path / ("f%02d.obj" % k)).read_bytes() == (tmp_path / ("c%02d.obj" % k)).read_bytes()


@needs_fcl
def test_bad_schedule_is_a_usage_error(tmp_path):
    start, end, _ = crossing_poses()
    with pytest.raises(pt.UsageError, match="--schedule: 'sideways' is not together"):
        pt.Plan([start, end], frames=10, parts=np.repeat([0, 1], 8), schedule="sideways")
    with pytest.raises(pt.UsageError, match="nothing to schedule"):
        pt.Plan([start, start + 1], frames=10, schedule="collision-free")  # one part
    keys = sc.rings(str(tmp_path))
    with pytest.raises(pt.Error, match="ring_a"):
        pt.tween(keys, str(tmp_path / "r%02d.obj"), frames=5, schedule="collision-free:strict")
    assert not list(tmp_path.glob("r*.obj"))


@pytest.mark.skipif(not windows, reason="Windows only")
def test_windows_says_why():
    start, end, _ = crossing_poses()
    with pytest.raises(pt.UsageError, match="no FCL"):
        pt.Plan([start, end], frames=10, parts=np.repeat([0, 1], 8), schedule="collision-free")

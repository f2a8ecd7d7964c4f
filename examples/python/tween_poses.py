"""posetween from Python: the maths on arrays, then the whole job on files.

    python examples/python/tween_poses.py OUT_FOLDER

Checked by mypy against the package's type stubs (scripts/test.sh)."""
import os
import sys

import numpy as np

import posetween as pt


def main(out: str) -> int:
    here = os.path.dirname(os.path.abspath(__file__))
    start = os.path.join(here, "..", "data", "cube_start.obj")
    end = os.path.join(here, "..", "data", "cube_end.obj")

    a = pt.read(start).vertices
    b = pt.read(end).vertices
    fit = pt.fit_rigid(a, b)
    print("rotation %.3f rad, translation %s, rms %.2g" % (2 * np.arccos(min(1.0, abs(fit.quaternion[3]))),
                                                           np.round(fit.translation, 3), fit.rms))
    frames = pt.animate([a, b], frames=24, ease="in-out")
    print("frames", frames.shape, "last equals END:", bool(np.array_equal(frames[-1], b)))

    path = pt.Path(np.stack([np.eye(4), fit.matrix]), np.array([0.0, 1.0]), pivot=a.mean(axis=0))
    half: np.ndarray = path(0.5)
    print("half way:\n", np.round(half, 3))

    report = pt.tween([start, end], os.path.join(out, "frame_%02d.obj"), frames=24, ease="in-out")
    print("wrote", len(report["outputs"]), "files, status", report["status"])
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "out/python"))

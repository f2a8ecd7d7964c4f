"""posetween's smooth rotation path against scipy's RotationSpline, the
construction it follows, on random and adversarial keys.

scipy stops its fixed-point iteration after 10 steps (RotationSpline.MAX_ITER)
without saying whether it converged; posetween iterates Newton's method to
convergence. The reference here is scipy's own code with MAX_ITER raised and
TOL tightened so that it converges too; the gap to scipy as shipped is
printed, not asserted. Usage: path_scipy.py PATH_SAMPLES_EXECUTABLE"""
import subprocess
import sys
import unittest

import numpy as np
from scipy.spatial.transform import Rotation, RotationSpline

EXE = sys.argv.pop(1) if len(sys.argv) > 1 else None


def run(times, rotations, samples):
    lines = ["ends chord"]
    lines += ["key %.17g %.17g %.17g %.17g %.17g" % (t, *q) for t, q in zip(times, rotations.as_quat())]
    lines += ["sample %.17g" % t for t in samples]
    out = subprocess.run([EXE], input="\n".join(lines), capture_output=True, text=True, check=True).stdout
    rows = [l.split() for l in out.splitlines() if l.startswith("rotation")]
    data = np.array([[float(x) for x in r[1:]] for r in rows])
    return Rotation.from_quat(data[:, 1:5]), data[:, 5:8]


def converged_spline(times, rotations):
    saved = RotationSpline.MAX_ITER, RotationSpline.TOL
    RotationSpline.MAX_ITER, RotationSpline.TOL = 1000, 1e-15
    try:
        return RotationSpline(times, rotations)
    finally:
        RotationSpline.MAX_ITER, RotationSpline.TOL = saved


class against_scipy(unittest.TestCase):
    def check(self, times, rotations, name):
        samples = np.linspace(times[0], times[-1], 397)
        ours, rate = run(times, rotations, samples)
        ref = converged_spline(times, rotations)
        angle = (ref(samples).inv() * ours).magnitude().max()
        rate_err = np.abs(ref(samples, 1) - rate).max() / (1 + np.abs(rate).max())
        shipped = (RotationSpline(times, rotations)(samples).inv() * ours).magnitude().max()
        print("%s: %.2e rad from converged scipy (rate %.2e relative); scipy as shipped is %.2e rad off"
              % (name, angle, rate_err, shipped))
        self.assertLessEqual(angle, 1e-8)
        self.assertLessEqual(rate_err, 1e-8)

    def test_random_keys(self):
        rng = np.random.default_rng(7)
        for trial in range(5):
            n = int(rng.integers(3, 12))
            times = np.cumsum(rng.uniform(0.2, 3, n))
            self.check(times, Rotation.random(n, random_state=int(rng.integers(1 << 30))), "random %d" % trial)

    def test_small_steps(self):
        rng = np.random.default_rng(8)
        steps = Rotation.from_rotvec(rng.normal(0, 0.2, (9, 3)))
        rots = [Rotation.identity()]
        for s in steps:
            rots.append(rots[-1] * s)
        self.check(np.cumsum(rng.uniform(0.5, 1.5, 10)), Rotation.concatenate(rots), "small steps")

    def test_near_half_turns_and_uneven_times(self):
        rng = np.random.default_rng(9)
        rots = [Rotation.random(random_state=1)]
        for _ in range(6):
            axis = rng.normal(size=3)
            rots.append(rots[-1] * Rotation.from_rotvec(axis / np.linalg.norm(axis) * (np.pi - 1e-3)))
        self.check(np.array([0, 0.01, 3, 3.2, 9, 9.05, 20.0]), Rotation.concatenate(rots), "near half turns")


if __name__ == "__main__":
    unittest.main(verbosity=2)

"""The assignment solver (scene/src/match/assignment.cpp) and --match-parts
nearest against scipy's linear_sum_assignment, on random, tied, sparse,
infeasible and geometric problems; the parts' "same shape" rule against a
Kabsch fit of its own. Totals are compared (ties make several pairings
optimal), to 1e-9 of the largest cost. Usage:
assignment_scipy.py ASSIGNMENT_SAMPLES_EXECUTABLE"""
import subprocess
import sys
import unittest

import numpy as np
from scipy.optimize import linear_sum_assignment
from scipy.spatial.transform import Rotation

EXE = sys.argv.pop(1) if len(sys.argv) > 1 else None


def run(text):
    out = subprocess.run([EXE], input=text, capture_output=True, text=True, check=True).stdout.split()
    return None if out[0] == "none" else np.array([int(x) for x in out[1:]])


def solve_dense(cost, per_row=16):
    n = len(cost)
    rows = [" ".join("inf" if not np.isfinite(c) else repr(float(c)) for c in r) for r in cost]
    return run("dense %d %d\n%s\n" % (n, per_row, "\n".join(rows)))


def reference(cost):
    """scipy's optimum (forbidden pairs as +inf), or None if infeasible."""
    try:
        r, c = linear_sum_assignment(cost)
    except ValueError:  # "cost matrix is infeasible"
        return None
    return cost[r, c].sum()


def kabsch_rms(a, b):
    a, b = a - a.mean(0), b - b.mean(0)
    u, s, vt = np.linalg.svd(a.T @ b)
    d = np.sign(np.linalg.det(u @ vt))
    r = u @ np.diag([1, 1, d]) @ vt
    return np.sqrt(np.mean(np.sum((a @ r - b) ** 2, axis=1)))


class dense(unittest.TestCase):
    def check(self, cost, per_row=16):
        want = reference(cost)
        got = solve_dense(cost, per_row)
        if want is None:
            self.assertIsNone(got)
            return
        self.assertIsNotNone(got)
        self.assertEqual(sorted(got), list(range(len(cost))))  # a permutation
        total = cost[np.arange(len(cost)), got].sum()
        self.assertTrue(np.isfinite(total))
        scale = np.max(np.abs(cost[np.isfinite(cost)]))
        self.assertAlmostEqual(total, want, delta=1e-9 * scale * len(cost))

    def test_random(self):
        rng = np.random.default_rng(1)
        for n in (1, 2, 3, 5, 17, 40, 120):
            for per_row in (2, 16):
                self.check(rng.random((n, n)) * 100, per_row)

    def test_ties(self):
        rng = np.random.default_rng(2)
        for n in (4, 30, 90):
            self.check(rng.integers(0, 3, (n, n)).astype(float), 2)
            self.check(np.zeros((n, n)), 2)

    def test_sparse_and_infeasible(self):
        rng = np.random.default_rng(3)
        feasible = infeasible = 0
        for trial in range(40):
            n = int(rng.integers(2, 60))
            cost = rng.random((n, n)) * 10
            cost[rng.random((n, n)) < rng.uniform(0.5, 0.97)] = np.inf
            feasible += reference(cost) is not None
            infeasible += reference(cost) is None
            self.check(cost, int(rng.integers(2, 8)))
        self.assertGreater(feasible, 5)
        self.assertGreater(infeasible, 5)

    def test_geometric_far_from_origin(self):
        """Euclidean costs between far-apart sets: flat, nearly tied."""
        rng = np.random.default_rng(4)
        a = rng.normal(size=(150, 3)) + 1e6
        b = rng.normal(size=(150, 3)) * 3 + [1e6 + 50, 0, 0]
        self.check(np.linalg.norm(a[:, None] - b[None], axis=2), 4)


def triangle(kind, rng):
    """One of a few triangles (kind 3: kind 0 mirrored, not congruent to it)."""
    base = {0: [[0, 0, 0], [2, 0, 0], [0, 1, 0]], 1: [[0, 0, 0], [1, 0, 0], [0, 1, 0]],
            2: [[0, 0, 0], [3, 0, 0], [1, 2, 0]], 3: [[0, 0, 0], [0, 1, 0], [2, 0, 0]]}[kind]
    return np.array(base, dtype=float)


class parts(unittest.TestCase):
    def problem(self, n, rng, noise=0.0, offset=0.0):
        kinds = rng.integers(0, 4, n)
        a = [triangle(k, rng) @ Rotation.random(random_state=rng).as_matrix().T + rng.uniform(-50, 50, 3) + offset
             for k in kinds]
        perm = rng.permutation(n)
        b = [triangle(kinds[p], rng) @ Rotation.random(random_state=rng).as_matrix().T + rng.uniform(-50, 50, 3) + offset
             + rng.normal(size=(3, 3)) * noise for p in perm]
        return a, b

    def check(self, a, b, tolerance):
        n = len(a)
        lines = ["parts %d %r" % (n, tolerance)] + [" ".join(repr(float(x)) for x in t.ravel()) for t in a + b]
        got = run("\n".join(lines) + "\n")
        cost = np.full((n, n), np.inf)
        for i in range(n):
            for j in range(n):
                if kabsch_rms(a[i], b[j]) <= tolerance:
                    cost[i, j] = np.linalg.norm(b[j].mean(0) - a[i].mean(0))
        want = reference(cost)
        if want is None:
            self.assertIsNone(got)
            return
        self.assertIsNotNone(got)
        self.assertEqual(sorted(got), list(range(n)))
        total = cost[np.arange(n), got].sum()
        self.assertTrue(np.isfinite(total), "a pair of different shapes")
        self.assertAlmostEqual(total, want, delta=1e-9 * np.max(cost[np.isfinite(cost)]) * n)

    def test_shapes_and_mirror_images(self):
        rng = np.random.default_rng(5)
        for n in (1, 3, 50, 200):
            self.check(*self.problem(n, rng), 1e-6)

    def test_far_from_origin(self):
        rng = np.random.default_rng(6)
        self.check(*self.problem(120, rng, offset=1e6), 1e-5)

    def test_noise_near_the_tolerance(self):
        """Noise of the order of the tolerance: pairs decided one by one."""
        rng = np.random.default_rng(7)
        for tolerance in (0.02, 0.05, 0.1):
            self.check(*self.problem(80, rng, noise=0.04), tolerance)

    def test_no_complete_pairing_is_refused(self):
        rng = np.random.default_rng(8)
        a, b = self.problem(20, rng)
        b[0] = triangle(2, rng) * 1.5 + 7  # a shape START does not have
        n = len(a)
        lines = ["parts %d 1e-6" % n] + [" ".join(repr(float(x)) for x in t.ravel()) for t in a + b]
        out = subprocess.run([EXE], input="\n".join(lines) + "\n", capture_output=True, text=True, check=True).stdout
        self.assertTrue(out.startswith("none pose.gltf: "), out)


class one_shape(unittest.TestCase):
    """Every part congruent: pair_points, whose auction starts from the
    prices of the same problem over groups of 4 (two levels above 1,024
    parts, one above 256)."""

    def check(self, a, b):
        tri = triangle(0, None)
        lines = ["parts %d 1e-6" % len(a)] + [" ".join(repr(float(x)) for x in (tri - tri.mean(0) + p).ravel())
                                               for p in np.vstack([a, b])]
        got = run("\n".join(lines) + "\n")
        self.assertEqual(sorted(got), list(range(len(a))))
        cost = np.linalg.norm(a[:, None] - b[None], axis=2)
        r, c = linear_sum_assignment(cost)
        want = cost[r, c].sum()
        self.assertAlmostEqual(cost[np.arange(len(a)), got].sum(), want, delta=1e-9 * cost.max() * len(a))

    def test_grid_onto_a_far_sphere(self):
        """The sphere demo's shape of problem: nearly tied everywhere."""
        rng = np.random.default_rng(9)
        a = np.stack(np.meshgrid(*[np.arange(11.0)] * 3), -1).reshape(-1, 3)[:1100] * 2.0
        d = rng.normal(size=(1100, 3))
        self.check(a, d / np.linalg.norm(d, axis=1)[:, None] * 30 + [80, 0, 0])

    def test_a_grid_moved_along_its_rows(self):
        """Exact ties: many pairings cost the same."""
        a = np.stack(np.meshgrid(*[np.arange(9.0)] * 3), -1).reshape(-1, 3)[:600]
        self.check(a, a + [3, 0, 0])

    def test_far_from_origin(self):
        rng = np.random.default_rng(10)
        a = rng.uniform(-20, 20, size=(600, 3)) + 1e6
        self.check(a, rng.normal(size=(600, 3)) * 5 + [1e6 + 60, 1e6, 1e6])


if __name__ == "__main__":
    unittest.main()

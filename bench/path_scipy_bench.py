#!/usr/bin/env python3
"""scipy's RotationSpline beside posetween's smooth path, on the same kind of
keys as bench/path_bench.cpp (10,000 random steps of up to 1.5 rad at
uneven times): building the spline and evaluating it at one time. scipy's
build is timed as shipped (10 fixed-point iterations, converged or not)
and iterated to convergence; its evaluation is timed per call on one time
and per time on a batch of 4096 (numpy's best case).

    bench/path_scipy_bench.py BUILD/bench/path_bench

Runs path_bench in the same invocation and prints one Markdown table."""
import json
import subprocess
import sys
import timeit

import numpy as np
from scipy.spatial.transform import Rotation, RotationSpline


def keys(n, seed=42):
    rng = np.random.default_rng(seed)
    axes = rng.uniform(-1, 1, (n, 3))
    axes /= np.linalg.norm(axes, axis=1)[:, None]
    steps = Rotation.from_rotvec(axes * rng.uniform(-1.5, 1.5, n)[:, None])
    q = [Rotation.identity()]
    for s in steps[1:]:
        q.append(q[-1] * s)
    times = np.concatenate([[0], np.cumsum(1 + 0.9 * rng.uniform(-1, 1, n - 1))])
    return times, Rotation.concatenate(q)


def best(f, number, repeat=5):
    return min(timeit.repeat(f, number=number, repeat=repeat)) / number


def main():
    exe = sys.argv[1]
    out = subprocess.run([exe, "--benchmark_format=json", "--benchmark_min_time=0.3",
                          "--benchmark_filter=build/smooth/10000|evaluate/smooth/10000|evaluate_velocity"],
                         check=True, capture_output=True, text=True).stdout
    ours = {b["name"]: b["real_time"] * {"ns": 1e-9, "us": 1e-6, "ms": 1e-3}[b["time_unit"]]
            for b in json.loads(out)["benchmarks"]}
    times, rots = keys(10000)
    build_shipped = best(lambda: RotationSpline(times, rots), 1, 3)
    saved = RotationSpline.MAX_ITER, RotationSpline.TOL
    RotationSpline.MAX_ITER, RotationSpline.TOL = 1000, 1e-13
    build_converged = best(lambda: RotationSpline(times, rots), 1, 3)
    RotationSpline.MAX_ITER, RotationSpline.TOL = saved
    spline = RotationSpline(times, rots)
    t1 = np.array([times[-1] * 0.37])
    one = best(lambda: spline(t1), 200)
    batch = np.random.default_rng(7).uniform(times[0], times[-1], 4096)
    per = best(lambda: spline(batch), 5) / len(batch)
    rate = best(lambda: spline(batch, 1), 5) / len(batch)
    rows = [
        ("build, 10,000 keys", ours["build/smooth/10000"], build_shipped, "as shipped (10 iterations)"),
        ("build, 10,000 keys, converged", ours["build/smooth/10000"], build_converged, "MAX_ITER 1000, TOL 1e-13"),
        ("one evaluation", ours["evaluate/smooth/10000"], one, "one time per call"),
        ("one evaluation, batched", ours["evaluate/smooth/10000"], per, "4096 times per call"),
        ("angular velocity, batched", ours["evaluate_velocity/10000"], rate, "4096 times per call"),
    ]

    def fmt(s):
        return "%.3g ms" % (s * 1e3) if s >= 1e-4 else "%.0f ns" % (s * 1e9) if s < 1e-6 else "%.3g us" % (s * 1e6)

    print("| | posetween | scipy RotationSpline | scipy / posetween | scipy run |")
    print("|---|---:|---:|---:|---|")
    for name, a, b, note in rows:
        print("| %s | %s | %s | %.1fx | %s |" % (name, fmt(a), fmt(b), b / a, note))


if __name__ == "__main__":
    main()

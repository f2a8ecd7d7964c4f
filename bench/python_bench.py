#!/usr/bin/env python3
"""The Python package against what a Python user would write instead, in one run.

    .venv/bin/python bench/python_bench.py [--fit-bench build/test/bench/fit_bench]

1. posetween.fit_rigid against the numpy Kabsch a user would write (centroids,
   covariance, SVD, reflection fix), at N = 8 and N = 1e6, float64; and
   fit_rigid_batch of 10,000 sets of 8 points against numpy's batched Kabsch
   (one np.linalg.svd on the (B, 3, 3) stack).
2. posetween.fit_rigid against the C++ call (fit_bench's bm_posetween<double>
   at N = 1e6, Google Benchmark, run from here), as a ratio.
3. posetween.tween against tween_cli on the same job (the dragon of
   bench/cli_bench.py, 100,250 vertices, 30 OBJ frames), run in turn, the
   median of the pairs' ratios: tween in this process, tween_cli as a
   process of its own (its start-up included).
Times are the median of repeated calls (timeit, 7 repeats)."""
import argparse
import json
import subprocess
import timeit

import numpy as np

import posetween as pt


def kabsch(a, b):
    ca, cb = a.mean(axis=0), b.mean(axis=0)
    h = (a - ca).T @ (b - cb)
    u, _, vt = np.linalg.svd(h)
    d = np.sign(np.linalg.det(vt.T @ u.T))
    r = vt.T @ np.diag([1.0, 1.0, d]) @ u.T
    t = cb - r @ ca
    rms = np.sqrt(np.mean(np.sum((a @ r.T + t - b) ** 2, axis=1)))
    return r, t, rms


def kabsch_batch(a, b):
    """The numpy Kabsch of B sets at once: (B, 3, 3) covariances, one stacked SVD."""
    ca, cb = a.mean(axis=1, keepdims=True), b.mean(axis=1, keepdims=True)
    h = np.einsum("bni,bnj->bij", a - ca, b - cb)
    u, _, vt = np.linalg.svd(h)
    v, ut = vt.transpose(0, 2, 1), u.transpose(0, 2, 1)
    d = np.sign(np.linalg.det(v @ ut))
    v[:, :, 2] *= d[:, None]
    r = v @ ut
    t = cb[:, 0] - np.einsum("bij,bj->bi", r, ca[:, 0])
    rms = np.sqrt(np.mean(np.sum((np.einsum("bij,bnj->bni", r, a) + t[:, None] - b) ** 2, axis=2), axis=1))
    return r, t, rms


def batch_against_numpy(rng, sets=10000, n=8):
    """fit_rigid_batch against numpy's stacked-SVD Kabsch (and, for a package without
    the batched call, a Python loop of fit_rigid)."""
    a = rng.uniform(-1, 1, size=(sets, n, 3))
    q = np.linalg.qr(rng.normal(size=(sets, 3, 3)))[0]
    q *= np.sign(np.linalg.det(q))[:, None, None]
    b = np.einsum("bij,bnj->bni", q, a) + rng.normal(size=(sets, 1, 3)) + rng.normal(size=a.shape) * 1e-3
    tn = median_time(lambda: kabsch_batch(a, b), 3)
    if hasattr(pt, "fit_rigid_batch"):
        assert np.allclose(pt.fit_rigid_batch(a, b).rotation, kabsch_batch(a, b)[0], atol=1e-9)
        tp, what = median_time(lambda: pt.fit_rigid_batch(a, b), 3), "posetween.fit_rigid_batch"
    else:
        tp, what = median_time(lambda: [pt.fit_rigid(x, y) for x, y in zip(a, b)], 1), "a loop of posetween.fit_rigid"
    print("%d sets of %d points: %s %10.2f ms   numpy batched Kabsch %10.2f ms   ratio %.1fx"
          % (sets, n, what, tp * 1e3, tn * 1e3, tn / tp))


def median_time(f, number):
    runs = timeit.repeat(f, number=number, repeat=7)
    return float(np.median(runs)) / number


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--fit-bench", help="fit_bench from a -DPOSETWEEN_BUILD_BENCHMARKS=ON build")
    ap.add_argument("--tween-cli", help="tween_cli, for the end-to-end comparison")
    ap.add_argument("--runs", type=int, default=5)
    args = ap.parse_args()
    rng = np.random.default_rng(1)
    rows = []
    for n, number in ((8, 20000), (1_000_000, 5)):
        a = rng.uniform(-1, 1, size=(n, 3))
        r = np.linalg.qr(rng.normal(size=(3, 3)))[0]
        r *= np.sign(np.linalg.det(r))
        b = a @ r.T + [0.1, 0.2, 0.3] + rng.normal(size=(n, 3)) * 1e-3
        assert np.allclose(kabsch(a, b)[0], pt.fit_rigid(a, b).rotation, atol=1e-9)
        tp = median_time(lambda: pt.fit_rigid(a, b), number)
        tn = median_time(lambda: kabsch(a, b), number)
        rows.append((n, tp, tn))
        print("N = %-9d posetween.fit_rigid %10.2f us   numpy Kabsch %10.2f us   ratio %.1fx" % (n, tp * 1e6, tn * 1e6, tn / tp))
    batch_against_numpy(rng)
    if args.fit_bench:
        out = subprocess.run([args.fit_bench, "--benchmark_filter=^bm_posetween<double>/1000000$",
                              "--benchmark_format=json", "--benchmark_repetitions=5",
                              "--benchmark_report_aggregates_only=true"], capture_output=True, text=True, check=True)
        median = [b for b in json.loads(out.stdout)["benchmarks"] if b["aggregate_name"] == "median"][0]
        cpp = median["real_time"] * {"ns": 1e-9, "us": 1e-6, "ms": 1e-3}[median["time_unit"]]
        tp = rows[-1][1]
        print("N = 1000000 posetween.fit_rigid %10.2f us   C++ fit_rigid %11.2f us   ratio %.2fx" % (tp * 1e6, cpp * 1e6, tp / cpp))


    if args.tween_cli:
        tween_against_cli(args.tween_cli, args.runs)


def tween_against_cli(cli, runs):
    import os
    import shutil
    import sys
    import tempfile
    import time
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    import cli_bench
    start, end = cli_bench.setup()[:2]
    work = tempfile.mkdtemp()
    pairs = []
    try:
        for _ in range(runs):
            shutil.rmtree(os.path.join(work, "a"), ignore_errors=True)
            shutil.rmtree(os.path.join(work, "b"), ignore_errors=True)
            t0 = time.perf_counter()
            subprocess.run([cli, start, end, "-n", "30", "-o", os.path.join(work, "a", "f%02d.obj"), "-q"], check=True)
            t1 = time.perf_counter()
            pt.tween([start, end], os.path.join(work, "b", "f%02d.obj"), frames=30)
            t2 = time.perf_counter()
            pairs.append((t1 - t0, t2 - t1))
    finally:
        shutil.rmtree(work)
    cli_t = np.median([a for a, _ in pairs])
    py_t = np.median([b for _, b in pairs])
    ratio = np.median([b / a for a, b in pairs])
    print("dragon, 30 OBJ frames: tween_cli %.3f s   posetween.tween %.3f s   ratio (pairwise median) %.2fx"
          % (cli_t, py_t, ratio))


if __name__ == "__main__":
    main()

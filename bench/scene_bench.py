#!/usr/bin/env python3
"""tween_cli on a scene of 1,000 boxes (24 vertices each, one glTF mesh node
per box, 4 materials), every box with its own rigid motion, 90 frames: to
one animated GLB and to 90 OBJ frames. Prints wall time (best of --runs)
and peak RSS, and the animated GLB's size against the START file's.

    bench/scene_bench.py TWEEN_CLI [--runs 3]"""
import argparse
import os
import subprocess
import sys
import tempfile
import time

import numpy as np
from scipy.spatial.transform import Rotation

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "cli"))
import meshfiles as mf  # noqa: E402


def write_scene(path, moved, n=1000):
    v, f = mf.box()
    rng = np.random.default_rng(1)
    nodes, meshes = [], []
    for i in range(n):
        t = np.array([3.0 * (i % 10), 3.0 * ((i // 10) % 10), 3.0 * (i // 100)])
        q = [0, 0, 0, 1]
        if moved:
            t = t + rng.normal(size=3) * 5
            q = Rotation.random(random_state=i).as_quat().tolist()
        nodes.append({"name": "box%d" % i, "mesh": i, "translation": t.tolist(), "rotation": q})
        meshes.append((v, f, i % 4, None))
    mats = [{"pbrMetallicRoughness": {"baseColorFactor": [i / 4, 0.5, 1 - i / 4, 1]}} for i in range(4)]
    mf.write_gltf_scene(path, nodes, list(range(n)), meshes, materials=mats, binary=True)


def timed(cmd):
    """Wall time and peak RSS (KB) of one run."""
    t = time.perf_counter()
    p = subprocess.Popen(cmd)
    _, status, usage = os.wait4(p.pid, 0)
    if status != 0:
        sys.exit("failed: %s" % " ".join(cmd))
    return time.perf_counter() - t, usage.ru_maxrss


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("cli")
    ap.add_argument("--runs", type=int, default=3)
    a = ap.parse_args()
    with tempfile.TemporaryDirectory() as d:
        s, e = os.path.join(d, "s.glb"), os.path.join(d, "e.glb")
        write_scene(s, False)
        write_scene(e, True)
        print("| job (1,000 boxes, 90 frames) | best wall time | peak RSS |")
        print("|---|---:|---:|")
        for name, out in (("animated GLB", "anim.glb"), ("90 OBJ frames", "f/f_%02d.obj")):
            runs = [timed([a.cli, s, e, "-n", "90", "-o", os.path.join(d, out), "-q"]) for _ in range(a.runs)]
            print("| %s | %.3f s | %.0f MB |" % (name, min(r[0] for r in runs), max(r[1] for r in runs) / 1024))
        print("\nanimated GLB %.2f MB for a START file of %.2f MB" %
              (os.path.getsize(os.path.join(d, "anim.glb")) / 1e6, os.path.getsize(s) / 1e6))


if __name__ == "__main__":
    main()

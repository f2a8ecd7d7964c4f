#!/usr/bin/env python3
"""The assignment's second demo, as three glTF pose files and a camera path:

  - 64 boxes of one size in 4 colours (materials), in a loose grid;
  - then each on a point of a Fibonacci sphere, turned 180 degrees about an
    axis of its own;
  - then a formation at x + 300, each box turned a further 90 degrees, the
    slots shuffled by a fixed permutation (the box that sat on sphere point
    i goes to slot perm[i]); the nodes are named, so the shuffle is carried
    by the names (tween_cli --match-parts name).

    make_sphere_demo.py OUT_DIR   -> OUT_DIR/grid.glb sphere.glb formation.glb camera.json
    make_sphere_demo.py OUT_DIR --count 4096   the same scene with 4,096 boxes
                                   (bench/parts_bench.py; the grid and the
                                   formation ceil(sqrt(count)) wide, the
                                   sphere's radius grown with sqrt(count))

Deterministic (a fixed seed): the same bytes on every run."""
import argparse
import json
import math
import os
import sys

import numpy as np
from scipy.spatial.transform import Rotation

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tests", "cli"))
import meshfiles as mf  # noqa: E402

COUNT, SIZE, RADIUS, SHIFT = 64, 4.0, 40.0, 300.0
COLOURS = [("coral", [0.95, 0.35, 0.25]), ("teal", [0.1, 0.6, 0.6]), ("gold", [0.95, 0.75, 0.2]), ("slate", [0.25, 0.3, 0.45])]
FRAMES = {"grid": 0, "sphere": 90, "formation": 179}  # the key frames demo.sh uses (-n 180)


def fibonacci_sphere(n):
    i = np.arange(n) + 0.5
    phi = np.arccos(1 - 2 * i / n)
    theta = np.pi * (1 + 5 ** 0.5) * i
    return np.stack([np.cos(theta) * np.sin(phi), np.cos(phi), np.sin(theta) * np.sin(phi)], axis=1)


def poses(count=COUNT):
    rng = np.random.default_rng(20261214)
    w = math.ceil(math.sqrt(count))  # 8 for the demo's 64
    c = (w - 1) / 2
    radius = RADIUS * math.sqrt(count / COUNT)
    grid = np.array([[(i % w - c) * SIZE * 2.2, 0.0, (i // w - c) * SIZE * 2.2] for i in range(count)])
    start = Rotation.from_rotvec(rng.normal(scale=0.15, size=(count, 3)))
    axes = rng.normal(size=(count, 3))
    axes /= np.linalg.norm(axes, axis=1)[:, None]
    sphere_at = fibonacci_sphere(count) * radius + [0, radius + SIZE, 0]
    on_sphere = Rotation.from_rotvec(axes * np.pi) * start  # 180 degrees about each box's own axis
    perm = rng.permutation(count)
    slots = np.array([[SHIFT + (j % w - c) * SIZE * 1.6, SIZE + (j // w) * SIZE * 1.6, 0.0] for j in range(count)])
    formation_at = slots[perm]
    formation = Rotation.from_rotvec(axes * np.pi / 2) * on_sphere  # a further 90 degrees
    return [(grid, start), (sphere_at, on_sphere), (formation_at, formation)], perm


def write_pose(path, at, rot):
    v, f = mf.box((SIZE, SIZE, SIZE))
    meshes = [(v, f, c, None) for c in range(len(COLOURS))]
    materials = [{"name": name, "pbrMetallicRoughness": {"baseColorFactor": rgb + [1.0], "roughnessFactor": 0.5}}
                 for name, rgb in COLOURS]
    quats = rot.as_quat()
    nodes = [{"name": "box%02d" % i, "mesh": i % len(COLOURS), "translation": [round(float(x), 9) for x in at[i]],
              "rotation": [round(float(x), 12) for x in quats[i]]} for i in range(len(at))]
    mf.write_gltf_scene(path, nodes, list(range(len(at))), meshes, materials=materials, binary=True)


def camera_path():
    """A sweep from above the grid, round the sphere, to the formation,
    always looking at the action (the look-at point follows the boxes)."""
    centre = [0, RADIUS + SIZE, 0]
    keys = [
        (0, [60, 70, 120], [0, 0, 0]),
        (45, [-40, 110, 120], [0, 25, 0]),
        (90, [-130, 60, 20], centre),
        (125, [60, 90, -150], [120, 40, 0]),
        (179, [SHIFT + 20, 50, 140], [SHIFT, 20, 0]),
    ]
    return {"frames": [{"frame": f, "position": p, "look_at": q} for f, p, q in keys], "lens_mm": 30}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("out", nargs="?", default=".")
    ap.add_argument("--count", type=int, default=COUNT, help="the number of boxes (default %(default)s)")
    a = ap.parse_args()
    if a.count < 1:
        ap.error("--count must be at least 1")
    out = a.out
    os.makedirs(out, exist_ok=True)
    (grid, sphere, formation), _ = poses(a.count)
    for name, (at, rot) in zip(FRAMES, (grid, sphere, formation)):
        write_pose(os.path.join(out, name + ".glb"), at, rot)
    with open(os.path.join(out, "camera.json"), "w") as f:
        json.dump(camera_path(), f, indent=1)
        f.write("\n")


if __name__ == "__main__":
    main()

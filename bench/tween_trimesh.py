#!/usr/bin/env python3
"""The job of `tween_cli START END -n N -o OUT/frame_%04d.obj`, written the
way a Python user would with trimesh and scipy: the baseline of the
end-to-end benchmark (bench/cli_bench.py). Same steps: read both poses, fit
the rigid transform (Kabsch via scipy), check rigidity, interpolate
decoupled about the centroid (scipy Slerp) with the residual blended in,
write N OBJ frames.

    tween_trimesh.py START END N OUT_PATTERN"""
import os
import sys

import numpy as np
import trimesh
from scipy.spatial.transform import Rotation, Slerp


def main():
    start_path, end_path, n, pattern = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4]
    a = trimesh.load(start_path, process=False)  # process=False keeps the vertex order
    b = trimesh.load(end_path, process=False)
    va, vb = np.asarray(a.vertices, float), np.asarray(b.vertices, float)
    if va.shape != vb.shape:
        sys.exit("vertex counts differ")
    ca, cb = va.mean(axis=0), vb.mean(axis=0)
    rot, _ = Rotation.align_vectors(vb - cb, va - ca)
    fitted = rot.apply(va - ca) + cb
    residual = vb - fitted
    rms = np.sqrt(np.mean(np.sum(residual ** 2, axis=1)))
    if rms > 1e-4 * np.linalg.norm(va.max(axis=0) - va.min(axis=0)):
        sys.exit("not rigid: rms %g" % rms)
    slerp = Slerp([0, 1], Rotation.concatenate([Rotation.identity(), rot]))
    os.makedirs(os.path.dirname(pattern) or ".", exist_ok=True)
    local = va - ca
    for k in range(n):
        t = k / (n - 1)
        v = slerp([t])[0].apply(local) + ca + (cb - ca) * t + residual * t
        frame = trimesh.Trimesh(vertices=v, faces=a.faces, process=False)
        frame.export(pattern % k)


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""--match geometry end to end on the Stanford dragon (437,645 vertices),
side by side with Open3D's global registration (Debian's python3-open3d:
FPFH features, RANSAC, then point-to-point ICP), in one run.

The dragon is moved by a fixed rigid motion, rounded to float and its
vertices shuffled (faces renumbered), then written as binary PLY. tween_cli
runs it twice: START against the moved copy in the same order (--match
index) and against the shuffled copy (--match geometry); the difference is
what matching adds. Open3D gets the same shuffled points. Reported: seconds,
rotation error, the share of vertices paired with their true partner.

  match_cli_bench.py TWEEN_CLI DRAGON_PLY     (bench/get_dragon.sh gives the PLY)
"""
import json
import os
import subprocess
import sys
import tempfile
import time

import numpy as np
from scipy.spatial.transform import Rotation

cli, dragon = sys.argv[1], sys.argv[2]


def read_ascii_ply(path):
    with open(path) as f:
        n = f_count = 0
        for line in f:
            if line.startswith("element vertex"):
                n = int(line.split()[2])
            if line.startswith("element face"):
                f_count = int(line.split()[2])
            if line.strip() == "end_header":
                break
        v = np.loadtxt(f, max_rows=n)
        faces = np.loadtxt(f, max_rows=f_count, dtype=np.int64)[:, 1:4]
    return v, faces


def write_ply(path, v, faces):
    head = ("ply\nformat binary_little_endian 1.0\nelement vertex %d\nproperty float x\nproperty float y\n"
            "property float z\nelement face %d\nproperty list uchar int vertex_indices\nend_header\n" % (len(v), len(faces)))
    f = np.empty(len(faces), dtype=[("n", "u1"), ("i", "<i4", 3)])
    f["n"] = 3
    f["i"] = faces
    with open(path, "wb") as out:
        out.write(head.encode())
        out.write(v.astype("<f4").tobytes())
        out.write(f.tobytes())


def timed(args):
    t = time.perf_counter()
    p = subprocess.run(args, capture_output=True, text=True)
    return time.perf_counter() - t, p


v, faces = read_ascii_ply(dragon)
v = v.astype(np.float32).astype(np.float64)
rot = Rotation.from_rotvec([0.7, -0.4, 1.9])
shift = np.array([0.3, -0.1, 0.2])
moved = (rot.apply(v) + shift).astype(np.float32).astype(np.float64)
rng = np.random.default_rng(5)
perm = rng.permutation(len(v))          # shuffled[k] = moved[perm[k]]
inverse = np.argsort(perm)              # START vertex i is shuffled vertex inverse[i]
with tempfile.TemporaryDirectory() as d:
    a, same, shuf = (os.path.join(d, n) for n in ("start.ply", "moved.ply", "shuffled.ply"))
    write_ply(a, v, faces)
    write_ply(same, moved, faces)
    write_ply(shuf, moved[perm], inverse[faces])
    runs = {}
    for name, end, how in (("index", same, "index"), ("geometry", shuf, "geometry")):
        best = None
        for _ in range(3):
            t, p = timed([cli, a, end, "-n", "2", "-o", os.path.join(d, name, "f%d.ply"), "--match", how, "--json", "-q"])
            assert p.returncode == 0, p.stderr
            best = t if best is None else min(best, t)
        runs[name] = (best, json.loads(p.stdout))
    # The last frame of the geometry run is END's vertices in START's order:
    # it is right where it equals moved (exactly, as float).
    last = np.fromfile(os.path.join(d, "geometry", "f1.ply"), dtype=np.uint8)
    body = last[last.tobytes().index(b"end_header\n") + 11:]
    frame = np.frombuffer(body[: 12 * len(v)].tobytes(), dtype="<f4").reshape(-1, 3).astype(np.float64)
    tween_right = np.mean(np.all(frame == moved, axis=1)) * 100
    rep = runs["geometry"][1]
    q = rep["rotation"] if "rotation" in rep else rep["keys"][-1]["rotation"]
    tween_err = (Rotation.from_quat(q) * rot.inv()).magnitude()

print("tween_cli --match index:    %.3f s %s" % (runs["index"][0], runs["index"][1]["seconds"]))
print("tween_cli --match geometry: %.3f s  (matching adds %.3f s); rotation error %.2e rad; %.2f%% of vertices right"
      % (runs["geometry"][0], runs["geometry"][0] - runs["index"][0], tween_err, tween_right), runs["geometry"][1]["seconds"])

try:
    import open3d as o3d
except ImportError:
    print("open3d: not installed (apt-get install python3-open3d)")
    sys.exit(0)
src = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(v))
dst = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(moved[perm]))
diag = np.linalg.norm(v.max(0) - v.min(0))
t0 = time.perf_counter()
voxel = diag / 100  # Open3D's tutorial: downsample, then features on the voxels
s_down, d_down = src.voxel_down_sample(voxel), dst.voxel_down_sample(voxel)
for pc in (s_down, d_down):
    pc.estimate_normals(o3d.geometry.KDTreeSearchParamHybrid(radius=2 * voxel, max_nn=30))
feat = [o3d.pipelines.registration.compute_fpfh_feature(pc, o3d.geometry.KDTreeSearchParamHybrid(radius=5 * voxel, max_nn=100))
        for pc in (s_down, d_down)]
o3d.utility.random.seed(1)
ransac = o3d.pipelines.registration.registration_ransac_based_on_feature_matching(
    s_down, d_down, feat[0], feat[1], True, 1.5 * voxel,
    o3d.pipelines.registration.TransformationEstimationPointToPoint(False), 3,
    [o3d.pipelines.registration.CorrespondenceCheckerBasedOnEdgeLength(0.9),
     o3d.pipelines.registration.CorrespondenceCheckerBasedOnDistance(1.5 * voxel)],
    o3d.pipelines.registration.RANSACConvergenceCriteria(100000, 0.999))
icp = o3d.pipelines.registration.registration_icp(src, dst, 0.4 * voxel, ransac.transformation,
                                                  o3d.pipelines.registration.TransformationEstimationPointToPoint())
t1 = time.perf_counter()
m = np.array(icp.transformation)
o3d_err = (Rotation.from_matrix(m[:3, :3]) * rot.inv()).magnitude()
# Its correspondence: the nearest target point of each moved source point.
tree = o3d.geometry.KDTreeFlann(dst)
mapped = v @ m[:3, :3].T + m[:3, 3]
right = sum(tree.search_knn_vector_3d(p, 1)[1][0] == inverse[i] for i, p in enumerate(mapped))
print("open3d %s FPFH + RANSAC + ICP: %.3f s; rotation error %.2e rad; %.2f%% of vertices right"
      % (o3d.__version__, t1 - t0, o3d_err, 100 * right / len(v)))
print("ratio open3d / tween_cli matching: %.1f" % ((t1 - t0) / max(runs["geometry"][0] - runs["index"][0], 1e-9)))

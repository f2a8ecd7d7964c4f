#!/usr/bin/env python3
"""Writes the demo poses from scratch: a unit cube with UVs and normals
(24 vertices, 6 quads) and the same cube turned 120 degrees about (1, 1, 0)
and moved by (3, 1, 0.5) -- the seed's demo 1. The end pose is written with
6 significant digits, as a DCC tool would, so tween_cli's residual blending
is exercised.

    make_cube_poses.py OUT_DIR      writes OUT_DIR/cube_start.obj, cube_end.obj

examples/data holds the output of this script (the bundled example)."""
import math
import os
import sys


def rotate(axis, angle, p):
    """p rotated by angle about axis (Rodrigues)."""
    n = math.sqrt(sum(a * a for a in axis))
    k = [a / n for a in axis]
    c, s = math.cos(angle), math.sin(angle)
    kxp = (k[1] * p[2] - k[2] * p[1], k[2] * p[0] - k[0] * p[2], k[0] * p[1] - k[1] * p[0])
    kdp = sum(k[i] * p[i] for i in range(3))
    return [p[i] * c + kxp[i] * s + k[i] * kdp * (1 - c) for i in range(3)]


def cube_faces():
    """(normal, 4 corners counter-clockwise seen from outside) per face."""
    faces = []
    for axis in range(3):
        for sign in (-1, 1):
            n = [0.0] * 3
            n[axis] = float(sign)
            u, v = [0.0] * 3, [0.0] * 3
            u[(axis + 1) % 3] = 1.0
            v[(axis + 2) % 3] = 1.0
            if sign < 0:
                u, v = v, u
            corners = [[0.5 * n[i] + 0.5 * a * u[i] + 0.5 * b * v[i] for i in range(3)]
                       for a, b in ((-1, -1), (1, -1), (1, 1), (-1, 1))]
            faces.append((n, corners))
    return faces


def write(path, point, normal, digits):
    verts, uvs, normals, faces = [], [], [], []
    for n, corners in cube_faces():
        base = len(verts)
        for k, c in enumerate(corners):
            verts.append(point(c))
            normals.append(normal(n))
            uvs.append(((0, 0), (1, 0), (1, 1), (0, 1))[k])
        faces.append([base + 1, base + 2, base + 3, base + 4])
    fmt = "%." + str(digits) + "g"
    with open(path, "w") as f:
        f.write("# posetween example: a unit cube with UVs and normals\n")
        for p in verts:
            f.write("v " + " ".join(fmt % c for c in p) + "\n")
        for t in uvs:
            f.write("vt %g %g\n" % t)
        for n in normals:
            f.write("vn " + " ".join(fmt % c for c in n) + "\n")
        for fc in faces:
            f.write("f " + " ".join("%d/%d/%d" % (i, i, i) for i in fc) + "\n")


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    out = sys.argv[1]
    os.makedirs(out, exist_ok=True)
    axis, angle, move = (1, 1, 0), math.radians(120), (3.0, 1.0, 0.5)
    write(os.path.join(out, "cube_start.obj"), lambda p: list(p), lambda n: list(n), 9)
    write(os.path.join(out, "cube_end.obj"),
          lambda p: [c + m for c, m in zip(rotate(axis, angle, p), move)],
          lambda n: rotate(axis, angle, n), 6)


if __name__ == "__main__":
    main()

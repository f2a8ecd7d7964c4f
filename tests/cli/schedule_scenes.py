"""Scenes of parts for --schedule's tests and benchmarks, as OBJ files of
named objects ('o' blocks): each function writes START and END (and more
keys) into a folder and returns their paths."""
import os

import numpy as np


def box(centre, size=1.0):
    """An axis-aligned box of 8 vertices and 12 triangles."""
    c, h = np.asarray(centre, float), size / 2
    v = np.array([[x, y, z] for x in (-h, h) for y in (-h, h) for z in (-h, h)]) + c
    f = [[0, 2, 3], [0, 3, 1], [4, 5, 7], [4, 7, 6], [0, 1, 5], [0, 5, 4],
         [2, 6, 7], [2, 7, 3], [0, 4, 6], [0, 6, 2], [1, 3, 7], [1, 7, 5]]
    return v, f


def cuboid(lo, hi):
    """A box from corner lo to corner hi."""
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    v, f = box((0, 0, 0), 1.0)
    return (v + 0.5) * (hi - lo) + lo, f


def tube(radius, length, n=24, axis_z=True, thickness=None):
    """A closed cylinder (thickness None) or an open-ended pipe wall along z
    from 0 to length."""
    a = np.linspace(0, 2 * np.pi, n, endpoint=False)
    ring = np.stack([np.cos(a), np.sin(a), np.zeros(n)], 1)
    if thickness is None:
        v = np.concatenate([ring * radius, ring * radius + [0, 0, length], [[0, 0, 0], [0, 0, length]]])
        f = []
        for i in range(n):
            j = (i + 1) % n
            f += [[i, j, n + j], [i, n + j, n + i], [2 * n, j, i], [2 * n + 1, n + i, n + j]]
        return v, f
    r0, r1 = radius, radius + thickness
    v = np.concatenate([ring * r0, ring * r0 + [0, 0, length], ring * r1, ring * r1 + [0, 0, length]])
    f = []
    for i in range(n):
        j = (i + 1) % n
        f += [[i, n + j, j], [i, n + i, n + j], [2 * n + i, 2 * n + j, 3 * n + j], [2 * n + i, 3 * n + j, 3 * n + i],
              [i, j, 2 * n + j], [i, 2 * n + j, 2 * n + i], [n + i, 3 * n + j, n + j], [n + i, 3 * n + i, 3 * n + j]]
    return v, f


def torus(major, minor, n=32, m=12):
    v, f = [], []
    for i in range(n):
        a = 2 * np.pi * i / n
        for j in range(m):
            b = 2 * np.pi * j / m
            v.append([(major + minor * np.cos(b)) * np.cos(a), (major + minor * np.cos(b)) * np.sin(a), minor * np.sin(b)])
    for i in range(n):
        for j in range(m):
            p, q = i * m + j, ((i + 1) % n) * m + j
            r, s = ((i + 1) % n) * m + (j + 1) % m, i * m + (j + 1) % m
            f += [[p, q, r], [p, r, s]]
    return np.array(v), f


def rotation(axis, angle):
    axis = np.asarray(axis, float) / np.linalg.norm(axis)
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + np.sin(angle) * k + (1 - np.cos(angle)) * k @ k


def write_parts(path, parts):
    """parts: [(name, vertices, faces)] as one OBJ of 'o' blocks."""
    with open(path, "w") as out:
        base = 1
        for name, v, f in parts:
            out.write(f"o {name}\n")
            for p in v:
                out.write("v %.17g %.17g %.17g\n" % tuple(p))
            for t in f:
                out.write("f " + " ".join(str(base + i) for i in t) + "\n")
            base += len(v)
    return path


def keys(folder, poses):
    """poses: K lists of parts; writes key0.obj, key1.obj, ..."""
    return [write_parts(os.path.join(folder, f"key{k}.obj"), p) for k, p in enumerate(poses)]


def moved(v, rot=np.eye(3), shift=(0, 0, 0), about=None):
    v = np.asarray(v, float)
    c = v.mean(0) if about is None else np.asarray(about, float)
    return (v - c) @ rot.T + c + np.asarray(shift, float)


def cross(folder):
    """Two unit boxes whose straight paths cross at the origin at the same
    time: 'east' from x = -3 to 3, 'north' from y = -3 to 3."""
    a, f = box((-3, 0, 0))
    b, _ = box((0, -3, 0))
    return keys(folder, [[("east", a, f), ("north", b, f)], [("east", a + [6, 0, 0], f), ("north", b + [0, 6, 0], f)]])


def swap(folder):
    """Two unit boxes swapping places along the x axis."""
    a, f = box((0, 0, 0))
    b, _ = box((4, 0, 0))
    return keys(folder, [[("left", a, f), ("right", b, f)], [("left", b, f), ("right", a, f)]])


def peg(folder, turn):
    """A peg (radius 0.5, length 2) in a hole of radius 0.55 through a block
    (2 deep): START has it inside; END has it beside the block, turned by
    90 degrees if `turn` (so it must leave along its axis before it turns)."""
    block = []
    wall, wf = tube(0.55, 2.0, thickness=1.0)
    block.append(("block", wall, wf))
    pv, pf = tube(0.5, 2.0)
    end = moved(pv, rotation((1, 0, 0), np.pi / 2) if turn else np.eye(3), (0, 0, 3.5))
    return keys(folder, [[("block", wall, wf), ("peg", pv, pf)], [("block", wall, wf), ("peg", end, pf)]])


def well(folder):
    """A unit box at the bottom of a well (a cup 8 deep, its hole of radius
    0.8: the box fits only unturned); END has it beside the rim, turned by
    90 degrees about x. A slide of up to 4 times its radius leaves it deep in
    the well: it must be drawn out all the way before it turns."""
    wall, wf = tube(0.8, 8.0, thickness=0.5)
    floor, ff = cuboid((-1.3, -1.3, -0.3), (1.3, 1.3, 0.0))
    cup = (np.concatenate([wall, floor]), wf + [[i + len(wall) for i in t] for t in ff])
    b, f = box((0, 0, 0.55))
    end = moved(b, rotation((1, 0, 0), np.pi / 2), (4, 0, 8.5))
    return keys(folder, [[("well", *cup), ("box", b, f)], [("well", *cup), ("box", end, f)]])


def rings(folder):
    """Two interlocked rings pulled apart (no motion frees them)."""
    a, f = torus(1.0, 0.15)
    b = a @ rotation((1, 0, 0), np.pi / 2).T + [1.0, 0, 0]
    return keys(folder, [[("ring_a", a, f), ("ring_b", b, f)], [("ring_a", a - [3, 0, 0], f), ("ring_b", b + [3, 0, 0], f)]])


def tunnel(folder):
    """A unit box jumping through a thin wall (0.05 thick) between two frames."""
    w, wf = cuboid((-0.025, -2, -2), (0.025, 2, 2))
    b, f = box((-1.5, 0, 0))
    return keys(folder, [[("wall", w, wf), ("box", b, f)], [("wall", w, wf), ("box", b + [3, 0, 0], f)]])


def sink(folder, how):
    """A unit box resting on a slab (touching it: exempt in START), which
    stays. END: the box pushed 0.4 into the slab ('in'), slid 2 along it
    ('along'), or lifted 2 off it ('up')."""
    slab, sf = cuboid((-3, -3, -1), (3, 3, 0))
    b, f = box((0, 0, 0.5))
    shift = {"in": (0, 0, -0.4), "along": (2, 0, 0), "up": (0, 0, 2)}[how]
    return keys(folder, [[("slab", slab, sf), ("box", b, f)], [("slab", slab, sf), ("box", b + shift, f)]])


def grid_to_sphere(folder, n, spacing=1.6, size=1.0):
    """n = k^3 unit boxes from a k x k x k grid (gaps of spacing - size) to a
    Fibonacci sphere of about the same spacing, in index order."""
    k = round(n ** (1 / 3))
    grid = np.array([[x, y, z] for x in range(k) for y in range(k) for z in range(k)], float) * spacing
    grid -= grid.mean(0)
    count = len(grid)
    radius = spacing * np.sqrt(count / (4 * np.pi)) * 1.05
    i = np.arange(count) + 0.5
    phi = np.arccos(1 - 2 * i / count)
    theta = np.pi * (1 + 5 ** 0.5) * i
    sphere = radius * np.stack([np.cos(theta) * np.sin(phi), np.sin(theta) * np.sin(phi), np.cos(phi)], 1)
    start, end = [], []
    for j in range(count):
        v, f = box(grid[j], size)
        start.append((f"box{j:04d}", v, f))
        end.append((f"box{j:04d}", v - grid[j] + sphere[j], f))
    return keys(folder, [start, end])

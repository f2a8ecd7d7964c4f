"""The Grasshopper component (examples/grasshopper/tween_component.py) with
rhino3dm's Mesh and Transform in place of RhinoCommon's."""
import importlib.util
import os

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

import posetween as pt
from conftest import ROOT

rhino3dm = pytest.importorskip("rhino3dm")  # in .venv (python/requirements-dev.txt); not in Debian's numpy-1.24 env

spec = importlib.util.spec_from_file_location("tween_component",
                                              os.path.join(ROOT, "examples", "grasshopper", "tween_component.py"))
component = importlib.util.module_from_spec(spec)
spec.loader.exec_module(component)


def mesh_of(v, faces):
    m = rhino3dm.Mesh()
    for p in v:
        m.Vertices.Add(float(p[0]), float(p[1]), float(p[2]))
    for f in faces:
        m.Faces.AddFace(*[int(i) for i in f])
    return m


def points_of(m):
    return np.array([(p.X, p.Y, p.Z) for p in m.Vertices.ToPoint3fArray()])


def matrix_of(x):
    return np.array([[getattr(x, "M%d%d" % (i, j)) for j in range(4)] for i in range(4)])


RNG = np.random.default_rng(2)
V = RNG.normal(size=(50, 3)) * [3, 2, 1]
FACES = [(i, (i + 1) % 50, (i + 9) % 50) for i in range(50)]
R1, T1 = Rotation.from_rotvec([0.3, 1.0, -0.4]), np.array([5.0, -1.0, 2.0])
END = R1.apply(V) + T1


def test_the_ends_and_the_middle():
    start, end = mesh_of(V, FACES), mesh_of(END, FACES)
    m0, x0, rms = component.solve(start, end, 0.0, geometry=rhino3dm)
    assert np.allclose(points_of(m0), V, atol=1e-5) and np.allclose(matrix_of(x0), np.eye(4), atol=1e-12)
    assert rms < 1e-5  # rhino3dm's vertices are float
    m1, x1, _ = component.solve(start, end, 1.0, geometry=rhino3dm)
    assert np.allclose(points_of(m1), END, atol=1e-4)
    assert np.allclose(matrix_of(x1)[:3, :3], R1.as_matrix(), atol=1e-6)
    # t = 0.4: START moved as animate moves it (decoupled about the centroid)
    m, x, _ = component.solve(start, end, 0.4, geometry=rhino3dm)
    f32 = points_of(start)
    frames = pt.animate([f32, points_of(end)], frames=6)
    assert np.allclose(points_of(m), frames[2], atol=1e-4)
    # the xform moves other geometry the same way
    p = rhino3dm.Point3d(1.0, 2.0, 3.0)
    p.Transform(x)
    mx = matrix_of(x)
    assert np.allclose([p.X, p.Y, p.Z], mx[:3, :3] @ [1, 2, 3] + mx[:3, 3], atol=1e-9)
    assert len(m.Faces) == len(FACES)


def test_keys_make_a_path():
    start, end = mesh_of(V, FACES), mesh_of(END, FACES)
    mid = mesh_of(Rotation.from_rotvec([0, 0, 2.0]).apply(V) + [0, 3, 0], FACES)
    m, _, _ = component.solve(start, end, 0.5, keys=[mid], interp="smooth", ease="in-out", geometry=rhino3dm)
    assert np.allclose(points_of(m), points_of(mid), atol=1e-4)  # t = 0.5 is the middle key
    m, _, _ = component.solve(start, end, 0.25, keys=[mid], interp="smooth", geometry=rhino3dm)
    plan = pt.Plan([points_of(start), points_of(mid), points_of(end)], frames=3, interp="smooth")
    assert np.allclose(points_of(m), plan.positions(0.5), atol=1e-4)


def test_errors_not_wrong_meshes():
    start, end = mesh_of(V, FACES), mesh_of(END, FACES)
    with pytest.raises(component.ComponentError, match=r"t = 1.5 is outside \[0, 1\]"):
        component.solve(start, end, 1.5, geometry=rhino3dm)
    with pytest.raises(component.ComponentError, match="end has 49 vertices, start has 50"):
        component.solve(start, mesh_of(END[:49], []), 0.5, geometry=rhino3dm)
    bent = END.copy()
    bent[0] += 1.0
    with pytest.raises(component.ComponentError, match="end: not a rigid motion of start: rms"):
        component.solve(start, mesh_of(bent, FACES), 0.5, geometry=rhino3dm)
    with pytest.raises(component.ComponentError, match="--ease"):
        component.solve(start, end, 0.5, ease="bouncy", geometry=rhino3dm)
    with pytest.raises(component.ComponentError, match="start: no mesh"):
        component.solve(None, end, 0.5, geometry=rhino3dm)


NET_CHILD = r"""
import json, sys
import numpy as np
sys.path.insert(0, sys.argv[1])
from pythonnet import load
load("mono")  # Debian's Mono standing in for Rhino 8's .NET
import System
import rhino3dm
import tween_component as component

class NetVertices:
    # RhinoCommon's MeshVertexList: ToFloatArray gives x0 y0 z0 x1 ... as a System.Single[]
    def __init__(self, mesh):
        self.mesh, self.arrays = mesh, []
    def ToFloatArray(self):
        pts = [c for p in self.mesh.Vertices.ToPoint3fArray() for c in (p.X, p.Y, p.Z)]
        a = System.Array[System.Single](pts)
        self.arrays.append(a)
        return a

class NetMesh:
    def __init__(self, mesh):
        self.mesh, self.Vertices = mesh, NetVertices(mesh)
    def DuplicateMesh(self):
        return NetMesh(self.mesh.Duplicate())
    def Transform(self, x):
        return self.mesh.Transform(x)

v, faces, end, t = json.loads(sys.stdin.read())
def make(points):
    m = rhino3dm.Mesh()
    for p in points:
        m.Vertices.Add(*map(float, p))
    for f in faces:
        m.Faces.AddFace(*f)
    return NetMesh(m)
start = make(v)
moved, x, rms = component.solve(start, make(end), t, geometry=rhino3dm)
net = start.Vertices.arrays[0]
print(json.dumps({"moved": [[p.X, p.Y, p.Z] for p in moved.mesh.Vertices.ToPoint3fArray()],
                  "start_after": [[p.X, p.Y, p.Z] for p in start.mesh.Vertices.ToPoint3fArray()],
                  "xform": [[getattr(x, "M%d%d" % (i, j)) for j in range(4)] for i in range(4)],
                  "rms": rms, "net_type": str(net.GetType()), "net_length": len(net)}))
"""


def test_pinned_dotnet_arrays_under_pythonnet_and_mono():
    """The RhinoCommon path: vertices as a System.Single[] (ToFloatArray's layout),
    pinned and read in place; START duplicated and transformed, START itself untouched."""
    import json
    import subprocess
    import sys

    pytest.importorskip("pythonnet")  # in .venv (python/requirements-dev.txt), with Debian's Mono
    payload = json.dumps([V.tolist(), [list(f) for f in FACES], END.tolist(), 0.4])
    p = subprocess.run([sys.executable, "-c", NET_CHILD, os.path.join(ROOT, "examples", "grasshopper")],
                       input=payload, capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, p.stderr
    got = json.loads(p.stdout.strip().splitlines()[-1])
    assert got["net_type"] == "System.Single[]" and got["net_length"] == 3 * len(V)
    f32 = V.astype(np.float32).astype(np.float64)
    frames = pt.animate([f32, END.astype(np.float32).astype(np.float64)], frames=6)
    assert np.allclose(got["moved"], frames[2], atol=1e-4)
    assert np.allclose(got["start_after"], f32, atol=0)  # no write-back into START
    m = np.array(got["xform"])
    assert np.allclose(f32 @ m[:3, :3].T + m[:3, 3], got["moved"], atol=1e-4) and got["rms"] < 1e-5

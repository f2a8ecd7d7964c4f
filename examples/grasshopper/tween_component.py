# r: numpy
# r: posetween
"""posetween for Grasshopper: a Rhino 8 Python 3 script component.

The assignment's component: START moved to t along the rigid motion that
takes it to END (and through more key poses, if given), as tween_cli moves
it. Inputs (set them up on the component, with these names and access):
    start   Mesh (item)             the pose at t = 0; the one that moves
    end     Mesh (item)             the pose at t = 1
    t       float (item)            in [0, 1]
    keys    Mesh (list, optional)   poses between start and end, in order, evenly spaced in t
    interp  str (item, optional)    'linear' (default) or 'smooth' (a C2 path through the keys)
    ease    str (item, optional)    'linear' (default), 'ease', 'in', 'out', 'in-out', 'cubic-bezier:X1,Y1,X2,Y2'
Outputs:
    mesh    START moved to t (START's topology, colours, UVs kept)
    xform   the Transform that does it, so that Breps, curves or any other
            geometry can follow the same motion (xform is exact and rigid)
    rms     the worst rms of the fits, in the model's units

t outside [0, 1], meshes of different vertex counts and poses that are not
one rigid motion (relative tolerance 1e-4 of START's bounding-box diagonal,
tween_cli's) give the component's error, never a wrong mesh.

Vertices cross from RhinoCommon in bulk and are not copied on the way:
Mesh.Vertices.ToFloatArray() gives a .NET float[], which is pinned
(GCHandle.Alloc(..., GCHandleType.Pinned)) and read in place by numpy and
posetween (through ctypes, into libposetween_c) while the plan is made; no
per-point loop, no Marshal.Copy. The motion is rigid, so the output is START
duplicated and transformed by the plan's Transform (no vertex write-back).
Under rhino3dm (the tests' stand-in for RhinoCommon, which has no bulk
accessor) vertices are read point by point.
"""
import contextlib
import ctypes

import numpy as np

import posetween as pt


class ComponentError(Exception):
    """The component's error message (shown in red on the component)."""


@contextlib.contextmanager
def pinned(floats):
    """A .NET float[] (System.Single[]) seen in place as an (N, 3) float32 array while
    the block runs: the array is pinned, so that the garbage collector cannot move it."""
    from System.Runtime.InteropServices import GCHandle, GCHandleType  # pythonnet, in Rhino

    handle = GCHandle.Alloc(floats, GCHandleType.Pinned)
    try:
        address = handle.AddrOfPinnedObject().ToInt64()
        n = len(floats)
        view = np.ctypeslib.as_array((ctypes.c_float * n).from_address(address)) if n else np.zeros(0, np.float32)
        yield view.reshape(-1, 3)
    finally:
        handle.Free()


def vertices_of(mesh, name, stack):
    """A mesh's vertices as an (N, 3) array: RhinoCommon's in place (pinned for as long
    as `stack`, a contextlib.ExitStack, is open), rhino3dm's read point by point."""
    if mesh is None:
        raise ComponentError("%s: no mesh" % name)
    vertices = mesh.Vertices
    if hasattr(vertices, "ToFloatArray"):  # RhinoCommon (Rhino 8)
        return stack.enter_context(pinned(vertices.ToFloatArray()))
    if hasattr(vertices, "ToPoint3fArray"):  # rhino3dm
        return np.array([(p.X, p.Y, p.Z) for p in vertices.ToPoint3fArray()], dtype=np.float64).reshape(-1, 3)
    raise ComponentError("%s: not a mesh" % name)


def transform_of(matrix, geometry):
    """A row-major 4x4 numpy matrix as a Transform (RhinoCommon's or rhino3dm's)."""
    x = geometry.Transform(1.0)
    for i in range(4):
        for j in range(4):
            setattr(x, "M%d%d" % (i, j), float(matrix[i, j]))
    return x


def solve(start, end, t, keys=None, interp=None, ease=None, geometry=None):
    """(mesh, xform, rms) for the component's inputs; ComponentError with the message otherwise."""
    if geometry is None:
        import Rhino.Geometry as geometry  # noqa: N813
    if t is None or not (0.0 <= float(t) <= 1.0):
        raise ComponentError("t = %s is outside [0, 1]" % t)
    meshes = [start] + list(keys or []) + [end]
    names = ["start"] + ["keys[%d]" % i for i in range(len(keys or []))] + ["end"]
    with contextlib.ExitStack() as stack:
        poses = [vertices_of(m, n, stack) for m, n in zip(meshes, names)]
        for p, n in zip(poses[1:], names[1:]):
            if len(p) != len(poses[0]):
                raise ComponentError("%s has %d vertices, start has %d: the poses must be the same mesh"
                                     % (n, len(p), len(poses[0])))
        try:
            plan = pt.Plan(poses, frames=len(poses), interp=interp or "linear", ease=ease or "linear", names=names)
        except pt.Error as e:
            raise ComponentError(str(e))
    xform = transform_of(plan.pose(float(t) * (len(poses) - 1)), geometry)
    moved = start.DuplicateMesh() if hasattr(start, "DuplicateMesh") else start.Duplicate()
    moved.Transform(xform)  # rigid: START's vertices, normals, UVs and colours carried along
    return moved, xform, plan.rms


if "ghenv" in globals():  # inside Grasshopper: the component's globals are its inputs and outputs
    import Grasshopper

    try:
        mesh, xform, rms = solve(start, end, t, keys, interp, ease)  # noqa: F821 (inputs)
    except ComponentError as e:
        mesh = xform = rms = None
        ghenv.Component.AddRuntimeMessage(Grasshopper.Kernel.GH_RuntimeMessageLevel.Error, str(e))  # noqa: F821

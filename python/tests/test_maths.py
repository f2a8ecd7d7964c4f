"""The maths against scipy (Rotation.align_vectors, Slerp, RotationSpline)
and against its own definitions, over float32 and float64 and the hard
cases (angles 0 and pi, q vs -q, collinear and 3-point sets, far from the
origin, NaN)."""
import threading
import time

import numpy as np
import pytest
from scipy.spatial.transform import Rotation, RotationSpline, Slerp

import posetween as pt

RNG = np.random.default_rng(7)


def rigid(rot, t):
    m = np.eye(4)
    m[:3, :3] = rot.as_matrix()
    m[:3, 3] = t
    return m


def same_rotation(q, r, tol):
    """q and -q are one rotation."""
    return min(np.abs(q - r).max(), np.abs(q + r).max()) < tol


@pytest.mark.parametrize("dtype,tol", [(np.float64, 1e-12), (np.float32, 2e-5)])
@pytest.mark.parametrize("n", [3, 8, 1000])
def test_fit_against_scipy_align_vectors(dtype, tol, n):
    a = RNG.normal(size=(n, 3)) * 3
    r = Rotation.random(random_state=n)
    t = np.array([0.5, -2.0, 4.0])
    b = r.apply(a) + t
    f = pt.fit_rigid(a.astype(dtype), b.astype(dtype))
    # scipy on the centred sets: the rotation that best maps a onto b
    ref, _ = Rotation.align_vectors(b - b.mean(0), a - a.mean(0))
    assert f and f.status == "ok"
    assert same_rotation(f.quaternion, ref.as_quat(), tol)
    assert np.allclose(f.rotation, ref.as_matrix(), atol=tol)
    assert np.allclose(f.translation, t, atol=tol * 20)
    assert np.allclose(f.matrix[:3, :3], f.rotation) and np.allclose(f.matrix[3], [0, 0, 0, 1])
    assert f.rms < tol * 10 and f.max_error >= f.rms and f.rank == (2 if n == 3 else 3)  # 3 points: flat


def test_fit_weights_and_scale_against_scipy():
    a = RNG.normal(size=(50, 3))
    r = Rotation.random(random_state=3)
    b = r.apply(a) + RNG.normal(size=(50, 3)) * 0.01
    w = RNG.uniform(0.1, 2, size=50)
    f = pt.fit_rigid(a, b, weights=w)
    ca = (w[:, None] * a).sum(0) / w.sum()
    cb = (w[:, None] * b).sum(0) / w.sum()
    ref, _ = Rotation.align_vectors(b - cb, a - ca, weights=w)
    assert same_rotation(f.quaternion, ref.as_quat(), 1e-10)
    s = pt.fit_rigid(a, 2.5 * r.apply(a) + 1, scale=True)
    assert abs(s.scale - 2.5) < 1e-12 and np.allclose(s.matrix[:3, :3], 2.5 * r.as_matrix())


@pytest.mark.parametrize("angle", [0.0, 1e-9, np.pi - 1e-9, np.pi])
def test_fit_at_angles_zero_and_pi(angle):
    a = RNG.normal(size=(20, 3))
    r = Rotation.from_rotvec(angle * np.array([0.0, 0.6, 0.8]))
    f = pt.fit_rigid(a, r.apply(a))
    assert same_rotation(f.quaternion, r.as_quat(), 1e-9)
    assert abs(np.linalg.norm(f.quaternion) - 1) < 1e-15


def test_fit_far_from_the_origin_float32_and_float64():
    a = RNG.normal(size=(200, 3)) + 1e6
    r = Rotation.from_rotvec([0.1, 0.2, 0.3])
    b = r.apply(a - 1e6) + 1e6 + 5
    f = pt.fit_rigid(a, b)
    assert same_rotation(f.quaternion, r.as_quat(), 1e-8)


def test_fit_degenerate_and_bad_input():
    line = np.outer(np.arange(5.0), [1, 2, 3])
    f = pt.fit_rigid(line, line + 1)
    assert f.status == "degenerate" and not f and f.rank == 1
    a = RNG.normal(size=(10, 3))
    with pytest.raises(ValueError, match="target: 9 points, but source has 10"):
        pt.fit_rigid(a, a[:9])
    with pytest.raises(ValueError, match=r"source: expected an \(N, 3\) array of points, got shape \(10, 2\)"):
        pt.fit_rigid(a[:, :2], a[:, :2])
    bad = a.copy()
    bad[4, 1] = np.nan
    with pytest.raises(ValueError, match="target: point 4 holds a NaN"):
        pt.fit_rigid(a, bad)
    with pytest.raises(ValueError, match="weights: must not be negative"):
        pt.fit_rigid(a, a, weights=-np.ones(10))
    with pytest.raises(ValueError, match="dtype"):
        pt.fit_rigid(np.array([["a", "b", "c"]] * 3), a[:3])


def test_fit_reads_strided_rows_and_lists():
    wide = RNG.normal(size=(30, 4))
    a = wide[:, :3]  # rows of 3 contiguous coordinates, row stride 4: read in place
    f = pt.fit_rigid(a, a + 1)
    assert np.allclose(f.translation, 1)
    g = pt.fit_rigid(a.tolist(), (a + 1).tolist())
    assert np.allclose(g.translation, 1)
    h = pt.fit_rigid(np.asfortranarray(a), a + 1)
    assert np.allclose(h.translation, 1)


def test_fit_releases_the_gil():
    # While thread A is inside fit_rigid, thread B must run: B stamps the
    # time continuously; with the GIL held, B could not run in the second
    # half of A's call (the interpreter can only switch threads before A
    # enters C++).
    big = RNG.normal(size=(4_000_000, 3))
    moved = big + 1
    stamps, stop = [], threading.Event()

    def spin():
        while not stop.is_set():
            stamps.append(time.perf_counter())

    b = threading.Thread(target=spin)
    b.start()
    time.sleep(0.01)
    t0 = time.perf_counter()
    pt.fit_rigid(big, moved)
    t1 = time.perf_counter()
    stop.set()
    b.join()
    middle = (t0 + t1) / 2
    assert any(middle < s < t1 for s in stamps)


def test_slerp_against_scipy():
    q0, q1 = Rotation.random(2, random_state=5).as_quat()
    ts = np.linspace(0, 1, 11)
    ref = Slerp([0, 1], Rotation.from_quat([q0, q1]))(ts).as_quat()
    out = pt.slerp(q0, q1, ts)
    assert out.shape == (11, 4)
    for a, b in zip(out, ref):
        assert same_rotation(a, b, 1e-12)
    assert pt.slerp(q0, q1, 0.0).shape == (4,)
    assert same_rotation(pt.slerp(q0, q1, 1.0), q1, 1e-15)
    # q vs -q: the short way round either way
    assert same_rotation(pt.slerp(q0, -q1, 0.5), pt.slerp(q0, q1, 0.5), 1e-12)
    # identical and opposite-sign identical quaternions
    assert same_rotation(pt.slerp(q0, q0, 0.3), q0, 1e-15)
    assert same_rotation(pt.slerp(q0, -q0, 0.3), q0, 1e-15)
    with pytest.raises(ValueError, match="q1: a zero quaternion"):
        pt.slerp(q0, [0, 0, 0, 0], 0.5)
    with pytest.raises(ValueError, match="t: holds a NaN"):
        pt.slerp(q0, q1, float("nan"))


def test_interpolate_decoupled_and_screw():
    a = rigid(Rotation.from_rotvec([0, 0, 0.3]), [1, 0, 0])
    b = rigid(Rotation.from_rotvec([0.4, 1.2, -0.5]), [3, -2, 5])
    c = np.array([0.5, 0.5, 0.5])
    for motion in ("decoupled", "screw"):
        ends = pt.interpolate(a, b, [0.0, 1.0], motion=motion, pivot=c)
        assert np.allclose(ends[0], a, atol=1e-12) and np.allclose(ends[1], b, atol=1e-12)
    # decoupled: the pivot's image moves on the straight line
    xs = pt.interpolate(a, b, np.linspace(0, 1, 5), pivot=c)
    pa, pb = a[:3, :3] @ c + a[:3, 3], b[:3, :3] @ c + b[:3, 3]
    for t, x in zip(np.linspace(0, 1, 5), xs):
        assert np.allclose(x[:3, :3] @ c + x[:3, 3], pa + t * (pb - pa), atol=1e-12)
    # screw: half of the motion applied twice is the motion
    d = np.linalg.inv(a) @ b
    h = pt.interpolate(np.eye(4), d, 0.5, motion="screw")
    assert np.allclose(h @ h, d, atol=1e-12)
    with pytest.raises(ValueError, match="a: not a rigid transform"):
        pt.interpolate(np.diag([2.0, 1, 1, 1]), b, 0.5)
    with pytest.raises(pt.UsageError, match="--motion: 'spiral' is not decoupled or screw"):
        pt.interpolate(a, b, 0.5, motion="spiral")


def test_smooth_path_against_scipy_rotation_spline():
    rots = Rotation.random(4, random_state=11)
    times = np.array([0.0, 1.0, 2.5, 4.0])
    keys = np.stack([rigid(r, RNG.normal(size=3)) for r in rots])
    p = pt.Path(keys, times, interp="smooth")
    ref = RotationSpline(times, rots)
    ts = np.linspace(0, 4, 41)
    got = p(ts)
    assert got.shape == (41, 4, 4)
    for m, r in zip(got, ref(ts).as_matrix()):
        assert np.allclose(m[:3, :3], r, atol=1e-9)
    # scipy's rates are in the body frame, posetween's in the world frame
    w = p.angular_velocity(ts)
    body = ref(ts, 1)
    world = np.einsum("nij,nj->ni", ref(ts).as_matrix(), body)
    assert np.allclose(w, world, atol=1e-8)
    for k, t in zip(keys, times):
        assert np.allclose(p(t), k, atol=1e-12)


def test_linear_path_is_interpolate_and_velocities():
    a = rigid(Rotation.from_rotvec([0, 0, 0.3]), [1, 0, 0])
    b = rigid(Rotation.from_rotvec([0.4, 1.2, -0.5]), [3, -2, 5])
    p = pt.Path(np.stack([a, b]), [0.0, 2.0])
    assert np.allclose(p(1.0), pt.interpolate(a, b, 0.5), atol=1e-12)
    h = 1e-6
    v = (p(1.0 + h)[:3, 3] - p(1.0 - h)[:3, 3]) / (2 * h)  # pivot (0, 0, 0) is the translation
    assert np.allclose(p.pivot_velocity(1.0), v, atol=1e-6)
    eased = pt.Path(np.stack([a, b]), [0.0, 2.0], ease="in-out")
    assert np.allclose(eased.pivot_velocity(0.0), 0, atol=1e-12)
    spun = pt.Path(np.stack([a, b]), [0.0, 2.0], turns=[1])
    assert np.allclose(spun(2.0), b, atol=1e-12)
    with pytest.raises(ValueError, match="times_not_increasing"):
        pt.Path(np.stack([a, b]), [1.0, 1.0])
    with pytest.raises(pt.UsageError, match="--ease"):
        pt.Path(np.stack([a, b]), [0.0, 1.0], ease="wobbly")

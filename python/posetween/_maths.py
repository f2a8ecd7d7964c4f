"""The maths from Python: fit_rigid (one set or a batch), slerp, interpolate, Path."""

from ctypes import byref, c_void_p
from typing import Any, Iterator, Optional, Sequence, Union

import numpy as np
import numpy.typing as npt

from . import _arrays as arrays
from . import _native as native
from ._arrays import Doubles
from ._native import lib

ArrayLike = npt.ArrayLike

# pt_fit_result as a numpy record (the C layout: 27 doubles, rank, status).
FIT_DTYPE = np.dtype([("matrix", "<f8", (16,)), ("quaternion", "<f8", (4,)), ("translation", "<f8", (3,)),
                      ("scale", "<f8"), ("rms", "<f8"), ("max_error", "<f8"), ("uniqueness", "<f8"),
                      ("rank", "<i4"), ("status", "<i4")])
assert FIT_DTYPE.itemsize == 224
_STATUS = {native.OK: "ok", native.DEGENERATE: "degenerate", native.NON_FINITE: "non_finite",
           native.TOO_FEW_POINTS: "too_few_points"}


def _rotations(q: Doubles) -> Doubles:
    """(B, 3, 3) rotation matrices of (B, 4) unit quaternions x, y, z, w."""
    x, y, z, w = q[:, 0], q[:, 1], q[:, 2], q[:, 3]
    r: Doubles = np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w),
                           2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w),
                           2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)], axis=-1)
    return r.reshape(-1, 3, 3)


class FitResult:
    """The rigid (or similarity) transform that best maps source onto target, with its
    diagnostics. It maps a source point p to scale * rotation @ p + translation."""
    __slots__ = ("_r",)

    def __init__(self, record: native.FitRecord) -> None:
        self._r = record

    @property
    def matrix(self) -> Doubles:
        """(4, 4) homogeneous matrix: m[:3, :3] = scale * rotation, m[:3, 3] = translation"""
        m: Doubles = np.array(self._r.matrix, dtype=np.float64).reshape(4, 4)
        return m

    @property
    def rotation(self) -> Doubles:
        """(3, 3) rotation matrix, acting on column vectors"""
        r: Doubles = _rotations(self.quaternion[None, :])[0]
        return r

    @property
    def quaternion(self) -> Doubles:
        """(4,) unit quaternion x, y, z, w (scipy's order), w >= 0"""
        q: Doubles = np.array(self._r.quaternion, dtype=np.float64)
        return q

    @property
    def translation(self) -> Doubles:
        """(3,) translation"""
        t: Doubles = np.array(self._r.translation, dtype=np.float64)
        return t

    @property
    def scale(self) -> float:
        """the uniform scale (1 unless scale=True)"""
        return float(self._r.scale)

    @property
    def rms(self) -> float:
        """root mean square distance between the moved source and target, in their units"""
        return float(self._r.rms)

    @property
    def max_error(self) -> float:
        """largest such distance"""
        return float(self._r.max_error)

    @property
    def rank(self) -> int:
        """0 (all points coincide), 1 (collinear), 2 (flat) or 3: how well the rotation is determined"""
        return int(self._r.rank)

    @property
    def uniqueness(self) -> float:
        """0 when the rotation is not unique; small when barely determined"""
        return float(self._r.uniqueness)

    @property
    def status(self) -> str:
        """'ok', or 'degenerate' (rank < 2: the rotation is not determined; the smallest that fits)"""
        return _STATUS.get(int(self._r.status), "error")

    def __bool__(self) -> bool:
        return int(self._r.status) == native.OK

    def __repr__(self) -> str:
        q = self.quaternion
        angle = 2 * float(np.arctan2(np.linalg.norm(q[:3]), q[3]))
        return "FitResult(status=%r, rms=%r, angle=%r)" % (self.status, self.rms, angle)


class FitBatch:
    """B fits at once (fit_rigid_batch): every field with a leading axis of B; fits[i]
    is the FitResult of set i."""
    __slots__ = ("_r",)

    def __init__(self, records: Any) -> None:
        self._r = records

    def __len__(self) -> int:
        return len(self._r)

    def __getitem__(self, i: int) -> FitResult:
        return FitResult(native.FitRecord.from_buffer_copy(self._r[i].tobytes()))

    def __iter__(self) -> Iterator[FitResult]:
        return (self[i] for i in range(len(self._r)))

    @property
    def matrix(self) -> Doubles:
        """(B, 4, 4)"""
        m: Doubles = self._r["matrix"].reshape(-1, 4, 4).copy()
        return m

    @property
    def rotation(self) -> Doubles:
        """(B, 3, 3)"""
        return _rotations(self._r["quaternion"])

    @property
    def quaternion(self) -> Doubles:
        """(B, 4) x, y, z, w"""
        q: Doubles = self._r["quaternion"].copy()
        return q

    @property
    def translation(self) -> Doubles:
        """(B, 3)"""
        t: Doubles = self._r["translation"].copy()
        return t

    @property
    def scale(self) -> Doubles:
        s: Doubles = self._r["scale"].copy()
        return s

    @property
    def rms(self) -> Doubles:
        s: Doubles = self._r["rms"].copy()
        return s

    @property
    def max_error(self) -> Doubles:
        s: Doubles = self._r["max_error"].copy()
        return s

    @property
    def rank(self) -> "npt.NDArray[np.int32]":
        s: "npt.NDArray[np.int32]" = self._r["rank"].copy()
        return s

    @property
    def ok(self) -> "npt.NDArray[np.bool_]":
        """(B,) True where the fit's status is 'ok'"""
        s: "npt.NDArray[np.bool_]" = self._r["status"] == native.OK
        return s

    @property
    def status(self) -> "list[str]":
        return [_STATUS.get(int(s), "error") for s in self._r["status"]]

    def __repr__(self) -> str:
        return "FitBatch(%d fits, %d ok)" % (len(self._r), int(self.ok.sum()))


def _pair(source: ArrayLike, target: ArrayLike) -> "tuple[np.ndarray[Any, Any], np.ndarray[Any, Any]]":
    a, b = arrays.points(source, "source"), arrays.points(target, "target")
    if a.shape[0] != b.shape[0]:
        raise ValueError("target: %d points, but source has %d" % (b.shape[0], a.shape[0]))
    if a.dtype != b.dtype:  # one precision for both: the wider
        a, b = np.ascontiguousarray(a, np.float64), np.ascontiguousarray(b, np.float64)
    return a, b


def _weights(weights: Optional[ArrayLike], shape: Sequence[int]) -> Optional[Doubles]:
    if weights is None:
        return None
    w = arrays.doubles(weights, "weights", shape, finite=False)
    if (w < 0).any():
        raise ValueError("weights: must not be negative")
    return w


def fit_rigid(source: ArrayLike, target: ArrayLike, weights: Optional[ArrayLike] = None,
              scale: bool = False) -> FitResult:
    """The rigid transform that best maps source onto target (Horn's closed form).

    Finds rotation R and translation t minimising sum_i w_i |R source_i + t - target_i|^2
    over all points (with scale=True also a uniform scale s, Umeyama's). Sums run in
    double precision even for float32 input.

    source, target: (N, 3) array-likes of the same N, float32 or float64 (rows of 3
        contiguous coordinates are read in place, without a copy); point i of source is
        point i of target.
    weights: optional (N,) non-negative weights.
    scale: also fit a uniform scale.

    Returns a FitResult: rotation (3, 3), quaternion (4,) as x, y, z, w, translation (3,),
    matrix (4, 4), scale, rms and max_error (in the points' units), rank, status ('ok' or
    'degenerate' for collinear or coincident points, whose rotation is not determined);
    bool(fit) is status == 'ok'.
    Raises ValueError for arrays of the wrong shape, of different lengths, or holding NaN.
    """
    a, b = _pair(source, target)
    held = _weights(weights, [a.shape[0]])  # alive through the call
    w = None if held is None else arrays.address(held)
    out = native.FitRecord()
    status = lib.pt_fit(arrays.address(a), arrays.address(b), a.shape[0], arrays.stride(a), arrays.stride(b),
                        native.FLOAT32 if a.dtype == np.float32 else native.FLOAT64, w, 1 if scale else 0, byref(out))
    if status not in (native.OK, native.DEGENERATE):
        raise native.fail(status)
    return FitResult(out)


def _sets(obj: ArrayLike, name: str) -> "np.ndarray[Any, Any]":
    a = np.asarray(obj)
    if a.dtype.kind not in "fiu":
        raise ValueError("%s: expected a (B, N, 3) array of numbers, got dtype %s" % (name, a.dtype))
    if a.ndim != 3 or a.shape[2] != 3:
        raise ValueError("%s: expected a (B, N, 3) array of point sets, got shape %s" % (name, arrays.shape_of(a)))
    return np.ascontiguousarray(a, dtype=a.dtype if a.dtype in (np.float32, np.float64) else np.float64)


def fit_rigid_batch(source: ArrayLike, target: ArrayLike, weights: Optional[ArrayLike] = None,
                    scale: bool = False) -> FitBatch:
    """fit_rigid of B point sets in one call: source and target (B, N, 3), weights (B, N).

    Returns a FitBatch: matrix (B, 4, 4), rotation (B, 3, 3), quaternion (B, 4),
    translation (B, 3), scale, rms, max_error, rank (B,), ok (B,) and status (B strings:
    'ok', 'degenerate', 'non_finite' for a set holding NaN); batch[i] is set i's FitResult.
    Sets are fitted on every core when there are many.
    """
    a, b = _sets(source, "source"), _sets(target, "target")
    if a.shape != b.shape:
        raise ValueError("target: shape %s, but source has %s" % (arrays.shape_of(b), arrays.shape_of(a)))
    if a.dtype != b.dtype:
        a, b = np.ascontiguousarray(a, np.float64), np.ascontiguousarray(b, np.float64)
    w = _weights(weights, [a.shape[0], a.shape[1]])
    out = np.zeros(a.shape[0], FIT_DTYPE)
    native.check(lib.pt_fit_batch(a.ctypes.data, b.ctypes.data, a.shape[0], a.shape[1],
                                  native.FLOAT32 if a.dtype == np.float32 else native.FLOAT64,
                                  None if w is None else w.ctypes.data, 1 if scale else 0, out.ctypes.data))
    return FitBatch(out)


def slerp(q0: ArrayLike, q1: ArrayLike, t: Union[float, ArrayLike]) -> Doubles:
    """Spherical linear interpolation of unit quaternions, the short way round.

    q0, q1: (4,) quaternions as x, y, z, w (scipy's order; normalised on input).
    t: a number (0 gives q0, 1 gives q1) -> (4,), or an array of n numbers -> (n, 4).
    The result has w of the same sign as the interpolation gives (q and -q are the same
    rotation).
    """
    a, b = arrays.doubles(q0, "q0", [4], False), arrays.doubles(q1, "q1", [4], False)
    ts, scalar = arrays.times(t)
    out = np.empty((len(ts), 4))
    native.check(lib.pt_slerp(a.ctypes.data, b.ctypes.data, ts.ctypes.data, len(ts), out.ctypes.data))
    return out[0] if scalar else out


def interpolate(a: ArrayLike, b: ArrayLike, t: Union[float, ArrayLike], motion: str = "decoupled",
                pivot: ArrayLike = (0.0, 0.0, 0.0)) -> Doubles:
    """The rigid motion between two poses at time t.

    a, b: (4, 4) rigid matrices (m[:3, :3] a rotation, m[:3, 3] the translation, bottom
        row 0 0 0 1).
    t: a number -> (4, 4), or an array of n numbers -> (n, 4, 4); 0 gives a, 1 gives b.
    motion: 'decoupled' (the rotation slerped about `pivot`, which moves on a straight
        line: p -> R(t)(p - c) + c + t (X(c) - c)) or 'screw' (the SE(3) geodesic,
        exp(t log X)).
    pivot: (3,) the point, in a's input coordinates, that moves straight (decoupled).
    """
    x0, x1 = arrays.doubles(a, "a", [4, 4]), arrays.doubles(b, "b", [4, 4])
    c = arrays.doubles(pivot, "pivot", [3])
    ts, scalar = arrays.times(t)
    out = np.empty((len(ts), 4, 4))
    native.check(lib.pt_interpolate_at(x0.ctypes.data, x1.ctypes.data, ts.ctypes.data, len(ts),
                                       str(motion).encode(), c.ctypes.data, out.ctypes.data))
    return out[0] if scalar else out


class Path:
    """A path of poses through key poses at increasing times: linear segments or a C2 spline."""

    def __init__(self, keys: ArrayLike, times: ArrayLike, interp: str = "linear", ease: str = "linear",
                 turns: Optional[Sequence[int]] = None, pivot: ArrayLike = (0.0, 0.0, 0.0),
                 end_condition: str = "chord", motion: str = "decoupled") -> None:
        """keys: (K, 4, 4) rigid matrices, K >= 2; times: (K,) strictly increasing.
        interp: 'linear' (each segment as interpolate moves it) or 'smooth' (a C2 path:
            scipy's RotationSpline construction for the rotation, a C2 cubic spline for the
            pivot).
        ease: time warp of every segment, as tween_cli's --ease: 'linear', 'ease', 'in',
            'out', 'in-out' or 'cubic-bezier:X1,Y1,X2,Y2'.
        turns: optional K - 1 integers, extra full turns per segment (-1: the long way round).
        pivot: (3,) the body point that moves on the line (linear) or the spline (smooth).
        end_condition: 'chord' (scipy's) or 'natural', for smooth paths.
        motion: 'decoupled' or 'screw' (linear paths only).
        Raises ValueError (or UsageError) for keys, times or options that cannot make a path.
        """
        k = arrays.doubles(keys, "keys", [-1, 4, 4])
        self._times = arrays.doubles(times, "times", [k.shape[0]])
        c = arrays.doubles(pivot, "pivot", [3])
        spins = None if turns is None else np.ascontiguousarray([int(n) for n in turns], dtype=np.int64)
        handle = c_void_p()
        native.check(lib.pt_path_new(k.ctypes.data, k.shape[0], self._times.ctypes.data, interp.encode(),
                                     ease.encode(), None if spins is None else spins.ctypes.data,
                                     0 if spins is None else len(spins), c.ctypes.data, end_condition.encode(),
                                     motion.encode(), byref(handle)))
        self._h = native.Handle(handle, lib.pt_path_free)

    def _eval(self, quantity: int, t: Union[float, ArrayLike], size: int) -> Doubles:
        ts, scalar = arrays.times(t)
        out = np.empty((len(ts), size))
        native.check(lib.pt_path_eval(self._h.ptr, quantity, ts.ctypes.data, len(ts), out.ctypes.data))
        shaped: Doubles = out.reshape((len(ts), 4, 4)) if size == 16 else out
        return shaped[0] if scalar else shaped

    def __call__(self, t: Union[float, ArrayLike]) -> Doubles:
        """The pose at time t: (4, 4) for a number, (n, 4, 4) for n times; clamped to the key times."""
        return self._eval(0, t, 16)

    def angular_velocity(self, t: Union[float, ArrayLike]) -> Doubles:
        """World-frame angular velocity at t, radians per unit of time: (3,) or (n, 3)."""
        return self._eval(1, t, 3)

    def pivot_velocity(self, t: Union[float, ArrayLike]) -> Doubles:
        """Velocity of the pivot at t: (3,) or (n, 3)."""
        return self._eval(2, t, 3)

    @property
    def times(self) -> Doubles:
        """(K,) the key times"""
        return self._times.copy()

"""numpy in and out: arrays checked once (shape, dtype), each error a ValueError that
names the argument and says why (finiteness is the library's to check: it names the
point)."""

import ctypes
from typing import Any, List, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

Doubles = npt.NDArray[np.float64]


def shape_of(a: "np.ndarray[Any, Any]") -> str:
    return "(" + ", ".join(str(n) for n in a.shape) + ("," if a.ndim == 1 else "") + ")"


def _in_place(a: "np.ndarray[Any, Any]") -> bool:
    """Rows of 3 contiguous float32 or float64 coordinates, any non-negative row stride."""
    item = a.itemsize
    return (a.dtype in (np.float32, np.float64) and a.ndim == 2 and a.shape[1] == 3 and a.strides[1] == item
            and a.strides[0] >= 0 and a.strides[0] % item == 0)


def points(obj: Any, name: str) -> "np.ndarray[Any, Any]":
    """An (N, 3) array, float32 or float64 rows read in place, anything else copied to float64."""
    if isinstance(obj, np.ndarray) and _in_place(obj):
        return obj
    try:
        a = np.asarray(obj)
    except (ValueError, TypeError):
        raise ValueError("%s: expected an (N, 3) array of points" % name) from None
    if a.dtype.kind not in "fiu":
        raise ValueError("%s: expected an (N, 3) array of numbers, got dtype %s" % (name, a.dtype))
    if a.ndim != 2 or a.shape[1] != 3:
        raise ValueError("%s: expected an (N, 3) array of points, got shape %s" % (name, shape_of(a)))
    return a if _in_place(a) else np.ascontiguousarray(a, dtype=np.float64)


def stride(a: "np.ndarray[Any, Any]") -> int:
    """Numbers from one row to the next (3 for a single row)."""
    return a.strides[0] // a.itemsize if a.shape[0] > 1 else 3


def doubles(obj: Any, name: str, shape: Sequence[int], finite: bool = True) -> Doubles:
    """A C-contiguous float64 array of this shape (-1: any size)."""
    try:
        a = np.ascontiguousarray(obj, dtype=np.float64)
    except (ValueError, TypeError):
        raise ValueError("%s: expected an array of numbers" % name) from None
    if a.ndim != len(shape) or any(s >= 0 and n != s for n, s in zip(a.shape, shape)):
        want = "(" + ", ".join("n" if s < 0 else str(s) for s in shape) + ("," if len(shape) == 1 else "") + ")"
        raise ValueError("%s: expected shape %s, got %s" % (name, want, shape_of(a)))
    if finite and not np.isfinite(a).all():
        raise ValueError("%s: holds a NaN or an infinity" % name)
    return a


def times(obj: Any, name: str = "t") -> Tuple[Doubles, bool]:
    """t as a number (scalar: True) or as a 1-D array of numbers."""
    if isinstance(obj, (float, int)) and not isinstance(obj, bool):
        return np.array([float(obj)]), True
    try:
        a = np.ascontiguousarray(obj, dtype=np.float64)
    except (ValueError, TypeError):
        raise ValueError("%s: expected a number or a 1-D array of numbers" % name) from None
    if a.ndim > 1:
        raise ValueError("%s: expected a number or a 1-D array of numbers" % name)
    return a.reshape(-1), a.ndim == 0


def indices(obj: Any, name: str, bound: int) -> "npt.NDArray[np.uint32]":
    """A 1-D array of indices in [0, bound), as uint32 for the library."""
    if obj is None:
        return np.zeros(0, np.uint32)
    try:
        a = np.asarray(obj, dtype=np.int64)
    except (ValueError, TypeError, OverflowError):
        raise ValueError("%s: expected a 1-D array of indices" % name) from None
    if a.ndim != 1:
        raise ValueError("%s: expected a 1-D array of indices" % name)
    if a.size and (a.min() < 0 or a.max() >= bound):
        v = int(a.min()) if a.min() < 0 else int(a.max())
        raise ValueError("%s: index %d is outside 0..%d" % (name, v, bound - 1))
    return np.ascontiguousarray(a, dtype=np.uint32)


def integers_text(values: Optional[Sequence[int]]) -> Optional[str]:
    """[0, 8, 20] as the options' text '0,8,20' (None: not given)."""
    if values is None:
        return None
    return ",".join(str(int(v)) for v in values)


def pivot_text(pivot: Union[None, str, Any]) -> str:
    """None (each body's centroid), 'centroid', 'origin' or (x, y, z), as --pivot's text."""
    if pivot is None:
        return "centroid"
    if isinstance(pivot, str):
        return pivot
    c = doubles(pivot, "pivot", [3])
    return ",".join(repr(float(x)) for x in c)


def address(a: "np.ndarray[Any, Any]") -> int:
    """The address of an array's first element. A writable contiguous array's is read
    through the buffer protocol (half the cost of ndarray.ctypes: this is most of a small
    fit's time), any other array's through ndarray.ctypes."""
    try:
        return ctypes.addressof(ctypes.c_char.from_buffer(a))  # type: ignore[arg-type]
    except (TypeError, ValueError, BufferError):
        data: int = a.ctypes.data
        return data


def as_list(a: Any) -> List[Any]:
    out: List[Any] = list(a)
    return out

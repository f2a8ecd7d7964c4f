"""libposetween_c, the one compiled part of the package, through ctypes.

The library sits next to this file (libposetween_c.so, posetween_c.dll or
libposetween_c.dylib) and is loaded by its absolute path, so that no other
copy on the system's search path is taken instead. Its ABI version is
checked at import: a mismatch is an ImportError that says which library and
which versions, never a crash later.
"""

import collections
import ctypes
import os
import sys
import threading
import warnings
from ctypes import POINTER, byref, c_char_p, c_double, c_int, c_int32, c_int64, c_size_t, c_uint32, c_uint64, c_void_p
from typing import Any, Callable, Deque, List, Optional, Sequence, Tuple, TypeVar

from ._errors import Error, InputError, OutputError, PosetweenWarning, UsageError

ABI_VERSION = 2
FLOAT64, FLOAT32 = 0, 1  # pt_dtype

# Statuses (include/posetween_c.h).
OK, NULL_POINTER, TOO_FEW_POINTS, NON_FINITE, DEGENERATE, NOT_RIGID = 0, 1, 2, 3, 4, 5
T_OUT_OF_RANGE, BAD_MOTION, NOT_A_RIGID_MATRIX, BAD_TOLERANCE, INTERNAL = 6, 7, 8, 9, 10
USAGE, INPUT, OUTPUT, INTERRUPTED, BAD_ARGUMENT = 11, 12, 13, 14, 15


def _library_path() -> str:
    here = os.path.dirname(os.path.abspath(__file__))
    if sys.platform == "win32":
        name = "posetween_c.dll"
    elif sys.platform == "darwin":
        name = "libposetween_c.dylib"
    else:
        name = "libposetween_c.so"
    return os.path.join(here, name)


class FitRecord(ctypes.Structure):
    """pt_fit_result: 27 doubles, then rank and status (224 bytes)."""
    _fields_ = [("matrix", c_double * 16), ("quaternion", c_double * 4), ("translation", c_double * 3),
                ("scale", c_double), ("rms", c_double), ("max_error", c_double), ("uniqueness", c_double),
                ("rank", c_int32), ("status", c_int32)]


class MatchInfo(ctypes.Structure):
    _fields_ = [("transform", c_double * 16), ("rms", c_double), ("max_error", c_double),
                ("symmetries", c_uint64), ("has_order", c_int32), ("reserved", c_int32)]


class SceneSizes(ctypes.Structure):
    _fields_ = [("vertices", c_uint64), ("faces", c_uint64), ("corners", c_uint64), ("normals", c_uint64),
                ("texcoords", c_uint64), ("parts", c_uint64)]


class PlanInfo(ctypes.Structure):
    _fields_ = [("vertices", c_uint64), ("bodies", c_uint64), ("parts", c_uint64), ("keys", c_uint64),
                ("frames", c_int64), ("rms", c_double), ("tolerance", c_double)]


INFO = ctypes.CFUNCTYPE(None, c_void_p, c_char_p)
PROGRESS = ctypes.CFUNCTYPE(None, c_void_p, c_int64, c_int64)


class Events(ctypes.Structure):
    _fields_ = [("info", INFO), ("warning", INFO), ("progress", PROGRESS), ("user", c_void_p)]


_P = c_void_p  # data pointers: numpy's ctypes.data (an int) or None
_H = POINTER(c_void_p)  # out-parameters of handles
_S = POINTER(c_char_p)  # arrays of texts

_SIGNATURES = {
    "pt_abi_version": (c_uint32, []),
    "pt_version": (c_char_p, []),
    "pt_last_error": (c_char_p, []),
    "pt_status_string": (c_char_p, [c_int]),
    "pt_fit": (c_int, [_P, _P, c_size_t, c_size_t, c_size_t, c_int32, _P, c_int32, _P]),
    "pt_fit_batch": (c_int, [_P, _P, c_size_t, c_size_t, c_int32, _P, c_int32, _P]),
    "pt_slerp": (c_int, [_P, _P, _P, c_size_t, _P]),
    "pt_interpolate_at": (c_int, [_P, _P, _P, c_size_t, c_char_p, _P, _P]),
    "pt_path_new": (c_int, [_P, c_size_t, _P, c_char_p, c_char_p, _P, c_size_t, _P, c_char_p, c_char_p, _H]),
    "pt_path_eval": (c_int, [c_void_p, c_int32, _P, c_size_t, _P]),
    "pt_path_free": (None, [c_void_p]),
    "pt_match_new": (c_int, [_P, c_size_t, _P, c_size_t, c_double, c_char_p, _H]),
    "pt_match_get": (c_int, [c_void_p, POINTER(MatchInfo)]),
    "pt_match_order": (c_int, [c_void_p, _P]),
    "pt_match_positions": (c_int, [c_void_p, _P]),
    "pt_match_json": (c_char_p, [c_void_p]),
    "pt_match_free": (None, [c_void_p]),
    "pt_scene_read": (c_int, [c_char_p, _H]),
    "pt_scene_new": (c_int, [_P, c_size_t, _P, c_size_t, _P, c_size_t, c_char_p, _H]),
    "pt_scene_add_part": (c_int, [c_void_p, c_char_p, _P, c_size_t, _P, c_size_t, c_int64]),
    "pt_scene_get_sizes": (c_int, [c_void_p, POINTER(SceneSizes)]),
    "pt_scene_get_arrays": (c_int, [c_void_p, _P, _P, _P, _P, _P]),
    "pt_scene_get_part": (c_int, [c_void_p, c_size_t, POINTER(c_char_p), POINTER(c_uint64), POINTER(c_uint64),
                                  POINTER(c_int64)]),
    "pt_scene_get_part_indices": (c_int, [c_void_p, c_size_t, _P, _P]),
    "pt_scene_json": (c_char_p, [c_void_p]),
    "pt_scene_free": (None, [c_void_p]),
    "pt_cancel_new": (c_int, [_H]),
    "pt_cancel_set": (None, [c_void_p]),
    "pt_cancel_free": (None, [c_void_p]),
    "pt_text_data": (c_void_p, [c_void_p]),
    "pt_text_size": (c_size_t, [c_void_p]),
    "pt_text_free": (None, [c_void_p]),
    "pt_plan_new": (c_int, [_P, c_size_t, _S, _S, c_size_t, _H]),
    "pt_plan_from_poses": (c_int, [_P, _P, c_size_t, _P, _S, _S, c_size_t, _H]),
    "pt_plan_get_info": (c_int, [c_void_p, POINTER(PlanInfo)]),
    "pt_plan_positions": (c_int, [c_void_p, c_double, _P]),
    "pt_plan_positions_at": (c_int, [c_void_p, _P, c_size_t, c_void_p, _P]),
    "pt_plan_body_pose": (c_int, [c_void_p, c_size_t, c_double, _P]),
    "pt_plan_part_bodies": (c_int, [c_void_p, _P]),
    "pt_plan_key_frames": (c_int, [c_void_p, _P]),
    "pt_plan_json": (c_char_p, [c_void_p]),
    "pt_plan_free": (None, [c_void_p]),
    "pt_job_run": (c_int, [_S, c_size_t, POINTER(Events), c_void_p, _H]),
    "pt_viewer_page": (c_int, [c_char_p, c_size_t, c_char_p, c_int64, c_int64, c_int64, c_double, _P, c_size_t, _H]),
}


def _load() -> ctypes.CDLL:
    path = _library_path()
    if not os.path.exists(path):
        raise ImportError("posetween: its library %s is missing (a broken install: reinstall the package)" % path)
    try:
        lib = ctypes.CDLL(path)
    except OSError as e:
        raise ImportError("posetween: cannot load %s (%s)" % (path, e)) from e
    try:
        found = lib.pt_abi_version
    except AttributeError:
        raise ImportError("posetween: %s is not posetween's library of ABI %d (no pt_abi_version)"
                          % (path, ABI_VERSION)) from None
    found.restype, found.argtypes = c_uint32, []
    if found() != ABI_VERSION:
        raise ImportError("posetween: %s has ABI version %d, this package needs %d (the library and the Python "
                          "files come from different versions: reinstall the package)" % (path, found(), ABI_VERSION))
    for name, (restype, argtypes) in _SIGNATURES.items():
        f = getattr(lib, name)
        f.restype, f.argtypes = restype, argtypes
    return lib


lib = _load()
VERSION: str = lib.pt_version().decode()


def last_error() -> str:
    text: bytes = lib.pt_last_error()
    return text.decode("utf-8", "replace")


_CLASSES = {USAGE: UsageError, INPUT: InputError, NOT_RIGID: InputError, OUTPUT: OutputError, INTERNAL: Error}


def fail(status: int, hint: Optional[Callable[[str], str]] = None) -> BaseException:
    """The exception of a failed call (the message: the library's, for this thread)."""
    message = last_error()
    if hint:
        message = hint(message)
    if status == INTERRUPTED:
        return KeyboardInterrupt()
    return _CLASSES.get(status, ValueError)(message)


def check(status: int, hint: Optional[Callable[[str], str]] = None) -> None:
    if status != OK:
        raise fail(status, hint)


def texts(values: Sequence[str]) -> "ctypes.Array[c_char_p]":
    return (c_char_p * max(1, len(values)))(*[v.encode("utf-8", "surrogateescape") for v in values])


def take_text(handle: c_void_p) -> bytes:
    """The bytes of a pt_text, which is freed."""
    try:
        return ctypes.string_at(lib.pt_text_data(handle), lib.pt_text_size(handle))
    finally:
        lib.pt_text_free(handle)


class Handle:
    """An owned library object, freed with its pt_*_free when collected."""
    __slots__ = ("ptr", "_free")

    def __init__(self, ptr: c_void_p, free: Callable[[c_void_p], None]) -> None:
        self.ptr, self._free = ptr, free

    def __del__(self) -> None:
        if self.ptr:
            self._free(self.ptr)
            self.ptr = c_void_p()


R = TypeVar("R")


def interruptibly(work: Callable[[Optional[c_void_p]], R], poll: Optional[Callable[[], None]] = None) -> R:
    """Runs work(cancel) on a thread of its own while this thread, every 50 ms, calls
    poll (messages, progress) and stays open to Ctrl-C. On Ctrl-C (or an exception
    from poll) the cancel flag is raised, the work is waited for (it stops at its next
    check and rolls back) and the exception propagates."""
    flag = c_void_p()
    check(lib.pt_cancel_new(byref(flag)))
    result: List[Any] = []
    failure: List[BaseException] = []
    # Not Thread.join: a join interrupted by Ctrl-C can mark a running thread as
    # stopped (CPython 3.9 to 3.12, bpo-45274's fix); an Event is safe to interrupt.
    finished = threading.Event()

    def run() -> None:
        try:
            result.append(work(flag))
        except BaseException as e:  # noqa: B902 - rethrown in the caller's thread
            failure.append(e)
        finally:
            finished.set()

    worker = threading.Thread(target=run, name="posetween", daemon=True)
    stopping: Optional[BaseException] = None
    try:
        worker.start()
        while not finished.is_set():
            try:
                finished.wait(0.05)
                if poll and stopping is None:
                    poll()
            except BaseException as e:  # noqa: B902 - Ctrl-C or poll's error: stop the work, then raise
                if stopping is None:
                    stopping = e
                    lib.pt_cancel_set(flag)
        if poll and stopping is None:
            poll()  # the last messages
    finally:
        lib.pt_cancel_free(flag)
    if stopping is not None:
        raise stopping
    if failure:
        raise failure[0]
    return result[0]  # type: ignore[no-any-return]


class Mailbox:
    """Messages of a running job, said in the caller's thread: info lines to stderr
    (when verbose), warnings as PosetweenWarning, progress to its callback."""

    def __init__(self, verbose: bool, progress: Optional[Callable[[int, int], Any]]) -> None:
        self.lines: Deque[Tuple[bool, str]] = collections.deque()
        self.done, self.total = -1, 0
        self.verbose, self.progress = verbose, progress
        self.events = Events(INFO(self._info), INFO(self._warning), PROGRESS(self._progress), None)

    def _info(self, _user: Any, text: bytes) -> None:
        self.lines.append((False, text.decode("utf-8", "replace")))

    def _warning(self, _user: Any, text: bytes) -> None:
        self.lines.append((True, text.decode("utf-8", "replace")))

    def _progress(self, _user: Any, done: int, total: int) -> None:
        self.done, self.total = done, total

    def say(self) -> None:
        while self.lines:
            warning, text = self.lines.popleft()
            if warning:
                warnings.warn(text, PosetweenWarning, stacklevel=4)
            elif self.verbose:
                sys.stderr.write("posetween: " + text + "\n")
        if self.progress is not None and self.done >= 0:
            self.progress(self.done, self.total)

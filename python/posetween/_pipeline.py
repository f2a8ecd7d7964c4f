"""The scene library from Python: read, match, Plan, animate, tween (tween_cli's job,
its options handed over as tween_cli's own text)."""

import json
import os
import types
import warnings
from ctypes import byref, c_char_p, c_int64, c_uint64, c_void_p
from typing import Any, Callable, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

from . import _arrays as arrays
from . import _native as native
from ._arrays import Doubles
from ._errors import PosetweenWarning, UsageError
from ._native import lib

ArrayLike = npt.ArrayLike
Pivot = Union[None, str, ArrayLike]


def _path_bytes(path: Union[str, "os.PathLike[str]"]) -> bytes:
    return os.fspath(path).encode("utf-8", "surrogateescape")


def _warn_all(texts: Sequence[str]) -> None:
    for w in texts:
        warnings.warn(w, PosetweenWarning, stacklevel=3)


def _python_hints(message: str) -> str:
    """The plan's hints name tween_cli's options; in Python they are keywords."""
    return message.replace("(--tolerance to relax)", "(tolerance= to relax)")


def _scene_namespace(handle: native.Handle) -> types.SimpleNamespace:
    sizes = native.SceneSizes()
    native.check(lib.pt_scene_get_sizes(handle.ptr, byref(sizes)))
    v = np.empty((sizes.vertices, 3))
    fs, fi = np.empty(sizes.faces, np.uint32), np.empty(sizes.corners, np.uint32)
    n, uv = np.empty((sizes.normals, 3)), np.empty((sizes.texcoords, 2))
    native.check(lib.pt_scene_get_arrays(handle.ptr, v.ctypes.data, fs.ctypes.data, fi.ctypes.data, n.ctypes.data,
                                         uv.ctypes.data))
    parts: List[Tuple[str, npt.NDArray[np.int64], npt.NDArray[np.int64]]] = []
    parents: List[int] = []
    for i in range(sizes.parts):
        name, nv, nf, parent = c_char_p(), c_uint64(), c_uint64(), c_int64()
        native.check(lib.pt_scene_get_part(handle.ptr, i, byref(name), byref(nv), byref(nf), byref(parent)))
        pv, pf = np.empty(nv.value, np.uint32), np.empty(nf.value, np.uint32)
        native.check(lib.pt_scene_get_part_indices(handle.ptr, i, pv.ctypes.data, pf.ctypes.data))
        parts.append(((name.value or b"").decode("utf-8", "replace"), pv.astype(np.int64), pf.astype(np.int64)))
        parents.append(parent.value)
    facts = json.loads(lib.pt_scene_json(handle.ptr))
    return types.SimpleNamespace(vertices=v, face_sizes=fs.astype(np.int64), face_indices=fi.astype(np.int64),
                                 normals=n, texcoords=uv, parts=parts, part_parents=parents,
                                 warnings=list(facts["warnings"]))


def read(path: Union[str, "os.PathLike[str]"]) -> Any:
    """Reads one pose file (OBJ, OFF, PLY, STL, glTF, GLB) as tween_cli reads it.

    Returns a namespace: vertices (V, 3) float64; face_sizes (F,) and face_indices (sum of
    sizes,) int64 (face f's corners follow one another); normals (V, 3) or (0, 3);
    texcoords (V, 2) or (0, 2); parts: a list of (name, vertex indices, face indices), one
    per glTF mesh node or OBJ object/group (else the whole file); part_parents: each part's
    parent part in the glTF node tree (-1: none); warnings: what the reader fixed up.
    Raises InputError naming the file and the reason (missing, corrupt, non-finite, ...).
    """
    encoded = _path_bytes(path)

    def work(_cancel: Optional[c_void_p]) -> native.Handle:
        h = c_void_p()
        native.check(lib.pt_scene_read(encoded, byref(h)))
        return native.Handle(h, lib.pt_scene_free)

    return _scene_namespace(native.interruptibly(work))


def match(source: ArrayLike, target: ArrayLike, tolerance: Optional[float] = None,
          symmetry: str = "error") -> Any:
    """The vertex correspondence of two poses of one shape listed in different orders.

    source, target: (N, 3) and (M, 3) points (M may differ from N: both are welded first).
    tolerance: how far a moved source point may lie from its partner, relative to source's
        bounding-box diagonal (None: 1e-4, tween_cli's default).
    symmetry: 'error' (a symmetric shape raises InputError with its count of symmetries)
        or 'smallest' (the symmetry that turns least, with a PosetweenWarning).
    Returns a namespace: order (N,) int64, target[order[i]] is source[i]'s partner (None
    when the vertex sets differ even after welding: registered by surface); positions
    (N, 3), the target in source's order; symmetries; transform (4, 4); rms; max_error;
    notes.
    """
    a = np.ascontiguousarray(arrays.points(source, "source"), np.float64)
    b = np.ascontiguousarray(arrays.points(target, "target"), np.float64)
    tol = -1.0 if tolerance is None else float(tolerance)

    def work(_cancel: Optional[c_void_p]) -> native.Handle:
        h = c_void_p()
        native.check(lib.pt_match_new(a.ctypes.data, len(a), b.ctypes.data, len(b), tol, symmetry.encode(), byref(h)))
        return native.Handle(h, lib.pt_match_free)

    h = native.interruptibly(work)
    info = native.MatchInfo()
    native.check(lib.pt_match_get(h.ptr, byref(info)))
    facts = json.loads(lib.pt_match_json(h.ptr))
    _warn_all(facts["warnings"])
    order: Optional[npt.NDArray[np.int64]] = None
    if info.has_order:
        order = np.empty(len(a), np.int64)
        native.check(lib.pt_match_order(h.ptr, order.ctypes.data))
    positions = np.empty((len(a), 3))
    native.check(lib.pt_match_positions(h.ptr, positions.ctypes.data))
    return types.SimpleNamespace(order=order, positions=positions, symmetries=int(info.symmetries),
                                 transform=np.array(info.transform).reshape(4, 4), rms=info.rms,
                                 max_error=info.max_error, notes=list(facts["notes"]))


def _motion_options(frames: int, key_frames: Optional[Sequence[int]], interp: str, ease: str,
                    turns: Optional[Sequence[int]], motion: str, pivot: Pivot, tolerance: float,
                    end_condition: str, schedule: Optional[Dict[str, Any]] = None) -> List[str]:
    """The motion keywords as tween_cli's options (--name=value: a value may start with '-');
    schedule: the schedule keywords (schedule, order, clearance, fps), if any."""
    out = ["--frames=%d" % int(frames), "--interp=" + interp, "--ease=" + ease, "--motion=" + motion,
           "--pivot=" + arrays.pivot_text(pivot), "--tolerance=" + repr(float(tolerance)),
           "--end-condition=" + end_condition]
    for key, value in (schedule or {}).items():
        out.append("--%s=%s" % (key, repr(float(value)) if isinstance(value, float) else str(value)))
    if key_frames is not None:
        out.append("--key-frames=" + (arrays.integers_text(key_frames) or ""))
    if turns is not None:
        out.append("--turns=" + (arrays.integers_text(turns) or ""))
    return out


def _field(scene: Any, name: str) -> Any:
    if isinstance(scene, dict):
        return scene.get(name)
    return getattr(scene, name, None)


def _scene_handle(scene: Any, name: str) -> native.Handle:
    """A scene from Python: vertices, optional faces (face_sizes, face_indices) and parts
    [(name, vertex indices[, face indices])]."""
    v = np.ascontiguousarray(arrays.points(_field(scene, "vertices"), name + ".vertices"), np.float64)
    fs = arrays.indices(_field(scene, "face_sizes"), name + ".face_sizes", 2 ** 32 - 1)
    fi = arrays.indices(_field(scene, "face_indices"), name + ".face_indices", len(v))
    h = c_void_p()
    native.check(lib.pt_scene_new(v.ctypes.data, len(v), fs.ctypes.data, len(fs), fi.ctypes.data, len(fi),
                                  name.encode("utf-8", "surrogateescape"), byref(h)))
    handle = native.Handle(h, lib.pt_scene_free)
    for p in _field(scene, "parts") or []:
        if not isinstance(p, (tuple, list)) or len(p) < 2:
            raise ValueError("%s.parts: each part is (name, vertex indices[, face indices])" % name)
        pv = arrays.indices(p[1], name + ".parts", len(v))
        pf = arrays.indices(p[2] if len(p) > 2 else None, name + ".parts", len(fs))
        native.check(lib.pt_scene_add_part(handle.ptr, str(p[0]).encode("utf-8", "surrogateescape"), pv.ctypes.data,
                                           len(pv), pf.ctypes.data, len(pf), -1))
    return handle


def _labels(parts: Optional[ArrayLike], vertices: int) -> Optional[npt.NDArray[np.int64]]:
    if parts is None:
        return None
    try:
        a = np.ascontiguousarray(parts, dtype=np.int64)
    except (ValueError, TypeError, OverflowError):
        a = np.zeros((0, 0), np.int64)
    if a.ndim != 1 or len(a) != vertices:
        raise ValueError("parts: expected (V,) integer labels, one per vertex of the poses (V = %d)" % vertices)
    return a


class Plan:
    """The motion through K poses of one mesh, planned once and asked at any time.

    The same plan as animate's and tween_cli's: every part fitted at every key (Horn),
    parts that move together gathered into rigid bodies, one path per body. Arguments as
    animate's; names: what messages call each pose (default poses[0], poses[1], ...);
    schedule, order, clearance: tween_cli's --schedule, --order, --clearance (fps: the
    frame rate of stagger:Ds), when the parts move (docs/schedule.md)."""

    def __init__(self, poses: Sequence[ArrayLike], frames: int = 2, key_frames: Optional[Sequence[int]] = None,
                 interp: str = "linear", ease: str = "linear", turns: Optional[Sequence[int]] = None,
                 motion: str = "decoupled", pivot: Pivot = None, tolerance: float = 1e-4,
                 end_condition: str = "chord", parts: Optional[ArrayLike] = None,
                 names: Optional[Sequence[str]] = None, schedule: str = "together", order: str = "distance",
                 clearance: float = 1e-3, fps: float = 24) -> None:
        keys = [np.ascontiguousarray(arrays.points(p, "poses[%d]" % j), np.float64) for j, p in enumerate(poses)]
        if names is not None and len(names) != len(keys):
            raise ValueError("names: %d names for %d poses" % (len(names), len(keys)))
        labels = _labels(parts, len(keys[0]) if keys else 0)
        timing = {"schedule": schedule, "order": order, "clearance": float(clearance), "fps": float(fps)}
        options = _motion_options(frames, key_frames, interp, ease, turns, motion, pivot, tolerance, end_condition,
                                  timing)
        pointers = (c_void_p * max(1, len(keys)))(*[k.ctypes.data for k in keys])
        counts = np.array([len(k) for k in keys] or [0], dtype=np.uintp)
        texts = native.texts(list(names)) if names is not None else None

        def work(_cancel: Optional[c_void_p]) -> native.Handle:
            h = c_void_p()
            native.check(lib.pt_plan_from_poses(pointers, counts.ctypes.data, len(keys),
                                                None if labels is None else labels.ctypes.data, texts,
                                                native.texts(options), len(options), byref(h)), _python_hints)
            return native.Handle(h, lib.pt_plan_free)

        self._adopt(native.interruptibly(work))

    def _adopt(self, handle: native.Handle) -> None:
        self._h = handle
        self._info = native.PlanInfo()
        native.check(lib.pt_plan_get_info(handle.ptr, byref(self._info)))
        self._facts: Dict[str, Any] = json.loads(lib.pt_plan_json(handle.ptr))
        _warn_all(self._facts["warnings"])

    @staticmethod
    def from_scenes(scenes: Sequence[Any], names: Optional[Sequence[str]] = None, parts: str = "auto",
                    match_parts: str = "auto", match: str = "auto", symmetry: str = "error", frames: int = 2,
                    key_frames: Optional[Sequence[int]] = None, interp: str = "linear", ease: str = "linear",
                    turns: Optional[Sequence[int]] = None, motion: str = "decoupled", pivot: Pivot = None,
                    tolerance: float = 1e-4, end_condition: str = "chord", schedule: str = "together",
                    order: str = "distance", clearance: float = 1e-3, fps: float = 24) -> "Plan":
        """The plan of K scenes of parts, paired as tween_cli pairs files.

        scenes: K scenes (pt.read's, or dicts) with vertices (V, 3), optionally face_sizes
            and face_indices, and parts [(name, vertex indices, face indices)] (none: the
            whole).
        names: what messages call each scene (default scenes[0], ...).
        parts, match_parts, match, symmetry: tween_cli's --parts, --match-parts, --match,
            --symmetry. The other keywords as Plan's. Vertices are START's (scenes[0]) order.
        schedule, order, clearance: tween_cli's --schedule, --order, --clearance (fps: the
            frame rate of stagger:Ds); what the schedule did is in .report["schedule"].
        """
        given = list(names) if names is not None else []
        if names is not None and len(given) != len(scenes):
            raise ValueError("names: %d names for %d scenes" % (len(given), len(scenes)))
        labels = given + ["scenes[%d]" % j for j in range(len(given), len(scenes))]
        handles = [_scene_handle(s, labels[j]) for j, s in enumerate(scenes)]
        timing = {"schedule": schedule, "order": order, "clearance": float(clearance), "fps": float(fps)}
        options = _motion_options(frames, key_frames, interp, ease, turns, motion, pivot, tolerance, end_condition,
                                  timing)
        options += ["--parts=" + parts, "--match-parts=" + match_parts, "--match=" + match, "--symmetry=" + symmetry]
        pointers = (c_void_p * max(1, len(handles)))(*[h.ptr.value for h in handles])

        def work(_cancel: Optional[c_void_p]) -> native.Handle:
            h = c_void_p()
            native.check(lib.pt_plan_new(pointers, len(handles), native.texts(labels), native.texts(options),
                                         len(options), byref(h)), _python_hints)
            return native.Handle(h, lib.pt_plan_free)

        plan = Plan.__new__(Plan)
        plan._adopt(native.interruptibly(work))
        return plan

    def positions(self, t: float) -> Doubles:
        """Every vertex at frame time t (0 to frames - 1, whole or not): (V, 3); a key's frame
        gives its own vertices."""
        out = np.empty((self._info.vertices, 3))
        native.check(lib.pt_plan_positions(self._h.ptr, float(t), out.ctypes.data))
        return out

    def positions_at(self, t: ArrayLike, cancel: Optional[c_void_p] = None) -> Doubles:
        """Every vertex at each of n frame times: (n, V, 3)."""
        ts = np.ascontiguousarray(t, dtype=np.float64).reshape(-1)
        out = np.empty((len(ts), self._info.vertices, 3))
        native.check(lib.pt_plan_positions_at(self._h.ptr, ts.ctypes.data, len(ts), cancel, out.ctypes.data))
        return out

    def pose(self, t: float, body: int = 0) -> Doubles:
        """Body `body`'s rigid motion at frame time t, START's coordinates to the world: (4, 4)."""
        if int(body) < 0:
            raise ValueError("body: %d is not a body" % body)
        out = np.empty((4, 4))
        native.check(lib.pt_plan_body_pose(self._h.ptr, int(body), float(t), out.ctypes.data))
        return out

    @property
    def bodies(self) -> int:
        """number of rigid bodies"""
        return int(self._info.bodies)

    @property
    def part_bodies(self) -> List[int]:
        """the body of each part (parts in the order of their labels' first vertex)"""
        out = np.empty(self._info.parts, np.int64)
        native.check(lib.pt_plan_part_bodies(self._h.ptr, out.ctypes.data))
        return [int(b) for b in out]

    @property
    def frames(self) -> int:
        return int(self._info.frames)

    @property
    def key_frames(self) -> List[int]:
        """the frame of each key"""
        out = np.empty(self._info.keys, np.int64)
        native.check(lib.pt_plan_key_frames(self._h.ptr, out.ctypes.data))
        return [int(k) for k in out]

    @property
    def rms(self) -> float:
        """the worst rms of any part's fit at any key, in the poses' units"""
        return float(self._info.rms)

    @property
    def tolerance(self) -> float:
        """the absolute tolerance: the relative one times START's bounding-box diagonal"""
        return float(self._info.tolerance)

    @property
    def warnings(self) -> List[str]:
        return list(self._facts["warnings"])

    @property
    def notes(self) -> List[str]:
        """what the matching did (the rule auto chose, welds), as tween_cli says it"""
        return list(self._facts["notes"])

    @property
    def part_names(self) -> List[str]:
        """START's parts, in order"""
        return list(self._facts["part_names"])

    @property
    def report(self) -> Dict[str, Any]:
        """The plan's figures: rms, max_error, tolerance, bbox_diagonal, rank, uniqueness,
        bodies, frames, parts (name, vertices, body, rms, max_error), keys (frame, rms), and
        with a schedule other than together, schedule (what tween_cli --json reports)."""
        return dict(self._facts)


def animate(poses: Sequence[ArrayLike], frames: int = 48, key_frames: Optional[Sequence[int]] = None,
            interp: str = "linear", ease: str = "linear", turns: Optional[Sequence[int]] = None,
            motion: str = "decoupled", pivot: Pivot = None, tolerance: float = 1e-4,
            end_condition: str = "chord", parts: Optional[ArrayLike] = None) -> Doubles:
    """Every frame of the rigid motion through K poses of one mesh, as tween_cli computes
    it (a Plan's frames 0 to N - 1).

    poses: K >= 2 arrays (V, 3) of the same vertices in the same order.
    frames: N >= K; frame k is at t = k / (N - 1).
    key_frames: the frame of each pose (0 first, N - 1 last, increasing); None: evenly spaced.
    interp, ease, turns, motion, end_condition: as tween_cli's --interp, --ease, --turns,
        --motion, --end-condition.
    pivot: None (each part's centroid), 'origin', or (3,).
    tolerance: the largest rms of a fit, relative to the bounding-box diagonal.
    parts: optional (V,) integer labels; each label is a rigid part with its own motion.
    Returns (N, V, 3) float64; the frame at each key is that key's vertices exactly.
    Raises UsageError for options that cannot work, InputError for poses that are not one
    rigid motion (naming the pose and the rms); Ctrl-C raises KeyboardInterrupt.
    """
    if int(frames) < 2:
        raise UsageError("frames: need at least 2 frames (the start and the end), got %d" % int(frames))
    plan = Plan(poses, frames, key_frames, interp, ease, turns, motion, pivot, tolerance, end_condition, parts)
    return native.interruptibly(lambda cancel: plan.positions_at(np.arange(int(frames), dtype=np.float64), cancel))


def tween_options(inputs: Sequence[str], output: str, frames: int, options: Dict[str, Any]) -> List[str]:
    """tween()'s keywords as tween_cli's arguments (--name=value)."""
    args = ["--frames=%d" % int(frames), "--output=" + str(output)]
    for key, value in options.items():
        if value is None:
            continue
        flag = "--" + key.replace("_", "-")
        if key in ("key_frames", "turns"):
            text = arrays.integers_text(value) or ""
        elif key == "pivot":
            text = arrays.pivot_text(value)
        elif key == "frame_range":
            r = list(value)
            if len(r) != 2:
                raise ValueError("frame_range: expected (first, last)")
            text = "%d:%d" % (int(r[0]), int(r[1]))
        elif isinstance(value, float):
            text = repr(value)
        else:
            text = str(value)
        args.append(flag + "=" + text)
    return args + ["--"] + [str(p) for p in inputs]  # after "--": a file may be called "-x.obj"


def run_job(args: Sequence[str], verbose: bool, progress: Optional[Callable[[int, int], Any]]) -> Dict[str, Any]:
    """pt_job_run off this thread: messages, warnings and progress said here; Ctrl-C
    cancels the job (nothing on disk) and raises KeyboardInterrupt."""
    box = native.Mailbox(verbose, progress)
    texts = native.texts(list(args))

    def work(cancel: Optional[c_void_p]) -> Dict[str, Any]:
        report = c_void_p()
        status = lib.pt_job_run(texts, len(args), byref(box.events), cancel, byref(report))
        error = native.fail(status) if status != native.OK else None
        facts: Dict[str, Any] = json.loads(native.take_text(report)) if report else {}
        if error is not None:
            raise error
        return facts

    return native.interruptibly(work, box.say)


def viewer_page(glb: bytes, title: str, frames: int, first: int, last: int, fps: float, keys: Sequence[int]) -> str:
    """The page tween_cli -o anim.html writes, around any GLB (frames 0: from the GLB)."""
    k = np.ascontiguousarray(list(keys) or [0], dtype=np.int64)
    page = c_void_p()
    native.check(lib.pt_viewer_page(glb, len(glb), title.encode("utf-8", "surrogateescape"), int(frames), int(first),
                                    int(last), float(fps), k.ctypes.data, len(keys), byref(page)))
    return native.take_text(page).decode("utf-8")

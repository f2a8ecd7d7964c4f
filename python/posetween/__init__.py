"""posetween: two or more poses of one rigid object turned into a smooth, exact animation.

The maths (numpy in and out):
    fit_rigid   the rigid transform that best maps one point set onto another (Horn)
    slerp       quaternion slerp, x, y, z, w order
    interpolate the rigid motion between two 4x4 poses (decoupled or screw)
    Path        a path of poses through key poses (linear or C2), with easing and turns
    match       the vertex correspondence of two poses listed in different orders

The pipeline (tween_cli's, through the same C++ library):
    read        one pose file as arrays
    Plan        the motion through K poses of one mesh, asked at any time (vertices, body poses)
    animate     every frame of the motion through K poses of one mesh, as an array
    tween       the whole tween_cli job on files: writes the same bytes, returns its report

Conventions: quaternions are Hamilton, unit, x, y, z, w (scipy's order); 4x4 matrices
act on column vectors, m[:3, :3] the rotation and m[:3, 3] the translation.
Errors: Error (base), UsageError and InputError (also ValueError), OutputError (also
OSError); warnings are PosetweenWarning.
"""

from typing import Any, Callable, Dict, Optional, Sequence, Tuple, Union

from . import _core
from ._core import (  # noqa: F401
    Error,
    FitResult,
    InputError,
    OutputError,
    Path,
    Plan,
    UsageError,
    animate,
    fit_rigid,
    interpolate,
    match,
    read,
    slerp,
)

__version__: str = _core.__version__

__all__ = [
    "Error", "UsageError", "InputError", "OutputError", "PosetweenWarning", "FitResult", "Path", "Plan",
    "fit_rigid", "slerp", "interpolate", "match", "read", "animate", "tween", "__version__",
]


class PosetweenWarning(UserWarning):
    """Something the user should know: a barely determined rotation, a symmetry resolved,
    vertices merged by a reader. tween() also lists them in its report's 'warnings'."""


def tween(
    inputs: Sequence[str],
    output: str,
    *,
    frames: int,
    motion: str = "decoupled",
    pivot: Union[str, Sequence[float]] = "centroid",
    tolerance: float = 1e-4,
    fps: float = 24,
    start_number: int = 0,
    frame_range: Optional[Tuple[int, int]] = None,
    precision: int = 0,
    threads: Optional[int] = None,
    interp: str = "linear",
    key_frames: Optional[Sequence[int]] = None,
    ease: str = "linear",
    turns: Optional[Sequence[int]] = None,
    parts: str = "auto",
    match_parts: str = "auto",
    match: str = "auto",
    symmetry: str = "error",
    end_condition: str = "chord",
    verbose: bool = False,
    progress: Optional[Callable[[int, int], Any]] = None,
) -> Dict[str, Any]:
    """Runs tween_cli's job: reads the pose files, matches them, plans and writes.

    inputs: the pose files P0 P1 [P2 ...] (OBJ, OFF, PLY, STL, glTF, GLB), START first.
    output: a frame pattern ('frames/f_%04d.obj', also .ply .off .stl .glb) or one
        animated glTF ('anim.glb', 'anim.gltf').
    Every other keyword is the tween_cli option of the same name (--frames, --motion,
    --pivot ('centroid', 'origin' or (x, y, z)), --tolerance, --fps, --start-number,
    --frame-range (first, last), --precision, --threads, --interp, --key-frames [...],
    --ease, --turns [...], --parts, --match-parts, --match, --symmetry, --end-condition),
    with the same defaults and meaning (docs/cli.md).
    verbose: print tween_cli's messages to stderr ("posetween: ...").
    progress: called as progress(done, total) while frames are written.

    Writes exactly the bytes tween_cli writes, all files or none, never over an input.
    Returns the report tween_cli --json prints, as a dict. Raises UsageError,
    InputError or OutputError with tween_cli's message; Ctrl-C raises KeyboardInterrupt
    and leaves nothing on disk.
    """
    options: Dict[str, Any] = {
        "motion": motion, "pivot": pivot, "tolerance": tolerance, "fps": fps, "start_number": start_number,
        "frame_range": frame_range, "precision": precision, "threads": threads, "interp": interp,
        "key_frames": key_frames, "ease": ease, "turns": turns, "parts": parts, "match_parts": match_parts,
        "match": match, "symmetry": symmetry, "end_condition": end_condition,
    }
    if isinstance(inputs, (str, bytes)):
        raise UsageError("inputs: give a list of pose files, not one string")
    return _core._tween([str(p) for p in inputs], str(output), int(frames), options, verbose, progress)

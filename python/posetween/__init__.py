"""posetween: two or more poses of one rigid object turned into a smooth, exact animation.

The maths (numpy in and out):
    fit_rigid   the rigid transform that best maps one point set onto another (Horn)
    fit_rigid_batch  the same for B point sets in one call
    slerp       quaternion slerp, x, y, z, w order
    interpolate the rigid motion between two 4x4 poses (decoupled or screw)
    Path        a path of poses through key poses (linear or C2), with easing and turns
    match       the vertex correspondence of two poses listed in different orders

The pipeline (tween_cli's, through the same C++ library, libposetween_c, through ctypes):
    read        one pose file as arrays
    Plan        the motion through K poses of one mesh, asked at any time (vertices, body poses)
    animate     every frame of the motion through K poses of one mesh, as an array
    tween       the whole tween_cli job on files: writes the same bytes, returns its report
    view        a page that plays a result (anim.html, a GLB or tween's report), inline in Jupyter

Conventions: quaternions are Hamilton, unit, x, y, z, w (scipy's order); 4x4 matrices
act on column vectors, m[:3, :3] the rotation and m[:3, 3] the translation.
Errors: Error (base), UsageError and InputError (also ValueError), OutputError (also
OSError); warnings are PosetweenWarning.
"""

import html as _html
import os
from typing import Any, Callable, Dict, Optional, Sequence, Tuple, Union

from . import _native
from ._errors import Error, InputError, OutputError, PosetweenWarning, UsageError
from ._maths import FitBatch, FitResult, Path, fit_rigid, fit_rigid_batch, interpolate, slerp
from ._pipeline import Plan, animate, match, read, run_job, tween_options, viewer_page

__version__: str = _native.VERSION

__all__ = [
    "Error", "UsageError", "InputError", "OutputError", "PosetweenWarning", "FitResult", "FitBatch", "Path", "Plan",
    "fit_rigid", "fit_rigid_batch", "slerp", "interpolate", "match", "read", "animate", "tween", "view", "View",
    "__version__",
]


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
    schedule: str = "together",
    order: str = "distance",
    clearance: float = 1e-3,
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
    --ease, --turns [...], --parts, --match-parts, --match, --symmetry, --end-condition,
    --schedule ('together', 'stagger:D', 'collision-free', 'collision-free:strict'),
    --order, --clearance),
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
        "match": match, "symmetry": symmetry, "end_condition": end_condition, "schedule": schedule,
        "order": order, "clearance": clearance,
    }
    if isinstance(inputs, (str, bytes)):
        raise UsageError("inputs: give a list of pose files, not one string")
    return run_job(tween_options([str(p) for p in inputs], str(output), int(frames), options), verbose, progress)


class View:
    """A page that plays an animation (what tween_cli -o anim.html writes): shown inline
    by Jupyter (an iframe whose srcdoc is the page, so that several views in one notebook
    never share a script), saved with .save(path). .html is the page's text."""

    def __init__(self, page: str, height: int = 480) -> None:
        self.html = page
        self.height = int(height)

    def _repr_html_(self) -> str:
        return ('<iframe srcdoc="%s" style="width: 100%%; height: %dpx; border: 1px solid #cfd4dc" '
                'sandbox="allow-scripts" title="posetween viewer"></iframe>' % (_html.escape(self.html), self.height))

    def save(self, path: Union[str, "os.PathLike[str]"]) -> None:
        """Writes the page (UTF-8), whole or not at all."""
        path = os.fspath(path)
        temp = path + ".posetween-partial"
        try:
            with open(temp, "w", encoding="utf-8", newline="") as f:
                f.write(self.html)
            os.replace(temp, path)
        except OSError as e:
            if os.path.exists(temp):
                os.remove(temp)
            raise OutputError("%s: cannot write the page (%s)" % (path, e.strerror or e)) from e

    def __repr__(self) -> str:
        return "<posetween.View: a page of %d bytes>" % len(self.html.encode("utf-8"))


def view(source: Union[str, "os.PathLike[str]", Dict[str, Any]], *, height: int = 480) -> View:
    """A View of an animation, to show in a notebook or save as one offline page.

    source: a page tween_cli (or tween(..., "anim.html")) wrote; an animated GLB (the page
        is made around it: the frames and their rate from its animation, its ends as keys);
        or the report tween() returns for an .html or .glb output (the job's frames and
        keys are taken from it).
    height: the inline frame's height in a notebook, in pixels.
    Raises InputError for a file that is missing or not an .html page or a GLB, UsageError
    for a report without such an output.
    """
    facts: Dict[str, Any] = {"frames": 0, "first": 0, "last": 0, "keys": []}
    if isinstance(source, dict):
        outputs = [o for o in source.get("outputs", []) if str(o).lower().endswith((".html", ".htm", ".glb"))]
        if len(outputs) != 1:
            raise UsageError("view: the report has no .html or .glb output to show (outputs: %s)"
                             % ", ".join(map(str, source.get("outputs", []))))
        path = str(outputs[0])
        first, last = source.get("frame_range", [0, int(source.get("frames", 1)) - 1])
        facts = {"frames": int(source.get("frames", 0)), "first": int(first), "last": int(last),
                 "keys": [int(k["frame"]) for k in source.get("keys", [])]}
    else:
        path = os.fspath(source)
    lower = path.lower()
    try:
        if lower.endswith((".html", ".htm")):
            with open(path, encoding="utf-8") as f:
                return View(f.read(), height)
        if not lower.endswith(".glb"):
            raise InputError("%s: view shows an .html page or a .glb (a .gltf may name files a page cannot load)" % path)
        with open(path, "rb") as f:
            glb = f.read()
    except OSError as e:
        raise InputError("%s: cannot read it (%s)" % (path, e.strerror or e)) from e
    if glb[:4] != b"glTF":
        raise InputError("%s: not a GLB (no 'glTF' header)" % path)
    page = viewer_page(glb, os.path.basename(path), facts["frames"], facts["first"], facts["last"], 0.0, facts["keys"])
    return View(page, height)

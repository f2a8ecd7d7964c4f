"""The package over libposetween_c: what it is made of, how it loads, the batched fit,
and the hints that name Python's keywords."""
import os
import shutil
import subprocess
import sys

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

import posetween as pt

PACKAGE = os.path.dirname(os.path.abspath(pt.__file__))
LIBRARY = {"win32": "posetween_c.dll", "darwin": "libposetween_c.dylib"}.get(sys.platform, "libposetween_c.so")


def test_the_library_is_the_only_compiled_part():
    files = sorted(os.listdir(PACKAGE))
    compiled = [f for f in files if f.endswith((".so", ".pyd", ".dll", ".dylib"))]
    assert compiled == [LIBRARY]
    assert "py.typed" in files and not any(f.endswith(".pyi") for f in files)


def _import_in(folder):
    code = "import sys; sys.path.insert(0, %r); import posetween" % folder
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)


def test_a_missing_or_foreign_library_is_a_clear_import_error(tmp_path):
    copy = tmp_path / "posetween"
    shutil.copytree(PACKAGE, copy, ignore=shutil.ignore_patterns("__pycache__", LIBRARY))
    p = _import_in(str(tmp_path))
    assert p.returncode != 0 and "ImportError" in p.stderr
    assert "its library %s is missing" % (copy / LIBRARY) in p.stderr
    # a library that is not posetween's (the C library itself) under posetween's name
    import ctypes.util
    libc = ctypes.util.find_library("c")
    if libc is None or not sys.platform.startswith("linux"):
        pytest.skip("no C library to stand in")
    found = [os.path.join(d, libc) for d in ("/lib/x86_64-linux-gnu", "/usr/lib/x86_64-linux-gnu", "/lib64", "/lib")
             if os.path.exists(os.path.join(d, libc))]
    shutil.copy(found[0], copy / LIBRARY)
    p = _import_in(str(tmp_path))
    assert p.returncode != 0 and "is not posetween's library of ABI 2 (no pt_abi_version)" in p.stderr
    assert "Segmentation" not in p.stderr


def test_an_abi_mismatch_is_a_clear_import_error(tmp_path):
    """Python files of one version beside the library of another: refused at import."""
    copy = tmp_path / "posetween"
    shutil.copytree(PACKAGE, copy, ignore=shutil.ignore_patterns("__pycache__"))
    native = (copy / "_native.py").read_text()
    assert "\nABI_VERSION = 2\n" in native
    (copy / "_native.py").write_text(native.replace("\nABI_VERSION = 2\n", "\nABI_VERSION = 3\n"))
    p = _import_in(str(tmp_path))
    assert p.returncode != 0 and "ImportError" in p.stderr
    assert "has ABI version 2, this package needs 3" in p.stderr and str(copy / LIBRARY) in p.stderr


def test_fit_rigid_batch_is_fit_rigid_per_set():
    rng = np.random.default_rng(3)
    a = rng.normal(size=(50, 8, 3))
    rots = Rotation.random(50, random_state=4)
    b = np.stack([r.apply(s) for r, s in zip(rots, a)]) + rng.normal(size=(50, 1, 3))
    b[7, 2, 1] = np.nan
    batch = pt.fit_rigid_batch(a, b)
    assert len(batch) == 50 and batch.matrix.shape == (50, 4, 4) and batch.quaternion.shape == (50, 4)
    assert batch.status[7] == "non_finite" and not batch.ok[7] and batch.ok.sum() == 49
    for i in (0, 13, 49):
        one = pt.fit_rigid(a[i], b[i])
        assert np.array_equal(batch.matrix[i], one.matrix) and batch[i].rms == one.rms
        assert np.allclose(batch.rotation[i], rots[i].as_matrix(), atol=1e-12)
    # float32 sets, weights, scale
    w = rng.uniform(0.5, 2, size=(50, 8))
    f = pt.fit_rigid_batch(a.astype(np.float32), (2 * a + 1).astype(np.float32), weights=w, scale=True)
    assert np.allclose(f.scale, 2, atol=1e-5) and np.allclose(f.translation, 1, atol=1e-4)
    with pytest.raises(ValueError, match=r"target: shape \(50, 7, 3\), but source has \(50, 8, 3\)"):
        pt.fit_rigid_batch(a, b[:, :7])
    with pytest.raises(ValueError, match=r"source: expected a \(B, N, 3\) array"):
        pt.fit_rigid_batch(a[0], b[0])


def test_a_big_batch_runs_on_threads_and_agrees():
    rng = np.random.default_rng(5)
    a = rng.normal(size=(20000, 8, 3))
    r = Rotation.from_rotvec([0.3, -0.2, 0.9])
    b = r.apply(a.reshape(-1, 3)).reshape(a.shape) + 2
    batch = pt.fit_rigid_batch(a, b)
    assert batch.ok.all()
    assert np.allclose(batch.rotation, r.as_matrix(), atol=1e-12) and np.allclose(batch.translation, 2, atol=1e-12)


def test_hints_name_pythons_keywords():
    rng = np.random.default_rng(6)
    a = rng.normal(size=(30, 3))
    b = a + 1
    b[0] += 0.5
    with pytest.raises(pt.InputError, match=r"\(tolerance= to relax\)") as info:
        pt.animate([a, b], frames=3)
    assert "--tolerance" not in str(info.value)


def test_scene_parts_have_parents(tmp_path):
    """A glTF whose mesh nodes nest (a wheel under a car, a bolt under the wheel, a
    light under a mesh-less pivot): each part's parent is its nearest ancestor with a mesh."""
    import meshfiles as mf

    v, f = mf.box()
    nodes = [{"name": "car", "mesh": 0, "children": [1, 3]},
             {"name": "wheel", "mesh": 0, "translation": [2, 0, 0], "children": [2]},
             {"name": "bolt", "mesh": 0, "translation": [0, 1, 0]},
             {"name": "pivot", "translation": [0, 0, 5], "children": [4]},
             {"name": "lamp", "mesh": 0}]
    path = str(tmp_path / "car.gltf")
    mf.write_gltf_scene(path, nodes, [0], [(v, f, None, None)])
    s = pt.read(path)
    names = [p[0] for p in s.parts]
    parent = {names[i]: (names[p] if p >= 0 else None) for i, p in enumerate(s.part_parents)}
    assert parent == {"car": None, "wheel": "car", "bolt": "wheel", "lamp": "car"}

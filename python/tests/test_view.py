"""posetween.view: the page tween_cli -o anim.html writes, from a page, a GLB or a
tween() report; inline in Jupyter (_repr_html_) and saved. The browser tests of the
page itself are tests/viewer."""
import base64
import html
import json
import os
import re

import pytest

import posetween as pt
from conftest import run_cli


def embedded(page):
    glb = re.search(r'id="posetween-glb">([A-Za-z0-9+/=]*)</script>', page).group(1)
    meta = re.search(r'id="posetween-meta">([^<]*)</script>', page).group(1)
    return base64.b64decode(glb), json.loads(meta)


def test_tween_writes_the_page_tween_cli_writes(tween_cli, cube, tmp_path):
    report = pt.tween(list(cube), str(tmp_path / "a.html"), frames=9, key_frames=[0, 8], fps=12)
    assert report["outputs"] == [str(tmp_path / "a.html")]
    rc, _, err = run_cli(tween_cli, *cube, "-n", 9, "-o", tmp_path / "b.html", "--fps", 12)
    assert rc == 0, err
    assert (tmp_path / "a.html").read_bytes() == (tmp_path / "b.html").read_bytes()
    rc, _, err = run_cli(tween_cli, *cube, "-n", 9, "-o", tmp_path / "c.glb", "--fps", 12)
    glb, meta = embedded((tmp_path / "a.html").read_text(encoding="utf-8"))
    assert glb == (tmp_path / "c.glb").read_bytes()
    assert meta == {"title": "cube_start.obj \u2192 cube_end.obj", "frames": 9, "first": 0, "last": 8, "fps": 12.0,
                    "keys": [0, 8]}


def test_view_of_a_page_a_glb_and_a_report(cube, tmp_path):
    page = tmp_path / "a.html"
    pt.tween(list(cube), str(page), frames=5)
    v = pt.view(page)
    assert v.html == page.read_text(encoding="utf-8")
    # A GLB alone: the page around exactly its bytes; frames from its animation.
    report = pt.tween(list(cube), str(tmp_path / "a.glb"), frames=7, frame_range=(2, 6))
    from_glb = pt.view(str(tmp_path / "a.glb"))
    glb, meta = embedded(from_glb.html)
    assert glb == (tmp_path / "a.glb").read_bytes()
    assert meta == {"title": "a.glb"}
    # tween's report: the job's frames, range and keys.
    glb, meta = embedded(pt.view(report).html)
    assert glb == (tmp_path / "a.glb").read_bytes()
    assert (meta["frames"], meta["first"], meta["last"], meta["keys"]) == (7, 2, 6, [0, 6])
    assert meta["fps"] == 0  # from the GLB's key times, in the page


def test_notebook_frames_and_save(cube, tmp_path):
    pt.tween(list(cube), str(tmp_path / "a.html"), frames=5)
    a, b = pt.view(tmp_path / "a.html", height=300), pt.view(tmp_path / "a.html")
    for v in (a, b):
        shown = v._repr_html_()
        m = re.fullmatch(r'<iframe srcdoc="([^"]*)" style="[^"]*height: (\d+)px[^"]*" sandbox="allow-scripts"[^>]*></iframe>', shown)
        assert m, shown[:200]
        assert html.unescape(m.group(1)) == v.html  # the whole page, escaped into one attribute
    assert a._repr_html_().count("height: 300px") == 1
    a.save(tmp_path / "saved.html")
    assert (tmp_path / "saved.html").read_text(encoding="utf-8") == a.html
    with pytest.raises(pt.OutputError, match="cannot write the page"):
        a.save(tmp_path / "no" / "such" / "dir.html")
    assert sorted(os.listdir(tmp_path)) == ["a.html", "saved.html"]


def test_two_views_in_one_notebook_page_play_apart(cube, tmp_path):
    """Two inline views in one host page (as Jupyter puts cell outputs), in Debian's
    headless Chromium: each frame loads its own page, and a t set in one leaves the
    other alone. Skipped where the browser or the viewer's npm packages are missing
    (scripts/install-deps.sh installs them; the tests under tests/viewer require them)."""
    import shutil
    import subprocess
    probe = os.path.join(os.path.dirname(__file__), "..", "..", "tests", "viewer", "probe.js")
    playwright = os.path.join(os.path.dirname(__file__), "..", "..", "viewer", "node_modules", "playwright-core")
    if not (shutil.which("chromium") and shutil.which("node") and os.path.isdir(playwright)):
        pytest.skip("chromium, node or viewer/node_modules missing")
    a = pt.view(pt.tween(list(cube), str(tmp_path / "a.html"), frames=5))
    b = pt.view(pt.tween(list(cube), str(tmp_path / "b.glb"), frames=9, key_frames=[0, 8]))
    host = tmp_path / "notebook.html"
    host.write_text("<!DOCTYPE html><html><body>%s%s</body></html>" % (a._repr_html_(), b._repr_html_()), encoding="utf-8")
    steps = tmp_path / "steps.json"
    steps.write_text(json.dumps([{"do": "frames"}, {"do": "frames", "index": 1, "call": "setT", "arg": 0.5}]))
    p = subprocess.run(["node", probe, str(host), str(steps)], capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    r = json.loads(p.stdout)
    assert r["requests"] == [] and r["consoleErrors"] == [] and r["pageErrors"] == []
    before, after = r["results"][0]["frames"], r["results"][1]["frames"]
    assert [f["job"]["frames"] for f in before] == [5, 9]
    assert [f["errors"] for f in after] == [[], []]
    assert [f["t"] for f in before] == [0, 0] and [f["t"] for f in after] == [0, 0.5]


def test_view_errors(cube, tmp_path):
    with pytest.raises(pt.InputError, match="missing.html: cannot read it"):
        pt.view(tmp_path / "missing.html")
    with pytest.raises(pt.InputError, match="view shows an .html page or a .glb"):
        pt.view(cube[0])
    (tmp_path / "fake.glb").write_bytes(b"not a glb")
    with pytest.raises(pt.InputError, match="fake.glb: not a GLB"):
        pt.view(tmp_path / "fake.glb")
    report = pt.tween(list(cube), str(tmp_path / "f%d.obj"), frames=2)
    with pytest.raises(pt.UsageError, match="no .html or .glb output"):
        pt.view(report)

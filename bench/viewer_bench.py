#!/usr/bin/env python3
"""The HTML viewer's size and speed in headless Chromium (Debian's, software
WebGL through SwiftShader: a real GPU is far faster): for the cube, the 64-box
and the 4,096-box demo 2 scenes (examples/demos/make_sphere_demo.py, three
poses, -n 180), the page's size, the time from navigation to the first
rendered frame and to the page's being ready, the frames per second while
it plays, and the main thread's milliseconds per frame posing the scene and
drawing it (to gl.finish) (medians of --runs page loads).

    bench/viewer_bench.py TWEEN_CLI [--runs 3] [--counts 64,4096]

Needs scripts/install-deps.sh (chromium, viewer/node_modules)."""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
PROBE = os.path.join(ROOT, "tests", "viewer", "probe.js")


def probe(page, steps):
    with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as f:
        json.dump(steps, f)
    try:
        out = subprocess.run(["node", PROBE, page, f.name], capture_output=True, text=True, check=True).stdout
    finally:
        os.remove(f.name)
    return json.loads(out)


def measure(name, page, runs):
    first, ready, fps, pose, draw = [], [], [], [], []
    for _ in range(runs):
        r = probe(page, [{"do": "environment"}, {"do": "fps", "ms": 4000}, {"do": "timeFrames", "count": 20}])
        assert not (r["requests"] or r["consoleErrors"] or r["pageErrors"] or r["hookErrors"]), r
        first.append(r["firstFrameMs"] / 1000)
        ready.append(r["readyMs"] / 1000)
        fps.append(r["results"][1]["fps"])
        pose.append(r["results"][2]["pose"])
        draw.append(r["results"][2]["draw"])
    size = os.path.getsize(page)
    m = statistics.median
    print("| %s | %.2f MB | %.2f s | %.2f s | %.1f | %.1f + %.1f ms |" % (name, size / 1e6, m(first), m(ready), m(fps),
                                                                     m(pose), m(draw)))
    sys.stdout.flush()


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("tween_cli")
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--counts", default="64,4096")
    a = ap.parse_args()
    work = tempfile.mkdtemp(prefix="viewer_bench_")
    print("| scene | page | first frame | ready | frames/s playing | a frame: pose + draw |")
    print("|---|---|---|---|---|---|")
    data = os.path.join(ROOT, "examples", "data")
    cube = os.path.join(work, "cube.html")
    subprocess.run([a.tween_cli, os.path.join(data, "cube_start.obj"), os.path.join(data, "cube_end.obj"), "-n", "48",
                    "-o", cube, "-q"], check=True)
    measure("cube (48 frames)", cube, a.runs)
    for count in [int(c) for c in a.counts.split(",")]:
        d = os.path.join(work, str(count))
        subprocess.run(["/usr/bin/python3", os.path.join(ROOT, "examples", "demos", "make_sphere_demo.py"), d,
                        "--count", str(count)], check=True, stdout=subprocess.DEVNULL)
        page = os.path.join(d, "demo.html")
        subprocess.run([a.tween_cli] + [os.path.join(d, p) for p in ("grid.glb", "sphere.glb", "formation.glb")] +
                       ["-n", "180", "--key-frames", "0,90,179", "--match-parts", "name", "-o", page, "-q"], check=True)
        measure("demo 2, %d boxes (180 frames)" % count, page, a.runs)


if __name__ == "__main__":
    main()

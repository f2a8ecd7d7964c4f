#!/usr/bin/env python3
"""--schedule collision-free on the issue's scenes: planning time (the report's
schedule.seconds), the shot's length over one part's motion, lead-outs, parts not
freed, and the certified contacts with and without the schedule.

    bench/schedule_bench.py TWEEN_CLI [--boxes 64,1000] [--engine PATH.glb] [--timeout S]

The boxes go from a k x k x k grid (unit boxes, gaps of 1.6) to a Fibonacci sphere
(tests/cli/schedule_scenes.py); the engine is exploded by
examples/demos/make_exploded_engine.py (Debian's assimp-testmodels has
2CylinderEngine.glb). Results: docs/benchmarks.md and docs/schedule.md."""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "tests", "cli"))
import schedule_scenes as sc  # noqa: E402

ENGINE = "/usr/share/assimp/models/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb"


def run(cli, keys, out, timeout):
    t0 = time.perf_counter()
    try:
        p = subprocess.run([cli, *keys, "-n", "61", "-o", out, "--schedule", "collision-free", "--json", "-q"],
                           capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return None, timeout
    wall = time.perf_counter() - t0
    if p.returncode != 0:
        sys.exit(p.stderr)
    return json.loads(p.stdout)["schedule"], wall


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("cli")
    ap.add_argument("--boxes", default="64,1000")
    ap.add_argument("--engine", default=ENGINE if os.path.exists(ENGINE) else None)
    ap.add_argument("--timeout", type=float, default=600)
    a = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        scenes = []
        for n in [int(x) for x in a.boxes.split(",") if x]:
            folder = os.path.join(tmp, "boxes%d" % n)
            os.makedirs(folder)
            scenes.append(("%d boxes, grid to sphere" % n, sc.grid_to_sphere(folder, n, spacing=2.6)))
        if a.engine:
            end = os.path.join(tmp, "exploded.glb")
            subprocess.run([sys.executable, os.path.join(HERE, "..", "examples", "demos", "make_exploded_engine.py"),
                            a.engine, end], check=True)
            scenes.append(("2CylinderEngine exploded", [a.engine, end]))
        print("| scene | parts | together: contact pairs | contacts | shot / one motion | lead-outs | not freed |"
              " planning | wall |")
        print("|---|---:|---:|---:|---:|---:|---:|---:|---:|")
        for name, keys in scenes:
            s, wall = run(a.cli, keys, os.path.join(tmp, "out.glb"), a.timeout)
            if s is None:
                print("| %s | | | | | | | over %.0f s | |" % (name, wall))
                continue
            print("| %s | %d | %d | %d | %.2f | %d | %d | %.2f s | %.2f s |" % (
                name, len(s["parts"]), s["together"]["contact_pairs"], len(s["contacts"]), max(s["shot_ratio"]),
                sum(p["lead_out"] for p in s["parts"]), len(s["not_freed"]), s["seconds"], wall))


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""tween_cli on the sphere demo's three key poses made bigger: COUNT boxes
of one shape (examples/demos/make_sphere_demo.py --count), 180 frames,
--key-frames 0,90,179, --ease in-out, an animated GLB, each --match-parts
rule. Prints wall time (best of --runs) and the stages' seconds from --json
(read includes matching). With --scipy, also scipy's linear_sum_assignment
on the same costs (the centroid travel between START's boxes and each
pose's: every box may pair with every box), which nearest must equal.

    bench/parts_bench.py TWEEN_CLI [--counts 1024,4096] [--runs 1] [--scipy]"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "examples", "demos"))


def job(cli, d, rule):
    out = os.path.join(d, "anim.glb")
    cmd = [cli] + [os.path.join(d, n + ".glb") for n in ("grid", "sphere", "formation")]
    cmd += ["-n", "180", "--key-frames", "0,90,179", "--ease", "in-out", "--match-parts", rule, "-o", out, "--json", "-q"]
    t = time.perf_counter()
    p = subprocess.run(cmd, capture_output=True, text=True)
    wall = time.perf_counter() - t
    if p.returncode != 0:
        sys.exit("failed: %s\n%s" % (" ".join(cmd), p.stderr))
    return wall, json.loads(p.stdout)["seconds"]


def scipy_seconds(count):
    import numpy as np
    from scipy.optimize import linear_sum_assignment
    import make_sphere_demo as demo

    (grid, _), (sphere, _), (formation, _) = demo.poses(count)[0]
    total = 0.0
    for at in (sphere, formation):
        cost = np.linalg.norm(grid[:, None, :] - at[None, :, :], axis=2)
        t = time.perf_counter()
        linear_sum_assignment(cost)
        total += time.perf_counter() - t
    return total


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("cli")
    ap.add_argument("--counts", default="1024,4096")
    ap.add_argument("--runs", type=int, default=1)
    ap.add_argument("--scipy", action="store_true")
    a = ap.parse_args()
    print("| boxes | --match-parts | wall (s) | read + match (s) | plan (s) | write (s) |" +
          (" scipy LSA, both poses (s) |" if a.scipy else ""))
    print("|---:|---|---:|---:|---:|---:|" + ("---:|" if a.scipy else ""))
    for count in (int(c) for c in a.counts.split(",")):
        with tempfile.TemporaryDirectory() as d:
            subprocess.run([sys.executable, os.path.join(HERE, "..", "examples", "demos", "make_sphere_demo.py"), d,
                            "--count", str(count)], check=True)
            for rule in ("name", "order", "nearest"):
                runs = [job(a.cli, d, rule) for _ in range(a.runs)]
                wall, s = min(runs, key=lambda r: r[0])
                extra = ""
                if a.scipy:
                    extra = " %.2f |" % scipy_seconds(count) if rule == "nearest" else " |"
                print("| %d | %s | %.2f | %.2f | %.2f | %.2f |%s" % (count, rule, wall, s["read"], s["plan"], s["write"], extra),
                      flush=True)


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""The timing of a --schedule as a Gantt chart: one bar per rigid body from its
start to its end frame (the first quarter hatched where it took a lead-out), parts
not freed as a thin red line. Reads tween_cli's --json report.

    tween_cli start.glb end.glb -n 61 -o anim.glb --schedule collision-free --json > report.json
    schedule_gantt.py report.json gantt.png [--title TEXT]

Needs matplotlib (pip install matplotlib)."""
import argparse
import json

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("report")
    ap.add_argument("image")
    ap.add_argument("--title", default="")
    a = ap.parse_args()
    with open(a.report) as f:
        report = json.load(f)
    s = report["schedule"]
    bodies = {}
    for p in s["parts"]:  # every part of a body shares its timing: one bar a body
        bodies.setdefault(p["body"], p)
    rows = sorted(bodies.values(), key=lambda p: (p["start"][0], p["end"][0]))
    fig, ax = plt.subplots(figsize=(8, max(2.5, 0.12 * len(rows) + 1)), dpi=110)
    for y, p in enumerate(rows):
        for start, end in zip(p["start"], p["end"]):
            if end == start:  # stays in place (not freed, or still in this segment)
                ax.barh(y, report["frames"] - 1, left=0, height=0.3, color="#d62728" if not p["freed"] else "#bbbbbb")
                continue
            ax.barh(y, end - start, left=start, height=0.8, color="#1f77b4")
            if p["lead_out"]:
                ax.barh(y, (end - start) / 4, left=start, height=0.8, color="#ff7f0e")
    ax.set_yticks([])
    ax.set_ylabel("%d rigid bodies, ordered by start" % len(rows))
    ax.set_xlabel("frame")
    ax.set_xlim(0, report["frames"] - 1)
    ax.set_ylim(-1, len(rows))
    led = sum(p["lead_out"] for p in rows)
    stuck = sum(not p["freed"] for p in rows)
    ax.set_title(a.title or "%s: shot %.2fx one motion, %d led out (orange), %d not freed (red)"
                 % (s["mode"], max(s["shot_ratio"]), led, stuck), fontsize=10)
    fig.tight_layout()
    fig.savefig(a.image)


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""An exploded view of a glTF assembly: every mesh node pushed out from the
scene's centre along the line to its own centre, and turned a little about
it. Writes the END pose of the exploded-view example in the README.

    make_exploded_engine.py START.glb END.glb [--push 1.5] [--turn 25]

Deterministic: the same input gives the same bytes. Node matrices are
rewritten (as 'matrix'); meshes, materials and images are left untouched."""
import argparse
import json
import os
import struct
import sys

import numpy as np
from scipy.spatial.transform import Rotation

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "tests", "cli"))
import meshfiles as mf  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("start")
    ap.add_argument("end")
    ap.add_argument("--push", type=float, default=1.5, help="how far out, as a multiple of each part's distance")
    ap.add_argument("--turn", type=float, default=25, help="degrees each part turns about its own centre")
    a = ap.parse_args()
    doc, binary = mf.read_glb(a.start)
    world = mf.node_world_matrices(doc)
    centres = {}
    for i, w in world.items():
        n = doc["nodes"][i]
        if "mesh" not in n:
            continue
        lo, hi = [], []
        for p in doc["meshes"][n["mesh"]]["primitives"]:
            acc = doc["accessors"][p["attributes"]["POSITION"]]
            lo.append(acc["min"])
            hi.append(acc["max"])
        c = (np.min(lo, axis=0) + np.max(hi, axis=0)) / 2
        centres[i] = (w @ np.append(c, 1))[:3]
    centre = np.mean(list(centres.values()), axis=0)
    new_world = {}
    rng = np.random.default_rng(2024)
    for i in sorted(centres):
        c = centres[i]
        axis = rng.normal(size=3)
        turn = Rotation.from_rotvec(axis / np.linalg.norm(axis) * np.radians(a.turn)).as_matrix()
        m = np.eye(4)
        m[:3, :3] = turn
        m[:3, 3] = c - turn @ c + (c - centre) * a.push
        new_world[i] = m @ world[i]
    # Each moved node's local matrix, from its parent's new world matrix.
    parent = {c: i for i, n in enumerate(doc["nodes"]) for c in n.get("children", [])}
    local = {}
    for i in sorted(new_world):
        p = parent.get(i)
        pw = np.eye(4) if p is None else new_world.get(p, None)
        if pw is None:
            pw = mf.node_world_matrices(doc, local)[p]
        local[i] = np.linalg.inv(pw) @ new_world[i]
    for i, m in local.items():
        n = doc["nodes"][i]
        for k in ("translation", "rotation", "scale"):
            n.pop(k, None)
        n["matrix"] = [float(x) for x in m.T.reshape(-1)]
    text = json.dumps(doc, separators=(",", ":")).encode()
    while len(text) % 4:
        text += b" "
    out = struct.pack("<III", 0x46546C67, 2, 12 + 8 + len(text) + 8 + len(binary))
    out += struct.pack("<II", len(text), 0x4E4F534A) + text + struct.pack("<II", len(binary), 0x004E4942) + binary
    open(a.end, "wb").write(out)


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Writes the seed corpora of the reading targets (fuzz/corpus/read_*):
small valid files of every format and flavour tween_cli reads, made by
tween_cli itself and by the tests' own writers. Run once; the seeds are
committed (rerun after a reader learns a new feature).

  make_seeds.py TWEEN_CLI [DRACO_ENCODE]

DRACO_ENCODE (build/.../tests/cli/draco_encode) adds the Draco-compressed
glTF and GLB seeds (KHR_draco_mesh_compression).
"""
import os
import pathlib
import struct
import subprocess
import sys
import tempfile

here = pathlib.Path(__file__).resolve().parent
sys.path.insert(0, str(here.parent / "tests" / "cli"))
import meshfiles  # noqa: E402

cli = sys.argv[1]
corpus = here / "corpus"
cube = here.parent / "examples" / "data"


def put(target, name, data):
    d = corpus / target
    d.mkdir(parents=True, exist_ok=True)
    (d / name).write_bytes(data)


with tempfile.TemporaryDirectory() as tmp:
    tmp = pathlib.Path(tmp)
    # Every output format of tween_cli, from the bundled cube.
    for ext in ("obj", "off", "ply", "stl", "glb"):
        subprocess.run([cli, str(cube / "cube_start.obj"), str(cube / "cube_end.obj"), "-n", "2",
                        "-o", str(tmp / f"frame_%d.{ext}"), "-q", "--precision", "6"], check=True)
        put(f"read_{ext}", f"cube.{ext}", (tmp / f"frame_0.{ext}").read_bytes())
    subprocess.run([cli, str(cube / "cube_start.obj"), str(cube / "cube_end.obj"), "-n", "3",
                    "-o", str(tmp / "anim.glb"), "-q"], check=True)
    put("read_glb", "animated.glb", (tmp / "anim.glb").read_bytes())
    subprocess.run([cli, str(cube / "cube_start.obj"), str(cube / "cube_end.obj"), "-n", "3",
                    "-o", str(tmp / "anim.gltf"), "-q"], check=True)
    put("read_gltf", "animated.gltf", (tmp / "anim.gltf").read_bytes())

    v, faces = meshfiles.box((1.0, 2.0, 3.0))
    # OBJ flavours: uv and normals, corner UVs, objects and groups, relative indices.
    meshfiles.write_obj(tmp / "uv.obj", v, faces, uv=[(x, y) for x, y, _ in v], vn=[(0.0, 0.0, 1.0)] * len(v), digits=6)
    put("read_obj", "uv_normals.obj", (tmp / "uv.obj").read_bytes())
    meshfiles.write_obj_corner_uv(tmp / "seam.obj", v, faces, [(0.0, 0.0)] * sum(len(f) for f in faces))
    put("read_obj", "corner_uv.obj", (tmp / "seam.obj").read_bytes())
    put("read_obj", "objects.obj", b"mtllib m.mtl\no a\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl red\nf 1 2 3\n"
                                   b"o b\ng g1\nv 0 0 1\nv 1 0 1\nv 0 1 1\nf -3 -2 -1\nf 4/1 5/2 6/3\n")
    put("read_obj", "slashes.obj", b"v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\nf 1/1/1 2//1 3/1\n# c\n")
    # PLY: ASCII, binary little and big endian, extra properties and elements.
    meshfiles.write_ply_ascii(tmp / "a.ply", v, faces)
    put("read_ply", "ascii.ply", (tmp / "a.ply").read_bytes())
    verts = b"".join(struct.pack(">fff", *p) for p in v)
    fcs = b"".join(struct.pack(">B", len(f)) + struct.pack(">" + "i" * len(f), *f) for f in faces)
    put("read_ply", "big_endian.ply",
        f"ply\nformat binary_big_endian 1.0\ncomment c\nelement vertex {len(v)}\nproperty float x\n"
        f"property float y\nproperty float z\nelement face {len(faces)}\n"
        f"property list uchar int vertex_indices\nend_header\n".encode() + verts + fcs)
    verts = b"".join(struct.pack("<dddBBB", *p, 1, 2, 3) for p in v)
    fcs = b"".join(struct.pack("<H", len(f)) + struct.pack("<" + "I" * len(f), *f) + struct.pack("<h", 7) for f in faces)
    put("read_ply", "little_endian_extra.ply",
        f"ply\nformat binary_little_endian 1.0\nobj_info x\nelement vertex {len(v)}\nproperty double x\n"
        f"property double y\nproperty double z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n"
        f"element face {len(faces)}\nproperty list ushort uint vertex_index\nproperty short flag\n"
        f"element edge 0\nproperty int vertex1\nend_header\n".encode() + verts + fcs)
    # OFF: plain, with colours, with normals.
    put("read_off", "colour.off", b"COFF\n4 2 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n0 1 0 0 0 255 255\n"
                                  b"0 0 1 9 9 9 255\n3 0 1 2\n3 0 1 3 1 0 0\n")
    put("read_off", "normals.off", b"NOFF\n# c\n3 1 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2\n")
    # STL ASCII.
    put("read_stl", "ascii.stl", b"solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
                                 b"vertex 0 1 0\nendloop\nendfacet\nendsolid t\n")
    # glTF scenes: a hierarchy with TRS and matrix nodes, as .gltf and .glb.
    meshes = [(v, faces, None, None)]
    nodes = [{"name": "root", "children": [1, 2], "translation": [1, 2, 3]},
             {"name": "a", "mesh": 0, "rotation": [0, 0, 0.7071068, 0.7071068]},
             {"name": "b", "mesh": 0, "matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 5, 0, 0, 1]}]
    meshfiles.write_gltf_scene(tmp / "s.gltf", nodes, [0], meshes)
    put("read_gltf", "hierarchy.gltf", (tmp / "s.gltf").read_bytes())
    meshfiles.write_gltf_scene(tmp / "s.glb", nodes, [0], meshes, binary=True)
    put("read_glb", "hierarchy.glb", (tmp / "s.glb").read_bytes())
    meshfiles.write_gltf(tmp / "t.gltf", v, faces, translation=[1, 0, 0], parent_translation=[0, 1, 0])
    put("read_gltf", "parent.gltf", (tmp / "t.gltf").read_bytes())
    # Syntax read since issue 23: OBJ numbers with '+' and 'l'/'p' elements;
    # OFF comments before the keyword; an old exporter's PLY header line;
    # glTF strips, fans and points.
    put("read_obj", "plus_lines_points.obj", b"v +1 +2. +3.0\nv .5 -0 2e0\nv 0 1 0\nf 1 2 3\nl 1 2 3\nl 3 1\np 2\n")
    put("read_off", "comments_first.off", b"# Output of a CGAL tool\n\nOFF\n# counts\n3 1 0\n# vertices\n0 0 0\n"
                                          b"1 0 0\n0 1 0\n3 0 1 2 # a face\n")
    put("read_ply", "old_exporter.ply",
        b"ply\nformat ascii 1.0\nCreated by Blender3D 247 - www.blender.org, source file: 'x.blend'\n"
        b"element vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\n"
        b"property list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")
    # UTF-16 OBJ (both byte orders, a non-ASCII name), OFF face colours and
    # counts on the keyword line.
    text = "o W\u00fcrfel\nv 1 2 3\nv 4 5 6\nv 7 8 9\nf 1 2 3\n"
    put("read_obj", "utf16be.obj", text.encode("utf-16-be").join([b"\xfe\xff", b""]))
    put("read_obj", "utf16le.obj", text.encode("utf-16-le").join([b"\xff\xfe", b""]))
    put("read_off", "face_colours.off", b"COFF 4 2 0\n0 0 0 1 0 0 1\n1 0 0 0 1 0 1\n0 1 0 0 0 1 1\n1 1 1 1 1 1 1\n"
                                        b"3 0 1 2 .7 0 0\n3 1 3 2 255 0 0\n")
    import json
    for name, modes in (("strip_fan.gltf", (5, 6)), ("points_lines.gltf", (0, 1))):
        meshfiles.write_gltf_scene(tmp / name, [{"name": "a", "mesh": 0}, {"name": "b", "mesh": 1}], [0, 1],
                                   [(v, faces, None, None), (v, faces, None, None)])
        doc = json.loads((tmp / name).read_text())
        for mesh, mode in zip(doc["meshes"], modes):
            mesh["primitives"][0]["mode"] = mode
        put("read_gltf", name, json.dumps(doc).encode())
    if len(sys.argv) > 2:  # two compressed parts, one with normals, one quantized
        tris = [[f[0], f[i], f[i + 1]] for f in faces for i in range(1, len(f) - 1)]
        for name, binary in (("draco.gltf", False), ("draco.glb", True)):
            meshfiles.write_draco_gltf(tmp / name, sys.argv[2], [(v, tris, v, 0), (v + 2, tris, None, 8)], binary)
            put("read_" + name.split(".")[1], name, (tmp / name).read_bytes())
print("seeds written to", corpus)

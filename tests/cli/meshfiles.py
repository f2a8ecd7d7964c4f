"""Small readers and writers of the mesh formats tween_cli handles, written
independently of it, so that the tests check its files against their specs
and not against its own code."""
import json
import os
import struct

import numpy as np


def write_obj(path, v, faces, uv=None, vn=None, digits=17):
    with open(path, "w") as f:
        for p in v:
            f.write("v %s\n" % " ".join("%.*g" % (digits, c) for c in p))
        if uv is not None:
            for t in uv:
                f.write("vt %r %r\n" % (float(t[0]), float(t[1])))
        if vn is not None:
            for n in vn:
                f.write("vn %s\n" % " ".join("%.17g" % c for c in n))
        for face in faces:
            if uv is not None and vn is not None:
                f.write("f %s\n" % " ".join("%d/%d/%d" % (i + 1, i + 1, i + 1) for i in face))
            elif uv is not None:
                f.write("f %s\n" % " ".join("%d/%d" % (i + 1, i + 1) for i in face))
            else:
                f.write("f %s\n" % " ".join(str(i + 1) for i in face))


def read_obj(path):
    v, vt, vn, faces = [], [], [], []
    with open(path) as f:
        for line in f:
            w = line.split()
            if not w:
                continue
            if w[0] == "v":
                v.append([float(x) for x in w[1:4]])
            elif w[0] == "vt":
                vt.append([float(x) for x in w[1:3]])
            elif w[0] == "vn":
                vn.append([float(x) for x in w[1:4]])
            elif w[0] == "f":
                faces.append([int(c.split("/")[0]) - 1 for c in w[1:]])
    return np.array(v), np.array(vt), np.array(vn), faces


def write_ply_ascii(path, v, faces):
    with open(path, "w") as f:
        f.write("ply\nformat ascii 1.0\nelement vertex %d\n" % len(v))
        f.write("property float x\nproperty float y\nproperty float z\n")
        f.write("element face %d\nproperty list uchar int vertex_indices\nend_header\n" % len(faces))
        for p in v:
            f.write("%.9g %.9g %.9g\n" % tuple(p))
        for face in faces:
            f.write("%d %s\n" % (len(face), " ".join(map(str, face))))


def write_ply_binary(path, v, triangles):
    """Little-endian binary PLY: float vertices, triangles as uchar/int lists."""
    head = ("ply\nformat binary_little_endian 1.0\nelement vertex %d\nproperty float x\nproperty float y\n"
            "property float z\nelement face %d\nproperty list uchar int vertex_indices\nend_header\n"
            % (len(v), len(triangles))).encode()
    f = np.empty(len(triangles), dtype=[("n", "u1"), ("i", "<i4", 3)])
    f["n"] = 3
    f["i"] = triangles
    with open(path, "wb") as out:
        out.write(head + np.asarray(v, dtype="<f4").tobytes() + f.tobytes())


def read_ply_binary(path):
    data = open(path, "rb").read()
    end = data.index(b"end_header\n") + len(b"end_header\n")
    header = data[:end].decode().splitlines()
    assert header[1] == "format binary_little_endian 1.0", header[1]
    nv = nf = 0
    props = []
    element = None
    for line in header:
        w = line.split()
        if w[0] == "element":
            element = w[1]
            if element == "vertex":
                nv = int(w[2])
            if element == "face":
                nf = int(w[2])
        if w[0] == "property" and element == "vertex":
            assert w[1] == "float"
            props.append(w[2])
    k = len(props)
    verts = np.frombuffer(data, dtype="<f4", count=nv * k, offset=end).reshape(nv, k)
    pos = end + nv * k * 4
    count_size = 4 if "property list uint int vertex_indices" in header else 1
    faces = []
    for _ in range(nf):
        n = data[pos] if count_size == 1 else struct.unpack_from("<I", data, pos)[0]
        faces.append(list(struct.unpack_from("<%di" % n, data, pos + count_size)))
        pos += count_size + 4 * n
    assert pos == len(data), "trailing bytes in PLY"
    cols = {name: verts[:, i] for i, name in enumerate(props)}
    return np.stack([cols["x"], cols["y"], cols["z"]], axis=1).astype(float), faces, cols


def read_off(path):
    tokens = open(path).read().split()
    assert tokens[0] == "OFF"
    nv, nf = int(tokens[1]), int(tokens[2])
    vals = tokens[4:]
    v = np.array([float(x) for x in vals[: 3 * nv]]).reshape(nv, 3)
    faces, i = [], 3 * nv
    for _ in range(nf):
        n = int(vals[i])
        faces.append([int(x) for x in vals[i + 1 : i + 1 + n]])
        i += 1 + n
    return v, faces


def read_stl_binary(path):
    data = open(path, "rb").read()
    (n,) = struct.unpack_from("<I", data, 80)
    assert len(data) == 84 + 50 * n, "binary STL size"
    tris = []
    for i in range(n):
        vals = struct.unpack_from("<12f", data, 84 + 50 * i)
        tris.append(np.array(vals[3:]).reshape(3, 3))
    return np.array(tris)


def read_glb(path):
    """The JSON and binary chunk of a GLB (glTF 2.0 binary container)."""
    data = open(path, "rb").read()
    magic, version, length = struct.unpack_from("<III", data, 0)
    assert magic == 0x46546C67 and version == 2 and length == len(data)
    jlen, jtype = struct.unpack_from("<II", data, 12)
    assert jtype == 0x4E4F534A
    doc = json.loads(data[20 : 20 + jlen])
    binary = b""
    if 20 + jlen < len(data):
        blen, btype = struct.unpack_from("<II", data, 20 + jlen)
        assert btype == 0x004E4942
        binary = data[28 + jlen : 28 + jlen + blen]
    return doc, binary


def accessor(doc, binary, index):
    a = doc["accessors"][index]
    view = doc["bufferViews"][a["bufferView"]]
    width = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4}[a["type"]]
    dtype = {5126: "<f4", 5125: "<u4", 5123: "<u2"}[a["componentType"]]
    start = view.get("byteOffset", 0) + a.get("byteOffset", 0)
    arr = np.frombuffer(binary, dtype=dtype, count=a["count"] * width, offset=start)
    return arr.reshape(a["count"], width) if width > 1 else arr


def write_gltf(path, v, faces, translation=None, rotation=None, scale=None, parent_translation=None):
    """A minimal .gltf with an embedded buffer and an optional node hierarchy."""
    import base64

    pos = np.asarray(v, dtype="<f4")
    idx = np.asarray([i for f in faces for i in f], dtype="<u4")
    blob = pos.tobytes() + idx.tobytes()
    node = {"mesh": 0}
    if translation is not None:
        node["translation"] = list(map(float, translation))
    if rotation is not None:
        node["rotation"] = list(map(float, rotation))
    if scale is not None:
        node["scale"] = list(map(float, scale))
    nodes = [node]
    roots = [0]
    if parent_translation is not None:
        nodes.append({"children": [0], "translation": list(map(float, parent_translation))})
        roots = [1]
    doc = {
        "asset": {"version": "2.0"},
        "scene": 0,
        "scenes": [{"nodes": roots}],
        "nodes": nodes,
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "mode": 4}]}],
        "buffers": [{"byteLength": len(blob),
                     "uri": "data:application/octet-stream;base64," + base64.b64encode(blob).decode()}],
        "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": pos.nbytes},
                        {"buffer": 0, "byteOffset": pos.nbytes, "byteLength": idx.nbytes}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": len(pos), "type": "VEC3",
                       "min": pos.min(axis=0).tolist(), "max": pos.max(axis=0).tolist()},
                      {"bufferView": 1, "componentType": 5125, "count": len(idx), "type": "SCALAR"}],
    }
    with open(path, "w") as f:
        json.dump(doc, f)


def write_obj_corner_uv(path, v, faces, corner_uv):
    """An OBJ whose faces index their own 'vt' per corner (UV seams)."""
    with open(path, "w") as f:
        for p in v:
            f.write("v %s\n" % " ".join("%.17g" % c for c in p))
        k = 0
        for face in faces:
            for _ in face:
                f.write("vt %r %r\n" % tuple(map(float, corner_uv[k])))
                k += 1
        k = 0
        for face in faces:
            f.write("f %s\n" % " ".join("%d/%d" % (i + 1, k + j + 1) for j, i in enumerate(face)))
            k += len(face)


def read_obj_corner_uv(path):
    """The UV of every face corner, in face order."""
    vt, out = [], []
    with open(path) as f:
        for line in f:
            w = line.split()
            if w and w[0] == "vt":
                vt.append([float(x) for x in w[1:3]])
            elif w and w[0] == "f":
                out += [vt[int(c.split("/")[1]) - 1] for c in w[1:]]
    return np.array(out)


def box(size=(1.0, 1.0, 1.0)):
    """A box of 24 vertices (4 per side, as exporters write them for flat
    shading) and 12 triangles, centred on the origin."""
    sx, sy, sz = (s / 2 for s in size)
    v, f = [], []
    for axis in range(3):
        for sign in (-1, 1):
            u, w = [(a) for a in range(3) if a != axis]
            base = len(v)
            for a, b in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
                p = [0.0, 0.0, 0.0]
                p[axis] = sign
                p[u], p[w] = a, b
                v.append([p[0] * sx, p[1] * sy, p[2] * sz])
            quad = [base, base + 1, base + 2, base + 3]
            # Counter-clockwise seen from outside: (u, w) turns about u x w,
            # which is +axis except for y (z x x = y, but here u, w = x, z).
            if (sign < 0) != (axis == 1):
                quad = quad[::-1]
            f += [[quad[0], quad[1], quad[2]], [quad[0], quad[2], quad[3]]]
    return np.array(v), f


def write_gltf_scene(path, nodes, roots, meshes, materials=(), images=(), textures=(), binary=False, extras=None):
    """A glTF scene: `meshes` a list of (vertices, triangles, material index
    or None, uv or None); `nodes` glTF node dicts (mesh, children,
    translation, rotation, scale, matrix, name) as given; images as
    {"uri": ...} dicts. Writes .gltf (buffer as a data URI) or GLB."""
    import base64

    blob = b""
    views, accessors, out_meshes = [], [], []

    def add(arr, target=None):
        nonlocal blob
        while len(blob) % 4:
            blob += b"\0"
        views.append({"buffer": 0, "byteOffset": len(blob), "byteLength": arr.nbytes})
        if target:
            views[-1]["target"] = target
        blob += arr.tobytes()
        return len(views) - 1

    for v, tris, mat, uv in meshes:
        pos = np.asarray(v, dtype="<f4")
        idx = np.asarray([i for t in tris for i in t], dtype="<u4")
        accessors.append({"bufferView": add(pos, 34962), "componentType": 5126, "count": len(pos), "type": "VEC3",
                          "min": pos.min(axis=0).tolist(), "max": pos.max(axis=0).tolist()})
        attributes = {"POSITION": len(accessors) - 1}
        if uv is not None:
            t = np.asarray(uv, dtype="<f4")
            accessors.append({"bufferView": add(t, 34962), "componentType": 5126, "count": len(t), "type": "VEC2"})
            attributes["TEXCOORD_0"] = len(accessors) - 1
        accessors.append({"bufferView": add(idx, 34963), "componentType": 5125, "count": len(idx), "type": "SCALAR"})
        prim = {"attributes": attributes, "indices": len(accessors) - 1, "mode": 4}
        if mat is not None:
            prim["material"] = mat
        out_meshes.append({"primitives": [prim]})
    doc = {"asset": {"version": "2.0", "generator": "posetween tests"}, "scene": 0,
           "scenes": [{"nodes": list(roots)}], "nodes": list(nodes), "meshes": out_meshes,
           "bufferViews": views, "accessors": accessors}
    if materials:
        doc["materials"] = list(materials)
    if images:
        doc["images"] = list(images)
        doc["samplers"] = [{"magFilter": 9729, "minFilter": 9729}]
    if textures:
        doc["textures"] = list(textures)
    if extras is not None:
        doc["extras"] = extras
    while len(blob) % 4:
        blob += b"\0"
    if binary:
        doc["buffers"] = [{"byteLength": len(blob)}]
        text = json.dumps(doc).encode()
        while len(text) % 4:
            text += b" "
        data = struct.pack("<III", 0x46546C67, 2, 12 + 8 + len(text) + 8 + len(blob))
        data += struct.pack("<II", len(text), 0x4E4F534A) + text + struct.pack("<II", len(blob), 0x004E4942) + blob
        open(path, "wb").write(data)
    else:
        doc["buffers"] = [{"byteLength": len(blob), "uri": "data:application/octet-stream;base64," + base64.b64encode(blob).decode()}]
        with open(path, "w") as f:
            json.dump(doc, f)


def load_gltf(path):
    """The JSON of a .gltf or GLB and the bytes of each of its buffers (data
    URIs, external files, or the GLB's BIN chunk)."""
    import base64

    if path.endswith(".glb"):
        doc, binary = read_glb(path)
    else:
        doc, binary = json.load(open(path)), b""
    buffers = []
    for b in doc.get("buffers", []):
        uri = b.get("uri")
        if uri is None:
            buffers.append(binary)
        elif uri.startswith("data:"):
            buffers.append(base64.b64decode(uri.split(",", 1)[1]))
        else:
            buffers.append(open(os.path.join(os.path.dirname(path), uri), "rb").read())
    return doc, buffers


def accessor_of(doc, buffers, index):
    """Accessor `index` as a numpy array (float, unsigned int or short)."""
    a = doc["accessors"][index]
    view = doc["bufferViews"][a["bufferView"]]
    width = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4}[a["type"]]
    dtype = {5126: "<f4", 5125: "<u4", 5123: "<u2", 5121: "u1"}[a["componentType"]]
    start = view.get("byteOffset", 0) + a.get("byteOffset", 0)
    arr = np.frombuffer(buffers[view["buffer"]], dtype=dtype, count=a["count"] * width, offset=start)
    return arr.reshape(a["count"], width) if width > 1 else arr


def node_world_matrices(doc, local=None):
    """The world matrix of every node of the default scene; `local` may
    replace some nodes' local matrices (node index -> 4x4)."""
    from scipy.spatial.transform import Rotation

    def local_of(i):
        if local and i in local:
            return local[i]
        n = doc["nodes"][i]
        if "matrix" in n:
            return np.array(n["matrix"], dtype=float).reshape(4, 4).T
        m = np.eye(4)
        r = Rotation.from_quat(n.get("rotation", [0, 0, 0, 1])).as_matrix()
        m[:3, :3] = r * np.array(n.get("scale", [1, 1, 1]))
        m[:3, 3] = n.get("translation", [0, 0, 0])
        return m

    world = {}

    def visit(i, parent):
        world[i] = parent @ local_of(i)
        for c in doc["nodes"][i].get("children", []):
            visit(c, world[i])

    for r in doc["scenes"][doc.get("scene", 0)]["nodes"]:
        visit(r, np.eye(4))
    return world


def write_draco_gltf(path, encoder, meshes, binary=False):
    """A glTF (or GLB) of a node per mesh, each with one primitive compressed
    with KHR_draco_mesh_compression by `encoder` (tests/tools/draco_encode,
    on Debian's libdraco), with no uncompressed fallback. `meshes`: (v,
    triangles, normals or None, bits) each; bits 0 keeps float32 positions
    exactly. Returns the document written and the encoder's report for each
    mesh (ids, points, triangles, min, max of what its bytes decode to)."""
    import base64
    import subprocess
    import tempfile

    blob, views, accessors, out_meshes, infos = b"", [], [], [], []
    for v, tris, normals, bits in meshes:
        with tempfile.TemporaryDirectory() as tmp:
            src, drc = os.path.join(tmp, "in.txt"), os.path.join(tmp, "out.drc")
            with open(src, "w") as out:
                out.write("%d %d %d\n" % (len(v), len(tris), normals is not None))
                for i, p in enumerate(np.asarray(v, dtype=np.float32)):
                    row = list(p) + (list(np.asarray(normals[i], dtype=np.float32)) if normals is not None else [])
                    out.write(" ".join("%.9g" % x for x in row) + "\n")
                for t in tris:
                    out.write("%d %d %d\n" % tuple(t))
            cmd = [encoder, src, drc] + (["--quantize", str(bits)] if bits else [])
            info = json.loads(subprocess.run(cmd, check=True, capture_output=True, text=True).stdout)
            with open(drc, "rb") as f:
                data = f.read()
        infos.append(info)
        views.append({"buffer": 0, "byteOffset": len(blob), "byteLength": len(data)})
        blob += data + b"\0" * (-len(data) % 4)
        first = len(accessors)
        accessors.append({"componentType": 5125, "count": 3 * info["triangles"], "type": "SCALAR"})
        accessors.append({"componentType": 5126, "count": info["points"], "type": "VEC3", "min": info["min"], "max": info["max"]})
        attributes = {"POSITION": first + 1}
        if normals is not None:
            accessors.append({"componentType": 5126, "count": info["points"], "type": "VEC3"})
            attributes["NORMAL"] = first + 2
        out_meshes.append({"primitives": [{"attributes": attributes, "indices": first, "mode": 4, "extensions": {
            "KHR_draco_mesh_compression": {"bufferView": len(views) - 1, "attributes": info["ids"]}}}]})
    doc = {"asset": {"version": "2.0", "generator": "posetween tests"}, "scene": 0,
           "scenes": [{"nodes": list(range(len(meshes)))}],
           "nodes": [{"mesh": i, "name": "packed%d" % i} for i in range(len(meshes))],
           "meshes": out_meshes, "bufferViews": views, "accessors": accessors,
           "extensionsUsed": ["KHR_draco_mesh_compression"], "extensionsRequired": ["KHR_draco_mesh_compression"]}
    if binary:
        doc["buffers"] = [{"byteLength": len(blob)}]
        text = json.dumps(doc).encode()
        text += b" " * (-len(text) % 4)
        data = struct.pack("<III", 0x46546C67, 2, 12 + 8 + len(text) + 8 + len(blob))
        data += struct.pack("<II", len(text), 0x4E4F534A) + text + struct.pack("<II", len(blob), 0x004E4942) + blob
        with open(path, "wb") as f:
            f.write(data)
    else:
        doc["buffers"] = [{"byteLength": len(blob), "uri": "data:application/octet-stream;base64," + base64.b64encode(blob).decode()}]
        with open(path, "w") as f:
            json.dump(doc, f)
    return doc, infos

#!/usr/bin/env python3
"""The Windows artefacts made from the Linux wheel and the cross-built DLL,
for scripts/build-windows.sh:

  windows_packages.py wheel LINUX_WHEEL DLL OUT_DIR
      posetween-<version>-py3-none-win_amd64.whl: the same pure-Python package
      with posetween_c.dll in place of libposetween_c.so (the package has no
      CPython ABI in it, so the retag is the whole difference), its WHEEL tag
      and RECORD (sha256 of every file) rewritten.
  windows_packages.py yak WINDOWS_WHEEL COMPONENT VERSION OUT_DIR
      posetween-<version>-rh8-win.yak: Rhino 8's package (a zip with
      manifest.yml), carrying the wheel and the Grasshopper component.
"""
import base64
import hashlib
import os
import sys
import zipfile


def record_line(name, data):
    digest = base64.urlsafe_b64encode(hashlib.sha256(data).digest()).rstrip(b"=").decode()
    return "%s,sha256=%s,%d" % (name, digest, len(data))


def windows_wheel(linux_wheel, dll, out_dir):
    base = os.path.basename(linux_wheel)
    if "-py3-none-" not in base:
        raise SystemExit("windows_packages.py: %s is not a py3-none wheel" % linux_wheel)
    name = base.split("-py3-none-")[0] + "-py3-none-win_amd64.whl"
    files = {}
    with zipfile.ZipFile(linux_wheel) as z:
        for info in z.infolist():
            if info.filename.endswith("/RECORD") or info.filename.endswith(".so"):
                continue
            data = z.read(info.filename)
            if info.filename.endswith(".dist-info/WHEEL"):
                text = data.decode()
                tags = [l for l in text.splitlines() if l.startswith("Tag:")]
                if tags != ["Tag: py3-none-linux_x86_64"]:
                    raise SystemExit("windows_packages.py: unexpected tags in %s: %s" % (linux_wheel, tags))
                data = text.replace("Tag: py3-none-linux_x86_64", "Tag: py3-none-win_amd64").encode()
            files[info.filename] = data
    package = next(f.split("/")[0] for f in files if f.endswith("/__init__.py"))
    files[package + "/posetween_c.dll"] = open(dll, "rb").read()
    info_dir = next(f.split("/")[0] for f in files if ".dist-info/" in f)
    record = [record_line(n, d) for n, d in sorted(files.items())] + [info_dir + "/RECORD,,"]
    os.makedirs(out_dir, exist_ok=True)
    path = os.path.join(out_dir, name)
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as z:
        for n, d in sorted(files.items()):
            z.writestr(n, d)
        z.writestr(info_dir + "/RECORD", "\n".join(record) + "\n")
    print(path)


def yak(wheel, component, version, out_dir):
    manifest = "\n".join([
        "name: posetween",
        "version: %s" % version,
        "authors:",
        "- posetween",
        "description: >",
        "  Rigid motion between poses of one mesh: a Grasshopper Python 3 component",
        "  (start, end, t -> the moved mesh and its Transform) on the posetween package.",
        "url: https://github.com/posetween/posetween",
        "keywords:",
        "- animation",
        "- interpolation",
        "- rigid",
        "- mesh",
        "",
    ])
    os.makedirs(out_dir, exist_ok=True)
    path = os.path.join(out_dir, "posetween-%s-rh8-win.yak" % version)
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("manifest.yml", manifest)
        z.write(wheel, os.path.basename(wheel))
        z.write(component, os.path.basename(component))
    print(path)


if __name__ == "__main__":
    if len(sys.argv) == 5 and sys.argv[1] == "wheel":
        windows_wheel(*sys.argv[2:])
    elif len(sys.argv) == 6 and sys.argv[1] == "yak":
        yak(*sys.argv[2:])
    else:
        raise SystemExit(__doc__)

"""The add-on's one zip in both of Blender's formats, checked without Blender:
a legacy add-on (bl_info, Blender 3.4 to 4.1) and an extension (a
blender_manifest.toml with the fields Blender 4.2's validator requires), one
top-level folder, only relative imports, and the native library for every
platform the manifest lists.

    python3 tests/blender/test_zip.py dist/posetween_blender.zip include/posetween/version.hpp
"""
import ast
import re
import sys
import tomllib
import unittest
import zipfile

ZIP, VERSION_HPP = sys.argv[1:3]
LIBRARIES = {"linux-x64": "libposetween_c.so", "windows-x64": "posetween_c.dll"}


class AddonZip(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.zip = zipfile.ZipFile(ZIP)
        cls.names = cls.zip.namelist()

    def read(self, name):
        return self.zip.read("posetween_blender/" + name).decode("utf-8")

    def test_one_top_level_folder(self):
        self.assertEqual({n.split("/")[0] for n in self.names}, {"posetween_blender"})

    def test_manifest_has_blenders_required_fields(self):
        m = tomllib.loads(self.read("blender_manifest.toml"))
        for field in ("schema_version", "id", "version", "name", "tagline", "maintainer", "type",
                      "blender_version_min", "license"):
            self.assertIn(field, m)
            self.assertTrue(m[field], field)
        self.assertEqual(m["schema_version"], "1.0.0")
        self.assertEqual(m["type"], "add-on")
        self.assertRegex(m["id"], r"^[a-z][a-z0-9_]*$")
        self.assertTrue(len(m["tagline"]) <= 64 and not m["tagline"].endswith("."), m["tagline"])
        self.assertTrue(all(lic.startswith("SPDX:") for lic in m["license"]))
        self.assertGreaterEqual(tuple(int(x) for x in m["blender_version_min"].split(".")), (4, 2, 0))
        version = re.search(r'version_string\(\) \{ return "([0-9.]+)"', open(VERSION_HPP).read()).group(1)
        self.assertEqual(m["version"], version)

    def test_every_listed_platform_has_its_library(self):
        m = tomllib.loads(self.read("blender_manifest.toml"))
        self.assertIn("linux-x64", m["platforms"])
        carried = {p for p, lib in LIBRARIES.items() if "posetween_blender/_vendor/posetween/" + lib in self.names}
        self.assertEqual(set(m["platforms"]), carried)

    def test_legacy_bl_info(self):
        tree = ast.parse(self.read("__init__.py"))
        info = next(ast.literal_eval(n.value) for n in tree.body
                    if isinstance(n, ast.Assign) and getattr(n.targets[0], "id", "") == "bl_info")
        self.assertEqual(info["blender"], (3, 4, 0))
        self.assertEqual(".".join(map(str, info["version"])), tomllib.loads(self.read("blender_manifest.toml"))["version"])

    def test_only_relative_imports_and_no_sys_path(self):
        own = {"posetween_blender", "posetween", "_vendor", "core", "ui"}
        for name in self.names:
            if not name.endswith(".py"):
                continue
            source = self.zip.read(name).decode("utf-8")
            tree = ast.parse(source, name)
            for node in ast.walk(tree):
                if isinstance(node, ast.Import):
                    for alias in node.names:
                        self.assertNotIn(alias.name.split(".")[0], own, "%s: absolute import %s" % (name, alias.name))
                elif isinstance(node, ast.ImportFrom) and node.level == 0:
                    self.assertNotIn((node.module or "").split(".")[0], own, "%s: absolute import" % name)
            self.assertNotIn("sys.path", source, name)


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0], "-v"])

"""posetween for Blender: tween selected objects or collections into keyed
animation, with a live t slider.

The poses are compared as world-space vertices of the evaluated meshes
(modifiers applied), so poses that differ only in their vertices (applied
transforms, edited meshes, imported files) work, as they do in tween_cli.
Everything is computed by the posetween package (pure Python over
libposetween_c, the same C++ library as tween_cli, both inside the add-on's
_vendor folder: one zip for every Blender whatever its Python); this add-on
only moves data between Blender and it.

One zip, two formats: a legacy add-on (bl_info, Blender 3.4 to 4.1) and an
extension (blender_manifest.toml, Blender 4.2 and later), so every import
is relative.
"""

bl_info = {
    "name": "posetween",
    "author": "posetween",
    "version": (0, 1, 0),
    "blender": (3, 4, 0),
    "location": "View3D > Sidebar > posetween",
    "description": "Rigid motion through poses of one mesh (or collections of parts), keyed on every frame",
    "category": "Animation",
}

if "bpy" in locals():
    import importlib
    importlib.reload(core)  # noqa: F821
    importlib.reload(ui)  # noqa: F821
else:
    from . import core, ui  # noqa: F401

import bpy  # noqa: E402


def register():
    ui.register()


def unregister():
    ui.unregister()

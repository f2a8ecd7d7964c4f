"""posetween for Blender: tween selected objects or collections into keyed
animation, with a live t slider.

The poses are compared as world-space vertices of the evaluated meshes
(modifiers applied), so poses that differ only in their vertices (applied
transforms, edited meshes, imported files) work, as they do in tween_cli.
Everything is computed by the posetween package (the same C++ library as
tween_cli); this add-on only moves data between Blender and it.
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

import os
import sys

# The compiled posetween package ships inside the add-on (_vendor), built for
# the Python that Blender runs.
_vendor = os.path.join(os.path.dirname(os.path.abspath(__file__)), "_vendor")
if os.path.isdir(_vendor) and _vendor not in sys.path:
    sys.path.insert(0, _vendor)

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

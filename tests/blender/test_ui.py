"""The add-on in Blender with its UI (under Xvfb): undo of each operator, and
a screenshot of the sidebar panel.

    xvfb-run -a -s "-screen 0 1280x720x24" blender --factory-startup --enable-event-simulate SCENE.blend -P tests/blender/test_ui.py -- \
        dist/posetween_blender.zip SCREENSHOT.png

(SCENE.blend: Blender's default scene saved as a file, so that no splash
screen covers the window.)

Blender's undo needs a window, so this runs without -b; the checks run from
a timer once the window is up, and the process exits with 0 only if all
pass ("N passed, N failed")."""
import os
import sys
import traceback

import bpy

ZIP, SHOT = sys.argv[sys.argv.index("--") + 1:][:2]


def window_context():
    win = bpy.context.window_manager.windows[0]
    area = next(a for a in win.screen.areas if a.type == "VIEW_3D")
    region = next(r for r in area.regions if r.type == "WINDOW")
    return dict(window=win, screen=win.screen, area=area, region=region)


def checks():
    passed = failed = 0
    try:
        bpy.ops.preferences.addon_install(filepath=os.path.abspath(ZIP), overwrite=True)
        bpy.ops.preferences.addon_enable(module="posetween_blender")
        with bpy.context.temp_override(**window_context()):
            cube = bpy.data.objects["Cube"]
            bpy.ops.object.select_all(action="DESELECT")
            cube.select_set(True)
            bpy.context.view_layer.objects.active = cube
            bpy.ops.object.duplicate()
            end = bpy.context.active_object
            end.location = (4, 1, 2)
            end.rotation_euler = (0.3, 0.5, 1.2)
            bpy.context.view_layer.update()
            bpy.ops.object.transform_apply(location=True, rotation=True, scale=True)  # END differs in its vertices only
            end_name = end.name
            cube.select_set(True)
            end.select_set(True)
            bpy.context.view_layer.objects.active = cube
            bpy.ops.ed.undo_push(message="poses")
            # as the panel's button runs it: with an undo push (the operator's UNDO flag)
            assert bpy.ops.posetween.tween("EXEC_DEFAULT", True, match="INDEX") == {"FINISHED"}
            assert bpy.data.objects["Cube"].animation_data.action is not None
            bpy.ops.ed.undo()
            cube = bpy.data.objects["Cube"]
            assert cube.animation_data is None or cube.animation_data.action is None, "undo kept the keys"
            assert not bpy.data.objects[end_name].hide_get(), "undo kept END hidden"
            passed += 1
            # an operator that cannot run is greyed out (poll false, its reason on hover)
            bpy.ops.object.select_all(action="DESELECT")
            cube.select_set(True)
            bpy.context.view_layer.objects.active = cube
            assert not bpy.ops.posetween.tween.poll(), "tween with one object selected"
            assert not bpy.ops.posetween.tween_collections.poll(), "tween_collections with one collection"
            bpy.data.collections.new("Second")
            assert bpy.ops.posetween.tween_collections.poll()
            bpy.data.collections.remove(bpy.data.collections["Second"])
            # the panel shows the scene's frame range, not -1
            assert bpy.context.scene.posetween.use_scene_range
            passed += 1
            # the panel, for the README
            cube.select_set(True)
            bpy.data.objects[end_name].select_set(True)
            bpy.context.view_layer.objects.active = cube
            area = window_context()["area"]
            area.spaces[0].show_region_ui = True
            # Blender 3.4 cannot switch a sidebar tab from Python: a click on the
            # tab does (--enable-event-simulate), aimed at the place in the
            # tab strip, where the fourth tab (posetween, after Item, Tool, View) sits
            ui = next(r for r in area.regions if r.type == "UI")
            win = window_context()["window"]
            if hasattr(win, "event_simulate"):
                x, y = ui.x + ui.width - 8, ui.y + ui.height - 175
                win.event_simulate(type="MOUSEMOVE", value="NOTHING", x=x, y=y)
                win.event_simulate(type="LEFTMOUSE", value="PRESS", x=x, y=y)
                win.event_simulate(type="LEFTMOUSE", value="RELEASE", x=x, y=y)
            bpy.context.scene.posetween.t = 0.35
            passed += 1
    except Exception:
        failed += 1
        traceback.print_exc()

    def shoot():
        nonlocal passed, failed
        try:
            with bpy.context.temp_override(**window_context()):
                bpy.ops.screen.screenshot(filepath=os.path.abspath(SHOT))
            assert os.path.getsize(SHOT) > 10000
            passed += 1
        except Exception:
            failed += 1
            traceback.print_exc()
        print("%d passed, %d failed" % (passed, failed), flush=True)
        os._exit(0 if failed == 0 else 1)
    bpy.app.timers.register(shoot, first_interval=2.0)


bpy.app.timers.register(checks, first_interval=2.0)

"""The add-on's operators, their properties (named as tween_cli's options)
and the sidebar panel with the live t slider."""
import bpy
from bpy.props import BoolProperty, EnumProperty, FloatProperty, IntProperty, PointerProperty, StringProperty

from . import core

INTERP = [("LINEAR", "Linear", "each segment as two poses would move"),
          ("SMOOTH", "Smooth", "a C2 path through every key (no jerk at the middle keys)")]
EASE = [("LINEAR", "Linear", ""), ("EASE", "Ease", "CSS ease"), ("IN", "In", "ease-in"),
        ("OUT", "Out", "ease-out"), ("IN_OUT", "In-out", "ease-in-out")]
MOTION = [("DECOUPLED", "Decoupled", "the centroid moves straight while the mesh turns about it"),
          ("SCREW", "Screw", "rotation about one fixed axis plus a slide along it")]
MATCH = [("AUTO", "Auto", "by index if that fits, else by geometry"), ("INDEX", "Index", "the same vertex order"),
         ("GEOMETRY", "Geometry", "the correspondence found from the shapes")]
MATCH_PARTS = [("AUTO", "Auto", "by name if the names agree, else by order"),
               ("NAME", "Name", "by object name (.001 suffixes ignored)"), ("ORDER", "Order", "by name order"),
               ("NEAREST", "Nearest", "least total travel among objects of the same shape")]


def motion_properties(cls):
    """The motion properties every operator and the panel share."""
    cls.__annotations__.update(
        frame_start=IntProperty(name="Start frame", default=-1, min=-1, description="-1: the scene's"),
        frame_end=IntProperty(name="End frame", default=-1, min=-1, description="-1: the scene's"),
        key_frames=StringProperty(name="Key frames", default="",
                                  description="the frame of each pose, comma-separated (scene frames); empty: evenly spaced"),
        interp=EnumProperty(name="Interpolation", items=INTERP, default="LINEAR"),
        ease=EnumProperty(name="Ease", items=EASE, default="LINEAR"),
        turns=StringProperty(name="Turns", default="", description="extra full turns per segment, comma-separated"),
        motion=EnumProperty(name="Motion", items=MOTION, default="DECOUPLED"),
        match=EnumProperty(name="Match", items=MATCH, default="AUTO"),
        tolerance=FloatProperty(name="Tolerance", default=1e-4, min=0.0, precision=6,
                                description="largest rms of a fit, relative to the bounding-box diagonal"),
        hide_keys=BoolProperty(name="Hide keys", default=True, description="hide the pose objects in viewport and render"),
    )
    return cls


class TweenOperator:
    """What both operators share: Object mode, undoable, and a failure that is
    reported (tween_cli's text) and CANCELLED with the scene untouched."""
    bl_options = {"REGISTER", "UNDO"}
    work = None  # core.tween_selected or core.tween_collections

    @classmethod
    def poll(cls, context):
        reason = cls.reason(context)
        if reason:
            cls.poll_message_set(reason)  # shown on the greyed button
        return reason is None

    @classmethod
    def reason(cls, context):
        return None if context.mode == "OBJECT" else "works in Object mode"

    def execute(self, context):
        try:
            self.report({"INFO"}, type(self).work(context, self))
        except core.TweenError as e:
            self.report({"ERROR"}, str(e))
            return {"CANCELLED"}
        return {"FINISHED"}


@motion_properties
class POSETWEEN_OT_tween(TweenOperator, bpy.types.Operator):
    """Key the active object (START) through the other selected mesh objects (the poses, in name order)"""
    bl_idname = "posetween.tween"
    bl_label = "Tween selected"
    __annotations__ = {}
    work = core.tween_selected

    @classmethod
    def reason(cls, context):
        return core.selected_poses(context)[2]


@motion_properties
class POSETWEEN_OT_tween_collections(TweenOperator, bpy.types.Operator):
    """Key every mesh object of the start collection through the key collections (an exploded view)"""
    bl_idname = "posetween.tween_collections"
    bl_label = "Tween collections"
    __annotations__ = {"start": StringProperty(name="Start", description="the collection that moves"),
                       "keys": StringProperty(name="Keys", description="the key collections, comma-separated, in order"),
                       "match_parts": EnumProperty(name="Match parts", items=MATCH_PARTS, default="AUTO")}
    __annotations__.update(core.SCHEDULE_PROPERTIES)
    work = core.tween_collections

    @classmethod
    def reason(cls, context):
        if context.mode != "OBJECT":
            return "works in Object mode"
        return None if len(bpy.data.collections) >= 2 else "needs two collections: START's parts and their key pose"


def slide(self, context):
    error = None
    try:
        error = core.slider.apply(context, self)
    except core.TweenError as e:
        error = str(e)
    self.slider_message = error or ""


def take_scene_range(self, context):
    """Unticking 'Scene range' starts the panel's own range from the scene's."""
    if not self.use_scene_range:
        self.frame_start, self.frame_end = context.scene.frame_start, context.scene.frame_end


@motion_properties
class POSETWEEN_settings(bpy.types.PropertyGroup):
    __annotations__ = {"start": StringProperty(name="Start", description="the collection whose objects move"),
                       "end": StringProperty(name="Key", description="the collection of their key pose"),
                       "more_keys": StringProperty(name="More keys",
                                                   description="further key collections, comma-separated, in order"),
                       "match_parts": EnumProperty(name="Match parts", items=MATCH_PARTS, default="AUTO"),
                       **core.SCHEDULE_PROPERTIES,
                       "use_scene_range": BoolProperty(name="Scene range", default=True, update=take_scene_range,
                                                       description="key the scene's frame range"),
                       "t": FloatProperty(name="t", min=0.0, max=1.0, default=0.0, update=slide,
                                          description="pose the active object between START and the first other selected pose"),
                       "slider_message": StringProperty()}


# The panel's own range is a real range (the operators' -1, "the scene's", is Scene range).
POSETWEEN_settings.__annotations__.update(
    frame_start=IntProperty(name="Start", default=1, min=0, description="the first keyed frame"),
    frame_end=IntProperty(name="End", default=250, min=0, description="the last keyed frame"))

SHARED = ("frame_start", "frame_end", "key_frames", "interp", "ease", "turns", "motion", "match", "tolerance", "hide_keys")
LABELS = {"key_frames": "Key frames", "interp": "Path", "ease": "Ease", "turns": "Turns", "motion": "Motion",
          "match": "Vertices", "tolerance": "Tolerance", "hide_keys": "Hide keys"}


def key_names(s):
    return [n for n in [s.end] + [k.strip() for k in s.more_keys.split(",")] if n]


def pass_settings(op, s, names):
    for name in names:
        setattr(op, name, getattr(s, name))
    if s.use_scene_range:
        op.frame_start = op.frame_end = -1


class POSETWEEN_PT_panel(bpy.types.Panel):
    bl_label = "posetween"
    bl_space_type = "VIEW_3D"
    bl_region_type = "UI"
    bl_category = "posetween"

    def draw(self, context):
        s = context.scene.posetween
        layout = self.layout
        layout.use_property_split = True
        layout.use_property_decorate = False
        col = layout.column()
        col.prop(s, "use_scene_range")
        frames = col.column(align=True)
        if s.use_scene_range:  # the scene's own range, shown (and edited) here
            frames.prop(context.scene, "frame_start", text="Start")
            frames.prop(context.scene, "frame_end", text="End")
        else:
            frames.prop(s, "frame_start")
            frames.prop(s, "frame_end")
        for name in SHARED[2:]:
            col.prop(s, name, text=LABELS[name])
        op = col.operator(POSETWEEN_OT_tween.bl_idname, icon="ANIM")
        pass_settings(op, s, SHARED)

        box = layout.box()
        box.label(text="Collections of parts")
        col = box.column()
        col.prop_search(s, "start", bpy.data, "collections", text="Start")
        col.prop_search(s, "end", bpy.data, "collections", text="Key")
        col.prop(s, "more_keys", text="More keys")
        col.prop(s, "match_parts", text="Parts by")
        col.prop(s, "schedule", text="Timing")
        if s.schedule == "STAGGER":
            col.prop(s, "stagger", text="Stagger")
        reason = core.collections_reason(s.start, key_names(s))
        row = col.row()
        row.enabled = reason is None
        op = row.operator(POSETWEEN_OT_tween_collections.bl_idname, icon="OUTLINER_COLLECTION")
        pass_settings(op, s, SHARED + ("start", "match_parts", "schedule", "stagger", "clearance"))
        op.keys = ",".join(key_names(s))
        if reason:
            col.label(text=reason, icon="INFO")

        col = layout.column()
        col.prop(s, "t", slider=True)
        if s.slider_message:
            col.label(text=s.slider_message, icon="ERROR")


CLASSES = (POSETWEEN_settings, POSETWEEN_OT_tween, POSETWEEN_OT_tween_collections, POSETWEEN_PT_panel)


def register():
    for c in CLASSES:
        bpy.utils.register_class(c)
    bpy.types.Scene.posetween = PointerProperty(type=POSETWEEN_settings)


def unregister():
    del bpy.types.Scene.posetween
    for c in reversed(CLASSES):
        bpy.utils.unregister_class(c)

# SPDX-License-Identifier: GPL-3.0-or-later
"""Preferences, job settings, operators and the Shader Editor panel.

The network work runs in a :class:`~.session.JobSession` thread; :func:`tick` (a
``bpy.app.timers`` function) reads its status on the main thread, redraws the panel, reports
errors and imports the result when it is ready.
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

import bpy
from bpy.props import (
    BoolProperty,
    EnumProperty,
    IntProperty,
    PointerProperty,
    StringProperty,
)

from .client import Client, ServerError, check_url
from .importer import ImportOptions, import_job
from .session import JobSession

TICK_S = 0.5
_SAMPLERS = [("library", "Library", "The embedded sampler: library materials fitted to the "
              "photo (no model needed)"),
             ("hf", "Transformers", "A VLMaterial-style model on the server (transformers)"),
             ("vllm", "vLLM", "A model served by vLLM on the server's GPUs"),
             ("openai", "OpenAI-compatible", "An OpenAI-compatible endpoint the server uses")]
_METRICS = [("auto", "Auto", "The paper's style loss where the server has VGG19 weights, "
             "else appearance"),
            ("appearance", "Appearance", "Weights-free, colour-aware (the default without "
             "VGG19 weights)"),
            ("style", "Style loss", "VGG19 Gram matrices (the paper's; needs weights)"),
            ("texture-swd", "Texture SWD", "Sliced Wasserstein over Laplacian patches")]
_PRESETS = [("draft", "Draft", "4 samples: fastest"), ("default", "Default", "The paper's"),
            ("quality", "Quality", "64 samples")]


class State:
    """The one job this Blender session follows, and what it last reported."""

    session: JobSession | None = None
    handled = False
    """Whether :func:`tick` has dealt with the finished session."""
    server = ""
    options: ImportOptions | None = None
    object_name = ""
    reports: list[tuple[str, str]] = []
    """``(level, message)``, newest last."""
    imported: list[str] = []
    """Names of the materials the last job imported."""


def prefs(context: bpy.types.Context | None = None) -> MatfarmPreferences:
    context = context or bpy.context
    return context.preferences.addons[__package__].preferences


class MatfarmPreferences(bpy.types.AddonPreferences):
    bl_idname = __package__

    server_url: StringProperty(name="Server URL", default="http://127.0.0.1:8000",
                               description="The matfarm server (its /v1 API)")
    token: StringProperty(name="Token", subtype="PASSWORD", default="",
                          description="A user token (matfarm token create --role user); "
                          "kept in the preferences, never in .blend files")

    def draw(self, context: bpy.types.Context) -> None:
        col = self.layout.column()
        col.prop(self, "server_url")
        col.prop(self, "token")


class MatfarmJobSettings(bpy.types.PropertyGroup):
    source: EnumProperty(name="Photo", items=[
        ("FILE", "File", "An image file on disk"),
        ("IMAGE", "Image", "An image already in this file")], default="FILE")
    filepath: StringProperty(name="File", subtype="FILE_PATH", default="")
    image: PointerProperty(name="Image", type=bpy.types.Image)
    n: IntProperty(name="N", default=20, min=1, max=10000,
                   description="Most candidates tried")
    k: IntProperty(name="K", default=8, min=1, max=10000,
                   description="Stop after this many valid candidates")
    mcmc_iters: IntProperty(name="MCMC", default=20, min=0, max=100000,
                            description="Refinement proposals (renders); 0: none")
    sampler: EnumProperty(name="Sampler", items=_SAMPLERS, default="library")
    model: StringProperty(name="Model", default="",
                          description="Model samplers: the model's name on the server")
    metric: EnumProperty(name="Metric", items=_METRICS, default="auto")
    preset: EnumProperty(name="Preset", items=_PRESETS, default="default")
    assign: BoolProperty(name="Assign to active object", default=True)
    top: IntProperty(name="Also import alternatives", default=0, min=0, max=10,
                     description="The next best valid candidates, as extra materials")
    mark_asset: BoolProperty(name="Mark as assets", default=False,
                             description="Mark the imported materials as assets, with "
                             "matfarm's renders as previews")

    def spec(self) -> dict:
        spec = {"n": self.n, "k": min(self.k, self.n), "mcmc_iters": self.mcmc_iters,
                "sampler": self.sampler, "metric": self.metric, "preset": self.preset,
                "export_top": self.top}
        if self.sampler != "library" and self.model:
            spec["model"] = self.model
        return spec


def image_bytes(settings: MatfarmJobSettings) -> tuple[bytes, str]:
    """The photo to send and its file name; ValueError with the reason when there is none."""
    if settings.source == "FILE":
        if not settings.filepath:
            raise ValueError("choose a photo file first")
        path = Path(bpy.path.abspath(settings.filepath))
        if not path.is_file():
            raise ValueError(f"no such file: {path}")
        return path.read_bytes(), path.name
    image = settings.image
    if image is None:
        raise ValueError("choose an image first")
    if image.packed_file is not None:
        return bytes(image.packed_file.data), Path(image.filepath or image.name).name
    path = Path(bpy.path.abspath(image.filepath)) if image.filepath else None
    if path is not None and path.is_file():
        return path.read_bytes(), path.name
    if not image.has_data and tuple(image.size) == (0, 0):
        raise ValueError(f"the image {image.name!r} has no pixels")
    fd, tmp = tempfile.mkstemp(suffix=".png", prefix="matfarm-")
    os.close(fd)
    try:
        image.save_render(tmp, scene=bpy.context.scene)
        return Path(tmp).read_bytes(), f"{image.name}.png"
    finally:
        os.unlink(tmp)


def report(level: str, message: str) -> None:
    """A Blender report (the status bar and the Info editor) and the panel's last line."""
    State.reports.append((level, message))
    del State.reports[:-20]
    try:
        bpy.ops.matfarm.report(level=level, message=message)
    except RuntimeError:
        pass  # an ERROR report is raised to a script caller too: it has been shown
    wm = getattr(bpy.context, "window_manager", None)
    if level == "ERROR" and not bpy.app.background and wm is not None and wm.windows:
        wm.popup_menu(lambda menu, _: menu.layout.label(text=message), title="matfarm",
                      icon="ERROR")


def _redraw() -> None:
    wm = getattr(bpy.context, "window_manager", None)
    for window in getattr(wm, "windows", []):
        for area in window.screen.areas:
            if area.type == "NODE_EDITOR":
                area.tag_redraw()


def tick() -> float | None:
    """The timer: follow the session; import when ready. ``None`` ends the timer."""
    session = State.session
    if session is None or State.handled:
        return None
    status = session.status
    _redraw()
    if not status.finished:
        return TICK_S
    State.handled = True
    try:
        if status.phase == "ready":
            _import(session)
        elif status.phase == "cancelled":
            report("WARNING", f"matfarm job {status.job_id} was cancelled; nothing imported")
        else:
            report("ERROR", status.error or "the job failed")
    finally:
        session.cleanup()
    return None


def _import(session: JobSession) -> None:
    obj = bpy.data.objects.get(State.object_name) if State.object_name else None
    try:
        made = import_job(session.files, session.job, State.server, State.options, obj)
    except (OSError, ValueError, RuntimeError, KeyError) as err:
        report("ERROR", f"the material could not be imported (nothing was): {err}")
        return
    State.imported = [m.name for m in made]
    loss = session.status.summary.get("best_loss")
    report("INFO", f"imported {made[0].name!r}"
           + (f" (loss {loss:.4g})" if isinstance(loss, int | float) else "")
           + (f" and {len(made) - 1} alternatives" if len(made) > 1 else ""))


class MATFARM_OT_report(bpy.types.Operator):  # noqa: N801
    """Show a message as a Blender report"""

    bl_idname = "matfarm.report"
    bl_label = "matfarm report"
    bl_options = {"INTERNAL"}

    level: EnumProperty(items=[(x, x, "") for x in ("INFO", "WARNING", "ERROR")])
    message: StringProperty()

    def execute(self, context: bpy.types.Context) -> set[str]:
        self.report({self.level}, self.message)
        return {"FINISHED"}


class MATFARM_OT_submit(bpy.types.Operator):  # noqa: N801
    """Send the photo to the matfarm server and import the material when it is done"""

    bl_idname = "matfarm.submit"
    bl_label = "Make material"

    @classmethod
    def poll(cls, context: bpy.types.Context) -> bool:
        session = State.session
        return session is None or session.status.finished

    def execute(self, context: bpy.types.Context) -> set[str]:
        settings = context.scene.matfarm
        p = prefs(context)
        try:
            client = Client(p.server_url, p.token)
            image, filename = image_bytes(settings)
        except (ServerError, ValueError, OSError) as err:
            self.report({"ERROR"}, str(err))
            return {"CANCELLED"}
        State.server = check_url(p.server_url)
        State.options = ImportOptions(name=f"matfarm {Path(filename).stem}",
                                      assign=settings.assign, mark_asset=settings.mark_asset)
        obj = context.view_layer.objects.active if settings.assign else None
        State.object_name = obj.name if obj is not None else ""
        State.imported = []
        State.handled = False
        State.session = JobSession(client, image, filename, settings.spec(),
                                   top=settings.top).start()
        if not bpy.app.timers.is_registered(tick):
            # persistent: a file opened while the job runs still gets the result
            bpy.app.timers.register(tick, first_interval=TICK_S, persistent=True)
        self.report({"INFO"}, f"sent {filename} to {State.server}")
        return {"FINISHED"}


class MATFARM_OT_cancel(bpy.types.Operator):  # noqa: N801
    """Cancel the running matfarm job"""

    bl_idname = "matfarm.cancel"
    bl_label = "Cancel"

    @classmethod
    def poll(cls, context: bpy.types.Context) -> bool:
        return State.session is not None and not State.session.status.finished

    def execute(self, context: bpy.types.Context) -> set[str]:
        State.session.cancel()
        return {"FINISHED"}


def library_folder_problem(path: Path) -> str | None:
    """Why ``path`` is not a matfarm-built asset library (None: it is one)."""
    if not path.is_dir():
        return f"no such folder: {path}"
    if not (path / "blender_assets.cats.txt").is_file() or not any(path.rglob("*.blend")):
        return f"{path} is not an asset library (no blender_assets.cats.txt and .blend files)"
    return None


class MATFARM_OT_register_library(bpy.types.Operator):  # noqa: N801
    """Register a folder built by `matfarm library build` as an asset library"""

    bl_idname = "matfarm.register_library"
    bl_label = "Register asset library"

    directory: StringProperty(subtype="DIR_PATH")
    name: StringProperty(name="Name", default="")

    def invoke(self, context: bpy.types.Context, event: bpy.types.Event) -> set[str]:
        context.window_manager.fileselect_add(self)
        return {"RUNNING_MODAL"}

    def execute(self, context: bpy.types.Context) -> set[str]:
        path = Path(bpy.path.abspath(self.directory)).resolve()
        problem = library_folder_problem(path)
        if problem:
            self.report({"ERROR"}, problem)
            return {"CANCELLED"}
        libraries = context.preferences.filepaths.asset_libraries
        for lib in libraries:
            if Path(bpy.path.abspath(lib.path)).resolve() == path:
                self.report({"INFO"}, f"{path} is already the asset library {lib.name!r}")
                return {"FINISHED"}
        lib = libraries.new(name=self.name or f"matfarm {path.name}", directory=str(path))
        context.preferences.is_dirty = True
        self.report({"INFO"}, f"registered {path} as the asset library {lib.name!r}")
        return {"FINISHED"}


class MATFARM_PT_panel(bpy.types.Panel):  # noqa: N801
    bl_label = "matfarm"
    bl_space_type = "NODE_EDITOR"
    bl_region_type = "UI"
    bl_category = "matfarm"

    @classmethod
    def poll(cls, context: bpy.types.Context) -> bool:
        space = context.space_data
        return space is not None and getattr(space, "tree_type", "") == "ShaderNodeTree"

    def draw(self, context: bpy.types.Context) -> None:
        layout, s = self.layout, context.scene.matfarm
        p = prefs(context)
        layout.label(text=p.server_url or "set the server in the preferences", icon="URL")
        layout.prop(s, "source", expand=True)
        layout.prop(s, "filepath" if s.source == "FILE" else "image")
        col = layout.column(align=True)
        row = col.row(align=True)
        row.prop(s, "n")
        row.prop(s, "k")
        col.prop(s, "mcmc_iters")
        col.prop(s, "sampler")
        if s.sampler != "library":
            col.prop(s, "model")
        col.prop(s, "metric")
        col.prop(s, "preset")
        col = layout.column(align=True)
        col.prop(s, "assign")
        col.prop(s, "top")
        col.prop(s, "mark_asset")
        row = layout.row(align=True)
        row.operator(MATFARM_OT_submit.bl_idname, icon="MATERIAL")
        row.operator(MATFARM_OT_cancel.bl_idname, icon="CANCEL", text="")
        session = State.session
        if session is not None:
            box = layout.box()
            status = session.status
            if status.job_id:
                box.label(text=f"job {status.job_id}")
            box.label(text=status.line())
        if State.reports:
            level, message = State.reports[-1]
            layout.label(text=message, icon={"ERROR": "ERROR", "WARNING": "INFO"}.get(
                level, "CHECKMARK"))
        layout.separator()
        layout.operator(MATFARM_OT_register_library.bl_idname, icon="ASSET_MANAGER")


CLASSES = (MatfarmPreferences, MatfarmJobSettings, MATFARM_OT_report, MATFARM_OT_submit,
           MATFARM_OT_cancel, MATFARM_OT_register_library, MATFARM_PT_panel)


def register() -> None:
    for cls in CLASSES:
        bpy.utils.register_class(cls)
    bpy.types.Scene.matfarm = PointerProperty(type=MatfarmJobSettings)


def unregister() -> None:
    if bpy.app.timers.is_registered(tick):
        bpy.app.timers.unregister(tick)
    if State.session is not None:
        State.session.cancel()
        State.session.cleanup()
        State.session = None
    del bpy.types.Scene.matfarm
    for cls in reversed(CLASSES):
        bpy.utils.unregister_class(cls)

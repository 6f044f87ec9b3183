# SPDX-License-Identifier: GPL-3.0-or-later
"""The paper's studio scene (the render settings are ``workers/settings.py``).

This module needs only the standard library and ``bpy``, so Debian's Blender 3.4.1 can load it
by path (``tests/oracle``) and build the very same scene there: that is how matfarm's renders are
compared against the Blender 3.x renders the training data came from.

Scene (REFERENCE.md section 3.2): a 2x2 plane at the origin, a camera at (0, 0, 2.78) looking
straight down with the default 50 mm lens, a point light of radius 0 and 500 W at the camera
position, a world background of (0.1, 0.1, 0.1), a 512x512 JPEG at quality 90 and the Filmic view
transform (the 3.x default; 5.0 defaults to AgX).
"""

from __future__ import annotations

import hashlib
import json
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:  # by name only: Blender 3.4.1 loads this file alone, by path
    from matfarm.workers.settings import RenderSettings

CAMERA_LOCATION = (0.0, 0.0, 2.78)
LIGHT_ENERGY_W = 500.0
WORLD_COLOR = (0.1, 0.1, 0.1, 1.0)
PLANE_SIZE = 2.0
PLANE_NAME = "Plane"
MATERIAL_NAME = "Material"


def blender_version(bpy: Any) -> tuple[int, int]:
    """The running Blender's (major, minor): the one place version gates read from."""
    return tuple(bpy.app.version[:2])  # type: ignore[return-value]


def eevee_engine_id(bpy: Any) -> str:
    """EEVEE's engine id: ``BLENDER_EEVEE_NEXT`` in 4.2-4.4, ``BLENDER_EEVEE`` before and after."""
    items = bpy.types.RenderSettings.bl_rna.properties["engine"].enum_items.keys()
    return "BLENDER_EEVEE_NEXT" if "BLENDER_EEVEE_NEXT" in items else "BLENDER_EEVEE"


def build_studio_scene(bpy: Any, settings: RenderSettings) -> Any:
    """Empty the file and build the paper's studio; returns the scene.

    Called once per worker process (and once per oracle render in Blender 3.4.1).
    """
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    bpy.ops.mesh.primitive_plane_add(size=PLANE_SIZE, location=(0.0, 0.0, 0.0))
    plane = bpy.context.active_object
    plane.name = PLANE_NAME

    cam_data = bpy.data.cameras.new("Camera")
    camera = bpy.data.objects.new("Camera", cam_data)
    camera.location = CAMERA_LOCATION
    camera.rotation_euler = (0.0, 0.0, 0.0)
    scene.collection.objects.link(camera)
    scene.camera = camera

    light_data = bpy.data.lights.new("Light", "POINT")
    light_data.energy = LIGHT_ENERGY_W
    light_data.shadow_soft_size = 0.0
    light = bpy.data.objects.new("Light", light_data)
    light.location = CAMERA_LOCATION
    scene.collection.objects.link(light)

    world = bpy.data.worlds.new("World")
    if world.node_tree is None:  # Blender < 5.0 (5.0 deprecates World.use_nodes)
        world.use_nodes = True
    world.node_tree.nodes["Background"].inputs["Color"].default_value = WORLD_COLOR
    scene.world = world
    apply_render_settings(bpy, scene, settings)
    return scene


def apply_render_settings(bpy: Any, scene: Any, s: RenderSettings) -> None:
    """Write every render setting onto the scene (idempotent; used to restore too)."""
    r = scene.render
    r.resolution_x = r.resolution_y = s.resolution
    r.resolution_percentage = 100
    r.pixel_aspect_x = r.pixel_aspect_y = 1.0
    r.use_border = False
    r.image_settings.file_format = "JPEG"
    r.image_settings.color_mode = "RGB"
    r.image_settings.quality = s.jpeg_quality
    r.use_file_extension = True
    for prop in r.bl_rna.properties:  # no date/time/render-time stamps: same program, same bytes
        if prop.identifier.startswith("use_stamp"):
            setattr(r, prop.identifier, False)
    r.threads_mode = "FIXED" if s.threads else "AUTO"
    if s.threads:
        r.threads = s.threads
    scene.frame_set(1)
    _apply_color_management(scene, s)
    if s.engine == "eevee":
        r.engine = eevee_engine_id(bpy)
        scene.eevee.taa_render_samples = s.samples
    else:
        _apply_cycles(bpy, scene, s)


def _apply_color_management(scene: Any, s: RenderSettings) -> None:
    scene.display_settings.display_device = "sRGB"
    vs = scene.view_settings
    vs.view_transform = s.view_transform
    vs.look = s.look
    vs.exposure = 0.0
    vs.gamma = 1.0
    vs.use_curve_mapping = False


def _apply_cycles(bpy: Any, scene: Any, s: RenderSettings) -> None:
    scene.render.engine = "CYCLES"
    c = scene.cycles
    c.samples = s.samples
    c.use_adaptive_sampling = False
    c.seed = s.seed
    c.use_animated_seed = False
    c.max_bounces = s.max_bounces
    c.use_denoising = s.denoiser != "none"
    if s.denoiser != "none":
        c.denoiser = "OPENIMAGEDENOISE" if s.denoiser == "oidn" else "OPTIX"
    if s.device == "cpu":
        c.device = "CPU"
        return
    prefs = bpy.context.preferences.addons["cycles"].preferences
    prefs.compute_device_type = s.device.upper()
    prefs.get_devices()
    gpus = [d for d in prefs.devices if d.type == s.device.upper()]
    if not gpus:
        raise RuntimeError(f"no {s.device.upper()} device found for Cycles")
    for d in prefs.devices:
        d.use = d in gpus
    c.device = "GPU"


def scene_fingerprint(bpy: Any, scene: Any) -> str:
    """A digest of everything a program must not change: objects, camera, light, world, output."""
    r, vs = scene.render, scene.view_settings
    world_bg = scene.world.node_tree.nodes.get("Background") if scene.world else None
    state = {
        "objects": sorted(
            (o.name, o.type, tuple(round(v, 6) for v in o.location),
             tuple(round(v, 6) for v in o.rotation_euler), tuple(round(v, 6) for v in o.scale),
             o.hide_render)
            for o in bpy.data.objects
        ),
        "camera": scene.camera.name if scene.camera else None,
        "lens": [(c.name, c.lens, c.sensor_width, c.type) for c in bpy.data.cameras],
        "lights": [(lt.name, lt.type, lt.energy, lt.shadow_soft_size, tuple(lt.color))
                   for lt in bpy.data.lights],
        "world": scene.world.name if scene.world else None,
        "world_links": len(scene.world.node_tree.links) if scene.world else None,
        "world_bg": (tuple(world_bg.inputs[0].default_value), world_bg.inputs[1].default_value)
        if world_bg else None,
        "render": (r.engine, r.resolution_x, r.resolution_y, r.resolution_percentage,
                   r.image_settings.file_format, r.image_settings.quality, r.use_border),
        "view": (vs.view_transform, vs.look, vs.exposure, vs.gamma,
                 scene.display_settings.display_device),
        "cycles": (scene.cycles.samples, scene.cycles.seed, scene.cycles.device,
                   scene.cycles.use_denoising, scene.cycles.max_bounces),
        "frame": scene.frame_current,
    }
    return hashlib.sha256(json.dumps(state, default=str).encode()).hexdigest()

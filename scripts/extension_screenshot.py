# SPDX-License-Identifier: GPL-3.0-or-later
"""Inside a Blender window: open the matfarm panel, submit a job, take a screenshot.

Run by ``scripts/extension_screenshot.sh`` (which starts Blender under Xvfb and clicks the
splash screen away and the panel's tab open). Arguments after ``--``: server URL, token,
photo, output PNG, seconds to wait after submitting.
"""

import sys

import addon_utils
import bpy

url, token, photo, out, wait = sys.argv[sys.argv.index("--") + 1:]
addon_utils.enable("matfarm", default_set=True)
prefs = bpy.context.preferences.addons["matfarm"].preferences
prefs.server_url, prefs.token = url, token
settings = bpy.context.scene.matfarm
settings.filepath = photo
settings.n, settings.k, settings.mcmc_iters, settings.top, settings.mark_asset = 20, 8, 40, 2, True
material = bpy.data.materials.get("Material") or bpy.data.materials.new("Material")
material.use_nodes = True
bpy.data.objects["Cube"].active_material = material


def _window():
    return bpy.context.window_manager.windows[0]


def show_panel():
    """The largest area becomes a Shader Editor with its sidebar open."""
    area = max(_window().screen.areas, key=lambda a: a.width * a.height)
    area.type, area.ui_type = "NODE_EDITOR", "ShaderNodeTree"
    area.spaces.active.show_region_ui = True


def submit():
    with bpy.context.temp_override(window=_window()):
        bpy.ops.matfarm.submit()


def shoot():
    with bpy.context.temp_override(window=_window()):
        bpy.ops.screen.screenshot(filepath=out)
        bpy.ops.wm.quit_blender()


bpy.app.timers.register(show_panel, first_interval=4.0)
bpy.app.timers.register(submit, first_interval=5.0)
bpy.app.timers.register(shoot, first_interval=5.0 + float(wait))

# SPDX-License-Identifier: GPL-3.0-or-later
"""matfarm for Blender: turn a photo into a material in the open file.

The Shader Editor's sidebar gets a "matfarm" tab: pick a photo (a file or an image in the
file), set the job (N, K, MCMC proposals, sampler, metric), and Submit. The job runs on a
matfarm server (the URL and token are in this extension's preferences); its progress shows in
the panel while Blender stays responsive, and the best material (and, if asked, the next best
candidates) is appended into the file with matfarm's provenance in its ``matfarm`` custom
property, optionally assigned to the active object and marked as an asset.
"""



def register() -> None:
    from . import ui  # here, so that the client and session import without bpy (tests)

    ui.register()


def unregister() -> None:
    from . import ui

    ui.unregister()

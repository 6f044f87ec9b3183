# SPDX-License-Identifier: GPL-3.0-or-later
"""matfarm: a render farm that turns material photos into editable Blender procedural materials."""

__version__ = "0.1.0"

# SPDX-License-Identifier: GPL-3.0-or-later
"""One headless Blender process: studio scene, sandboxed execution, render, validate, export."""

# SPDX-License-Identifier: GPL-3.0-or-later
"""Export a material (and its node groups) to a ``.blend``, optionally as an asset.

Headless ``asset_generate_preview`` produces blank previews (ECOSYSTEM.md), so an asset's
preview is written from our own render: the JPEG is loaded, scaled and copied into the
material's preview pixels before the file is written.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

PREVIEW_SIZE = 256


def _groups_of(tree: Any, found: dict[str, Any]) -> dict[str, Any]:
    for node in tree.nodes:
        group = getattr(node, "node_tree", None)
        if group is not None and group.name not in found:
            found[group.name] = group
            _groups_of(group, found)
    return found


def set_preview_from_jpeg(bpy: Any, idblock: Any, jpeg_path: Path) -> None:
    """Give ``idblock`` a preview made from the rendered JPEG."""
    image = bpy.data.images.load(str(jpeg_path), check_existing=False)
    try:
        image.scale(PREVIEW_SIZE, PREVIEW_SIZE)
        pixels = list(image.pixels[:])
    finally:
        bpy.data.images.remove(image)
    preview = idblock.preview_ensure()
    preview.image_size = (PREVIEW_SIZE, PREVIEW_SIZE)
    preview.image_pixels_float[:] = pixels


def export_blend(bpy: Any, material: Any, out_path: Path, asset: Any = None,
                 preview_jpeg: Path | None = None) -> None:
    """Write ``material`` and the node groups it uses to ``out_path``."""
    blocks = {material, *_groups_of(material.node_tree, {}).values()}
    if asset is not None:
        if asset.name:
            material.name = asset.name
        material.asset_mark()
        data = material.asset_data
        data.description = asset.description
        for tag in asset.tags:
            data.tags.new(tag, skip_if_exists=True)
        if asset.catalog_id:
            data.catalog_id = asset.catalog_id
        for field in ("author", "license", "copyright"):
            if getattr(asset, field, ""):
                setattr(data, field, getattr(asset, field))
        if preview_jpeg is not None:
            set_preview_from_jpeg(bpy, material, preview_jpeg)
    bpy.data.libraries.write(str(out_path), blocks, fake_user=True, compress=True)

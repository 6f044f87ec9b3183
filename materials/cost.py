# SPDX-License-Identifier: GPL-3.0-or-later
"""A cost check of a material's node tree, made before the render.

A program can pass every check and execute in milliseconds yet make the render slow. In the
studio (one plane, `workers/studio.py`) what multiplies render time is the nodes that trace rays
of their own at every shading point: ambient occlusion and bevel (each ``samples`` rays, 16 and
8 by default); 200 AO nodes at 128 rays each make one render sample cost 25,600 extra rays per
pixel. Stacked volume shaders are refused too (they are cheap on the studio's plane, which has
no inside, but costly on any closed mesh). The worker refuses such a tree with a ``policy``
error that says why, instead of spending the whole render timeout on it. True displacement does
not multiply the cost in this studio (the plane is not subdivided), so it is not counted.

The limits are far above what the library and the corpus use (at most a few AO nodes).
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

RAY_NODES = {"ShaderNodeAmbientOcclusion": 16, "ShaderNodeBevel": 8}
"""Nodes that trace rays of their own at every shading point, with their default ray count
(the node's ``samples`` property, when set, counts instead)."""
VOLUME_NODES = {"ShaderNodeVolumePrincipled", "ShaderNodeVolumeScatter",
                "ShaderNodeVolumeAbsorption", "ShaderNodeVolumeCoefficients"}
MAX_RAYS = 512
"""Most AO/bevel rays per shading point a material may trace (e.g. 32 AO nodes at 16)."""
MAX_VOLUMES = 16
"""Most volume shaders in one material."""


@dataclass(frozen=True)
class NodeCost:
    """What the check needs of one node."""

    type: str
    """Its ``bl_idname``."""
    samples: int | None = None
    """Its own ray count, for nodes that have one."""


@dataclass(frozen=True)
class Estimate:
    """What in a tree makes the render slow."""

    rays: int
    """AO/bevel rays per shading point."""
    volumes: int
    """Volume shaders."""

    @property
    def refused(self) -> bool:
        """Whether this render is too costly to run."""
        return self.rays > MAX_RAYS or self.volumes > MAX_VOLUMES

    def reason(self) -> str:
        """Why it is refused, for the result's ``reason``."""
        if self.rays > MAX_RAYS:
            return (f"render cost: the material traces {self.rays} ambient-occlusion/bevel rays"
                    f" per shading point, more than the limit of {MAX_RAYS}")
        return (f"render cost: the material has {self.volumes} volume shaders, more than the"
                f" limit of {MAX_VOLUMES}")


def estimate(nodes: Iterable[NodeCost]) -> Estimate:
    """The cost figures of a material with ``nodes`` (a group's nodes once per use)."""
    rays = volumes = 0
    for node in nodes:
        if node.type in RAY_NODES:
            rays += max(node.samples if node.samples is not None else RAY_NODES[node.type], 1)
        elif node.type in VOLUME_NODES:
            volumes += 1
    return Estimate(rays=rays, volumes=volumes)

# SPDX-License-Identifier: GPL-3.0-or-later
"""The render cost check refuses render-time bombs and passes ordinary trees."""

from __future__ import annotations

from matfarm.materials.cost import MAX_RAYS, MAX_VOLUMES, NodeCost, estimate


def test_an_ordinary_tree_passes():
    tree = [NodeCost("ShaderNodeTexNoise"), NodeCost("ShaderNodeBsdfPrincipled"),
            NodeCost("ShaderNodeAmbientOcclusion"), NodeCost("ShaderNodeBevel", 8),
            NodeCost("ShaderNodeOutputMaterial")]
    est = estimate(tree)
    assert (est.rays, est.volumes, est.refused) == (16 + 8, 0, False)


def test_ray_and_volume_bombs_are_refused_with_their_figures():
    ao = estimate([NodeCost("ShaderNodeAmbientOcclusion", 128)] * 200)
    assert ao.refused and ao.rays == 25600 and "25600" in ao.reason()
    edge = estimate([NodeCost("ShaderNodeAmbientOcclusion")] * (MAX_RAYS // 16))
    assert not edge.refused and estimate([NodeCost("ShaderNodeAmbientOcclusion")] *
                                         (MAX_RAYS // 16 + 1)).refused
    vol = estimate([NodeCost("ShaderNodeVolumeScatter")] * (MAX_VOLUMES + 1))
    assert vol.refused and f"{MAX_VOLUMES + 1} volume shaders" in vol.reason()

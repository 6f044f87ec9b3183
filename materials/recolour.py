# SPDX-License-Identifier: GPL-3.0-or-later
"""Recolouring a material: the colour parameters that reach its surface colour, moved in CIELAB.

:func:`colour_params` finds the colours that decide what colour a material shows: the
unlinked colour input of a BSDF's surface-colour socket (``Base Color``, ``Color``,
``Subsurface Color``), and every colour parameter (unlinked colour inputs, RGB node outputs,
colour-ramp stop colours) of the nodes upstream of such a socket, followed through colour
sockets only. A colour ramp's ``Fac`` is a float socket, so the pattern that drives a ramp is
not a colour source; emission, tints and the colours that only feed a bump height or a
roughness are left alone.

:func:`recolour` applies one :class:`PaletteShift` to all of them at once: first the
lightness contrast, about the mean lightness ``Lm`` of those colours in CIELAB
(``L -> Lm + exp(log_contrast) * (L - Lm)``), then a gain per channel in linear RGB
(``c -> (c + FLOOR) * exp(log_gain) - FLOOR``, so a channel at 0 can still be raised), clipped
to [0, 1]. A diffuse render's linear colour moves nearly in proportion to its albedo, so each
gain moves one channel of the render's mean colour, and four numbers move a whole palette
while keeping its pattern of light and dark: a fit needs few renders (``jobs.colour_fit``).
Colours are Blender's scene-linear RGB; alpha is kept.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from matfarm.materials import compat
from matfarm.materials.graph import MaterialGraph
from matfarm.materials.params import Param, apply, parameter_space

SURFACE_COLOUR_SOCKETS = ("Base Color", "Color", "Subsurface Color")
"""Inputs of a shader node that give the surface its colour."""
_SHADER_PREFIXES = ("ShaderNodeBsdf", "ShaderNodeSubsurfaceScattering")
_SRGB_TO_XYZ = np.array([[0.4123908, 0.3575843, 0.1804808],
                         [0.2126390, 0.7151687, 0.0721923],
                         [0.0193308, 0.1191948, 0.9505322]])
_XYZ_TO_SRGB = np.linalg.inv(_SRGB_TO_XYZ)
_D65 = np.array([0.9504559, 1.0, 1.0890578])
_DELTA = 6.0 / 29.0


FLOOR = 0.01
"""Added before a gain and taken off after it, so that a gain can lift a zero channel."""


@dataclass(frozen=True)
class PaletteShift:
    """One move of a palette (the module docstring)."""

    log_gain: tuple[float, float, float] = (0.0, 0.0, 0.0)
    log_contrast: float = 0.0

    @classmethod
    def of(cls, values: Sequence[float]) -> PaletteShift:
        """From ``(log_gain_r, log_gain_g, log_gain_b, log_contrast)``."""
        v = [float(x) for x in values]
        return cls((v[0], v[1], v[2]), v[3])

    def as_array(self) -> np.ndarray:
        """``(log_gain_r, log_gain_g, log_gain_b, log_contrast)``."""
        return np.array([*self.log_gain, self.log_contrast])


def linear_to_lab(rgb: np.ndarray) -> np.ndarray:
    """Scene-linear sRGB ``[..., 3]`` to CIELAB (D65, L in 0..100 for Y in 0..1)."""
    t = (np.asarray(rgb, dtype=float) @ _SRGB_TO_XYZ.T) / _D65
    f = np.where(t > _DELTA ** 3, np.cbrt(np.maximum(t, _DELTA ** 3)),
                 t / (3 * _DELTA ** 2) + 4.0 / 29.0)
    return np.stack((116.0 * f[..., 1] - 16.0, 500.0 * (f[..., 0] - f[..., 1]),
                     200.0 * (f[..., 1] - f[..., 2])), axis=-1)


def lab_to_linear(lab: np.ndarray) -> np.ndarray:
    """CIELAB ``[..., 3]`` to scene-linear sRGB (not clipped)."""
    lab = np.asarray(lab, dtype=float)
    fy = (lab[..., 0] + 16.0) / 116.0
    f = np.stack((fy + lab[..., 1] / 500.0, fy, fy - lab[..., 2] / 200.0), axis=-1)
    t = np.where(f > _DELTA, f ** 3, 3 * _DELTA ** 2 * (f - 4.0 / 29.0))
    return (t * _D65) @ _XYZ_TO_SRGB.T


def _colour_typed(layout: compat.NodeLayout | None, socket: str) -> bool:
    info = layout.input_by_key(socket) if layout else None
    return info is not None and info.type.startswith("NodeSocketColor")


def _reachable(graph: MaterialGraph) -> set[str]:
    out = graph.output_node()
    return graph.upstream([out.name]) if out is not None else set()


def colour_sources(graph: MaterialGraph) -> dict[str, set[str] | None]:
    """Real node name -> the input identifiers of it that are surface-colour sources
    (``None``: every colour parameter of the node)."""
    graph = graph.without_reroutes()
    layouts = compat.layouts_33() if graph.blender == "3.3" else compat.layouts_current()
    live = _reachable(graph)
    found: dict[str, set[str] | None] = {}
    todo: list[str] = []
    for node in graph.nodes:
        if node.name in live and node.type.startswith(_SHADER_PREFIXES):
            linked = {lk.to_socket: lk.from_node for lk in graph.links_into(node.name)}
            own = {s for s in SURFACE_COLOUR_SOCKETS if s in node.inputs and s not in linked}
            if own:
                found[node.name] = own
            todo += [src for s, src in linked.items() if s in SURFACE_COLOUR_SOCKETS]
    while todo:
        name = todo.pop()
        if name in found and found[name] is None:
            continue
        found[name] = None
        layout = layouts.get(graph.node(name).type)
        todo += [lk.from_node for lk in graph.links_into(name)
                 if _colour_typed(layout, lk.to_socket)]
    return found


def colour_params(graph: MaterialGraph) -> list[Param]:
    """The mutable colour parameters that reach the surface colour (module docstring)."""
    sources = colour_sources(graph)
    canon = graph.canonical_names()
    wanted = {canon[name]: keys for name, keys in sources.items() if name in canon}
    out = []
    for p in parameter_space(graph):
        if p.type != "color" or not p.mutable or p.node not in wanted:
            continue
        keys = wanted[p.node]
        if keys is None or (p.kind == "input" and p.key in keys):
            out.append(p)
    return out


def recolour(graph: MaterialGraph, params: Sequence[Param],
             shift: PaletteShift) -> MaterialGraph:
    """``graph`` with ``shift`` applied to the colours ``params`` (from :func:`colour_params`)."""
    if not params or not shift.as_array().any():
        return graph
    rgb = np.array([[min(max(float(c), 0.0), 1.0) for c in p.value[:3]] for p in params])
    if shift.log_contrast:
        lab = linear_to_lab(rgb)
        mean_l = float(lab[:, 0].mean())
        lab[:, 0] = np.clip(mean_l + np.exp(shift.log_contrast) * (lab[:, 0] - mean_l),
                            0.0, 100.0)
        rgb = np.clip(lab_to_linear(lab), 0.0, 1.0)
    new = np.clip((rgb + FLOOR) * np.exp(np.asarray(shift.log_gain)) - FLOOR, 0.0, 1.0)
    values = {p.id: [float(x) for x in new[i]] + list(p.value[3:]) for i, p in enumerate(params)}
    return apply(graph, values)

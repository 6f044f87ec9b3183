# SPDX-License-Identifier: GPL-3.0-or-later
"""Blender 3.3 compatibility: the 3.3 socket layouts and the shims that map them onto bpy 5.0.

Programs written for Blender 3.3 address sockets by index in 3.3 layouts, use node types that
are gone (Musgrave, Velvet, Combine/Separate RGB/HSV) and rely on 3.3 defaults that changed.
matfarm runs them on the installed Blender this way (see ``docs/compat.md``):

1. every ``inputs[i]``/``outputs[i]`` is resolved through the 3.3 layout table (made from
   Blender 3.4.1 by ``materials/data/dump_node_layouts.py``) to a 3.3 socket identifier, then
   mapped to the current socket (renames below; identity otherwise);
2. when a node is created, every 3.3 default is written onto the mapped current socket or
   property, so an omitted value means what it meant in 3.3;
3. conversions that Blender's own versioning code applies to old files (Musgrave -> Noise,
   Principled v1 -> v2, Velvet -> Sheen, SHARP -> GGX, Combine/Separate -> Color) run once the
   program has finished, on "deferred" sockets whose 3.3 values and links were recorded.
   The formulas follow Blender's versioning (``docs/notes/blender-versioning.md``).

Nothing here imports bpy; :mod:`matfarm.materials.program_api` applies it to real nodes.
"""

from __future__ import annotations

import functools
import json
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

DATA_DIR = Path(__file__).parent / "data"
LAYOUT_33_FILE = DATA_DIR / "nodes-3.4.1.json"
LAYOUT_CURRENT_FILE = DATA_DIR / "nodes-5.0.1.json"
SHARP_TYPES = ("ShaderNodeBsdfGlossy", "ShaderNodeBsdfAnisotropic", "ShaderNodeBsdfGlass",
               "ShaderNodeBsdfRefraction")


@dataclass(frozen=True)
class SocketInfo:
    """One socket of a node layout."""

    identifier: str
    """Stable socket identifier (``Fac``, ``Base Color``, ``Value_001``)."""
    name: str
    """Display name of that Blender release."""
    type: str
    """Socket bl_idname, e.g. ``NodeSocketFloatFactor``."""
    default: Any = None
    """Default value (float, int, bool or list), ``None`` for shader sockets."""


@dataclass(frozen=True)
class NodeLayout:
    """The sockets and properties of one node type in one Blender release."""

    type: str
    inputs: tuple[SocketInfo, ...]
    outputs: tuple[SocketInfo, ...]
    properties: Mapping[str, Mapping[str, Any]]
    color_ramp: Mapping[str, Any] | None = None
    curve_mapping: Mapping[str, Any] | None = None

    def input_by_key(self, key: str) -> SocketInfo | None:
        """The input called ``key`` (identifier first, then display name), as bpy looks it up."""
        return _by_key(self.inputs, key)

    def output_by_key(self, key: str) -> SocketInfo | None:
        """The output called ``key`` (identifier first, then display name)."""
        return _by_key(self.outputs, key)


def _by_key(sockets: tuple[SocketInfo, ...], key: str) -> SocketInfo | None:
    for s in sockets:
        if s.identifier == key:
            return s
    for s in sockets:
        if s.name == key:
            return s
    return None


def _load_layouts(path: Path) -> dict[str, NodeLayout]:
    raw = json.loads(path.read_text(encoding="utf-8"))["nodes"]
    out = {}
    for type_name, entry in raw.items():
        out[type_name] = NodeLayout(
            type=type_name,
            inputs=tuple(SocketInfo(s["identifier"], s["name"], s["type"], s.get("default"))
                         for s in entry["inputs"]),
            outputs=tuple(SocketInfo(s["identifier"], s["name"], s["type"], s.get("default"))
                          for s in entry["outputs"]),
            properties=entry["properties"],
            color_ramp=entry.get("color_ramp"),
            curve_mapping=entry.get("curve_mapping"),
        )
    return out


@functools.cache
def layouts_33() -> dict[str, NodeLayout]:
    """Blender 3.3 node layouts (taken from Blender 3.4.1, which shares them)."""
    return _load_layouts(LAYOUT_33_FILE)


@functools.cache
def layouts_current() -> dict[str, NodeLayout]:
    """Layouts of the Blender matfarm is built against (bpy 5.0.1), for tools and tests."""
    return _load_layouts(LAYOUT_CURRENT_FILE)


@dataclass(frozen=True)
class NodeShim:
    """How one 3.3 node type becomes a current node."""

    old_type: str
    """The 3.3 bl_idname the program asks for."""
    new_type: str
    """The bl_idname created instead (the same one for kept types)."""
    inputs: Mapping[str, str | None] = field(default_factory=dict)
    """3.3 input identifier -> current identifier; ``None`` drops the socket (links and values)."""
    outputs: Mapping[str, str] = field(default_factory=dict)
    """3.3 output identifier -> current identifier."""
    attrs: Mapping[str, str] = field(default_factory=dict)
    """3.3 attribute name -> current attribute name."""
    enums: Mapping[str, Mapping[str, str]] = field(default_factory=dict)
    """Attribute -> 3.3 enum item -> current enum item (Blender kept the integer, not the name)."""
    init: Mapping[str, Any] = field(default_factory=dict)
    """Attributes set on the new node right after creation."""
    input_init: Mapping[str, Any] = field(default_factory=dict)
    """Current inputs with no 3.3 counterpart, set to what versioning gives old files."""
    deferred: tuple[str, ...] = ()
    """3.3 inputs whose values and links are held back and converted by ``finalize``."""
    finalize: Callable[[Any], None] | None = None
    """Conversion run after the program, given a ``FinalizeContext``."""
    note: str = ""
    """What the shim does, for the result's list of rewrites."""


class FinalizeContext:
    """What a shim's ``finalize`` may do; implemented over real nodes by program_api.

    Values are constants (float or list) or opaque socket handles; ``math``/``mix`` fold
    constants and insert nodes only when an operand is linked, as Blender's versioning does.
    """

    def value(self, old_id: str) -> Any:  # pragma: no cover - interface
        """The deferred 3.3 input: its link source if linked, else its value."""
        raise NotImplementedError

    def attr(self, name: str) -> Any:  # pragma: no cover - interface
        """A 3.3 attribute value as the program left it."""
        raise NotImplementedError

    def set(self, new_id: str, value: Any) -> None:  # pragma: no cover - interface
        """Set a current input to a constant or link a socket handle into it."""
        raise NotImplementedError

    def get(self, new_id: str) -> Any:  # pragma: no cover - interface
        """A current input: its link source if linked, else its value."""
        raise NotImplementedError

    def set_attr(self, name: str, value: Any) -> None:  # pragma: no cover - interface
        """Set an attribute on the current node."""
        raise NotImplementedError

    def stored(self, key: str) -> Any:  # pragma: no cover - interface
        """The value an input holds whether or not it is linked: a deferred 3.3 input's
        recorded value, else the current input ``key``'s own value."""
        raise NotImplementedError

    def math(self, op: str, a: Any, b: Any = 0.0,
             clamp: bool = False) -> Any:  # pragma: no cover - interface
        """``op`` of a Math node (MULTIPLY, POWER, ...) applied to a and b; ``clamp`` sets
        the node's clamp flag (result limited to [0, 1])."""
        raise NotImplementedError

    def clamp(self, value: Any, lo: float, hi: float) -> Any:  # pragma: no cover - interface
        """``value`` limited to [lo, hi] (a Clamp node, MINMAX, when linked)."""
        raise NotImplementedError

    def mix(self, fac: Any, a: Any, b: Any) -> Any:  # pragma: no cover - interface
        """Linear RGBA mix of a and b by fac."""
        raise NotImplementedError

    def reroute_output(self, new_id: str, through: Callable[[Any], Any]) -> None:
        """Send every link leaving output ``new_id`` through ``through(socket)`` instead."""
        raise NotImplementedError  # pragma: no cover - interface

    def is_const(self, v: Any) -> bool:  # pragma: no cover - interface
        """Whether a value is a constant (not a socket handle)."""
        raise NotImplementedError


# -- conversions (formulas from Blender's versioning code; see docs/notes) -------------------

def _finalize_musgrave(ctx: FinalizeContext) -> None:
    kind = ctx.attr("musgrave_type")
    # Blender's guard node is Maximum(x, -1e-5); a constant is clamped to at least 1e-5.
    lac, dim = ctx.value("Lacunarity"), ctx.value("Dimension")
    lac = max(lac, 1e-5) if ctx.is_const(lac) else ctx.math("MAXIMUM", lac, -1e-5)
    dim = max(dim, 1e-5) if ctx.is_const(dim) else ctx.math("MAXIMUM", dim, -1e-5)
    ctx.set("Lacunarity", lac)
    ctx.set("Roughness", ctx.math("POWER", lac, ctx.math("MULTIPLY", dim, -1.0)))
    detail = ctx.value("Detail")
    ridged = kind in ("RIDGED_MULTIFRACTAL", "HETERO_TERRAIN")
    if ctx.is_const(detail):
        if detail >= 1.0:
            ctx.set("Detail", min(detail - 1.0, 14.0))
            return
        ctx.set("Detail", detail if ridged else 0.0)
        if ridged:
            return
        scale, rest = detail, 1.0 - detail
    else:
        step = ctx.math("GREATER_THAN", detail, 1.0) if ridged else 1.0
        ctx.set("Detail", ctx.math("MINIMUM", ctx.math("SUBTRACT", detail, step), 14.0))
        if ridged:
            return
        scale = ctx.clamp(detail, 0.0, 1.0)
        rest = ctx.math("SUBTRACT", 1.0, detail, clamp=True) if kind == "MULTIFRACTAL" else 0.0
    if kind == "MULTIFRACTAL":
        ctx.reroute_output("Fac", lambda fac: ctx.math(
            "ADD", ctx.math("MULTIPLY", fac, scale), rest))
    else:
        ctx.reroute_output("Fac", lambda fac: ctx.math("MULTIPLY", fac, scale))


_WHITE = [1.0, 1.0, 1.0, 1.0]


def _finalize_principled(ctx: FinalizeContext) -> None:
    base = ctx.get("Base Color")
    metallic = ctx.get("Metallic")
    # 4.0 sheen model: weight x0.2 and white tint when unlinked, grey tint when linked.
    sheen = ctx.value("Sheen")
    if ctx.is_const(sheen):
        ctx.set("Sheen Weight", sheen * 0.2)
        ctx.set("Sheen Tint", _WHITE)
    else:
        ctx.set("Sheen Weight", sheen)
        ctx.set("Sheen Tint", [0.2, 0.2, 0.2, 1.0])
    coat = ctx.value("Clearcoat")
    ctx.set("Coat Weight", coat * 0.25 if ctx.is_const(coat) else coat)
    ctx.set("Coat IOR", 1.5 if ctx.is_const(coat) else 1.2)
    # Subsurface: the weight becomes the scale, the colour is mixed into the base colour.
    sss, sss_color = ctx.value("Subsurface"), ctx.value("Subsurface Color")
    if ctx.is_const(sss) and sss == 0.0:
        ctx.set("Subsurface Scale", 0.05)
        ctx.set("Subsurface Weight", 0.0)
    else:
        # Blender's specular-tint step that follows sees the Base Color as the subsurface step
        # left its stored value (the mix of the stored values), not the link it inserted.
        stored = ctx.mix(ctx.stored("Subsurface"), ctx.stored("Base Color"),
                         ctx.stored("Subsurface Color"))
        ctx.set("Base Color", ctx.mix(sss, base, sss_color))
        ctx.set("Subsurface Weight", 1.0)
        ctx.set("Subsurface Scale", sss)
        base = stored
    _specular_tint(ctx, base, metallic)


def _specular_tint(ctx: FinalizeContext, base: Any, metallic: Any) -> None:
    """Specular Tint (float) -> colour mix(white, mix(base, white, metallic), tint), with the
    nodes Blender's versioning inserts: no metallic mix when Metallic is a constant <= 0."""
    tint = ctx.value("Specular Tint")
    if ctx.is_const(tint) and tint <= 0.0:
        ctx.set("Specular Tint", _WHITE)
        return
    if ctx.is_const(metallic) and metallic <= 0.0 and not ctx.is_const(base):
        metallic_mix = base
    else:
        metallic_mix = ctx.mix(metallic, base, _WHITE)
    ctx.set("Specular Tint", ctx.mix(tint, _WHITE, metallic_mix))


def _finalize_noise(ctx: FinalizeContext) -> None:
    # 3.x clamped Noise roughness to [0, 1] internally; 4.1 versioning makes that explicit.
    ctx.set("Roughness", ctx.clamp(ctx.value("Roughness"), 0.0, 1.0))


def _finalize_sharp(ctx: FinalizeContext) -> None:
    if ctx.attr("distribution") == "SHARP":
        ctx.set_attr("distribution", "GGX")
        ctx.set("Roughness", 0.0)


_COLOR_RGB = {"R": "Red", "G": "Green", "B": "Blue"}
_COLOR_HSV = {"H": "Red", "S": "Green", "V": "Blue"}
_SSS_ENUM = {"RANDOM_WALK": "RANDOM_WALK_SKIN", "RANDOM_WALK_FIXED_RADIUS": "RANDOM_WALK",
             "BURLEY": "BURLEY"}
_SHARP_ENUM = {"SHARP": "GGX"}  # the 3.3 value stays recorded; _finalize_sharp zeroes roughness

SHIMS: dict[str, NodeShim] = {
    "ShaderNodeTexMusgrave": NodeShim(
        "ShaderNodeTexMusgrave", "ShaderNodeTexNoise",
        inputs={"Dimension": "Roughness"},
        attrs={"musgrave_type": "noise_type", "musgrave_dimensions": "noise_dimensions"},
        init={"normalize": False},
        deferred=("Dimension", "Lacunarity", "Detail"),
        finalize=_finalize_musgrave,
        note="ShaderNodeTexMusgrave -> ShaderNodeTexNoise (noise_type from musgrave_type,"
             " normalize off, roughness = lacunarity^-dimension, detail - 1)"),
    "ShaderNodeBsdfVelvet": NodeShim(
        "ShaderNodeBsdfVelvet", "ShaderNodeBsdfSheen", inputs={"Sigma": "Roughness"},
        init={"distribution": "ASHIKHMIN"},
        note="ShaderNodeBsdfVelvet -> ShaderNodeBsdfSheen (ASHIKHMIN, sigma -> roughness)"),
    "ShaderNodeCombineRGB": NodeShim(
        "ShaderNodeCombineRGB", "ShaderNodeCombineColor", inputs=_COLOR_RGB,
        outputs={"Image": "Color"}, init={"mode": "RGB"},
        note="ShaderNodeCombineRGB -> ShaderNodeCombineColor (RGB)"),
    "ShaderNodeSeparateRGB": NodeShim(
        "ShaderNodeSeparateRGB", "ShaderNodeSeparateColor", inputs={"Image": "Color"},
        outputs=_COLOR_RGB, init={"mode": "RGB"},
        note="ShaderNodeSeparateRGB -> ShaderNodeSeparateColor (RGB)"),
    "ShaderNodeCombineHSV": NodeShim(
        "ShaderNodeCombineHSV", "ShaderNodeCombineColor", inputs=_COLOR_HSV,
        init={"mode": "HSV"}, note="ShaderNodeCombineHSV -> ShaderNodeCombineColor (HSV)"),
    "ShaderNodeSeparateHSV": NodeShim(
        "ShaderNodeSeparateHSV", "ShaderNodeSeparateColor", outputs=_COLOR_HSV,
        init={"mode": "HSV"}, note="ShaderNodeSeparateHSV -> ShaderNodeSeparateColor (HSV)"),
    "ShaderNodeBsdfPrincipled": NodeShim(
        "ShaderNodeBsdfPrincipled", "ShaderNodeBsdfPrincipled",
        inputs={"Subsurface": None, "Subsurface Color": None, "Specular": "Specular IOR Level",
                "Specular Tint": None, "Sheen": None, "Sheen Tint": None,
                "Clearcoat": None, "Clearcoat Roughness": "Coat Roughness",
                "Clearcoat Normal": "Coat Normal", "Transmission": "Transmission Weight",
                "Transmission Roughness": None, "Emission": "Emission Color"},
        enums={"subsurface_method": _SSS_ENUM},
        deferred=("Subsurface", "Subsurface Color", "Specular Tint", "Sheen", "Sheen Tint",
                  "Clearcoat"),
        finalize=_finalize_principled,
        note="Principled BSDF v1 -> v2 (4.0 versioning: sheen x0.2, coat x0.25, subsurface"
             " colour mixed into base colour, specular tint as colour)"),
    "ShaderNodeTexNoise": NodeShim(
        "ShaderNodeTexNoise", "ShaderNodeTexNoise", deferred=("Roughness",),
        finalize=_finalize_noise),
    "ShaderNodeBump": NodeShim(
        "ShaderNodeBump", "ShaderNodeBump", input_init={"Filter Width": 1.0},
        note="ShaderNodeBump: Filter Width 1.0 as 4.4 versioning gives 3.x files"),
    "ShaderNodeTexSky": NodeShim(
        "ShaderNodeTexSky", "ShaderNodeTexSky",
        enums={"sky_type": {"NISHITA": "SINGLE_SCATTERING"}},
        note="ShaderNodeTexSky: NISHITA -> SINGLE_SCATTERING (5.0)"),
    "ShaderNodeOutputAOV": NodeShim(
        "ShaderNodeOutputAOV", "ShaderNodeOutputAOV", attrs={"name": "aov_name"},
        note="ShaderNodeOutputAOV: name (the AOV's name in 3.x) -> aov_name"),
    "ShaderNodeSubsurfaceScattering": NodeShim(
        "ShaderNodeSubsurfaceScattering", "ShaderNodeSubsurfaceScattering",
        enums={"falloff": _SSS_ENUM}),
    **{t: NodeShim(t, "ShaderNodeBsdfAnisotropic" if t == "ShaderNodeBsdfGlossy" else t,
                   enums={"distribution": _SHARP_ENUM}, finalize=_finalize_sharp)
       for t in SHARP_TYPES},
}


def shim_for(type_name: str) -> NodeShim:
    """The shim for a 3.3 node type (an identity shim for types that did not change)."""
    return SHIMS.get(type_name) or NodeShim(type_name, type_name)


def map_enum(shim: NodeShim, attr: str, value: Any) -> Any:
    """A 3.3 enum value in current terms."""
    table = shim.enums.get(attr)
    if table is None or not isinstance(value, str):
        return value
    return table.get(value, value)


def convert_value(value: Any, old_type: str, new_type: str) -> Any:
    """Convert a value of a 3.3 socket type to the current socket's type (float <-> colour).

    Only the socket *types* decide: a value that does not fit its own socket is passed on
    unchanged, so Blender rejects it as 3.3 would have.
    """
    old_arr, new_arr = _is_array_socket(old_type), _is_array_socket(new_type)
    if old_arr == new_arr or isinstance(value, list) != old_arr:
        return value
    if new_arr:
        v = float(value)
        return [v, v, v, 1.0] if new_type.startswith("NodeSocketColor") else [v, v, v]
    return sum(value[:3]) / 3.0


def _is_array_socket(socket_type: str) -> bool:
    return socket_type.startswith(("NodeSocketColor", "NodeSocketVector", "NodeSocketRotation"))

# SPDX-License-Identifier: GPL-3.0-or-later
"""``import bpy`` and ``material`` inside a program.

The program gets a ``material`` proxy and, for ``import bpy``, a module proxy that offers only
``bpy.types`` (for annotations) and ``bpy.data.node_groups`` (loaded from the configured
node-group library).
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from matfarm.materials.program_api.policy import MATERIAL_FIELDS
from matfarm.materials.program_api.tree import TreeProxy
from matfarm.materials.program_api.values import GroupRef, _Opaque, _plain
from matfarm.materials.sandbox import PolicyViolation

if TYPE_CHECKING:
    from matfarm.materials.program_api.context import ProgramContext


_BLEND_TO_RENDER_METHOD = {"BLEND": "BLENDED", "OPAQUE": "DITHERED", "CLIP": "DITHERED",
                           "HASHED": "DITHERED"}


class _Stub:
    __slots__ = ("_name",)

    def __init__(self, name: str) -> None:
        self._name = name

    def __getattr__(self, name: str) -> _Stub:
        if name.startswith("_"):
            raise AttributeError(name)
        return _Stub(f"{self._name}.{name}")

    def __repr__(self) -> str:
        return f"<bpy.types.{self._name}>"


class BpyProxy(_Opaque):
    """``import bpy`` inside a program: ``bpy.types`` for annotations, ``bpy.data.node_groups``."""

    __slots__ = ("_ctx", "types", "data")

    def __init__(self, ctx: ProgramContext) -> None:
        object.__setattr__(self, "_ctx", ctx)
        object.__setattr__(self, "types", _Stub("types"))
        object.__setattr__(self, "data", DataProxy(ctx))

    def __getattr__(self, name: str) -> Any:
        raise PolicyViolation(f"bpy.{name} is not available to material programs")

    def __setattr__(self, name: str, value: Any) -> None:
        raise PolicyViolation("the bpy module is read-only for material programs")


class DataProxy(_Opaque):
    """``bpy.data`` inside a program: only ``node_groups``."""

    __slots__ = ("_ctx", "node_groups")

    def __init__(self, ctx: ProgramContext) -> None:
        object.__setattr__(self, "_ctx", ctx)
        object.__setattr__(self, "node_groups", NodeGroupsProxy(ctx))

    def __getattr__(self, name: str) -> Any:
        raise PolicyViolation(f"bpy.data.{name} is not available to material programs")

    def __setattr__(self, name: str, value: Any) -> None:
        raise PolicyViolation("bpy.data is read-only for material programs")


class NodeGroupsProxy(_Opaque):
    """``bpy.data.node_groups[name]``: groups come from the node-group library, by name."""

    __slots__ = ("_ctx",)

    def __init__(self, ctx: ProgramContext) -> None:
        self._ctx = ctx

    def __getitem__(self, name: str) -> GroupRef:
        group = self.get(name)
        if group is None:
            raise KeyError(f"node group '{name}' is not in the node-group library")
        return group

    def get(self, name: str, default: Any = None) -> GroupRef | None:
        """The group called ``name`` or ``default``."""
        if not isinstance(name, str):
            raise TypeError("node group names are strings")
        if self._ctx.group_loader is None:
            return default
        real = self._ctx.group_loader(name)
        if real is None:
            return default
        if name not in self._ctx.groups_used:
            self._ctx.groups_used.append(name)
        return GroupRef(real)

    def __contains__(self, name: str) -> bool:
        return self.get(name) is not None


class MaterialProxy(_Opaque):
    """The ``material`` a program receives."""

    __slots__ = ("_ctx", "_tree")

    def __init__(self, ctx: ProgramContext) -> None:
        object.__setattr__(self, "_ctx", ctx)
        object.__setattr__(self, "_tree", TreeProxy(ctx))

    @property
    def use_nodes(self) -> bool:
        """Always True: a material program's material always has a node tree."""
        return True

    @property
    def node_tree(self) -> TreeProxy:
        """The material's node tree."""
        return self._tree

    @property
    def name(self) -> str:
        """The material's name."""
        return self._ctx.material.name

    def __getattr__(self, name: str) -> Any:
        if name in MATERIAL_FIELDS and hasattr(self._ctx.material, name):
            return _plain(getattr(self._ctx.material, name))
        raise PolicyViolation(f"material.{name} is not available to material programs")

    def __setattr__(self, name: str, value: Any) -> None:
        mat = self._ctx.material
        if name == "use_nodes":
            return
        if name not in MATERIAL_FIELDS:
            raise PolicyViolation(f"material.{name} cannot be set by material programs")
        if hasattr(mat, name):
            setattr(mat, name, value)
        elif name == "blend_method" and hasattr(mat, "surface_render_method"):
            mat.surface_render_method = _BLEND_TO_RENDER_METHOD.get(value, "DITHERED")
            self._ctx.note("material.blend_method -> surface_render_method (Blender 4.2)")
        else:
            self._ctx.note(f"material.{name} ignored (not in this Blender)")

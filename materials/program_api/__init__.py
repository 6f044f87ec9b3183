# SPDX-License-Identifier: GPL-3.0-or-later
"""What a material program touches: proxies over its own material, never real bpy objects.

The program gets a ``material`` proxy and, for ``import bpy``, a module proxy that offers only
``bpy.types`` (for annotations) and ``bpy.data.node_groups`` (loaded from the configured
node-group library). Every attribute a program reads or writes goes through an allow-list here;
the real datablocks sit in underscore slots that the static policy keeps out of reach.

In the ``3.3`` dialect the proxies also apply :mod:`matfarm.materials.compat`: socket indices
are resolved in 3.3 layouts, removed node types are replaced, 3.3 defaults are materialised and
deferred conversions run in :func:`finalize`. In the ``5.0`` dialect indices and types pass
through to the running Blender unchanged. Either way names and identifiers work.

The parts: :mod:`.context` (one run: :class:`ProgramContext`, :func:`make_environment`),
:mod:`.policy` (the allow-lists), :mod:`.values` (plain values and small shared helpers),
:mod:`.bpy_module` (``bpy``, ``bpy.data.node_groups``, ``material``), :mod:`.tree` (the tree,
its nodes and links), :mod:`.node` (a node and its sockets), :mod:`.curves` (colour ramps and
curve mappings) and :mod:`.finalize` (:func:`program_view` and :func:`finalize`). This package
re-exports their public names.
"""

from __future__ import annotations

from matfarm.materials.program_api.bpy_module import (
    BpyProxy,
    DataProxy,
    MaterialProxy,
    NodeGroupsProxy,
)
from matfarm.materials.program_api.context import DIALECTS, ProgramContext, make_environment
from matfarm.materials.program_api.curves import (
    ColorRampProxy,
    CurveMappingProxy,
    CurvePointProxy,
    CurvePointsProxy,
    CurveProxy,
    RampElementProxy,
    RampElementsProxy,
)
from matfarm.materials.program_api.finalize import ProgramNode, finalize, program_view
from matfarm.materials.program_api.node import (
    DeferredSocket,
    DroppedSocket,
    NodeProxy,
    SocketProxy,
    SocketsProxy,
)
from matfarm.materials.program_api.policy import (
    ALLOWLIST_FILE,
    DENIED_NODE_PROPS,
    DENIED_NODE_TYPES,
    EXTRA_NODE_TYPES,
    MATERIAL_FIELDS,
    NODE_FIELDS,
    PASS_THROUGH,
    allowed_node_types,
)
from matfarm.materials.program_api.tree import LinkProxy, LinksProxy, NodesProxy, TreeProxy
from matfarm.materials.program_api.values import ArrayValue, GroupRef

__all__ = [
    "ALLOWLIST_FILE", "DENIED_NODE_PROPS", "DENIED_NODE_TYPES", "DIALECTS", "EXTRA_NODE_TYPES",
    "MATERIAL_FIELDS", "NODE_FIELDS", "PASS_THROUGH", "ArrayValue", "BpyProxy", "ColorRampProxy",
    "CurveMappingProxy", "CurvePointProxy", "CurvePointsProxy", "CurveProxy", "DataProxy",
    "DeferredSocket", "DroppedSocket", "GroupRef", "LinkProxy", "LinksProxy", "MaterialProxy",
    "NodeGroupsProxy", "NodeProxy", "NodesProxy", "ProgramContext", "ProgramNode",
    "RampElementProxy", "RampElementsProxy", "SocketProxy", "SocketsProxy", "TreeProxy",
    "allowed_node_types", "finalize", "make_environment", "program_view",
]

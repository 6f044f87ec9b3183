# SPDX-License-Identifier: GPL-3.0-or-later
"""One headless Blender: the studio built once, then program after program.

``BlenderWorker`` runs inside the child process that :mod:`matfarm.workers.supervisor` starts;
bpy is imported once per process. Each request gets a fresh material; afterwards every
datablock the request created (material, node groups, images, ...) is removed, so nothing leaks
from one program into the next. The scene is fingerprinted and checked before every render.
"""

from __future__ import annotations

import logging
import os
import time
from pathlib import Path
from typing import Any

from matfarm.materials.cost import Estimate, NodeCost, estimate
from matfarm.materials.program_api import DENIED_NODE_TYPES, allowed_node_types
from matfarm.materials.sandbox import PolicyViolation, ProgramRuntimeError, ProgramSyntaxError
from matfarm.workers import studio
from matfarm.workers.describe import describe_program, describe_tree
from matfarm.workers.execute import detect_dialect, execute_program
from matfarm.workers.export import export_blend
from matfarm.workers.groups import NodeGroupLibrary
from matfarm.workers.protocol import RenderRequest, RenderResult
from matfarm.workers.settings import RenderSettings
from matfarm.workers.validate import judge, strip_jpeg_comments

log = logging.getLogger(__name__)


def rss_mb() -> float:
    """Resident memory of this process in MiB."""
    with open("/proc/self/statm", encoding="ascii") as fh:
        pages = int(fh.read().split()[1])
    return pages * os.sysconf("SC_PAGE_SIZE") / 2**20


def _id_collections(bpy: Any) -> list[str]:
    props = bpy.types.BlendData.bl_rna.properties
    return [p.identifier for p in props
            if p.type == "COLLECTION" and p.fixed_type is not None
            and issubclass(getattr(bpy.types, p.fixed_type.identifier, object), bpy.types.ID)]


class BlenderWorker:
    """The in-process render worker (owns bpy for the life of the process)."""

    def __init__(self, settings: RenderSettings, workdir: Path,
                 group_library: str | None = None, max_nodes: int = 256) -> None:
        import bpy

        self.bpy = bpy
        self.workdir = workdir
        self.max_nodes = max_nodes
        self.groups = NodeGroupLibrary(group_library)
        self.collections = _id_collections(bpy)
        self.served = 0
        self._build(settings)

    def _build(self, settings: RenderSettings) -> None:
        self.settings = settings
        self.scene = studio.build_studio_scene(self.bpy, settings)
        self.plane = self.bpy.data.objects[studio.PLANE_NAME]
        self.fingerprint = studio.scene_fingerprint(self.bpy, self.scene)
        self.baseline = self._snapshot()

    def _snapshot(self) -> set[int]:
        data = self.bpy.data
        return {idb.as_pointer() for c in self.collections for idb in getattr(data, c)}

    def cleanup(self) -> None:
        """Remove every datablock created since the studio was built."""
        data = self.bpy.data
        self.plane.data.materials.clear()
        extra = [idb for c in self.collections for idb in getattr(data, c)
                 if idb.as_pointer() not in self.baseline]
        if extra:
            data.batch_remove(extra)
        data.orphans_purge(do_local_ids=True, do_linked_ids=True, do_recursive=True)

    def leftovers(self) -> int:
        """How many datablocks exist beyond the studio's (0 after a clean request)."""
        return len(self._snapshot() - self.baseline)

    def handle(self, req: RenderRequest) -> RenderResult:
        """Serve one request; never raises for anything the program did."""
        self.served += 1
        try:
            return self._handle(req)
        finally:
            self.cleanup()

    def _new_material(self) -> Any:
        mat = self.bpy.data.materials.new(studio.MATERIAL_NAME)
        if mat.node_tree is None:
            mat.use_nodes = True
        mat.node_tree.nodes.clear()
        self.plane.data.materials.clear()
        self.plane.data.materials.append(mat)
        return mat

    def _handle(self, req: RenderRequest) -> RenderResult:
        if req.settings != self.settings:
            studio.apply_render_settings(self.bpy, self.scene, req.settings)
            self.settings = req.settings
            self.fingerprint = studio.scene_fingerprint(self.bpy, self.scene)
        if req.blend_file:
            return self._from_blend(req)
        dialect = detect_dialect(req.source, req.dialect)
        base = {"request_id": req.request_id, "dialect": dialect, "worker_pid": os.getpid()}
        material = self._new_material()
        start = time.perf_counter()
        try:
            record = (lambda ctx: describe_program(self.bpy, ctx)) \
                if req.describe and dialect == "3.3" else None
            outcome = execute_program(material, req.source, dialect,
                                      group_loader=lambda n: self.groups.load(self.bpy, n),
                                      max_nodes=self.max_nodes, before_finalize=record)
        except (PolicyViolation, ProgramSyntaxError, ProgramRuntimeError) as err:
            kind = {PolicyViolation: "policy", ProgramSyntaxError: "syntax"}.get(
                type(err), "runtime")
            return self._fail(base, kind, str(err), getattr(err, "line", None), start)
        except Exception as err:  # bpy raised outside the program's frames
            log.exception("unexpected error executing %s", req.name)
            return self._fail(base, "runtime", f"{type(err).__name__}: {err}", None, start)
        common = dict(base, compat=outcome.notes, node_count=outcome.node_count,
                      exec_s=outcome.exec_s, stdout=outcome.stdout)
        if req.describe:
            common["graph"] = describe_tree(self.bpy, material.node_tree)
            common["program_graph"] = outcome.record
        if studio.scene_fingerprint(self.bpy, self.scene) != self.fingerprint:
            self._build(self.settings)
            return RenderResult(valid=False, error_kind="policy", rss_mb=rss_mb(),
                                reason="the program changed the studio scene", **common)
        if not req.render:
            return RenderResult(valid=True, rss_mb=rss_mb(), **common)
        cost = render_cost(material)
        if cost.refused:
            return RenderResult(valid=False, error_kind="policy", reason=cost.reason(),
                                rss_mb=rss_mb(), **common)
        jpeg, render_s = self._render()
        blend = self._export(material, req, jpeg) if req.export_blend else b""
        verdict = judge(jpeg, self.settings.min_jpeg_bytes)
        return RenderResult(valid=verdict.valid,
                            error_kind=None if verdict.valid else "degenerate",
                            reason=verdict.reason, jpeg=jpeg, jpeg_bytes=verdict.jpeg_bytes,
                            render_s=render_s,
                            blend=blend, rss_mb=rss_mb(), **common)

    def _from_blend(self, req: RenderRequest) -> RenderResult:
        """Append one material from a .blend file, check its nodes, describe and render it."""
        base = {"request_id": req.request_id, "dialect": "5.0", "worker_pid": os.getpid()}
        start = time.perf_counter()
        path = self.workdir / "input.blend"
        path.write_bytes(req.blend_file)
        try:
            with self.bpy.data.libraries.load(str(path), link=False) as (src, dst):
                names = sorted(src.materials)
                name = req.material or (names[0] if names else None)
                if name not in names:
                    raise LookupError(f"no material {name!r} in the .blend file"
                                      f" (materials: {', '.join(names) or 'none'})")
                dst.materials = [name]
        except (OSError, RuntimeError, LookupError) as err:
            return self._fail(base, "runtime", str(err), None, start)
        finally:
            path.unlink(missing_ok=True)
        material = dst.materials[0]
        if material is None or material.node_tree is None:
            return self._fail(base, "runtime", f"material {name!r} has no node tree", None, start)
        types = _node_types(material.node_tree)
        denied = sorted(t for t in types if t in DENIED_NODE_TYPES)
        if denied:
            return self._fail(base, "policy", "node types not allowed: " + ", ".join(
                f"{t} ({DENIED_NODE_TYPES[t]})" for t in denied), None, start)
        unreviewed = sorted(types - allowed_node_types() - GROUP_IO_TYPES)
        if unreviewed:
            return self._fail(base, "policy", "node types not on the reviewed allow-list: "
                              + ", ".join(unreviewed), None, start)
        common = dict(base, node_count=len(material.node_tree.nodes),
                      exec_s=time.perf_counter() - start,
                      graph=describe_tree(self.bpy, material.node_tree))
        if not req.render:
            return RenderResult(valid=True, rss_mb=rss_mb(), **common)
        cost = render_cost(material)
        if cost.refused:
            return RenderResult(valid=False, error_kind="policy", reason=cost.reason(),
                                rss_mb=rss_mb(), **common)
        self.plane.data.materials.clear()
        self.plane.data.materials.append(material)
        jpeg, render_s = self._render()
        verdict = judge(jpeg, self.settings.min_jpeg_bytes)
        return RenderResult(valid=verdict.valid,
                            error_kind=None if verdict.valid else "degenerate",
                            reason=verdict.reason, jpeg=jpeg, jpeg_bytes=verdict.jpeg_bytes,
                            render_s=render_s, rss_mb=rss_mb(), **common)

    def _fail(self, base: dict, kind: str, reason: str, line: int | None,
              start: float) -> RenderResult:
        return RenderResult(valid=False, error_kind=kind, reason=reason, line=line,
                            exec_s=time.perf_counter() - start, rss_mb=rss_mb(), **base)

    def _render(self) -> tuple[bytes, float]:
        out = self.workdir / "render.jpg"
        self.scene.render.filepath = str(out)
        start = time.perf_counter()
        self.bpy.ops.render.render(write_still=True)
        render_s = time.perf_counter() - start
        data = strip_jpeg_comments(out.read_bytes())
        out.unlink()
        return data, render_s

    def _export(self, material: Any, req: RenderRequest, jpeg: bytes) -> bytes:
        path, preview = self.workdir / "export.blend", self.workdir / "preview.jpg"
        material.name = req.asset.name if req.asset and req.asset.name else req.name
        if req.asset is not None:
            preview.write_bytes(jpeg)
        export_blend(self.bpy, material, path, asset=req.asset,
                     preview_jpeg=preview if req.asset is not None else None)
        data = path.read_bytes()
        for p in (path, preview):
            p.unlink(missing_ok=True)
        return data


GROUP_IO_TYPES = frozenset({"NodeGroupInput", "NodeGroupOutput"})
"""Node types that only exist inside node groups (a group's own sockets)."""


def _node_types(tree: Any, seen: set[str] | None = None) -> set[str]:
    """Every node type in ``tree`` and, through group nodes, in the groups it uses."""
    seen = set() if seen is None else seen
    seen.add(tree.name)
    types = set()
    for node in tree.nodes:
        types.add(node.bl_idname)
        inner = getattr(node, "node_tree", None)
        if inner is not None and inner.name not in seen:
            types |= _node_types(inner, seen)
    return types


def _cost_nodes(tree: Any, depth: int = 0) -> list[NodeCost]:
    """The nodes of ``tree`` for the cost estimate, a group's nodes once per use."""
    out = []
    for node in tree.nodes:
        inner = getattr(node, "node_tree", None)
        if inner is not None and depth < 8:
            out += _cost_nodes(inner, depth + 1)
            continue
        samples = getattr(node, "samples", None)
        out.append(NodeCost(node.bl_idname, samples if isinstance(samples, int) else None))
    return out


def render_cost(material: Any) -> Estimate:
    """The render cost figures of ``material`` (``materials/cost.py``)."""
    return estimate(_cost_nodes(material.node_tree))

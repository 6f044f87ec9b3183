# SPDX-License-Identifier: GPL-3.0-or-later
"""Tree oracle: Blender's own versioning against matfarm's 3.3 conversion, node by node.

1. ``build_blender341.py`` runs each 3.3-style program in Debian's Blender 3.4.1 and saves the
   material as a ``.blend`` (:func:`build_blends`).
2. In one bpy 5.0.1 process (``python -m tests.oracle.tree_oracle collect``, :func:`collect`),
   matfarm runs each program as its worker does (a ``BlenderWorker``'s fresh material,
   ``execute_program``: sandbox, dialect detection, 3.3 conversions), and then each ``.blend``
   is opened with ``bpy.ops.wm.open_mainfile``, so Blender versions it on load. Both trees are
   read with ``workers/describe.py``'s ``describe_tree`` plus what it leaves out (mute, socket
   sets, unavailable inputs, Normal output, material settings). The worker's studio goes with
   the first opened file, so every matfarm tree is built first; the process is a child of the
   test, whose own bpy state is left alone (:func:`collect_in_child`).
3. :func:`compare` matches the nodes of the two graphs (:func:`match_nodes`) and lists every
   difference in node types, links (socket identifiers), unlinked input values, node
   properties, output values, colour ramps, curves, labels, mute, socket sets and material
   settings as one readable line each.

The comparison is plain Python over :class:`MaterialGraph` values and needs no bpy.
"""

from __future__ import annotations

import argparse
import math
import subprocess
import sys
from pathlib import Path
from typing import Any

import msgspec

from matfarm.materials.graph import CurveMap, GraphLink, MaterialGraph, Ramp

BUILD_SCRIPT = Path(__file__).with_name("build_blender341.py")
REPO = Path(__file__).resolve().parents[2]
ABS_TOL = 1e-4
REL_TOL = 1e-4
BLENDER = "Blender"  # the side read from the versioned 3.4.1 file
OURS = "matfarm"
OUTPUT_PARAMETER_TYPES = ("ShaderNodeNormal",)
"""Nodes with a vector output value set by the program, which ``describe_tree`` leaves out."""


class NodeExtra(msgspec.Struct, frozen=True):
    """What ``describe_tree`` leaves out of a node and the oracle compares too."""

    mute: bool = False
    inputs: list[str] = []
    """Every input socket identifier, in order."""
    outputs: list[str] = []
    """Every output socket identifier, in order."""
    unavailable: list[str] = []
    """Inputs the node's mode hides (a value difference there has no effect)."""
    output_values: dict[str, Any] = {}
    """Output values that are parameters and ``describe_tree`` leaves out (Normal node)."""


class TreeSide(msgspec.Struct, frozen=True):
    """One material as read in bpy 5.0.1."""

    graph: MaterialGraph
    nodes: dict[str, NodeExtra] = {}
    """Node name -> what the graph does not hold."""
    material: dict[str, Any] = {}
    """The material settings a program may set (``program_api.MATERIAL_FIELDS``)."""


class TreePair(msgspec.Struct, frozen=True):
    """One program's two trees, as read in bpy 5.0.1."""

    matfarm: TreeSide | None = None
    """The tree matfarm's conversion built (``None`` when the program failed)."""
    blender: TreeSide | None = None
    """The tree Blender 5.0.1 made of the 3.4.1 file."""
    error: str = ""
    """Why a tree is missing."""


# -- step 1: Blender 3.4.1 ------------------------------------------------------------------

def build_blends(binary: str, programs: list[Path], out_dir: Path,
                 timeout: float = 300) -> dict[str, str]:
    """Build every program in one Blender 3.4.1 process; stem -> ``"ok"`` or the error."""
    cmd = [binary, "-b", "--factory-startup", "--python", str(BUILD_SCRIPT), "--",
           "--out-dir", str(out_dir), *map(str, programs)]
    res = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
    status_file = out_dir / "status.json"
    if res.returncode not in (0, 3) or not status_file.is_file():
        tail = "\n".join((res.stdout + res.stderr).splitlines()[-12:])
        raise RuntimeError(f"Blender 3.4.1 build failed ({res.returncode}): {tail}")
    return msgspec.json.decode(status_file.read_bytes(), type=dict[str, str])


# -- step 2: bpy 5.0.1 ----------------------------------------------------------------------

def _read(bpy: Any, material: Any) -> TreeSide:
    from matfarm.materials.program_api import MATERIAL_FIELDS
    from matfarm.workers.describe import describe_tree

    tree = material.node_tree
    nodes = {n.name: NodeExtra(
        mute=bool(n.mute), inputs=[s.identifier for s in n.inputs],
        outputs=[s.identifier for s in n.outputs],
        unavailable=[s.identifier for s in n.inputs if s.is_unavailable],
        output_values={s.identifier: [float(x) for x in s.default_value] for s in n.outputs
                       if n.bl_idname in OUTPUT_PARAMETER_TYPES and s.type == "VECTOR"})
        for n in tree.nodes}
    props = {}
    for name in sorted(MATERIAL_FIELDS):
        if hasattr(material, name):
            v = getattr(material, name)
            props[name] = v if isinstance(v, (bool, int, float, str)) else [float(x) for x in v]
    return TreeSide(graph=describe_tree(bpy, tree), nodes=nodes, material=props)


def _matfarm_sides(bpy: Any, programs: list[Path], workdir: Path) -> dict[str, TreeSide | str]:
    """Each program run as the worker runs it (sandbox, 3.3 dialect, conversions)."""
    from matfarm.materials.sandbox import PolicyViolation, ProgramRuntimeError, ProgramSyntaxError
    from matfarm.workers.execute import detect_dialect, execute_program
    from matfarm.workers.settings import RenderSettings
    from matfarm.workers.worker import BlenderWorker

    worker = BlenderWorker(RenderSettings(samples=1, resolution=64), workdir)
    out: dict[str, TreeSide | str] = {}
    for path in programs:
        source = path.read_text(encoding="utf-8")
        material = worker._new_material()
        try:
            execute_program(material, source, detect_dialect(source),
                            group_loader=lambda n: worker.groups.load(bpy, n),
                            max_nodes=worker.max_nodes)
            out[path.stem] = _read(bpy, material)
        except (PolicyViolation, ProgramSyntaxError, ProgramRuntimeError) as err:
            out[path.stem] = f"matfarm: {type(err).__name__}: {err}"
        finally:
            worker.cleanup()
    return out


def collect(programs: list[Path], blend_dir: Path, workdir: Path) -> dict[str, TreePair]:
    """Both trees of every program; runs in a bpy 5.0.1 process (it replaces the open file)."""
    import bpy

    ours = _matfarm_sides(bpy, programs, workdir)
    pairs = {}
    for path in programs:
        stem, mine = path.stem, ours[path.stem]
        blend = blend_dir / f"{stem}.blend"
        if isinstance(mine, str):
            pairs[stem] = TreePair(error=mine)
        elif not blend.is_file():
            pairs[stem] = TreePair(matfarm=mine, error=f"Blender 3.4.1 wrote no {blend.name}")
        else:
            try:
                bpy.ops.wm.open_mainfile(filepath=str(blend), load_ui=False)
                theirs = _read(bpy, bpy.data.materials["Material"])
            except (RuntimeError, KeyError) as err:  # one unreadable file spoils no other
                pairs[stem] = TreePair(matfarm=mine, error=f"bpy 5.0.1: {blend.name}: {err}")
                continue
            pairs[stem] = TreePair(matfarm=mine, blender=theirs)
    return pairs


def collect_in_child(programs: list[Path], blend_dir: Path, workdir: Path,
                     timeout: float = 300) -> dict[str, TreePair]:
    """:func:`collect` in a fresh bpy process (so this process's bpy state is untouched)."""
    out = workdir / "pairs.json"
    cmd = [sys.executable, "-m", "tests.oracle.tree_oracle", "collect", "--blend-dir",
           str(blend_dir), "--workdir", str(workdir), "--out", str(out), *map(str, programs)]
    res = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout, cwd=REPO)
    if res.returncode != 0 or not out.is_file():
        tail = "\n".join((res.stdout + res.stderr).splitlines()[-12:])
        raise RuntimeError(f"bpy 5.0.1 collection failed ({res.returncode}): {tail}")
    return msgspec.json.decode(out.read_bytes(), type=dict[str, TreePair])


# -- step 3: matching -----------------------------------------------------------------------

def _links_by_target(g: MaterialGraph) -> dict[str, dict[str, list[GraphLink]]]:
    out: dict[str, dict[str, list[GraphLink]]] = {}
    for lk in g.links:
        out.setdefault(lk.to_node, {}).setdefault(lk.to_socket, []).append(lk)
    return out


def _links_by_source(g: MaterialGraph) -> dict[str, dict[str, list[GraphLink]]]:
    out: dict[str, dict[str, list[GraphLink]]] = {}
    for lk in g.links:
        out.setdefault(lk.from_node, {}).setdefault(lk.from_socket, []).append(lk)
    return out


class _Matcher:
    """Pairs nodes of two graphs: outputs first, then along links, then by name, then by type
    and likeness."""

    def __init__(self, a: MaterialGraph, b: MaterialGraph) -> None:
        self.types_a = {n.name: n.type for n in a.nodes}
        self.types_b = {n.name: n.type for n in b.nodes}
        self.into_a, self.into_b = _links_by_target(a), _links_by_target(b)
        self.from_a, self.from_b = _links_by_source(a), _links_by_source(b)
        self.order_a, self.order_b = [n.name for n in a.nodes], [n.name for n in b.nodes]
        self.nodes_a, self.nodes_b = {n.name: n for n in a.nodes}, {n.name: n for n in b.nodes}
        self.pairs: dict[str, str] = {}
        self.taken: set[str] = set()

    def pair(self, x: str, y: str) -> bool:
        if x in self.pairs or y in self.taken or self.types_a[x] != self.types_b[y]:
            return False
        self.pairs[x] = y
        self.taken.add(y)
        return True

    def propagate(self, queue: list[tuple[str, str]]) -> None:
        """Follow links from matched pairs: same socket, same node type, one candidate each."""
        while queue:
            x, y = queue.pop(0)
            for sock, lks in self.into_a.get(x, {}).items():
                other = self.into_b.get(y, {}).get(sock, [])
                if len(lks) == 1 and len(other) == 1 and lks[0].from_socket == \
                        other[0].from_socket and self.pair(lks[0].from_node, other[0].from_node):
                    queue.append((lks[0].from_node, other[0].from_node))
            for sock, lks in self.from_a.get(x, {}).items():
                other = self.from_b.get(y, {}).get(sock, [])
                for lk in lks:
                    cands = [o for o in other if o.to_socket == lk.to_socket
                             and self.types_b[o.to_node] == self.types_a[lk.to_node]
                             and o.to_node not in self.taken]
                    if len(cands) == 1 and self.pair(lk.to_node, cands[0].to_node):
                        queue.append((lk.to_node, cands[0].to_node))

    def run(self) -> dict[str, str]:
        outputs = [n for n in self.order_a if self.types_a[n] == "ShaderNodeOutputMaterial"]
        mine = [n for n in self.order_b if self.types_b[n] == "ShaderNodeOutputMaterial"]
        self.propagate([(x, y) for x, y in zip(outputs, mine, strict=False) if self.pair(x, y)])
        # Whatever links did not reach: the same name and type first; then, of the nodes of
        # the same type, the most alike (equal values), the earlier created on a tie (both
        # trees keep the program's creation order).
        for x in self.order_a:
            if x not in self.pairs and x in self.types_b and self.pair(x, x):
                self.propagate([(x, x)])
        for x in self.order_a:
            cands = [y for y in self.order_b if y not in self.taken
                     and self.types_b[y] == self.types_a[x]]
            if x in self.pairs or not cands:
                continue
            y = max(cands, key=lambda c: (self.alike(x, c), -self.order_b.index(c)))
            self.pair(x, y)
            self.propagate([(x, y)])
        return self.pairs

    def alike(self, x: str, y: str) -> int:
        a, b = self.nodes_a[x], self.nodes_b[y]
        return sum(k in b.attrs and _close(v, b.attrs[k]) for k, v in a.attrs.items()) + \
            sum(k in b.inputs and _close(v, b.inputs[k]) for k, v in a.inputs.items())


def match_nodes(blender: MaterialGraph, ours: MaterialGraph) -> dict[str, str]:
    """Blender node name -> matfarm node name for every node the two graphs share."""
    return _Matcher(blender, ours).run()


# -- step 3: differences --------------------------------------------------------------------

def _close(a: Any, b: Any) -> bool:
    if isinstance(a, bool) or isinstance(b, bool) or isinstance(a, str) or isinstance(b, str):
        return a == b
    if isinstance(a, list) or isinstance(b, list):
        return isinstance(a, list) and isinstance(b, list) and len(a) == len(b) and all(
            _close(x, y) for x, y in zip(a, b, strict=True))
    return math.isclose(float(a), float(b), rel_tol=REL_TOL, abs_tol=ABS_TOL)


def _fmt(v: Any) -> str:
    if isinstance(v, float):
        return f"{v:.4g}"
    if isinstance(v, list):
        return "[" + ", ".join(_fmt(x) for x in v) + "]"
    return repr(v) if isinstance(v, str) else str(v)


def _label(x: str, y: str) -> str:
    return f"'{x}'" if x == y else f"'{x}' (matfarm '{y}')"


def _dict_diffs(what: str, a: dict[str, Any], b: dict[str, Any],
                skip: set[str] = frozenset(), unused: set[str] = frozenset()) -> list[str]:
    out = []
    for key in sorted(set(a) | set(b)):
        if key in skip:
            continue
        note = " (unavailable socket)" if key in unused else ""
        if key not in b:
            out.append(f"{what} {key}{note}: {BLENDER} {_fmt(a[key])}, absent in {OURS}")
        elif key not in a:
            out.append(f"{what} {key}{note}: {OURS} {_fmt(b[key])}, absent in {BLENDER}")
        elif not _close(a[key], b[key]):
            out.append(f"{what} {key}{note}: {BLENDER} {_fmt(a[key])}, {OURS} {_fmt(b[key])}")
    return out


def _ramp_diffs(a: Ramp | None, b: Ramp | None) -> list[str]:
    if a is None or b is None:
        return [] if a is b else [f"colour ramp only in {BLENDER if b is None else OURS}"]
    out = _dict_diffs("ramp", {"color_mode": a.color_mode, "interpolation": a.interpolation,
                               "hue_interpolation": a.hue_interpolation},
                      {"color_mode": b.color_mode, "interpolation": b.interpolation,
                       "hue_interpolation": b.hue_interpolation})
    if len(a.stops) != len(b.stops):
        return [*out, f"ramp stops: {BLENDER} {len(a.stops)}, {OURS} {len(b.stops)}"]
    for i, (sa, sb) in enumerate(zip(a.stops, b.stops, strict=True)):
        out += _dict_diffs(f"ramp stop {i}", {"position": sa.position, "color": sa.color},
                           {"position": sb.position, "color": sb.color})
    return out


def _curve_diffs(a: CurveMap | None, b: CurveMap | None) -> list[str]:
    if a is None or b is None:
        return [] if a is b else [f"curves only in {BLENDER if b is None else OURS}"]
    out = _dict_diffs("curves", {"use_clip": a.use_clip, "curves": len(a.curves)},
                      {"use_clip": b.use_clip, "curves": len(b.curves)})
    for i, (ca, cb) in enumerate(zip(a.curves, b.curves, strict=False)):
        if len(ca) != len(cb):
            out.append(f"curve {i} points: {BLENDER} {len(ca)}, {OURS} {len(cb)}")
            continue
        out += _dict_diffs(f"curve {i} point", {str(j): p for j, p in enumerate(ca)},
                           {str(j): p for j, p in enumerate(cb)})
    return out


def _extra_diffs(a: NodeExtra | None, b: NodeExtra | None) -> list[str]:
    if a is None or b is None:
        return []
    out = _dict_diffs("muted", {"": a.mute}, {"": b.mute})
    out += _dict_diffs("output", a.output_values, b.output_values)
    for what, xs, ys in (("input", a.inputs, b.inputs), ("output", a.outputs, b.outputs)):
        out += [f"{what} socket {s} only in {BLENDER}" for s in xs if s not in ys]
        out += [f"{what} socket {s} only in {OURS}" for s in ys if s not in xs]
    return [d.replace("muted : ", "muted: ") for d in out]


def _node_diffs(pair: TreePair, x: str, y: str) -> list[str]:
    ga, gb = pair.blender.graph, pair.matfarm.graph
    a, b = ga.node(x), gb.node(y)
    ea, eb = pair.blender.nodes.get(x), pair.matfarm.nodes.get(y)
    linked = {lk.to_socket for lk in ga.links_into(x)} | {lk.to_socket for lk in gb.links_into(y)}
    diffs = _dict_diffs("input", a.inputs, b.inputs, skip=linked,
                        unused=set(ea.unavailable if ea is not None else ()))
    diffs += _dict_diffs("output", a.outputs, b.outputs)
    diffs += _dict_diffs("property", a.attrs, b.attrs)
    if a.label != b.label:
        diffs.append(f"label: {BLENDER} {a.label!r}, {OURS} {b.label!r}")
    diffs += _ramp_diffs(a.ramp, b.ramp) + _curve_diffs(a.curves, b.curves)
    diffs += _extra_diffs(ea, eb)
    return [f"node {_label(x, y)}: {d}" for d in diffs]


def _link_diffs(a: MaterialGraph, b: MaterialGraph, back: dict[str, str]) -> list[str]:
    # In Blender names: a matfarm node with a Blender partner takes the partner's name, one
    # without is named "matfarm 'its name'".
    def end(name: str) -> str:
        return f"'{back[name]}'" if name in back else f"{OURS} '{name}'"

    ours = {f"{end(lk.from_node)}.{lk.from_socket} -> {end(lk.to_node)}.{lk.to_socket}"
            for lk in b.links}
    theirs = {f"'{lk.from_node}'.{lk.from_socket} -> '{lk.to_node}'.{lk.to_socket}"
              for lk in a.links}
    return [f"link only in {BLENDER}: {t}" for t in theirs - ours] + \
        [f"link only in {OURS}: {t}" for t in ours - theirs]


def compare(pair: TreePair) -> list[str]:
    """Every difference between the two trees of one program, one line each, sorted.

    Nodes and links are named as in the Blender tree; a matfarm node whose name differs is
    given after it, a node only in one tree by its own name (in links: "matfarm 'name'").
    """
    if pair.blender is None or pair.matfarm is None:
        return [f"no comparison: {pair.error}"]
    a, b = pair.blender.graph, pair.matfarm.graph
    pairs = match_nodes(a, b)
    back = {y: x for x, y in pairs.items()}
    diffs = [f"node '{n.name}' {n.type} only in {BLENDER}" for n in a.nodes
             if n.name not in pairs]
    diffs += [f"node '{n.name}' {n.type} only in {OURS}" for n in b.nodes if n.name not in back]
    for x, y in pairs.items():
        diffs += _node_diffs(pair, x, y)
    diffs += _link_diffs(a, b, back)
    diffs += _dict_diffs("material", pair.blender.material, pair.matfarm.material)
    return sorted(diffs)


def counts(pair: TreePair) -> dict[str, int]:
    """What one comparison covered: nodes matched, links, values compared."""
    if pair.blender is None or pair.matfarm is None:
        return {"nodes": 0, "links": 0, "values": 0}
    ga, gb = pair.blender.graph, pair.matfarm.graph
    pairs = match_nodes(ga, gb)
    values = len(pair.blender.material)
    for x, y in pairs.items():
        a, b = ga.node(x), gb.node(y)
        values += len(set(a.inputs) | set(b.inputs)) + len(set(a.attrs) | set(b.attrs))
        values += len(set(a.outputs) | set(b.outputs)) + 1  # + mute
        extra = pair.blender.nodes.get(x)
        values += len(extra.output_values) if extra is not None else 0
        values += len(a.ramp.stops) * 2 + 3 if a.ramp is not None else 0
        values += sum(len(c) for c in a.curves.curves) + 1 if a.curves is not None else 0
    return {"nodes": len(pairs), "links": len(ga.links), "values": values}


# -- command line ---------------------------------------------------------------------------

def main(argv: list[str] | None = None) -> int:
    """``collect`` (in bpy 5.0.1: both trees to JSON) or ``report`` (build, collect, print)."""
    p = argparse.ArgumentParser(prog="python -m tests.oracle.tree_oracle")
    sub = p.add_subparsers(dest="cmd", required=True)
    c = sub.add_parser("collect", help="read both trees of every program (bpy 5.0.1)")
    c.add_argument("--blend-dir", type=Path, required=True)
    c.add_argument("--workdir", type=Path, required=True)
    c.add_argument("--out", type=Path, required=True)
    c.add_argument("programs", type=Path, nargs="+")
    r = sub.add_parser("report", help="build in Blender 3.4.1, collect, print the differences")
    r.add_argument("--workdir", type=Path, required=True)
    r.add_argument("programs", type=Path, nargs="+")
    opts = p.parse_args(argv)
    if opts.cmd == "collect":
        pairs = collect(opts.programs, opts.blend_dir, opts.workdir)
        opts.out.write_bytes(msgspec.json.encode(pairs))
        return 0
    from tests.oracle.fidelity import oracle_binary

    opts.workdir.mkdir(parents=True, exist_ok=True)
    binary = oracle_binary()
    if binary is None:
        print("Debian's Blender 3.4.1 is not installed", file=sys.stderr)
        return 2
    build_blends(binary, opts.programs, opts.workdir)
    for stem, pair in collect_in_child(opts.programs, opts.workdir, opts.workdir).items():
        diffs = compare(pair)
        print(f"== {stem}: {len(diffs)} differences {counts(pair)}")
        for d in diffs:
            print(f"   {d}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

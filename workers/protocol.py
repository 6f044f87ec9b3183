# SPDX-License-Identifier: GPL-3.0-or-later
"""Typed messages between a supervisor and its Blender child, and the render result contract.

Messages are msgspec structs sent as length-prefixed msgpack frames over a private pipe (the
child's stdout belongs to Blender's own chatter). ``RenderResult`` is also what the CLI prints
as JSON lines and what the farm passes around.
"""

from __future__ import annotations

import struct
from typing import Any, BinaryIO, Literal

import msgspec

from matfarm.materials.graph import MaterialGraph
from matfarm.workers.settings import RenderSettings

SCHEMA_VERSION = 1
ErrorKind = Literal["policy", "syntax", "runtime", "timeout", "crash", "degenerate",
                    "cancelled"]
Dialect = Literal["auto", "3.3", "5.0"]
_FRAME = struct.Struct("!I")
MAX_FRAME_BYTES = 512 * 1024 * 1024


class AssetInfo(msgspec.Struct, frozen=True, kw_only=True):
    """Marks an exported material as a Blender asset."""

    name: str | None = None
    """Asset (material) name; ``None`` keeps the request's name."""
    description: str = ""
    """Asset description (provenance: source image, sampler, loss, seed...)."""
    tags: tuple[str, ...] = ()
    """Asset tags."""
    catalog_id: str | None = None
    """UUID of the asset catalog the asset belongs to."""
    author: str = ""
    """Asset author (empty: not set)."""
    license: str = ""
    """Asset license, e.g. ``CC-BY-4.0`` (empty: not set)."""
    copyright: str = ""
    """Asset copyright notice (empty: not set)."""


class RenderRequest(msgspec.Struct, frozen=True, kw_only=True, tag=True):
    """Render one program: run it in the sandbox, render the studio, validate."""

    schema_version: int = SCHEMA_VERSION
    request_id: str
    """Caller's id, echoed in the result."""
    source: str
    """The program text (untrusted)."""
    name: str = "program"
    """Label for messages and the material name in exports."""
    settings: RenderSettings = msgspec.field(default_factory=RenderSettings)
    """Render settings for this request."""
    dialect: Dialect = "auto"
    """Blender API the program targets; ``auto`` reads a ``# matfarm: blender=X`` header and
    defaults to 3.3, the API the VLMaterial models write."""
    render: bool = True
    """False only executes the program (a dry run that still checks it)."""
    export_blend: bool = False
    """Also return the material (and its node groups) as a ``.blend`` file."""
    asset: AssetInfo | None = None
    """With ``export_blend``: mark the material as an asset with our render as its preview."""
    blend_file: bytes = b""
    """Instead of running ``source``: take a material from this ``.blend`` file (appended,
    never linked; no scripts run) and describe (and, with ``render``, render) it."""
    material: str | None = None
    """With ``blend_file``: the material's name (default: the first by name)."""
    describe: bool = False
    """Also return the material's node graph (for parameter spaces and transpiling)."""


class RenderResult(msgspec.Struct, frozen=True, kw_only=True):
    """The outcome of one request. ``valid`` is the paper's rule: ran, and JPEG >= 12,000 B."""

    schema_version: int = SCHEMA_VERSION
    request_id: str
    valid: bool
    """Executed without error and the JPEG is at least 12,000 bytes."""
    error_kind: ErrorKind | None = None
    """Why it is not valid: policy, syntax, runtime, timeout, crash or degenerate."""
    reason: str = ""
    """A readable explanation (empty when valid)."""
    line: int | None = None
    """The program line of a policy, syntax or runtime error, when known."""
    jpeg: bytes = b""
    """The rendered JPEG (empty when nothing was rendered)."""
    jpeg_bytes: int = 0
    """Size of the JPEG in bytes."""
    exec_s: float = 0.0
    """Seconds spent executing the program."""
    render_s: float = 0.0
    """Seconds spent rendering."""
    compat: tuple[str, ...] = ()
    """Rewrites applied to run the program on this Blender (3.3 compatibility)."""
    dialect: str = ""
    """The dialect the program ran in."""
    node_count: int = 0
    """Nodes in the material after the program ran."""
    blend: bytes = b""
    """The exported ``.blend`` when asked for."""
    worker_pid: int = 0
    """Process id of the Blender child that served the request."""
    rss_mb: float = 0.0
    """Resident memory of that child after the request."""
    isolation: str = ""
    """The OS isolation that child ran with (strict, basic, off; ``workers/isolation.py``)."""
    stdout: str = ""
    """What the program printed (truncated)."""
    graph: MaterialGraph | None = None
    """The node graph the program built, when the request asked for it."""
    program_graph: MaterialGraph | None = None
    """With ``describe`` in the 3.3 dialect: the graph in the program's own (3.3) terms."""

    def summary(self) -> dict[str, Any]:
        """The result without binary payloads, for JSON lines and logs."""
        out = msgspec.structs.asdict(self)
        out.pop("jpeg")
        out.pop("blend")
        out.pop("graph")
        out.pop("program_graph")
        out["compat"] = list(self.compat)
        return out


class Ready(msgspec.Struct, frozen=True, kw_only=True, tag=True):
    """First message of a child: bpy is imported and the studio is built."""

    pid: int
    blender: str
    startup_s: float


class Shutdown(msgspec.Struct, frozen=True, kw_only=True, tag=True):
    """Ask the child to exit cleanly."""


_encoder = msgspec.msgpack.Encoder()


def write_frame(stream: BinaryIO, message: Any) -> None:
    """Write one message as a length-prefixed msgpack frame."""
    data = _encoder.encode(message)
    stream.write(_FRAME.pack(len(data)) + data)
    stream.flush()


def read_frame(stream: BinaryIO) -> bytes | None:
    """Read one frame's payload; ``None`` at end of stream."""
    head = _read_exact(stream, _FRAME.size)
    if head is None:
        return None
    (size,) = _FRAME.unpack(head)
    if size > MAX_FRAME_BYTES:
        raise ValueError(f"frame of {size} bytes is too large")
    return _read_exact(stream, size)


def _read_exact(stream: BinaryIO, size: int) -> bytes | None:
    chunks, left = [], size
    while left:
        chunk = stream.read(left)
        if not chunk:
            return None
        chunks.append(chunk)
        left -= len(chunk)
    return b"".join(chunks)


def encode(message: Any) -> bytes:
    """One message as msgpack bytes (for Ray and other transports)."""
    return _encoder.encode(message)


def decode(payload: bytes, kind: Any) -> Any:
    """Decode a frame payload as ``kind``."""
    return msgspec.msgpack.decode(payload, type=kind)

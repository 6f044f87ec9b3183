# SPDX-License-Identifier: GPL-3.0-or-later
"""A render worker child that really crashes in native code, for the fault tests.

Generated programs cannot crash Blender on purpose: the sandbox gives them proxies, not raw
bpy pointers. To test what happens when Blender itself dies (a driver fault, a bug in a node),
the tests run the ordinary child (``matfarm.workers.child``) through this launcher instead. It
adds one thing: a ``render_pre`` handler that, while a program carrying :data:`MARKER` renders,
dereferences a null pointer from native code (``ctypes.string_at(0)``). The Blender process
then dies of SIGSEGV in the middle of ``bpy.ops.render.render``, exactly as a native crash
would; nothing in matfarm is told about it.

:func:`launcher` writes an executable that the supervisor can use as its interpreter
(``WorkerSettings.python`` or ``MATFARM_WORKER_PYTHON``).
"""

from __future__ import annotations

import ctypes
import runpy
import sys
from pathlib import Path

MARKER = "matfarm-fault: segfault-mid-render"
"""A comment line that makes this launcher's child crash while rendering that program."""


def launcher(folder: Path) -> Path:
    """Write ``folder/crashing-python``: runs this module with the test interpreter."""
    path = folder / "crashing-python"
    path.write_text(f'#!/bin/sh\nexec "{sys.executable}" "{Path(__file__).resolve()}" "$@"\n')
    path.chmod(0o755)
    return path


def _install() -> None:
    import bpy

    from matfarm.workers.worker import BlenderWorker

    armed = {"on": False}
    handle = BlenderWorker.handle

    def marked_handle(self, req):
        armed["on"] = MARKER in req.source
        return handle(self, req)

    @bpy.app.handlers.persistent
    def crash(*_args) -> None:
        if armed["on"]:
            ctypes.string_at(0)  # SIGSEGV inside the render

    BlenderWorker.handle = marked_handle
    bpy.app.handlers.render_pre.append(crash)


def main() -> None:
    """``crashing-python -m matfarm.workers.child ARGS``: the child, with the crash armed."""
    if sys.argv[1:2] != ["-m"]:
        raise SystemExit("usage: crashing-python -m MODULE ARGS...")
    module = sys.argv[2]
    sys.argv = [module, *sys.argv[3:]]
    _install()
    runpy.run_module(module, run_name="__main__", alter_sys=True)


if __name__ == "__main__":
    main()

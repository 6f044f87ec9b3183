# SPDX-License-Identifier: GPL-3.0-or-later
"""Print matfarm's requirements from pyproject.toml, one a line, for a Docker build.

    python requirements.py [--extra NAME]... [--without NAME]... [PYPROJECT]

The images install these, then matfarm itself with ``pip install --no-deps``, so an image
can leave out what its role never loads (the API and sampler images leave out ``bpy``)
while every version pin stays in pyproject.toml.
"""

from __future__ import annotations

import argparse
import re
import sys
import tomllib
from pathlib import Path


def _name(req: str) -> str:
    return re.split(r"[\s\[<>=!~;@]", req, maxsplit=1)[0].lower().replace("_", "-")


def requirements(pyproject: Path, extras: list[str], without: list[str]) -> list[str]:
    """Requirements of the project plus ``extras``, less those named in ``without``."""
    project = tomllib.loads(pyproject.read_text())["project"]
    reqs = list(project["dependencies"])
    optional = project.get("optional-dependencies", {})
    for extra in extras:
        if extra not in optional:
            raise SystemExit(f"requirements.py: pyproject has no extra {extra!r}")
        reqs += optional[extra]
    drop = {w.lower().replace("_", "-") for w in without}
    out: list[str] = []
    for req in reqs:
        if _name(req) not in drop and req not in out:
            out.append(req)
    return out


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("pyproject", nargs="?", default="pyproject.toml")
    p.add_argument("--extra", action="append", default=[])
    p.add_argument("--without", action="append", default=[])
    args = p.parse_args(argv)
    lines = requirements(Path(args.pyproject), args.extra, args.without)
    sys.stdout.write("".join(f"{line}\n" for line in lines))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

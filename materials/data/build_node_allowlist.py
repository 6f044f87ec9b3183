# SPDX-License-Identifier: GPL-3.0-or-later
"""Build the reviewed node-type allow-list from the shipped node-layout dumps.

    python materials/data/build_node_allowlist.py materials/data/nodes-3.4.1.json \
        materials/data/nodes-5.0.1.json > materials/data/node-allowlist.json

Every shader node type of the dumps (``dump_node_layouts.py``: the types a material program of
either dialect may create), plus frames and reroutes, minus the types that read files, run code
or reach outside the material (``DENIED`` below, mirrored in ``program_api.DENIED_NODE_TYPES``).
A type that a future Blender adds is in no dump yet, so ``nodes.new`` refuses it until its dump
is shipped and this list is rebuilt: the diff of ``node-allowlist.json`` is the review.
"""

import json
import sys

EXTRA = ("NodeFrame", "NodeReroute")
DENIED = ("ShaderNodeScript", "ShaderNodeTexImage", "ShaderNodeTexEnvironment",
          "ShaderNodeTexIES", "ShaderNodeTexPointDensity")


def allowlist(dumps: list[dict]) -> dict:
    """The allow-list document for the parsed ``dumps``."""
    types = set(EXTRA)
    for dump in dumps:
        types.update(dump["nodes"])
    return {"from_dumps": sorted(d["blender"] for d in dumps),
            "types": sorted(types - set(DENIED))}


if __name__ == "__main__":
    loaded = []
    for path in sys.argv[1:]:
        with open(path, encoding="utf-8") as fh:
            loaded.append(json.load(fh))
    sys.stdout.write(json.dumps(allowlist(loaded), indent=1) + "\n")

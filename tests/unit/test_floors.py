# SPDX-License-Identifier: GPL-3.0-or-later
"""The floors pyproject.toml sets for the model libraries are the releases the floor check runs,
and the dtype keyword follows the installed transformers."""

from __future__ import annotations

import re
import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def floor_pins() -> dict[str, str]:
    pins = {}
    for line in (ROOT / "scripts" / "floors.txt").read_text().splitlines():
        if line.strip() and not line.startswith("#"):
            name, version = line.split("==")
            pins[name.strip()] = version.strip()
    return pins


def test_pyproject_floors_are_the_checked_releases():
    extras = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"][
        "optional-dependencies"]
    pins = floor_pins()
    for extra in ("test", "hf", "clip", "vllm"):
        for req in extras[extra]:
            found = re.fullmatch(r"([A-Za-z0-9_.-]+)>=([0-9.]+)(,<[0-9.]+)?", req)
            assert found, req
            name, floor = found[1], found[2]
            if name in ("transformers", "peft", "accelerate"):
                assert pins[name] == floor or pins[name] == floor + ".0", (extra, req, pins)
    assert pins["transformers"] == "4.56.0"  # the first release whose from_pretrained has dtype=


def test_the_dtype_keyword_follows_the_transformers_release(monkeypatch):
    import transformers

    from matfarm.samplers.checkpoint import dtype_arg

    for version, key in (("4.45.2", "torch_dtype"), ("4.55.4", "torch_dtype"),
                         ("4.56.0", "dtype"), ("5.27.1", "dtype"), ("4.57.0.dev0", "dtype")):
        monkeypatch.setattr(transformers, "__version__", version)
        assert dtype_arg("bfloat16") == {key: "bfloat16"}

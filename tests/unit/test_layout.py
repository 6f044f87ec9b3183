# SPDX-License-Identifier: GPL-3.0-or-later
"""Architecture rules from DESIGN.md/STYLE.md, checked on the source tree."""

from __future__ import annotations

import ast
import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
PACKAGES = ["matfarm", "materials", "workers", "scoring", "cluster", "actors", "samplers", "jobs",
            "api"]
LAYERS = ["materials", "workers", "actors", "jobs", "api"]  # each may import only leftwards


def _sources():
    for pkg in PACKAGES:
        for path in (ROOT / pkg).rglob("*.py"):
            parts = path.relative_to(ROOT).parts
            if "data" in parts or ("library" in parts and path.name != "__init__.py"):
                continue  # Blender-side generator scripts; library material programs
            yield path, ast.parse(path.read_text(), filename=str(path))


def _imports(tree):
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            yield from (a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module:
            yield node.module


def test_bpy_is_imported_only_by_workers():
    allowed = {"workers"}
    for path, tree in _sources():
        top = path.relative_to(ROOT).parts[0]
        if "bpy" in {m.split(".")[0] for m in _imports(tree)}:
            assert top in allowed, f"{path} imports bpy"


def test_imports_flow_one_way():
    for path, tree in _sources():
        top = path.relative_to(ROOT).parts[0]
        if top not in LAYERS:
            continue
        for mod in _imports(tree):
            parts = mod.split(".")
            if parts[0] == "matfarm" and len(parts) > 1 and parts[1] in LAYERS:
                assert LAYERS.index(parts[1]) <= LAYERS.index(top), f"{path} imports {mod}"


def test_ray_is_initialised_only_in_cluster_connect():
    for path, tree in _sources():
        for node in ast.walk(tree):
            if isinstance(node, ast.Attribute) and node.attr in {"init", "shutdown"} \
                    and isinstance(node.value, ast.Name) and node.value.id == "ray":
                assert path.relative_to(ROOT).as_posix() == "cluster/connect.py", \
                    f"{path}:{node.lineno} calls ray.{node.attr}"


def test_leaves_do_not_import_the_farm():
    for path, tree in _sources():
        top = path.relative_to(ROOT).parts[0]
        if top not in ("scoring", "samplers", "cluster"):
            continue
        for mod in _imports(tree):
            parts = mod.split(".")
            assert not (parts[0] == "matfarm" and len(parts) > 1
                        and parts[1] in ("actors", "jobs", "api")), f"{path} imports {mod}"


def test_settings_are_loaded_only_by_the_entry_points():
    """``load_settings`` is called in ``matfarm/`` only (the commands and the composition
    root); everything below takes the settings as an argument."""
    for path, tree in _sources():
        if path.relative_to(ROOT).parts[0] == "matfarm":
            continue
        for node in ast.walk(tree):
            if isinstance(node, ast.Call):
                name = getattr(node.func, "id", None) or getattr(node.func, "attr", None)
                assert name != "load_settings", f"{path}:{node.lineno} loads the settings"


API_REACHES = ("matfarm.api", "matfarm.jobs", "matfarm.errors")  # errors: the shared base


def test_api_reaches_only_jobs():
    """The service's code reaches the pools, the cluster and the scorers through ``jobs/``
    and the farm ``matfarm.farm`` builds for it, never directly."""
    for path, tree in _sources():
        if path.relative_to(ROOT).parts[0] != "api":
            continue
        for mod in _imports(tree):
            if mod.split(".")[0] == "matfarm":
                assert any(mod == a or mod.startswith(a + ".") for a in API_REACHES), \
                    f"{path} imports {mod}"


def test_farms_are_assembled_only_in_the_composition_root():
    """Package code builds a ``Farm`` only in ``matfarm/farm.py`` (tests and benches may
    build their own around a pool they need)."""
    for path, tree in _sources():
        if path.relative_to(ROOT).as_posix() == "matfarm/farm.py":
            continue
        for node in ast.walk(tree):
            builds = isinstance(node, ast.Call) and getattr(node.func, "id", None) == "Farm"
            assert not builds, f"{path}:{node.lineno} builds a Farm"


def test_one_exec_site():
    for path, tree in _sources():
        for node in ast.walk(tree):
            if isinstance(node, ast.Call) and isinstance(node.func, ast.Name) \
                    and node.func.id in {"exec", "eval", "compile"}:
                assert path.name == "sandbox.py", f"{path}:{node.lineno} calls {node.func.id}"


def test_environment_is_read_only_in_settings():
    for path, tree in _sources():
        for node in ast.walk(tree):
            if isinstance(node, ast.Attribute) and node.attr in {"environ", "getenv"}:
                assert path.name == "settings.py" and path.parent.name == "matfarm", \
                    f"{path}:{node.lineno} reads the environment"


def test_redis_keys_are_built_only_in_jobs_keys():
    for path, tree in _sources():
        if path.name == "keys.py" and path.parent.name == "jobs":
            continue
        for node in ast.walk(tree):
            if isinstance(node, ast.Constant) and isinstance(node.value, str):
                assert not node.value.startswith("mf:"), f"{path}:{node.lineno} builds a key"


def test_no_print_in_package_code():
    for path, tree in _sources():
        for node in ast.walk(tree):
            if isinstance(node, ast.Call) and isinstance(node.func, ast.Name):
                assert node.func.id != "print", f"{path}:{node.lineno} prints"


MAX_MODULE_LINES = 600


def test_modules_stay_narrow():
    """A module past 600 lines holds several concerns (``program_api``, ``api/app.py`` and
    ``jobs/store.py`` were split along their seams when they had); ruff holds each function to
    McCabe complexity 10 (pyproject.toml)."""
    for path, _ in _sources():
        lines = path.read_text().count("\n")
        assert lines <= MAX_MODULE_LINES, f"{path.relative_to(ROOT)}: {lines} lines"


@pytest.mark.skipif(shutil.which("ruff") is None and not (ROOT / ".venv/bin/ruff").exists(),
                    reason="ruff is not installed")
def test_ruff_is_clean():
    ruff = shutil.which("ruff") or str(ROOT / ".venv/bin/ruff")
    out = subprocess.run([ruff, "check", *PACKAGES, "bench", "tests", "blender_extension"],
                         cwd=ROOT, capture_output=True, text=True)
    assert out.returncode == 0, out.stdout + out.stderr


BUILTIN_ERRORS = {"Exception", "BaseException", "RuntimeError", "ValueError", "OSError",
                  "KeyError", "TypeError", "LookupError"}


def test_errors_raised_on_purpose_derive_from_matfarm_error():
    """Only ``MatfarmError`` itself subclasses a built-in exception: every other error class
    of the package derives from it, so one handler (the CLI's, the API's) catches them all."""
    for path, tree in _sources():
        for node in ast.walk(tree):
            if not isinstance(node, ast.ClassDef):
                continue
            bases = {b.id for b in node.bases if isinstance(b, ast.Name)}
            if bases & BUILTIN_ERRORS:
                assert node.name == "MatfarmError", f"{path}:{node.lineno} {node.name}"

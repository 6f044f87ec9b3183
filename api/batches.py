# SPDX-License-Identifier: GPL-3.0-or-later
"""Checks on a batch upload before anything is stored: names, kinds of file, sizes, the
manifest's references; and the listing and archive of a batch's outputs."""

from __future__ import annotations

import re
import zipfile
from dataclasses import dataclass
from pathlib import Path, PurePosixPath

from matfarm.api.uploads import UploadLimits, check_image
from matfarm.errors import InputError
from matfarm.jobs.batch import IMAGE_SUFFIXES, PROGRAM_SUFFIXES
from matfarm.jobs.batches import MANIFEST
from matfarm.jobs.evaluate import manifest_entries, program_is_text

PART = re.compile(r"[A-Za-z0-9][A-Za-z0-9._ -]{0,99}")
ALLOWED = {"eval": ("image", "program", "manifest"), "library": ("image", "program"),
           "augment": ("program",)}


@dataclass(frozen=True)
class BatchLimits:
    """What a batch upload may be."""

    max_files: int = 1000
    max_total_bytes: int = 1024 * 2**20
    max_program_bytes: int = 256 * 2**10
    max_manifest_bytes: int = 4 * 2**20
    max_outputs_listed: int = 5000


def check_name(name: str | None) -> str:
    """A safe relative path from an upload's file name (folders kept, for catalogs).

    Raises:
        InputError: The name is missing, absolute, has ``..`` or unusual characters.
    """
    if not name:
        raise InputError("every file needs a name")
    parts = name.replace("\\", "/").split("/")
    if len(parts) > 8 or not all(PART.fullmatch(p) and not p.endswith((".", " "))
                                 for p in parts):
        raise InputError(f"file name {name!r}: use a relative path of at most 8 parts made of"
                         " letters, digits, '._- ' (no '..', no leading dot or slash)")
    return "/".join(parts)


def _kind_of(rel: str) -> str:
    suffix = PurePosixPath(rel).suffix.lower()
    if rel == MANIFEST:
        return "manifest"
    if suffix in IMAGE_SUFFIXES:
        return "image"
    if suffix in PROGRAM_SUFFIXES:
        return "program"
    return "other"


def check_files(kind: str, files: list[tuple[str | None, bytes]], limits: UploadLimits,
                batch: BatchLimits = BatchLimits()) -> list[tuple[str, bytes]]:
    """The upload's files as (relative path, bytes), every one checked.

    Raises:
        InputError: What is wrong, naming the file.
    """
    if not files:
        raise InputError("a batch needs at least one file")
    if len(files) > batch.max_files:
        raise InputError(f"at most {batch.max_files} files per batch")
    if sum(len(d) for _, d in files) > batch.max_total_bytes:
        raise InputError(f"the files are larger than {batch.max_total_bytes} bytes together")
    out: dict[str, bytes] = {}
    for name, data in files:
        rel = check_name(name)
        if rel.lower() in {k.lower() for k in out}:
            raise InputError(f"{rel}: two files have this name")
        what = _kind_of(rel)
        if what not in ALLOWED[kind]:
            raise InputError(f"{rel}: a {kind} batch takes "
                             f"{' / '.join(ALLOWED[kind])} files only")
        _check_content(rel, what, data, limits, batch)
        out[rel] = data
    if MANIFEST in out:
        _check_manifest(out)
    if not any(_kind_of(r) in ("image", "program") and (kind != "eval" or
                                                          _kind_of(r) == "image")
               for r in out):
        raise InputError(f"a {kind} batch needs at least one "
                         f"{'image' if kind == 'eval' else 'input'}")
    return list(out.items())


def _check_content(rel: str, what: str, data: bytes, limits: UploadLimits,
                   batch: BatchLimits) -> None:
    try:
        if what == "image":
            check_image(data, limits)
        elif what == "program":
            if len(data) > batch.max_program_bytes:
                raise InputError(f"larger than {batch.max_program_bytes} bytes")
            data.decode("utf-8")
        elif len(data) > batch.max_manifest_bytes:
            raise InputError(f"larger than {batch.max_manifest_bytes} bytes")
    except UnicodeDecodeError as err:
        raise InputError(f"{rel}: not UTF-8 text ({err.reason})") from err
    except InputError as err:
        raise InputError(f"{rel}: {err}") from err


def _check_manifest(files: dict[str, bytes]) -> None:
    """Every ``image`` / ``program`` of the manifest names an uploaded file."""
    try:
        text = files[MANIFEST].decode("utf-8")
    except UnicodeDecodeError as err:
        raise InputError(f"{MANIFEST}: not UTF-8 text") from err
    for where, entry in manifest_entries(text, MANIFEST):
        refs = [entry["image"]]
        program = entry.get("program")
        if isinstance(program, str) and not program_is_text(program):
            refs.append(program)
        for ref in refs:
            if ref.replace("\\", "/") not in files:
                raise InputError(f"{where}: {ref!r} is not one of the uploaded files")


def output_names(folder: Path, limit: int) -> list[str]:
    """The downloadable outputs of a batch (relative paths; internal state left out)."""
    if not folder.is_dir():
        return []
    names = []
    for path in sorted(folder.rglob("*")):
        rel = path.relative_to(folder)
        if path.is_file() and not any(p.startswith(".") for p in rel.parts) and \
                not path.name.endswith(".tmp"):
            names.append(rel.as_posix())
            if len(names) >= limit:
                break
    return names


def output_file(folder: Path, name: str) -> Path | None:
    """The output file ``name`` inside ``folder``, or None (also for anything outside it,
    hidden, or not a plain file)."""
    if not name or any(p.startswith(".") or p == "" for p in name.split("/")):
        return None
    root = folder.resolve()
    path = (folder / name).resolve()
    if root not in path.parents or not path.is_file():
        return None
    return path


def write_archive(folder: Path, target: Path) -> None:
    """A zip of every output of ``folder`` (as :func:`output_names` lists them)."""
    with zipfile.ZipFile(target, "w", zipfile.ZIP_DEFLATED) as zf:
        for name in output_names(folder, 10**7):
            zf.write(folder / name, name)

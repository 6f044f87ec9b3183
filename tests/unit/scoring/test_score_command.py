# SPDX-License-Identifier: GPL-3.0-or-later
"""``matfarm score`` end to end on files."""

from __future__ import annotations

import argparse
import json

import pytest
from PIL import Image

from matfarm.commands import score

from .conftest import texture


def _run(argv: list[str]) -> int:
    parser = argparse.ArgumentParser()
    score.add_parser(parser.add_subparsers(dest="command"), "score")
    return score.run(parser.parse_args(["score", *argv]))


def _save(tensor, path):
    Image.fromarray((tensor.permute(1, 2, 0).numpy() * 255).astype("uint8")).save(path)
    return str(path)


@pytest.fixture()
def files(tmp_path, monkeypatch):
    monkeypatch.setenv("TORCH_HOME", str(tmp_path / "torch"))
    monkeypatch.delenv("MATFARM_VGG19_WEIGHTS", raising=False)
    big = texture("stripes", size=400)
    return {"target": _save(big[:, :200, :200], tmp_path / "t.png"),
            "same": _save(big[:, 180:380, 150:350], tmp_path / "same.jpg"),
            "other": _save(texture("blobs", size=200), tmp_path / "other.png")}


def test_json_lines_rank_the_same_texture_first(files, capsys):
    code = _run([files["target"], files["other"], files["same"], "--json"])
    assert code == 0
    lines = [json.loads(line) for line in capsys.readouterr().out.splitlines()]
    assert [line["candidate"] for line in lines] == [files["other"], files["same"]]
    assert {line["metric"] for line in lines} == {"appearance"}
    assert lines[1]["rank"] == 1 and lines[0]["rank"] == 2


def test_style_without_weights_exits_3_and_says_where(files, capsys, tmp_path):
    assert _run([files["target"], files["same"], "--metric", "style"]) == 3
    err = capsys.readouterr().err
    assert "vgg19-dcbb9e9d.pth" in err and str(tmp_path / "torch" / "hub") in err


def test_unreadable_candidate_exits_2(files, tmp_path, capsys):
    assert _run([files["target"], str(tmp_path / "missing.png")]) == 2
    assert "no such file" in capsys.readouterr().err

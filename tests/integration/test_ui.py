# SPDX-License-Identifier: GPL-3.0-or-later
"""The web UI in headless Chromium: a finished job's page and the cluster page."""

from __future__ import annotations

import json
import math
import os
import re
import shutil
import subprocess
import urllib.parse
import urllib.request
from html.parser import HTMLParser
from pathlib import Path

import pytest

from matfarm.workers.isolation import resolve as resolve_isolation

pytestmark = [pytest.mark.blender, pytest.mark.ray]

REPO = Path(__file__).resolve().parents[2]
IMAGE = REPO / "examples" / "images" / "brick_variant.jpg"
DOCS_SCREENSHOT = REPO / "docs" / "ui-job.png"
"""Refreshed by the test only with ``MATFARM_UPDATE_SCREENSHOT=1`` (else a temporary file)."""
UPDATE_SCREENSHOT = os.environ.get("MATFARM_UPDATE_SCREENSHOT") == "1"
CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
# the pages are checked against the job's own records, not for image quality: the test preset
# (128 px), but the draft preset's 512 px renders for the screenshot the docs show
SPEC = {"n": 6, "k": 2, "mcmc_iters": 3, "seed": 1,
        "preset": "draft" if UPDATE_SCREENSHOT else "test"}

needs_chromium = pytest.mark.skipif(CHROMIUM is None, reason="no chromium binary on PATH")


class Node:
    """One element of the dumped DOM."""

    def __init__(self, tag: str, attrs: dict[str, str], parent: Node | None) -> None:
        self.tag, self.attrs, self.parent = tag, attrs, parent
        self.children: list[Node] = []
        self.text_parts: list[str] = []

    @property
    def classes(self) -> set[str]:
        return set(self.attrs.get("class", "").split())

    def text(self) -> str:
        return "".join(self.text_parts + [c.text() for c in self.children])

    def walk(self):
        yield self
        for child in self.children:
            yield from child.walk()

    def find(self, tag: str | None = None, cls: str | None = None,
             id: str | None = None) -> list[Node]:
        return [n for n in self.walk() if (tag is None or n.tag == tag)
                and (cls is None or cls in n.classes)
                and (id is None or n.attrs.get("id") == id)]


VOID = {"area", "base", "br", "col", "embed", "hr", "img", "input", "link", "meta", "source",
        "track", "wbr"}


class Tree(HTMLParser):
    """A small DOM from Chromium's --dump-dom output (well formed: Chromium wrote it)."""

    def __init__(self) -> None:
        super().__init__()
        self.root = self.top = Node("#root", {}, None)

    def handle_starttag(self, tag, attrs):
        node = Node(tag, {k: v or "" for k, v in attrs}, self.top)
        self.top.children.append(node)
        if tag not in VOID:
            self.top = node

    def handle_startendtag(self, tag, attrs):
        self.top.children.append(Node(tag, {k: v or "" for k, v in attrs}, self.top))

    def handle_endtag(self, tag):
        node = self.top
        while node.parent is not None and node.tag != tag:
            node = node.parent
        if node.parent is not None:
            self.top = node.parent

    def handle_data(self, data):
        self.top.text_parts.append(data)


def chromium(url: str, *extra: str) -> subprocess.CompletedProcess:
    """Run headless Chromium on ``url`` (page console messages go to stderr)."""
    cmd = [CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars",
           "--enable-logging=stderr", "--virtual-time-budget=15000", *extra, url]
    out = subprocess.run(cmd, capture_output=True, text=True, timeout=120, check=False)
    assert out.returncode == 0, f"chromium failed ({out.returncode}): {out.stderr[-2000:]}"
    return out


class Page:
    """A dumped page: its DOM and what to show when an assertion fails."""

    def __init__(self, url: str) -> None:
        out = chromium(url, "--dump-dom")
        tree = Tree()
        tree.feed(out.stdout)
        self.root = tree.root
        console = [line for line in out.stderr.splitlines() if "CONSOLE" in line]
        view = self.root.find(id="view")
        self.why = (f"page text: {view[0].text()[:1500] if view else out.stdout[:1500]!r}\n"
                    f"console: {console[-20:]}")


def page_url(service, token: str, route: str) -> str:
    """The fragment format of app.js: ``#/<route>?token=<token>``."""
    return f"{service.url}/#/{route}?token={urllib.parse.quote(token, safe='')}"


def artifact(service, token: str, job_id: str, name: str) -> bytes:
    req = urllib.request.Request(f"{service.url}/v1/jobs/{job_id}/artifacts/{name}",
                                 headers={"Authorization": f"Bearer {token}"})
    with urllib.request.urlopen(req, timeout=30) as res:
        return res.read()


@pytest.fixture(scope="module")
def finished(service):
    """A finished small job: (token, job id, job JSON, result.json)."""
    token = service.token(role="user", name="alice")
    job_id = service.submit(token, IMAGE, SPEC)
    job = service.wait(token, job_id, timeout=900)  # the first job builds the library index
    assert job["state"] == "done", job
    result = json.loads(artifact(service, token, job_id, "result.json"))
    return token, job_id, job, result


@needs_chromium
def test_job_page_renders_a_finished_job(service, finished):
    token, job_id, job, result = finished
    page = Page(page_url(service, token, f"job/{job_id}"))
    root = page.root

    state = root.find(id="job-state")
    assert state and state[0].text().strip() == "done", page.why

    cards = root.find(cls="candidate")
    assert len(cards) == result["n"] == len(result["candidates"]), page.why
    by_index = {int(c.attrs["data-index"]): c for c in cards}
    for rec in result["candidates"]:
        card = by_index[rec["index"]]
        assert ("valid" if rec["valid"] else "invalid") in card.classes, rec
        if rec["valid"]:
            loss = card.find(cls="loss")
            assert loss and math.isclose(float(loss[0].attrs["data-value"]), rec["loss"],
                                         rel_tol=1e-9), rec
        else:
            reason = card.find(cls="reason")
            assert reason and reason[0].text().strip() == rec["reason"].strip(), rec

    plot = root.find(id="mcmc-plot")
    assert plot and plot[0].find("svg"), page.why
    assert plot[0].find("polyline") or plot[0].find("path")

    summary = root.find(id="summary")
    assert summary, page.why
    cell = summary[0].find(id="summary-best-loss")[0]
    best = result["best"]["loss"]
    assert math.isclose(float(cell.attrs["data-value"]), best, rel_tol=1e-9)
    shown = float(re.search(r"[-+0-9.eE]+", cell.text()).group())
    assert math.isclose(shown, best, rel_tol=1e-3), (cell.text(), best)
    assert job["summary"]["best_loss"] == pytest.approx(best)

    links = {a.attrs.get("data-name") for a in root.find(id="downloads")[0].find("a")}
    assert {"best.py", "best_vlmaterial.py", "best.jpg", "result.json"} <= links

    shot = DOCS_SCREENSHOT if UPDATE_SCREENSHOT else \
        service.root / "ui-job.png"
    shot.unlink(missing_ok=True)
    chromium(page_url(service, token, f"job/{job_id}"), f"--screenshot={shot}",
             "--window-size=1280,1600")
    data = shot.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    assert len(data) > 10_000


@needs_chromium
def test_cluster_page_shows_workers(service):
    token = service.token(role="operator", name="ops")
    page = Page(page_url(service, token, "cluster"))
    root = page.root
    workers = root.find(id="cluster-workers")
    assert workers, page.why
    assert re.fullmatch(r"\d+", workers[0].text().strip()), workers[0].text()
    assert root.find(id="cluster-queue") and root.find(id="cluster-jobs")
    isolation = root.find(id="cluster-isolation")
    assert isolation and isolation[0].text().strip() == resolve_isolation("auto"), page.why
    me = root.find(id="me")[0].text()
    assert "ops" in me and "operator" in me


@needs_chromium
def test_cluster_page_refuses_a_user(service):
    token = service.token(role="user", name="bob")
    page = Page(page_url(service, token, "cluster"))
    assert not page.root.find(id="cluster-workers"), page.why
    errors = page.root.find(cls="error")
    assert errors and "forbidden" in errors[0].text(), page.why


@needs_chromium
def test_job_list_shows_a_batch_with_its_outputs(service):
    token = service.token(role="user", name="una")
    program = REPO / "materials" / "library" / "brick" / "red_brick_running_bond.py"
    resp = service.request(
        "POST", "/v1/batches", token,
        data={"kind": "augment",
              "spec": json.dumps({"variants": 1, "max_trials": 2, "preset": SPEC["preset"]})},
        files=[("files", ("bricks/red.py", program.read_bytes(), "text/x-python"))])
    assert resp.status_code == 201, resp.text
    batch = service.wait(token, resp.json()["id"], timeout=600)
    assert batch["state"] == "done", batch
    page = Page(page_url(service, token, "jobs"))
    rows = page.root.find("tr", cls="batch-row")
    assert len(rows) == 1, page.why
    text = rows[0].text()
    assert "augment: 1 / 1 items" in text and "outputs.zip" in text, text

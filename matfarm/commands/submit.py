# SPDX-License-Identifier: GPL-3.0-or-later
"""``matfarm submit IMAGE --server URL --token T [--spec JSON] [--wait]`` and
``matfarm status JOB --server URL --token T``: the job service from the command line.

``submit`` uploads the image with a JSON spec (docs/api.md; e.g. ``'{"n": 8, "k": 4}'``) and
prints the job id; with ``--wait`` it follows the job's events with a progress bar and prints
the summary. ``status`` prints a job as JSON. The token may also come from ``MATFARM_TOKEN``.
"""

from __future__ import annotations

import argparse
import json
import sys
import uuid
from pathlib import Path
from typing import Any

from matfarm.errors import MatfarmError


class ApiClientError(MatfarmError):
    """The server refused a request (the message is its error)."""


def add_parser(sub: Any, name: str) -> None:
    """Register the subcommand."""
    p = sub.add_parser(name, help="submit an image to a matfarm server" if name == "submit"
                       else "show a job on a matfarm server", description=__doc__,
                       formatter_class=argparse.RawDescriptionHelpFormatter)
    if name == "submit":
        p.add_argument("image", type=Path, metavar="IMAGE")
        p.add_argument("--spec", default="{}", help="job spec as JSON")
        p.add_argument("--wait", action="store_true", help="follow the job to its end")
    else:
        p.add_argument("job", metavar="JOB")
    p.add_argument("--server", default="http://127.0.0.1:8000")
    p.add_argument("--token", default=None, help="API token (default: MATFARM_TOKEN)")


def _call(args: argparse.Namespace, method: str, path: str, body: bytes | None = None,
          headers: dict[str, str] | None = None) -> Any:
    import urllib.error
    import urllib.request

    req = urllib.request.Request(args.server.rstrip("/") + path, data=body, method=method,
                                 headers={"Authorization": f"Bearer {args.token}",
                                          **(headers or {})})
    try:
        return urllib.request.urlopen(req, timeout=60)
    except urllib.error.HTTPError as err:
        try:
            message = json.loads(err.read())["error"]["message"]
        except (ValueError, KeyError, TypeError):
            message = err.reason
        raise ApiClientError(f"HTTP {err.code}: {message}") from err
    except urllib.error.URLError as err:
        raise ApiClientError(f"cannot reach {args.server}: {err.reason}") from err


def _multipart(image: Path, spec: str) -> tuple[bytes, str]:
    boundary = uuid.uuid4().hex
    parts = [f'--{boundary}\r\nContent-Disposition: form-data; name="spec"\r\n\r\n{spec}\r\n'
             .encode(),
             f'--{boundary}\r\nContent-Disposition: form-data; name="image"; filename='
             f'"{image.name}"\r\nContent-Type: application/octet-stream\r\n\r\n'.encode(),
             image.read_bytes(), f"\r\n--{boundary}--\r\n".encode()]
    return b"".join(parts), f"multipart/form-data; boundary={boundary}"


def _follow(args: argparse.Namespace, job_id: str) -> dict[str, Any]:
    import msgspec

    from matfarm.commands.progress import Bars
    from matfarm.jobs import events

    bars = Bars()
    with _call(args, "GET", f"/v1/jobs/{job_id}/events") as resp:
        stage = None
        for raw in resp:
            line = raw.decode().rstrip("\n")
            if line.startswith("event: "):
                stage = line[7:]
            elif line.startswith("data: ") and stage is not None:
                try:
                    event = events.decode(stage, json.loads(line[6:]))
                except (ValueError, msgspec.ValidationError):
                    continue  # a stage or field this client does not know: not shown
                bars(event)
    bars.end()
    with _call(args, "GET", f"/v1/jobs/{job_id}") as resp:
        return json.loads(resp.read())


def run(args: argparse.Namespace) -> int:
    """0 on success; 1 when a waited-for job did not finish done; 2 on errors."""
    from matfarm.settings import load_settings

    args.token = args.token or load_settings().api_token
    try:
        if not args.token:
            raise MatfarmError("an API token is needed (--token or MATFARM_TOKEN)")
        if args.command == "status":
            with _call(args, "GET", f"/v1/jobs/{args.job}") as resp:
                sys.stdout.write(json.dumps(json.loads(resp.read()), indent=2) + "\n")
            return 0
        if not args.image.is_file():
            raise MatfarmError(f"{args.image}: no such file")
        body, ctype = _multipart(args.image, args.spec)
        with _call(args, "POST", "/v1/jobs", body, {"Content-Type": ctype,
                                                    "Idempotency-Key": uuid.uuid4().hex}) \
                as resp:
            job = json.loads(resp.read())
        sys.stdout.write(job["id"] + "\n")
        if not args.wait:
            return 0
        job = _follow(args, job["id"])
    except MatfarmError as err:
        sys.stderr.write(f"matfarm {args.command}: {err}\n")
        return 2
    sys.stdout.write(json.dumps({"state": job["state"], "error": job["error"],
                                 "summary": job["summary"]}, indent=2) + "\n")
    return 0 if job["state"] == "done" else 1

# SPDX-License-Identifier: GPL-3.0-or-later
"""``matfarm token create --role user|operator --name NAME``: a new API token (printed once;
only its SHA-256 is stored)."""

from __future__ import annotations

import argparse
import sys
from typing import Any

from matfarm.errors import MatfarmError


def add_parser(sub: Any, name: str) -> None:
    """Register the subcommand."""
    p = sub.add_parser(name, help="API tokens", description=__doc__)
    actions = p.add_subparsers(dest="action", required=True)
    c = actions.add_parser("create", help="create a token")
    c.add_argument("--role", choices=("user", "operator"), default="user")
    c.add_argument("--name", required=True, help="who the token is for (owns its jobs)")


def run(args: argparse.Namespace) -> int:
    """Print the new token."""
    from matfarm.api.service import service_store
    from matfarm.settings import load_settings

    try:
        with service_store(load_settings(), command="matfarm token") as store:
            token = store.create_token(args.name, args.role)
    except MatfarmError as err:
        sys.stderr.write(f"matfarm token: {err}\n")
        return 2
    sys.stdout.write(token + "\n")
    return 0

# SPDX-License-Identifier: GPL-3.0-or-later
"""The render-farm service: HTTP API, runner, web UI."""

# SPDX-License-Identifier: GPL-3.0-or-later
"""Subcommands of the matfarm command line, one module each."""

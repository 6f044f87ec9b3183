# SPDX-License-Identifier: GPL-3.0-or-later
"""Ray, started or connected in one place (``cluster.connect``)."""

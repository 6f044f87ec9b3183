# SPDX-License-Identifier: GPL-3.0-or-later
"""Ray actor shells around render workers and scorers, and the pools that run them."""

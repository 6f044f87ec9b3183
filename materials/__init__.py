# SPDX-License-Identifier: GPL-3.0-or-later
"""The material program language: sandbox policy, Blender 3.3 compatibility, program API."""

# SPDX-License-Identifier: GPL-3.0-or-later
"""Candidate-program samplers behind one interface (``samplers.base.Sampler``)."""

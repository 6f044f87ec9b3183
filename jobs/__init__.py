# SPDX-License-Identifier: GPL-3.0-or-later
"""The pipeline as orchestration: N/K sampling, selection, MCMC; on Ray pools or in-process."""

# SPDX-License-Identifier: GPL-3.0-or-later
"""Errors raised by the scoring package."""

from __future__ import annotations

from matfarm.errors import MatfarmError


class ScoringError(MatfarmError):
    """Base of every scoring error."""


class UnknownMetricError(ScoringError):
    """A metric name that the registry does not know."""


class MetricUnavailableError(ScoringError):
    """A metric cannot run here because files it needs (weights, a model folder) are absent.

    Attributes:
        metric: The metric's registry name.
        reason: What is missing and where it would go.
    """

    def __init__(self, metric: str, reason: str) -> None:
        super().__init__(f"metric {metric!r} is not available: {reason}")
        self.metric = metric
        self.reason = reason


class WeightsNotFoundError(MetricUnavailableError):
    """The VGG19 checkpoint file is not where settings or the torch hub cache say it is."""


class WeightsFormatError(ScoringError):
    """A weights file exists but is not a VGG19 checkpoint in torchvision's format."""

# SPDX-License-Identifier: GPL-3.0-or-later
"""Image metrics in torch: the paper's style loss, SWD, CLIP and a weights-free texture distance.

Use :class:`Scorer` (``Scorer("texture-swd", target).score(candidates)``) or
:func:`get_metric`; names are listed in :data:`METRICS`.
"""

from matfarm.scoring.config import ScoringConfig
from matfarm.scoring.errors import (
    MetricUnavailableError,
    ScoringError,
    UnknownMetricError,
    WeightsFormatError,
    WeightsNotFoundError,
)
from matfarm.scoring.metrics import (
    DEFAULT_METRIC,
    METRICS,
    Availability,
    Metric,
    MetricResult,
    Scorer,
    availability,
    choose_metric,
    get_metric,
    score,
)

__all__ = [
    "DEFAULT_METRIC", "METRICS", "Availability", "Metric", "MetricResult",
    "MetricUnavailableError", "Scorer", "ScoringConfig", "ScoringError", "UnknownMetricError",
    "WeightsFormatError", "WeightsNotFoundError", "availability", "choose_metric", "get_metric",
    "score",
]

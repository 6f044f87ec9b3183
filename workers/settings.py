# SPDX-License-Identifier: GPL-3.0-or-later
"""Render settings and the named presets.

Apart from the studio scene (``workers/studio.py``) on purpose: the shipped library renders and
the library's validity records depend on the scene's code by its SHA-256, and a new preset or
render here must not make them stale (the records also name the default preset's fields, so a
changed default does). Like the studio, this module needs only the standard
library, so Debian's Blender 3.4.1 can load it by path (``tests/oracle``).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import Any

VALID_MIN_JPEG_BYTES = 12_000
"""The paper's validity rule: a valid 512x512 JPEG is at least this many bytes (decimal)."""

TEST_MIN_JPEG_BYTES = 2_048
"""The ``test`` preset's threshold, measured against the default preset's verdicts."""

ENGINES = ("cycles", "eevee")
DEVICES = ("cpu", "cuda", "optix", "hip", "metal", "oneapi")
DENOISERS = ("none", "oidn", "optix")


@dataclass(frozen=True)
class RenderSettings:
    """Every render knob in one frozen object; the defaults are the measured CPU preset.

    See ``docs/render-presets.md`` for the measurement behind the default samples.
    """

    engine: str = "cycles"
    """``cycles`` or ``eevee`` (EEVEE needs a GPU to be practical: ~45 s per frame on a CPU)."""
    device: str = "cpu"
    """Cycles device: ``cpu`` or a GPU backend (``cuda``, ``optix``, ...)."""
    samples: int = 8
    """Cycles samples per pixel (fixed count, adaptive sampling off) or EEVEE TAA samples.

    8 is the fewest at which sampling noise no longer pushes flat materials over the 12 KB
    validity threshold (``docs/render-presets.md``)."""
    resolution: int = 512
    """Square output size in pixels; the paper renders 512x512."""
    threads: int = 0
    """CPU render threads; 0 lets Blender use every core."""
    denoiser: str = "none"
    """``none``, ``oidn`` or ``optix``; ``none`` keeps noise honest for the 12 KB rule."""
    view_transform: str = "Filmic"
    """Colour-management view transform; Filmic matches the Blender 3.x training renders."""
    look: str = "None"
    """Colour-management look."""
    seed: int = 0
    """Cycles sampling seed; fixed so the same program renders to the same pixels."""
    jpeg_quality: int = 90
    """JPEG quality of the output (Blender's default, which the paper inherited)."""
    max_bounces: int = 12
    """Cycles total light-path bounces (Blender's default)."""
    timeout_s: float = 120.0
    """Wall-clock limit for executing and rendering one program (the paper's render timeout)."""
    memory_mb: int = 4096
    """Resident-memory limit of a render worker process; above it the request is a crash."""
    min_jpeg_bytes: int = VALID_MIN_JPEG_BYTES
    """The validity rule at this preset: a render is valid when its JPEG (comments stripped)
    has at least this many bytes. The paper's 12,000 is defined at 512x512; a smaller preset
    carries the threshold measured to give the same verdicts (the ``test`` preset)."""

    def __post_init__(self) -> None:
        """Reject settings Blender would silently misread."""
        if self.engine not in ENGINES:
            raise ValueError(f"engine must be one of {ENGINES}, got {self.engine!r}")
        if self.device not in DEVICES:
            raise ValueError(f"device must be one of {DEVICES}, got {self.device!r}")
        if self.denoiser not in DENOISERS:
            raise ValueError(f"denoiser must be one of {DENOISERS}, got {self.denoiser!r}")
        if not 1 <= self.samples <= 4096:
            raise ValueError(f"samples must be in 1..4096, got {self.samples}")
        if not 16 <= self.resolution <= 4096:
            raise ValueError(f"resolution must be in 16..4096, got {self.resolution}")
        if not 1 <= self.jpeg_quality <= 100:
            raise ValueError(f"jpeg_quality must be in 1..100, got {self.jpeg_quality}")
        if self.min_jpeg_bytes < 0:
            raise ValueError(f"min_jpeg_bytes must be >= 0, got {self.min_jpeg_bytes}")
        if self.threads < 0 or self.timeout_s <= 0 or self.memory_mb < 256:
            raise ValueError("threads >= 0, timeout_s > 0 and memory_mb >= 256 are required")

    def replace(self, **changes: Any) -> RenderSettings:
        """A copy with some fields changed (validated again)."""
        return dataclasses.replace(self, **changes)

    def to_dict(self) -> dict[str, Any]:
        """Plain-JSON form, as written into results."""
        return dataclasses.asdict(self)


PRESETS: dict[str, RenderSettings] = {
    "draft": RenderSettings(samples=4),  # noise can make flat colours count as valid
    "default": RenderSettings(),
    "quality": RenderSettings(samples=64),
    "gpu": RenderSettings(device="optix", samples=64),
    "eevee": RenderSettings(engine="eevee", samples=64),
    # For tests that do not judge image quality: 128x128 at 2 samples, about a tenth of the
    # default's render time, with the validity threshold that agrees best with the default's
    # verdicts (BENCHMARKS.md, "Test suite").
    "test": RenderSettings(samples=2, resolution=128, min_jpeg_bytes=TEST_MIN_JPEG_BYTES),
}

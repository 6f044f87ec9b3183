# SPDX-License-Identifier: GPL-3.0-or-later
"""Colour ramps and curve mappings of a program's nodes: named fields, nothing else."""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

from matfarm.materials.program_api.values import _Opaque, _plain
from matfarm.materials.sandbox import ProgramLimitError


class _Fields(_Opaque):
    """Base for small proxies: named fields read/written on a real object, nothing else."""

    __slots__ = ("_real",)
    _get: frozenset[str] = frozenset()
    _set: frozenset[str] = frozenset()

    def __init__(self, real: Any) -> None:
        object.__setattr__(self, "_real", real)

    def __getattr__(self, name: str) -> Any:
        if name in self._get or name in self._set:
            return _plain(getattr(self._real, name))
        raise AttributeError(f"'{type(self).__name__}' has no attribute '{name}'")

    def __setattr__(self, name: str, value: Any) -> None:
        if name not in self._set:
            raise AttributeError(f"'{name}' cannot be set here")
        setattr(self._real, name, value)


class ColorRampProxy(_Fields):
    """``node.color_ramp``."""

    __slots__ = ()
    _set = frozenset({"color_mode", "interpolation", "hue_interpolation"})

    @property
    def elements(self) -> RampElementsProxy:
        """The ramp's stops."""
        return RampElementsProxy(self._real.elements)

    def evaluate(self, position: float) -> list[float]:
        """The ramp's colour at ``position``."""
        return _plain(self._real.evaluate(float(position)))


class RampElementsProxy(_Fields):
    """``color_ramp.elements``."""

    __slots__ = ()

    def new(self, position: float) -> RampElementProxy:
        """Add a stop at ``position``."""
        return RampElementProxy(self._real.new(float(position)))

    def remove(self, element: RampElementProxy) -> None:
        """Remove a stop."""
        if not isinstance(element, RampElementProxy):
            raise TypeError("elements.remove() takes a ramp element")
        self._real.remove(element._real)

    def __getitem__(self, i: int) -> RampElementProxy:
        return RampElementProxy(self._real[i])

    def __len__(self) -> int:
        return len(self._real)

    def __iter__(self) -> Iterator[RampElementProxy]:
        return iter([RampElementProxy(e) for e in self._real])


class RampElementProxy(_Fields):
    """One colour-ramp stop."""

    __slots__ = ()
    _set = frozenset({"position", "color", "alpha"})


class CurveMappingProxy(_Fields):
    """``node.mapping`` of a curve node."""

    __slots__ = ()
    _set = frozenset({"use_clip", "clip_min_x", "clip_min_y", "clip_max_x", "clip_max_y",
                      "extend", "tone", "black_level", "white_level"})

    @property
    def curves(self) -> list[CurveProxy]:
        """The mapping's curves."""
        return [CurveProxy(c) for c in self._real.curves]

    def update(self) -> None:
        """Recompute the curve tables after edits."""
        self._real.update()

    def initialize(self) -> None:
        """Initialise the mapping (a no-op kept for 3.x programs)."""
        self._real.initialize()

    def evaluate(self, curve: CurveProxy, position: float) -> float:
        """Evaluate ``curve`` at ``position``."""
        return float(self._real.evaluate(curve._real, float(position)))


class CurveProxy(_Fields):
    """One curve of a mapping."""

    __slots__ = ()

    @property
    def points(self) -> CurvePointsProxy:
        """The curve's control points."""
        return CurvePointsProxy(self._real.points)


class CurvePointsProxy(_Fields):
    """``curve.points``."""

    __slots__ = ()

    def new(self, x: float, y: float) -> CurvePointProxy:
        """Add a point at (x, y)."""
        if len(self._real) >= 256:
            raise ProgramLimitError("curve point limit of 256 reached")
        return CurvePointProxy(self._real.new(float(x), float(y)))

    def remove(self, point: CurvePointProxy) -> None:
        """Remove a point."""
        if not isinstance(point, CurvePointProxy):
            raise TypeError("points.remove() takes a curve point")
        self._real.remove(point._real)

    def __getitem__(self, i: int) -> CurvePointProxy:
        return CurvePointProxy(self._real[i])

    def __len__(self) -> int:
        return len(self._real)

    def __iter__(self) -> Iterator[CurvePointProxy]:
        return iter([CurvePointProxy(p) for p in self._real])


class CurvePointProxy(_Fields):
    """One curve control point."""

    __slots__ = ()
    _set = frozenset({"location", "handle_type", "select"})

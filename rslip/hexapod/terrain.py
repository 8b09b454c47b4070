r"""The rough floor of the hexapod: a height field of seeded random node heights (numpy only).

:class:`HeightField` holds node heights on a square grid; :func:`rough_floor` draws them
uniform in ±h; :func:`floor_height` is the floor's surface at a point exactly as MuJoCo builds
it from the field (:func:`rslip.hexapod.build.build_spec` adds it in place of the plane).
There is no floor beyond the field: :meth:`HeightField.contains` tells whether a point lies on
it (the simulator stops a run whose robot reaches the edge, ``left_floor``). Units: m.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from rslip.params import positive


@dataclass(frozen=True)
class HeightField:
    """A rough floor (MuJoCo height field) replacing the flat plane.

    Attributes:
        heights: floor heights at the grid nodes, m, shape (ny, nx); row j at
            y = −half_width + j·spacing, column i at x = x0 + i·spacing.
        spacing: node spacing, m.
        x0: x of the first column, m.
    """

    heights: np.ndarray
    spacing: float
    x0: float = -1.0

    @property
    def half_length(self) -> float:
        return 0.5 * (self.heights.shape[1] - 1) * self.spacing

    @property
    def half_width(self) -> float:
        return 0.5 * (self.heights.shape[0] - 1) * self.spacing

    @property
    def bounds(self) -> tuple[float, float, float, float]:
        """The field's extent (x_min, x_max, y_min, y_max), m."""
        return self.x0, self.x0 + 2 * self.half_length, -self.half_width, self.half_width

    def contains(self, x, y) -> np.ndarray:
        """Whether the points (x, y) [m, arrays of one shape] lie on the field (edges included)."""
        x0, x1, y0, y1 = self.bounds
        x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
        return (x >= x0) & (x <= x1) & (y >= y0) & (y <= y1)

    @property
    def relief(self) -> tuple[float, float]:
        """Lowest and highest node, m (the field's range; at least 1 mm so MuJoCo has a size)."""
        lo, hi = float(self.heights.min()), float(self.heights.max())
        return lo, max(hi, lo + 1e-3)


#: default width of the rough floor, m (y in ±3 m): the hexapod's hips are ±0.14 m from its body's
#: centre and it drifts sideways by tens of centimetres in 20 s; the 1 m floor it had before
#: (y in ±0.5 m) was left by the outer legs near 14 s, which counted as falls
FLOOR_WIDTH = 6.0


def rough_floor(h: float, *, seed: int = 0, length: float = 40.0, width: float = FLOOR_WIDTH, spacing: float = 0.1,
                flat_until: float = 0.3, x0: float = -1.0) -> HeightField:
    """Node heights independent uniform in [−h, h] m (a seeded numpy Generator), flat (0) for
    x < ``flat_until`` m so the robot starts on level ground; ``length`` × ``width`` m from x = x0,
    centred on y = 0 (there is no floor beyond it)."""
    h = float(h)
    if not (math.isfinite(h) and h >= 0):
        raise ValueError(f"terrain height h must be non-negative, got {h!r}")
    spacing = positive("spacing", spacing)
    nx = int(math.ceil(positive("length", length) / spacing)) + 1
    ny = int(math.ceil(positive("width", width) / spacing)) + 1
    H = np.random.default_rng(seed).uniform(-h, h, size=(ny, nx))
    H[:, x0 + np.arange(nx) * spacing < flat_until] = 0.0
    return HeightField(H, spacing, x0)


def floor_height(floor: HeightField, x: float, y: float) -> float:
    """The height field's floor height at (x, y), m (0 outside): MuJoCo's surface, two triangles
    per cell split along the (i, j)–(i + 1, j + 1) diagonal (checked against mj_ray)."""
    H = floor.heights
    fx, fy = (x - floor.x0) / floor.spacing, (y + floor.half_width) / floor.spacing
    i, j = int(math.floor(fx)), int(math.floor(fy))
    if not (0 <= i < H.shape[1] - 1 and 0 <= j < H.shape[0] - 1):
        return 0.0
    u, v = fx - i, fy - j
    a, b, c, e = H[j, i], H[j, i + 1], H[j + 1, i], H[j + 1, i + 1]
    return float(a + u * (b - a) + v * (e - b) if u >= v else a + v * (c - a) + u * (e - c))

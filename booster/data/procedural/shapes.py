"""Analytic 2-D shapes and disparity planes in continuous left-view pixel coordinates.

Every shape answers ``inside(x, y)`` for float arrays of any (broadcastable) shape, so the same
shape can be evaluated at integer left pixels and at the non-integer positions the right view's
inverse mapping asks for. Pixel centres are at integer coordinates.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Plane:
    """Disparity field d(x, y) = a + b*x + c*y of a plane in 3-D (affine in image coordinates)."""

    a: float
    b: float
    c: float

    def __call__(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        return self.a + self.b * x + self.c * y

    def left_x(self, xr: np.ndarray, y: np.ndarray) -> np.ndarray:
        """Left x of the plane point seen at right x ``xr`` on row ``y``: solves xl - d(xl, y) = xr."""
        return (xr + self.a + self.c * y) / (1.0 - self.b)


class Shape:
    """Base: a region of the left image plane with a bounding box (x0, y0, x1, y1), inclusive."""

    bbox: tuple[float, float, float, float]

    def inside(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:  # pragma: no cover - interface
        raise NotImplementedError


@dataclass(frozen=True)
class Everywhere(Shape):
    """The whole plane (the background)."""

    bbox: tuple[float, float, float, float] = (-np.inf, -np.inf, np.inf, np.inf)

    def inside(self, x, y):
        return np.ones(np.broadcast(x, y).shape, dtype=bool)


@dataclass(frozen=True)
class Ellipse(Shape):
    cx: float
    cy: float
    rx: float
    ry: float
    theta: float

    @property
    def bbox(self):
        c, s = np.cos(self.theta), np.sin(self.theta)
        hx = np.sqrt((self.rx * c) ** 2 + (self.ry * s) ** 2)
        hy = np.sqrt((self.rx * s) ** 2 + (self.ry * c) ** 2)
        return (self.cx - hx, self.cy - hy, self.cx + hx, self.cy + hy)

    def inside(self, x, y):
        c, s = np.cos(self.theta), np.sin(self.theta)
        dx, dy = x - self.cx, y - self.cy
        u = (dx * c + dy * s) / self.rx
        v = (-dx * s + dy * c) / self.ry
        return u * u + v * v <= 1.0


@dataclass(frozen=True)
class ConvexPolygon(Shape):
    """Convex polygon; ``vertices`` (N, 2) as (x, y) in counter-clockwise order (y down = image order)."""

    vertices: tuple[tuple[float, float], ...]

    @property
    def bbox(self):
        v = np.asarray(self.vertices)
        return (v[:, 0].min(), v[:, 1].min(), v[:, 0].max(), v[:, 1].max())

    def inside(self, x, y):
        v = np.asarray(self.vertices, dtype=np.float64)
        out = np.ones(np.broadcast(x, y).shape, dtype=bool)
        for (x0, y0), (x1, y1) in zip(v, np.roll(v, -1, axis=0)):
            # one half-plane per edge: cross((p1 - p0), (p - p0)) >= 0
            out &= (x1 - x0) * (y - y0) - (y1 - y0) * (x - x0) >= 0.0
        return out

    @staticmethod
    def from_points(points: np.ndarray) -> "ConvexPolygon":
        """Convex hull of (N, 2) points (monotone chain), oriented for :meth:`inside`."""
        pts = sorted(map(tuple, np.asarray(points, dtype=np.float64)))

        def cross(o, a, b):
            return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

        lower: list = []
        for p in pts:
            while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0:
                lower.pop()
            lower.append(p)
        upper: list = []
        for p in reversed(pts):
            while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0:
                upper.pop()
            upper.append(p)
        hull = lower[:-1] + upper[:-1]
        return ConvexPolygon(tuple((float(a), float(b)) for a, b in hull))


@dataclass(frozen=True)
class Segment(Shape):
    """A thick line segment (pole, wire): points within ``half_width`` of the segment p0-p1."""

    x0: float
    y0: float
    x1: float
    y1: float
    half_width: float

    @property
    def bbox(self):
        hw = self.half_width
        return (min(self.x0, self.x1) - hw, min(self.y0, self.y1) - hw,
                max(self.x0, self.x1) + hw, max(self.y0, self.y1) + hw)

    def inside(self, x, y):
        dx, dy = self.x1 - self.x0, self.y1 - self.y0
        ll = dx * dx + dy * dy
        t = np.clip(((x - self.x0) * dx + (y - self.y0) * dy) / max(ll, 1e-12), 0.0, 1.0)
        ex = x - (self.x0 + t * dx)
        ey = y - (self.y0 + t * dy)
        return ex * ex + ey * ey <= self.half_width * self.half_width

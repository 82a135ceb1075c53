"""Random scene layouts: a far slanted background plane plus objects at random depths."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from booster.data.procedural.config import ProceduralConfig
from booster.data.procedural.shapes import ConvexPolygon, Ellipse, Everywhere, Plane, Segment, Shape
from booster.data.procedural.textures import layer_texture


@dataclass
class Layer:
    """One opaque layer: a shape in left-view coordinates, its disparity plane and its texture.

    ``texture`` (th, tw, 3) float32 covers left-view pixels x in [tx0, tx0 + tw), y in [ty0, ty0 + th).
    """

    kind: str
    shape: Shape
    plane: Plane
    texture: np.ndarray
    tx0: int
    ty0: int


def _texture_box(bbox, cfg: ProceduralConfig) -> tuple[int, int, int, int]:
    """Integer texture domain (x0, y0, x1, y1), exclusive ends: the shape's box clipped to what either
    view can see (left-view x in [0, W + max_disp + 2), y in [0, H))."""
    x_hi = cfg.width + int(np.ceil(cfg.max_disp)) + 2
    x0 = int(np.clip(np.floor(bbox[0]) - 1, 0, x_hi - 2))
    x1 = int(np.clip(np.ceil(bbox[2]) + 2, x0 + 2, x_hi))
    y0 = int(np.clip(np.floor(bbox[1]) - 1, 0, cfg.height - 1))
    y1 = int(np.clip(np.ceil(bbox[3]) + 2, y0 + 1, cfg.height))
    return x0, y0, x1, y1


def _plane_around(rng, cx, cy, d0, slant, lo, hi, half_w, half_h) -> Plane:
    """Plane with disparity d0 at (cx, cy), random slopes |b|,|c| <= slant, kept inside [lo, hi] over
    the box of half sizes (half_w, half_h) by shrinking the slopes if needed."""
    b, c = rng.uniform(-slant, slant, size=2)
    reach = abs(b) * half_w + abs(c) * half_h
    room = min(d0 - lo, hi - d0)
    if reach > room > 0:
        b, c = b * room / reach, c * room / reach
    elif room <= 0:
        b = c = 0.0
    return Plane(float(d0 - b * cx - c * cy), float(b), float(c))


def _object(rng, kind: str, cfg: ProceduralConfig, d_lo: float, d_hi: float) -> tuple[Shape, Plane]:
    h, w = cfg.height, cfg.width
    size = min(h, w)
    # inverse depth uniform in [d_lo, d_hi]: many mid-range objects, a few near ones
    d0 = float(rng.uniform(d_lo, d_hi))
    cx = float(rng.uniform(-0.05 * w, 1.05 * w + 0.5 * cfg.max_disp))
    cy = float(rng.uniform(-0.05 * h, 1.05 * h))
    if kind == "ellipse":
        rx, ry = rng.uniform(0.05, 0.3, size=2) * size
        shape: Shape = Ellipse(cx, cy, float(rx), float(ry), float(rng.uniform(0, np.pi)))
        slant = cfg.object_slant
    elif kind == "polygon":
        n = int(rng.integers(3, 9))
        r = rng.uniform(0.06, 0.3) * size
        ang = np.sort(rng.uniform(0, 2 * np.pi, size=n))
        rad = r * rng.uniform(0.5, 1.0, size=n)
        pts = np.stack([cx + rad * np.cos(ang), cy + rad * np.sin(ang)], axis=1)
        if n < 3 or np.ptp(pts[:, 0]) < 2 or np.ptp(pts[:, 1]) < 2:
            pts = np.array([[cx - r, cy - r], [cx + r, cy - r], [cx, cy + r]])
        shape = ConvexPolygon.from_points(pts)
        slant = cfg.object_slant
    elif kind == "plane":  # a big strongly slanted quadrilateral (wall, board, ramp)
        hw_, hh_ = rng.uniform(0.15, 0.45) * w, rng.uniform(0.15, 0.45) * h
        rot = rng.uniform(-0.4, 0.4)
        corners = np.array([[-hw_, -hh_], [hw_, -hh_], [hw_, hh_], [-hw_, hh_]]) * rng.uniform(0.8, 1.2, size=(4, 2))
        rmat = np.array([[np.cos(rot), -np.sin(rot)], [np.sin(rot), np.cos(rot)]])
        shape = ConvexPolygon.from_points(corners @ rmat.T + [cx, cy])
        slant = cfg.max_slant
    elif kind == "pole":
        length = rng.uniform(0.3, 1.2) * h
        lean = rng.uniform(-0.15, 0.15) * length
        shape = Segment(cx, cy - length / 2, cx + lean, cy + length / 2, float(rng.uniform(0.8, 4.0)))
        slant = cfg.object_slant
    elif kind == "wire":
        ang = rng.uniform(-0.5, 0.5)
        length = rng.uniform(0.4, 1.5) * w
        dx, dy = np.cos(ang) * length / 2, np.sin(ang) * length / 2
        shape = Segment(cx - dx, cy - dy, cx + dx, cy + dy, float(rng.uniform(0.5, 1.5)))
        slant = cfg.object_slant
    else:  # pragma: no cover
        raise ValueError(f"unknown object kind {kind!r}")
    x0, y0, x1, y1 = shape.bbox
    plane = _plane_around(rng, cx, cy, d0, slant, cfg.min_disp, cfg.max_disp,
                          max(abs(x1 - cx), abs(cx - x0)), max(abs(y1 - cy), abs(cy - y0)))
    return shape, plane


def sample_layers(rng: np.random.Generator, cfg: ProceduralConfig) -> list[Layer]:
    """Background first, then objects sorted far to near (by disparity at their centre)."""
    h, w = cfg.height, cfg.width
    span = cfg.max_disp - cfg.min_disp
    bg_hi = cfg.min_disp + cfg.background_range * span
    # background: a far slanted plane whose disparity stays in [min_disp, bg_hi] over the visible domain
    xs, ys = w + cfg.max_disp + 2, h
    b = rng.uniform(-1, 1) * (bg_hi - cfg.min_disp) / (2 * xs)
    c = rng.uniform(0, 1) * (bg_hi - cfg.min_disp) / (2 * ys)  # bottom nearer, like a scene receding upward
    corners = [b * x + c * y for x in (0, xs) for y in (0, ys)]
    a = cfg.min_disp - min(corners) + rng.uniform(0, 1) * max(0.0, (bg_hi - cfg.min_disp)
                                                             - (max(corners) - min(corners)))
    layers_spec: list[tuple[str, Shape, Plane]] = [("background", Everywhere(), Plane(float(a), float(b), float(c)))]

    n = int(rng.integers(cfg.min_objects, cfg.max_objects + 1))
    d_lo = min(bg_hi + 0.5, cfg.max_disp)
    for _ in range(n):
        u = rng.random()
        if u < cfg.thin_fraction:
            kind = "pole" if rng.random() < 0.6 else "wire"
        elif u < cfg.thin_fraction + cfg.plane_fraction:
            kind = "plane"
        else:
            kind = "ellipse" if rng.random() < 0.45 else "polygon"
        shape, plane = _object(rng, kind, cfg, d_lo, cfg.max_disp)
        layers_spec.append((kind, shape, plane))

    def centre_disp(spec):
        kind, shape, plane = spec
        if kind == "background":
            return -np.inf
        x0, y0, x1, y1 = shape.bbox
        return plane((x0 + x1) / 2, (y0 + y1) / 2)

    layers_spec.sort(key=centre_disp)
    layers = []
    for kind, shape, plane in layers_spec:
        bbox = (0.0, 0.0, float(w + cfg.max_disp + 2), float(h)) if kind == "background" else shape.bbox
        x0, y0, x1, y1 = _texture_box(bbox, cfg)
        tex = layer_texture(rng, y1 - y0, x1 - x0, cfg.photo_probability, cfg.noise_mix, cfg.grain, cfg.use_photos)
        layers.append(Layer(kind, shape, plane, tex, x0, y0))
    return layers

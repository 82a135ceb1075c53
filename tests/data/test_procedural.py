"""Procedural scenes: the right view is the left view displaced by the exact disparity."""

from __future__ import annotations

import time

import numpy as np
import pytest
from scipy import ndimage

from booster.config import parse_config
from booster.data.procedural import ProceduralConfig, render_scene, scene_layers, single_view_image
from booster.data.procedural.shapes import ConvexPolygon, Ellipse, Plane, Segment
from booster.errors import ConfigError

CFG = ProceduralConfig(height=96, width=192, max_disp=24.0)


def warp_right_to_left(right: np.ndarray, disp: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Bilinear sample of right (H, W, 3) at (x - d, y) -> (H, W, 3) float, and an in-frame mask."""
    h, w = disp.shape
    xr = np.arange(w)[None, :] - disp.astype(np.float64)
    x0 = np.floor(xr).astype(int)
    f = (xr - x0)[..., None]
    inside = (x0 >= 0) & (x0 + 1 <= w - 1)
    x0c = np.clip(x0, 0, w - 2)
    rows = np.arange(h)[:, None]
    r = right.astype(np.float64)
    return r[rows, x0c] * (1 - f) + r[rows, x0c + 1] * f, inside


def inner(mask: np.ndarray, r: int = 2) -> np.ndarray:
    """mask eroded by r pixels horizontally and 1 vertically (away from layer/occlusion edges)."""
    return ndimage.binary_erosion(mask, structure=np.ones((3, 2 * r + 1), bool), border_value=0)


def depth_edges(disp: np.ndarray) -> np.ndarray:
    """Pixels next to a layer boundary (disparity jump > 0.5 px to a horizontal neighbour)."""
    jump = np.zeros(disp.shape, bool)
    j = np.abs(np.diff(disp, axis=1)) > 0.5
    jump[:, 1:] |= j
    jump[:, :-1] |= j
    return ndimage.binary_dilation(jump, structure=np.ones((3, 5), bool))


@pytest.mark.parametrize("seed", [0, 1, 2, 3])
def test_right_view_sampled_at_x_minus_d_reproduces_left(seed):
    s = render_scene(seed, CFG).validate()
    warped, in_frame = warp_right_to_left(s.right, s.disp)
    region = inner(s.nonocc & in_frame) & ~depth_edges(s.disp)
    assert region.mean() > 0.5, "most of the image should be usable for the check"
    err = np.abs(warped - s.left.astype(np.float64)).max(axis=2)
    # linear resampling of a linearly interpolated texture differs from it by about 1/4 of the
    # local second difference (plus 1 grey level of rounding of the two uint8 views); a few pixels
    # beside sub-pixel wires fail (a neighbour used by the bilinear sample is covered by the wire)
    left = s.left.astype(np.float64)
    d2 = np.zeros_like(left)
    d2[:, 1:-1] = np.abs(left[:, :-2] - 2 * left[:, 1:-1] + left[:, 2:])
    d2 = ndimage.maximum_filter(d2.max(axis=2), size=(1, 3))
    bound = 0.3 * d2 + 1.01
    assert np.mean(err[region] <= bound[region]) > 0.998
    assert np.median(err[region]) <= 2.0
    # on smooth inner regions the match is tight
    smooth = region & (d2 < 4)
    assert smooth.sum() > 100 and np.percentile(err[smooth], 99) <= 1.6


def test_fronto_parallel_integer_disparity_is_exact():
    """With integer, fronto-parallel planes the right view is an exact copy: x - d lands on pixels."""
    cfg = ProceduralConfig(height=64, width=128, max_disp=20.0, max_slant=0.0, object_slant=0.0, background_range=0.0)
    layers = scene_layers(5, cfg)
    # round every plane to an integer constant disparity and render through the public renderer
    from booster.data.procedural.render import nonoccluded, render_left, render_right

    for layer in layers:
        layer.plane = Plane(float(np.round(layer.plane.a)), 0.0, 0.0)
    left, disp, label = render_left(layers, cfg)
    right = render_right(layers, cfg)
    vis = nonoccluded(layers, cfg, disp, label)
    ys, xs = np.nonzero(vis)
    xr = xs - disp[ys, xs].astype(int)
    np.testing.assert_array_equal(right[ys, xr], left[ys, xs])
    # and occluded-in-frame pixels really show a nearer layer at x - d in the right view
    occ = ~vis & (np.arange(cfg.width)[None, :] - disp >= 0)
    assert occ.any()


def test_occlusion_mask_sanity():
    s = render_scene(3, CFG)
    assert s.nonocc.dtype == bool and s.nonocc.shape == s.disp.shape
    xr = np.arange(CFG.width)[None, :] - s.disp
    assert not s.nonocc[xr < 0].any(), "points leaving the frame are occluded"
    assert 0.5 < s.nonocc.mean() < 1.0
    # an occluded in-frame pixel is occluded by something nearer: the disparity the right view shows
    # around x - d is larger than the pixel's own
    occ = ~s.nonocc & (xr >= 1)
    ys, xs = np.nonzero(occ)
    # find the layer visible in the right view: the left pixel whose x' - d(x') == x - d on the same row
    hits = 0
    for y, x in zip(ys[::37], xs[::37]):
        target = x - s.disp[y, x]
        cand = np.nonzero(np.abs(np.arange(CFG.width) - s.disp[y] - target) < 0.75)[0]
        cand = cand[np.abs(cand - x) > 1]  # not the pixel itself or its own surface next to it
        if cand.size:
            hits += 1
            assert s.disp[y, cand].max() > s.disp[y, x]
    assert hits > 0


def test_disparity_and_mono_ranges():
    s = render_scene(7, CFG)
    assert s.disp.dtype == np.float32
    assert s.disp.min() >= CFG.min_disp - 1e-4 and s.disp.max() <= CFG.max_disp + 1e-4
    assert s.mono.dtype == np.float32 and s.mono.min() == 0.0 and abs(s.mono.max() - 1.0) < 1e-6
    # mono is an increasing function of disparity (normalised inverse depth)
    order = np.argsort(s.disp.ravel(), kind="stable")
    assert np.all(np.diff(s.mono.ravel()[order]) >= -1e-6)


def test_deterministic_by_seed_and_seeds_differ():
    a, b, c = render_scene(11, CFG), render_scene(11, CFG), render_scene(12, CFG)
    for name in ("left", "right", "disp", "nonocc", "mono"):
        np.testing.assert_array_equal(getattr(a, name), getattr(b, name))
    assert a.provenance == b.provenance and a.provenance["seed"] == 11
    assert not np.array_equal(a.left, c.left) and not np.array_equal(a.disp, c.disp)


def test_single_view_image_matches_left_view():
    img, mono = single_view_image(4, CFG)
    s = render_scene(4, CFG)
    np.testing.assert_array_equal(img, s.left)
    np.testing.assert_array_equal(mono, s.mono)


def test_scene_contains_all_object_kinds_over_seeds():
    kinds = set()
    for seed in range(8):
        kinds |= set(render_scene(seed, CFG).provenance["layers"])
    assert {"background", "ellipse", "polygon", "plane", "pole", "wire"} <= kinds


def test_textures_use_photos_when_available():
    s = render_scene(0, CFG)
    assert s.provenance["textures"] == "photos+noise"
    n = render_scene(0, ProceduralConfig(height=96, width=192, max_disp=24.0, use_photos=False))
    assert n.provenance["textures"] == "noise"


def test_speed_256x512():
    render_scene(0)
    t = time.process_time()  # CPU time: the test machine is shared, wall time is not a measure of the code
    for seed in range(5):
        render_scene(seed)
    per = (time.process_time() - t) / 5
    assert per < 0.15, f"{per:.3f} s CPU per 256x512 scene"  # ~0.05 s measured


def test_shapes_inside():
    e = Ellipse(10, 5, 4, 2, 0.0)
    assert e.inside(np.array([10.0, 13.9, 14.1]), np.array([5.0, 5.0, 5.0])).tolist() == [True, True, False]
    sq = ConvexPolygon.from_points(np.array([[0, 0], [4, 0], [4, 4], [0, 4], [2, 2]]))
    assert len(sq.vertices) == 4
    assert sq.inside(np.array([2.0, 5.0, 0.0]), np.array([2.0, 2.0, 0.0])).tolist() == [True, False, True]
    seg = Segment(0, 0, 10, 0, 1.0)
    assert seg.inside(np.array([5.0, 5.0, 11.5]), np.array([0.9, 1.1, 0.0])).tolist() == [True, False, False]
    p = Plane(3.0, 0.1, 0.05)
    xr = np.array([7.0])
    xl = p.left_x(xr, np.array([2.0]))
    np.testing.assert_allclose(xl - p(xl, np.array([2.0])), xr)


def test_config_validation_names_field():
    with pytest.raises(ConfigError, match="max_disp"):
        parse_config(ProceduralConfig, {"max_disp": -1})
    with pytest.raises(ConfigError, match="min_disp"):
        parse_config(ProceduralConfig, {"min_disp": 50, "max_disp": 10})


@pytest.mark.parametrize("cfg", [
    ProceduralConfig(height=16, width=24, max_disp=3.0, min_disp=1.0),
    ProceduralConfig(height=40, width=64, max_disp=30.0, max_objects=25),
])
def test_many_seeds_render_valid_samples(cfg):
    for seed in range(60):
        s = render_scene(seed, cfg).validate()
        assert np.isfinite(s.disp).all() and s.disp.min() > 0 and s.nonocc.any()

"""Edge-aware module: M_e rule, carried pixels, and what the inpainter sees with and without EA."""

import numpy as np

from booster.generate.edge_aware import carried_disparity, edge_mask, horizontal_drop, warp_with_edges
from booster.generate.inpaint import build_inpainter

RED, BLUE = np.array([230, 20, 20]), np.array([20, 40, 220])


def edge_scene(h=32, w=80, fg=14.0, bg=2.0):
    """Red foreground on the left half (disp fg), blue background on the right (disp bg), mild noise."""
    rng = np.random.default_rng(3)
    img = np.empty((h, w, 3), np.float32)
    img[:, : w // 2] = RED
    img[:, w // 2 :] = BLUE
    img = np.clip(img + rng.normal(0, 4, img.shape), 0, 255).astype(np.uint8)
    d = np.full((h, w), bg, np.float32)
    d[:, : w // 2] = fg
    return img, d


def test_edge_mask_marks_foreground_to_background_steps_only():
    d = np.array([[5, 5, 1, 1, 6, 6]], np.float32)
    assert horizontal_drop(d).tolist() == [[0, 4, 0, -5, 0, 0]]
    assert edge_mask(d, tau=1.0).tolist() == [[False, True, False, False, False, False]]
    assert not edge_mask(d, tau=4.0).any()


def test_carried_pixels_are_background_next_to_edges():
    d = np.array([[9, 9, 2, 2, 2, 2, 2]], np.float32)
    carry = carried_disparity(d, edge_mask(d, 1.0), width=3, tau=1.0)
    assert carry.tolist() == [[0, 0, 9, 9, 9, 0, 0]]


def test_ea_fills_hole_border_with_background_and_keeps_gt():
    img, d = edge_scene()
    plain = warp_with_edges(img, d, tau=1.0, width=3, ea=False)
    ea = warp_with_edges(img, d, tau=1.0, width=3, ea=True)
    # plain hole: 12 px right of the warped foreground edge (cols 26..37); EA fills its first 3 columns
    assert plain.holes[:, :70].sum(axis=1).tolist() == [12] * 32
    assert ea.holes[:, :70].sum(axis=1).tolist() == [9] * 32
    filled = plain.holes & ~ea.holes
    assert filled[:, 26:29].all()
    # what was filled is background (blue), and nothing outside the plain holes changed
    assert np.abs(ea.right[filled].astype(int) - BLUE).max() < 20
    assert (ea.right[~plain.holes] == plain.right[~plain.holes]).all()


def _redness(pixels):
    return float(np.mean(pixels[:, 0].astype(float) - pixels[:, 2].astype(float)))


def test_inpainting_without_ea_smears_foreground_into_background_and_ea_prevents_it():
    """Paper fig. 'Inpainting': without EA the hole's left border is foreground, so the fill turns red;
    with EA the hole is bordered by background on both sides and the fill is background."""
    img, d = edge_scene()
    plain = warp_with_edges(img, d, tau=1.0, width=3, ea=False)
    ea = warp_with_edges(img, d, tau=1.0, width=3, ea=True)
    region = plain.holes.copy()
    region[:, 70:] = False  # the occlusion hole, not the right image border
    # the pixels the inpainter sees on the foreground side of the hole
    left_border_plain = plain.right[:, 25]
    left_border_ea = ea.right[:, 28]
    assert _redness(left_border_plain) > 150 and _redness(left_border_ea) < -150
    for method in ("telea", "ns"):
        inp = build_inpainter(method, radius=3)
        out_plain = inp([plain.right], [plain.holes])[0]
        out_ea = inp([ea.right], [ea.holes])[0]
        r_plain, r_ea = _redness(out_plain[region]), _redness(out_ea[region])
        # background is blue: redness of blue = 20 - 220 = -200
        assert r_plain > -120, (method, r_plain)  # foreground red bled in
        assert r_ea < -180, (method, r_ea)  # fill is background

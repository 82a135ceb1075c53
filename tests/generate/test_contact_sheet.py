"""The contact sheet renders one row per example with the five panels."""

import numpy as np

from booster.generate.config import GenerateConfig
from booster.generate.contact_sheet import ea_comparison, holes_tile, render
from booster.generate.single_view import generate_pair


def test_contact_sheet_and_ea_comparison_shapes():
    rng = np.random.default_rng(0)
    img = rng.integers(0, 256, (48, 96, 3), dtype=np.uint8)
    mono = np.full((48, 96), 0.1, np.float32)
    mono[10:40, 20:50] = 0.9
    cfg = GenerateConfig(depth="given", inpaint="telea", dmin=12, dmax=12, unit="px")
    g = generate_pair(img, mono, cfg, "a")
    sheet = render([("a", g), ("b", g)])
    assert sheet.dtype == np.uint8 and sheet.shape[0] >= 2 * 48 and sheet.shape[1] >= 5 * 96
    t = holes_tile(g)
    assert (t[g.holes] == (255, 0, 255)).all()
    comp = ea_comparison([("a", g)], crop_width=40)
    assert comp.shape[0] == 96 and comp.shape[1] >= 3 * 80

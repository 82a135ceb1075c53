"""A contact sheet of generated DiffMFS pairs. Columns: left | right (inpainted) | warped right with holes
(magenta: left for the inpainter, green: filled by EA-carried background) | M_e (red) | disparity D'.

``python -m booster.generate.contact_sheet --out docs/img/diffmfs_examples.png`` renders procedural
single views (exact relative depth) and scikit-image's real Middlebury motorcycle image (its GT
disparity as the relative depth), with ``telea`` inpainting and EA on.
"""

from __future__ import annotations

import argparse

import numpy as np

from booster.generate.config import GenerateConfig
from booster.generate.single_view import Generated, generate_pair


def holes_tile(g: Generated) -> np.ndarray:
    """Warped right view before inpainting; plain-warp holes magenta, EA-filled part of them green."""
    t = g.warped.copy()
    t[g.holes] = (255, 0, 255)
    t[g.holes_plain & ~g.holes] = (0, 200, 0)
    return t


def ea_tile(g: Generated) -> np.ndarray:
    """Gray left view with M_e in red."""
    gray = g.sample.left.mean(axis=2, keepdims=True).astype(np.uint8).repeat(3, axis=2) // 2 + 64
    gray[g.edge] = (255, 30, 30)
    return gray


def render(examples: list[tuple[str, Generated]]) -> np.ndarray:
    from booster.viz import colorize_disparity, image_grid

    rows, labels = [], []
    for name, g in examples:
        rows.append([g.sample.left, g.sample.right, holes_tile(g), ea_tile(g), colorize_disparity(g.sample.disp)])
        labels.append(f"{name}, alpha={g.sample.provenance['alpha']:.0f}px")
    return image_grid(rows, labels)


def default_examples(cfg: GenerateConfig | None = None) -> list[tuple[str, Generated]]:
    import cv2

    from booster.data.procedural import ProceduralConfig, single_view_image

    cfg = cfg or GenerateConfig(depth="given", inpaint="telea", ea=True, dmin=0.05, dmax=0.12, unit="width", seed=0)
    out = []
    pc = ProceduralConfig(height=192, width=320)
    for seed in (3, 11, 17):
        img, mono = single_view_image(seed, pc)
        out.append((f"procedural {seed}", generate_pair(img, mono, cfg, f"procedural-{seed}")))
    try:
        from skimage.data import stereo_motorcycle

        left, _, disp = stereo_motorcycle()
        d = np.where(np.isfinite(disp), disp, np.nan)
        d = np.where(np.isnan(d), np.nanmin(d), d).astype(np.float32)
        left = cv2.resize(left, (370, 250), interpolation=cv2.INTER_AREA)
        d = cv2.resize(d, (370, 250), interpolation=cv2.INTER_NEAREST)
        mono = d / d.max()  # relative disparity, > 0 everywhere
        out.append(("motorcycle (real)", generate_pair(left, mono, cfg, "motorcycle")))
    except ImportError:
        pass
    return out


def ea_comparison(examples: list[tuple[str, Generated]] | None = None, method: str = "telea",
                  crop_width: int = 160) -> np.ndarray:
    """The paper's figure 'Inpainting': warped view with holes | inpainted w/o EA | inpainted w/ EA,
    cropped around the widest hole of each example (columns x2 enlarged)."""
    import cv2

    from booster.viz import image_grid

    rows, labels = [], []
    for name, g in examples or default_examples():
        cfg = GenerateConfig(**{**_cfg_of(g), "inpaint": method})
        left, mono = g.sample.left, g.sample.mono
        a = generate_pair(left, mono, cfg.model_copy(update={"ea": False}), g.sample.id)
        b = generate_pair(left, mono, cfg.model_copy(update={"ea": True}), g.sample.id)
        w = left.shape[1]
        inner = a.holes_plain.copy()
        inner[:, w - int(np.ceil(a.sample.disp.max())) - 2:] = False  # ignore the right-border strip
        col = int(np.argmax(inner.sum(axis=0))) if inner.any() else w // 2
        x0 = int(np.clip(col - crop_width // 2, 0, max(0, w - crop_width)))
        tiles = [holes_tile(a)[:, x0:x0 + crop_width], a.sample.right[:, x0:x0 + crop_width],
                 b.sample.right[:, x0:x0 + crop_width]]
        tiles = [cv2.resize(t, (t.shape[1] * 2, t.shape[0] * 2), interpolation=cv2.INTER_NEAREST) for t in tiles]
        rows.append(tiles)
        labels.append(f"{name}: holes | {method} w/o EA | {method} w/ EA")
    return image_grid(rows, labels)


def _cfg_of(g: Generated) -> dict:
    p = g.sample.provenance
    a = float(p["alpha"])
    return dict(depth="given", dmin=a, dmax=a, unit="px", tau=p["tau"], ea_width=p["ea_width"], seed=p["seed"])


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="docs/img/diffmfs_examples.png")
    ap.add_argument("--ea-out", default="docs/img/diffmfs_ea_comparison.png")
    args = ap.parse_args(argv)
    from booster.viz import save_png

    examples = default_examples()
    save_png(args.out, render(examples))
    save_png(args.ea_out, ea_comparison(examples))
    print(args.out, args.ea_out)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

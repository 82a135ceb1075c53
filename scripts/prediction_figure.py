"""Predictions next to SGBM's, on the real motorcycle pair and on DiffMFS pairs (docs/img/predictions_vs_sgbm.png).

    .venv/bin/python scripts/prediction_figure.py --checkpoint demo=CKPT@0.9 [--checkpoint hour=CKPT2] \\
        [--left-right-check demo=2] [--out docs/img/predictions_vs_sgbm.png] [--diffmfs 2] [--real-scale 1]

One row per pair: left image | ground truth | SGBM | each checkpoint, all disparities on the ground truth's
colour scale (invalid = black), each prediction labelled with its EPE and D1 over every finite ground-truth
pixel (invalid predictions count as errors, as in the benchmarks). The DiffMFS pairs are made the way
`booster generate` makes them (given depth, edge-aware warp, TELEA fill) from procedural single-view images
textured with scikit-image's photographs, at seeds no training store uses.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np


def pairs(n_diffmfs: int) -> list[tuple[str, np.ndarray, np.ndarray, np.ndarray]]:
    """(name, left, right, gt disparity with non-finite = invalid) for the motorcycle pair and n DiffMFS pairs."""
    from skimage.data import stereo_motorcycle

    from booster.data.procedural import ProceduralConfig, single_view_image
    from booster.generate.config import GenerateConfig
    from booster.generate.single_view import single_view_to_stereo

    left, right, disp = stereo_motorcycle()
    out = [("motorcycle (real, test set)", left, right, np.asarray(disp, np.float32))]
    cfg = GenerateConfig(depth="given", inpaint="telea", ea=True, dmin=8.0, dmax=40.0, unit="px", seed=0)
    pc = ProceduralConfig(height=256, width=384)
    for k in range(n_diffmfs):
        seed = 3_000_000 + k
        img, mono = single_view_image(seed, pc)
        s = single_view_to_stereo(img, mono, cfg, f"figure-{seed}")
        out.append((f"DiffMFS from a photo-textured view (seed {seed})", s.left, s.right, s.disp))
    return out


def caption(tile: np.ndarray, text: str) -> np.ndarray:
    """A copy of ``tile`` (H, W, 3) uint8 with ``text`` on a dark strip along its top edge."""
    import cv2

    out = np.ascontiguousarray(tile.copy())
    scale = max(0.4, tile.shape[1] / 900)
    (tw, th), _ = cv2.getTextSize(text, cv2.FONT_HERSHEY_SIMPLEX, scale, 1)
    cv2.rectangle(out, (0, 0), (min(out.shape[1], tw + 8), th + 10), (0, 0, 0), -1)
    cv2.putText(out, text, (4, th + 4), cv2.FONT_HERSHEY_SIMPLEX, scale, (255, 255, 255), 1, cv2.LINE_AA)
    return out


def scores(pred: np.ndarray, gt: np.ndarray) -> str:
    from booster.evaluate.metrics import aggregate_per_image, eval_mask, image_stats

    m = aggregate_per_image([image_stats(pred, gt, eval_mask(gt)).to_row()])
    return f"EPE {m['epe']:.2f} D1 {m['d1']:.1f}%"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--checkpoint", action="append", default=[], metavar="LABEL=DIR[@SCALE]",
                    help="a model to show (repeat); LABEL is its column caption, SCALE its inference scale on the "
                         "motorcycle pair (default --real-scale)")
    ap.add_argument("--out", default="docs/img/predictions_vs_sgbm.png")
    ap.add_argument("--diffmfs", type=int, default=2, help="DiffMFS pairs below the motorcycle pair")
    ap.add_argument("--real-scale", type=float, default=1.0,
                    help="inference scale of the models on the motorcycle pair where a --checkpoint gives none "
                         "(both demo profiles evaluate it at 0.9)")
    ap.add_argument("--left-right-check", action="append", default=[], metavar="LABEL=PX",
                    help="predict that model with the left-right check at PX (booster.models.left_right), as the "
                         "demo's evaluations do")
    args = ap.parse_args()

    from booster.evaluate.predictors import SGBMPredictor
    from booster.evaluate.protocols import get_protocol
    from booster.models import load_checkpoint
    from booster.models.inference import predict_pair
    from booster.viz import colorize_disparity, image_grid, save_png

    checks = {label: float(px) for label, _, px in (spec.partition("=") for spec in args.left_right_check)}
    models = []
    for spec in args.checkpoint:
        label, _, path = spec.partition("=")
        path, _, scale = path.partition("@")
        models.append((label, load_checkpoint(path), float(scale) if scale else args.real_scale, checks.get(label)))
    rows = []
    for name, left, right, gt in pairs(args.diffmfs):
        valid = np.isfinite(gt) & (gt > 0)
        lo, hi = np.percentile(gt[valid], [1, 99])
        sgbm = SGBMPredictor().bind(get_protocol("motorcycle" if name.startswith("motorcycle") else "procedural"))
        preds = [("SGBM", sgbm.predict(left, right))]
        real = name.startswith("motorcycle")
        preds += [(label, predict_pair(model, left, right, scale=scale if real else 1.0, left_right_check=check))
                  for label, model, scale, check in models]
        rows.append([caption(left, name), caption(colorize_disparity(np.where(valid, gt, 0), lo, hi), "ground truth")]
                    + [caption(colorize_disparity(p, lo, hi), f"{k}: {scores(p, gt)}") for k, p in preds])
        print(f"{name}: " + " | ".join(f"{k} {scores(p, gt)}" for k, p in preds), flush=True)
    out = save_png(Path(args.out), image_grid(rows))
    print(f"wrote {out}")


if __name__ == "__main__":
    main()

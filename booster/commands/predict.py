"""`booster predict LEFT RIGHT --checkpoint CKPT --out DIR`: disparity maps for one pair or folders of pairs."""

from __future__ import annotations

import argparse
from pathlib import Path

NAME = "predict"
HELP = "predict disparity for a stereo pair (or folders of pairs) with a trained checkpoint"
DESCRIPTION = (
    "Writes, per pair, NAME.pfm (float disparity in px), NAME.png (16-bit, value = disparity x 256, "
    "0 = invalid; larger disparities are clipped to 255.99) and NAME_color.png (colourised, with a colour bar). "
    "LEFT and RIGHT are two image files, or two folders whose images are paired by file name."
)
IMAGE_SUFFIXES = {".png", ".jpg", ".jpeg", ".webp", ".tif", ".tiff", ".bmp", ".ppm"}
PNG_MAX = 65535 / 256.0


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("left", help="left image, or a folder of left images")
    p.add_argument("right", help="right image, or a folder of right images with the same file names")
    p.add_argument("--checkpoint", required=True, help="checkpoint folder (model.safetensors + model.json)")
    p.add_argument("--out", required=True, help="output folder (created)")
    p.add_argument("--iters", type=int, default=None, help="refinement iterations (default: the model's test_iters)")
    p.add_argument("--device", default="cpu", help="torch device (default cpu)")


def match_pairs(left: Path, right: Path) -> list[tuple[str, Path, Path]]:
    """(name, left, right) pairs: two files, or two folders matched by file name."""
    from booster.errors import UserError

    if left.is_file() and right.is_file():
        return [(left.stem, left, right)]
    if left.is_dir() and right.is_dir():
        lefts = sorted(p for p in left.iterdir() if p.suffix.lower() in IMAGE_SUFFIXES)
        if not lefts:
            raise UserError(f"no images in {left} (looked for {', '.join(sorted(IMAGE_SUFFIXES))})")
        missing = [p.name for p in lefts if not (right / p.name).is_file()]
        if missing:
            raise UserError(f"{len(missing)} left image(s) have no partner of the same name in {right}: "
                            f"{', '.join(missing[:5])}{' ...' if len(missing) > 5 else ''}")
        return [(p.stem, p, right / p.name) for p in lefts]
    for p in (left, right):
        if not p.exists():
            raise UserError(f"not found: {p}")
    raise UserError(f"LEFT and RIGHT must both be files or both be folders (got {left} and {right})")


def run(args: argparse.Namespace) -> int:
    import numpy as np
    from tqdm import tqdm

    from booster.io import read_image, write_disparity_png, write_pfm
    from booster.models import load_checkpoint
    from booster.models.inference import predict_pair
    from booster.viz import save_disparity_with_colorbar

    pairs = match_pairs(Path(args.left), Path(args.right))
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    model = load_checkpoint(args.checkpoint, map_location=args.device)
    clipped = 0
    for name, lp, rp in tqdm(pairs, desc="predict", unit="pair", disable=len(pairs) < 2):
        disp = predict_pair(model, read_image(lp), read_image(rp), iters=args.iters, device=args.device)
        write_pfm(out / f"{name}.pfm", disp)
        if np.nanmax(disp) > PNG_MAX:
            clipped += 1
        write_disparity_png(out / f"{name}.png", np.minimum(disp, PNG_MAX))
        save_disparity_with_colorbar(out / f"{name}_color.png", disp, title=f"{name}: disparity [px]")
    print(f"wrote {len(pairs)} disparity map(s) to {out}"
          + (f" ({clipped} clipped to {PNG_MAX:.2f} px in the 16-bit PNG)" if clipped else ""))
    return 0

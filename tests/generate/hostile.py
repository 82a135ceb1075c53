"""A folder of awkward inputs with known expected outcomes (helpers for the generator tests)."""

from __future__ import annotations

from pathlib import Path

import numpy as np


def _rgb(h, w, seed):
    rng = np.random.default_rng(seed)
    base = np.linspace(0, 255, w)[None, :, None] * np.ones((h, 1, 3))
    return np.clip(base + rng.normal(0, 20, (h, w, 3)), 0, 255).astype(np.uint8)


def make_hostile_folder(root: Path, h: int = 64, w: int = 96) -> dict[str, str]:
    """Write inputs under ``root``; returns {id: expected} with expected 'ok' or a reject keyword."""
    import cv2
    from PIL import Image

    root.mkdir(parents=True, exist_ok=True)
    (root / "sub").mkdir(exist_ok=True)
    exp = {}
    for i in range(3):
        cv2.imwrite(str(root / f"good{i}.png"), _rgb(h, w, i)[..., ::-1])
        exp[f"good{i}.png"] = "ok"
    Image.fromarray(_rgb(h, w, 10)).save(root / "sub" / "photo.jpg", quality=90)
    exp["sub/photo.jpg"] = "ok"
    Image.fromarray(_rgb(h, w, 11)[..., 0]).save(root / "gray.png")
    exp["gray.png"] = "ok"
    cv2.imwrite(str(root / "sixteen.png"), (_rgb(h, w, 12).astype(np.uint16) * 257)[..., ::-1])
    exp["sixteen.png"] = "ok"
    Image.fromarray(_rgb(h, w, 13)).convert("CMYK").save(root / "cmyk.jpg")
    exp["cmyk.jpg"] = "ok"
    rgba = np.concatenate([_rgb(h, w, 14), np.full((h, w, 1), 128, np.uint8)], axis=2)
    Image.fromarray(rgba, "RGBA").save(root / "alpha.png")
    exp["alpha.png"] = "ok"
    Image.fromarray(_rgb(h, 3 * w, 15)).save(root / "huge.png")  # downscaled by max_side
    exp["huge.png"] = "ok"
    (root / "empty.jpg").write_bytes(b"")
    exp["empty.jpg"] = "empty"
    (root / "corrupt.jpg").write_bytes(b"\xff\xd8\xff\xe0 this is not really a jpeg" + bytes(range(256)) * 4)
    exp["corrupt.jpg"] = "decode"
    png = (root / "good0.png").read_bytes()
    (root / "truncated.png").write_bytes(png[: len(png) // 3])
    exp["truncated.png"] = "decode"
    Image.fromarray(_rgb(12, 12, 16)).save(root / "tiny.png")
    exp["tiny.png"] = "too small"
    return exp

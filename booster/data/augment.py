"""Training augmentation on :class:`StereoSample` (numpy + OpenCV), run inside data-loader workers.

``StereoAugment(cfg)(sample, rng) -> sample`` (the ``transform(sample, rng)`` protocol of
``StereoTorchDataset``). Steps (the geometric ones first; the photometric ones run on the crop only,
which gives the same pixels for a fraction of the cost):

1. colour jitter — brightness, contrast, saturation, hue (and optional gamma); the same parameters for
   both views, or with probability ``asymmetric_prob`` drawn independently per view;
2. occlusion erase — with probability ``erase_prob``, 1..``erase_max_count`` rectangles of the right
   image are filled with its mean colour (simulates regions visible only in the left view);
3. spatial — random scale ``2**U(min_log2, max_log2)``, with probability ``stretch_prob`` an extra
   independent stretch of x and y ``2**U(-stretch_log2, stretch_log2)``, then a random crop of
   ``crop_size`` (the same window in both views, so disparity is unchanged by the crop). The scale is
   raised to at least ``(crop + 8) / size`` so the crop always fits (as RAFT-Stereo);
   Resizing x by ``s_x`` multiplies disparity by ``s_x`` (y scaling does not change it);
4. vertical jitter (off by default) — the right view's crop window moves by up to ``yjitter_px`` rows,
   mimicking imperfect rectification.

Resizing follows OpenCV's pixel-centre convention (``x' = (x + 0.5) s - 0.5``) for images and
disparity alike, so a left pixel ``x`` matching right pixel ``x - d`` maps to ``x' `` matching
``x' - s_x d``. Ground truth: a dense map (every pixel valid, by :meth:`StereoSample.valid_mask`: an
explicit mask may mark disparity-0 pixels valid, as DiffMFS does for its farthest pixels) is resized
bilinearly; a map with invalid pixels (sparse LiDAR, occlusion holes) is resized with centre-aligned
nearest neighbour, so no invalid zero is ever blended into a valid value. ``valid``/``nonocc`` use
nearest; ``mono`` bilinear.
"""

from __future__ import annotations

from dataclasses import replace

import cv2
import numpy as np
from pydantic import Field, model_validator

from booster.config import Config
from booster.data.sample import StereoSample


class AugmentConfig(Config):
    """Augmentation settings. Defaults follow RAFT-Stereo / IGEV training augmentation."""

    crop_size: tuple[int, int] = Field((320, 736), description="(height, width) of the training crop")
    min_log2_scale: float = Field(-0.2, description="lower bound of log2 of the random scale")
    max_log2_scale: float = Field(0.4, description="upper bound of log2 of the random scale")
    spatial_prob: float = Field(1.0, ge=0, le=1, description="probability of random scaling (else only crop)")
    stretch_prob: float = Field(0.8, ge=0, le=1, description="probability of an extra x/y stretch")
    stretch_log2: float = Field(0.2, ge=0, description="max |log2| of the stretch")
    brightness: float = Field(0.4, ge=0, description="brightness factor range 1 +- this")
    contrast: float = Field(0.4, ge=0, description="contrast factor range 1 +- this")
    saturation: tuple[float, float] = Field((0.0, 1.4), description="saturation factor range")
    hue: float = Field(0.5 / 3.14, ge=0, le=0.5, description="hue shift range in turns (+-)")
    gamma: tuple[float, float] = Field((1.0, 1.0), description="gamma range; (1, 1) disables")
    color_prob: float = Field(1.0, ge=0, le=1, description="probability of any colour jitter")
    asymmetric_prob: float = Field(0.2, ge=0, le=1, description="probability of independent jitter per view")
    erase_prob: float = Field(0.5, ge=0, le=1, description="probability of occlusion erase on the right view")
    erase_max_count: int = Field(2, ge=1, description="max rectangles erased")
    erase_size: tuple[int, int] = Field((50, 100), description="(min, max) rectangle side in px")
    yjitter_px: int = Field(0, ge=0, description="max vertical shift of the right view (0 = off)")

    @model_validator(mode="after")
    def _check(self) -> "AugmentConfig":
        if self.min_log2_scale > self.max_log2_scale:
            raise ValueError("min_log2_scale must be <= max_log2_scale")
        if min(self.crop_size) < 1:
            raise ValueError("crop_size must be positive")
        if self.erase_size[0] > self.erase_size[1] or self.erase_size[0] < 1:
            raise ValueError("erase_size must be (min, max) with 1 <= min <= max")
        return self


# ------------------------------------------------------------------------------------- resizing
def resize_image(img: np.ndarray, sx: float, sy: float) -> np.ndarray:
    """(H,W,3) uint8 -> (round(H sy), round(W sx), 3), bilinear, pixel-centre aligned."""
    h, w = img.shape[:2]
    size = (max(1, int(round(w * sx))), max(1, int(round(h * sy))))
    return cv2.resize(img, size, interpolation=cv2.INTER_LINEAR)


def resize_disparity(
    disp: np.ndarray, valid: np.ndarray | None, sx: float, sy: float
) -> tuple[np.ndarray, np.ndarray | None]:
    """Resize a left-view disparity map and its valid mask; values are multiplied by the x scale.

    Valid pixels: ``valid AND disp >= 0`` with a mask (disparity 0 = at infinity is valid), else
    ``disp > 0`` (the rule of :meth:`StereoSample.valid_mask`). Dense (no invalid pixel): bilinear.
    Otherwise centre-aligned nearest neighbour, so resized valid pixels hold exactly (scaled) source
    values and invalid pixels stay 0 / False.
    """
    h, w = disp.shape
    size = (max(1, int(round(w * sx))), max(1, int(round(h * sy))))
    ex_sx = size[0] / w
    ok = np.isfinite(disp) & ((disp >= 0) & valid if valid is not None else disp > 0)
    dense = bool(ok.all())
    interp = cv2.INTER_LINEAR if dense else cv2.INTER_NEAREST_EXACT
    d = np.where(ok, disp, 0).astype(np.float32)
    out = cv2.resize(d, size, interpolation=interp) * np.float32(ex_sx)
    new_valid = None
    if valid is not None:
        new_valid = cv2.resize(valid.astype(np.uint8), size, interpolation=cv2.INTER_NEAREST_EXACT) > 0
        out = np.where(new_valid, out, 0).astype(np.float32)
    return out.astype(np.float32), new_valid


def _resize_mask(m: np.ndarray | None, size: tuple[int, int]) -> np.ndarray | None:
    if m is None:
        return None
    return cv2.resize(m.astype(np.uint8), size, interpolation=cv2.INTER_NEAREST_EXACT) > 0


def _resize_float(m: np.ndarray | None, size: tuple[int, int]) -> np.ndarray | None:
    if m is None:
        return None
    return cv2.resize(m.astype(np.float32), size, interpolation=cv2.INTER_LINEAR).astype(np.float32)


def scale_sample(sample: StereoSample, sx: float, sy: float) -> StereoSample:
    """Resize every field of ``sample`` by (sx, sy); disparity x ``sx`` (the exact, size-rounded one)."""
    left = resize_image(sample.left, sx, sy)
    right = resize_image(sample.right, sx, sy)
    size = (left.shape[1], left.shape[0])
    disp, valid = None, _resize_mask(sample.valid, size)
    if sample.disp is not None:
        ex_sx = size[0] / sample.shape[1]
        ex_sy = size[1] / sample.shape[0]
        disp, valid = resize_disparity(sample.disp, sample.valid, ex_sx, ex_sy)
    return replace(
        sample,
        left=left,
        right=right,
        disp=disp,
        valid=valid if sample.valid is not None else None,
        nonocc=_resize_mask(sample.nonocc, size),
        mono=_resize_float(sample.mono, size),
    )


def crop_sample(sample: StereoSample, y0: int, x0: int, h: int, w: int, right_dy: int = 0) -> StereoSample:
    """Crop every field to ``[y0:y0+h, x0:x0+w]``; the right view may be shifted by ``right_dy`` rows."""

    def c(a):
        return None if a is None else np.ascontiguousarray(a[y0 : y0 + h, x0 : x0 + w])

    ry = int(np.clip(y0 + right_dy, 0, sample.shape[0] - h))
    right = np.ascontiguousarray(sample.right[ry : ry + h, x0 : x0 + w])
    return replace(
        sample, left=c(sample.left), right=right, disp=c(sample.disp), valid=c(sample.valid),
        nonocc=c(sample.nonocc), mono=c(sample.mono),
    )


# ---------------------------------------------------------------------------------------- colour
def _jitter_params(cfg: AugmentConfig, rng: np.random.Generator) -> dict[str, float]:
    return {
        "brightness": float(rng.uniform(max(0.0, 1 - cfg.brightness), 1 + cfg.brightness)),
        "contrast": float(rng.uniform(max(0.0, 1 - cfg.contrast), 1 + cfg.contrast)),
        "saturation": float(rng.uniform(*cfg.saturation)),
        "hue": float(rng.uniform(-cfg.hue, cfg.hue)),
        "gamma": float(rng.uniform(*cfg.gamma)),
        "order": rng.permutation(4).tolist(),
    }


def apply_color_jitter(img: np.ndarray, p: dict) -> np.ndarray:
    """(H,W,3) uint8 -> uint8 with brightness/contrast/saturation/hue (random order) and gamma."""
    x = img.astype(np.float32) / 255.0
    for op in p["order"]:
        if op == 0:
            x = x * p["brightness"]
        elif op == 1:
            gray_mean = float((x @ np.array([0.299, 0.587, 0.114], np.float32)).mean())
            x = (x - gray_mean) * p["contrast"] + gray_mean
        elif op == 2:
            gray = (x @ np.array([0.299, 0.587, 0.114], np.float32))[..., None]
            x = (x - gray) * p["saturation"] + gray
        elif op == 3 and p["hue"] != 0:
            hsv = cv2.cvtColor(np.clip(x, 0, 1), cv2.COLOR_RGB2HSV)  # H in [0, 360)
            hsv[..., 0] = np.mod(hsv[..., 0] + 360.0 * p["hue"], 360.0)
            x = cv2.cvtColor(hsv, cv2.COLOR_HSV2RGB)
        x = np.clip(x, 0.0, 1.0)
    if p["gamma"] != 1.0:
        x = np.power(x, p["gamma"])
    return np.clip(x * 255.0 + 0.5, 0, 255).astype(np.uint8)


def color_jitter(left: np.ndarray, right: np.ndarray, cfg: AugmentConfig, rng: np.random.Generator):
    """Symmetric jitter (one parameter set) or, with ``asymmetric_prob``, one set per view."""
    if rng.random() < cfg.asymmetric_prob:
        return apply_color_jitter(left, _jitter_params(cfg, rng)), apply_color_jitter(right, _jitter_params(cfg, rng))
    p = _jitter_params(cfg, rng)
    return apply_color_jitter(left, p), apply_color_jitter(right, p)


def erase_occlusions(right: np.ndarray, cfg: AugmentConfig, rng: np.random.Generator) -> np.ndarray:
    """Fill 1..erase_max_count random rectangles of the right view with its mean colour."""
    out = right.copy()
    h, w = out.shape[:2]
    mean = right.reshape(-1, 3).mean(axis=0)
    for _ in range(int(rng.integers(1, cfg.erase_max_count + 1))):
        x0, y0 = int(rng.integers(0, w)), int(rng.integers(0, h))
        dx, dy = (int(v) for v in rng.integers(cfg.erase_size[0], cfg.erase_size[1] + 1, size=2))
        out[y0 : y0 + dy, x0 : x0 + dx] = mean.astype(np.uint8)
    return out


# -------------------------------------------------------------------------------------- pipeline
class StereoAugment:
    """``transform(sample, rng) -> sample`` for ``StereoTorchDataset``; picklable (loader workers)."""

    def __init__(self, cfg: AugmentConfig | dict | None = None) -> None:
        self.cfg = cfg if isinstance(cfg, AugmentConfig) else AugmentConfig.model_validate(cfg or {})

    def spatial_params(self, shape: tuple[int, int], rng: np.random.Generator) -> tuple[float, float]:
        """(sx, sy): random scale/stretch, raised if needed so the crop (+8 px) fits."""
        cfg = self.cfg
        h, w = shape
        ch, cw = cfg.crop_size
        floor = max((ch + 8) / h, (cw + 8) / w)
        s = 2.0 ** rng.uniform(cfg.min_log2_scale, cfg.max_log2_scale)
        sx = sy = s
        if rng.random() < cfg.stretch_prob:
            sx *= 2.0 ** rng.uniform(-cfg.stretch_log2, cfg.stretch_log2)
            sy *= 2.0 ** rng.uniform(-cfg.stretch_log2, cfg.stretch_log2)
        if rng.random() < cfg.spatial_prob:
            sx, sy = max(sx, floor), max(sy, floor)
        else:
            sx = sy = 1.0
            if h < ch or w < cw:
                sx = sy = max(ch / h, cw / w)
        return float(sx), float(sy)

    def __call__(self, sample: StereoSample, rng: np.random.Generator) -> StereoSample:
        cfg = self.cfg
        sx, sy = self.spatial_params(sample.shape, rng)
        out = scale_sample(sample, sx, sy) if (sx, sy) != (1.0, 1.0) else sample
        ch, cw = cfg.crop_size
        h, w = out.shape
        if h < ch or w < cw:
            raise ValueError(f"sample '{sample.id}' is {h}x{w} after scaling, smaller than crop {ch}x{cw}")
        y0 = int(rng.integers(0, h - ch + 1))
        x0 = int(rng.integers(0, w - cw + 1))
        dy = int(rng.integers(-cfg.yjitter_px, cfg.yjitter_px + 1)) if cfg.yjitter_px > 0 else 0
        out = crop_sample(out, y0, x0, ch, cw, right_dy=dy)
        # photometric steps after the crop: same result per pixel, a fraction of the cost
        left, right = out.left, out.right
        if rng.random() < cfg.color_prob:
            left, right = color_jitter(left, right, cfg, rng)
        if rng.random() < cfg.erase_prob:
            right = erase_occlusions(right, cfg, rng)
        out = replace(out, left=left, right=right)
        out.provenance = {**sample.provenance, "augment": {"sx": sx, "sy": sy, "crop": [y0, x0], "ydy": dy}}
        return out


def center_crop(sample: StereoSample, crop_size: tuple[int, int]) -> StereoSample:
    """Deterministic crop (for validation): the centre ``crop_size`` window, no resizing."""
    ch, cw = crop_size
    h, w = sample.shape
    ch, cw = min(ch, h), min(cw, w)
    return crop_sample(sample, (h - ch) // 2, (w - cw) // 2, ch, cw)

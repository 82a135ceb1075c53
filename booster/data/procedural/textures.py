"""Layer textures: crops of the photographs scikit-image ships, mixed with procedural noise.

All textures are float32 (h, w, 3) arrays in grey levels [0, 255]; the renderer samples them at
integer positions (left view) and linearly along rows (right view).
"""

from __future__ import annotations

import functools
import warnings

import cv2
import numpy as np

# Photographs bundled inside the scikit-image wheel (no download needed; checked on 0.26).
PHOTO_NAMES = (
    "astronaut", "coffee", "chelsea", "rocket", "coins", "camera", "immunohistochemistry",
    "hubble_deep_field", "brick", "grass", "gravel", "colorwheel", "moon", "page", "text", "cell", "clock",
)


@functools.lru_cache(maxsize=1)
def photo_pool() -> tuple[np.ndarray, ...]:
    """The bundled photos as float32 (h, w, 3); empty if scikit-image is not installed."""
    try:
        import skimage.data as skd
    except ImportError:
        return ()
    out = []
    for name in PHOTO_NAMES:
        fn = getattr(skd, name, None)
        if fn is None:
            continue
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                img = np.asarray(fn())
        except Exception:  # noqa: BLE001 - a photo that needs a download (pooch) in this scikit-image version
            continue
        if img.dtype != np.uint8 or img.ndim not in (2, 3):
            continue
        if img.ndim == 2:
            img = np.repeat(img[..., None], 3, axis=2)
        out.append(np.ascontiguousarray(img[..., :3], dtype=np.float32))
    return tuple(out)


def value_noise(rng: np.random.Generator, h: int, w: int, octaves: int = 6) -> np.ndarray:
    """(h, w, 3) float32 smooth multi-octave noise, roughly zero mean and unit std.

    Built as a pyramid: a coarse random grid is upsampled x2 and a finer random grid (amplitude
    x0.55) added, ``octaves`` times, then one resize to (h, w).
    """
    cell = max(h, w) / rng.uniform(2.0, 6.0)
    gh, gw = max(2, int(np.ceil(h / cell)) + 1), max(2, int(np.ceil(w / cell)) + 1)
    acc = rng.standard_normal((gh, gw, 3), dtype=np.float32)
    amp, total = 1.0, 1.0
    for _ in range(octaves - 1):
        if gh * 2 > h / 1.5 and gw * 2 > w / 1.5:
            break
        gh, gw = gh * 2, gw * 2
        amp *= 0.55
        total += amp * amp
        acc = cv2.resize(acc, (gw, gh), interpolation=cv2.INTER_LINEAR)
        acc += amp * rng.standard_normal((gh, gw, 3), dtype=np.float32)
    return cv2.resize(acc, (w, h), interpolation=cv2.INTER_CUBIC) / np.float32(np.sqrt(total))


def noise_texture(rng: np.random.Generator, h: int, w: int) -> np.ndarray:
    """A coloured procedural texture: a base colour modulated by value noise, sometimes striped."""
    base = rng.uniform(30, 225, size=3).astype(np.float32)
    tex = base + rng.uniform(20, 60) * value_noise(rng, h, w)
    if rng.random() < 0.3:  # stripes / checks give strong periodic texture like man-made objects
        period = rng.uniform(4, 24)
        ang = rng.uniform(0, np.pi)
        yy, xx = np.mgrid[0:h, 0:w].astype(np.float32)
        phase = (xx * np.cos(ang) + yy * np.sin(ang)) * (2 * np.pi / period)
        tex += rng.uniform(15, 50) * np.sin(phase)[..., None] * rng.uniform(0.3, 1.0, size=3).astype(np.float32)
    return tex


def photo_crop(rng: np.random.Generator, photo: np.ndarray, h: int, w: int) -> np.ndarray:
    """A random crop of ``photo`` resampled to (h, w): random scale, flips, channel gains."""
    ph, pw = photo.shape[:2]
    scale = rng.uniform(0.4, 1.6)  # photo pixels per output pixel
    ch, cw = max(2, h * scale), max(2, w * scale)
    fit = min(ph / ch, pw / cw, 1.0)  # shrink the crop if the photo is too small
    ch, cw = ch * fit, cw * fit
    y0 = rng.uniform(0, max(ph - ch, 0.0))
    x0 = rng.uniform(0, max(pw - cw, 0.0))
    # affine map output (u, v) -> photo (x0 + u*cw/w, y0 + v*ch/h) with sub-pixel offset
    m = np.array([[cw / w, 0.0, x0], [0.0, ch / h, y0]], np.float32)
    crop = cv2.warpAffine(photo, m, (w, h), flags=cv2.INTER_LINEAR | cv2.WARP_INVERSE_MAP,
                          borderMode=cv2.BORDER_REFLECT)
    if rng.random() < 0.5:
        crop = crop[:, ::-1]
    if rng.random() < 0.3:
        crop = crop[::-1]
    gains = rng.uniform(0.7, 1.3, size=3).astype(np.float32)
    return crop[..., rng.permutation(3)] * gains


def layer_texture(rng: np.random.Generator, h: int, w: int, photo_probability: float, noise_mix: float,
                  grain: float, use_photos: bool) -> np.ndarray:
    """(h, w, 3) float32 texture for one layer, clipped to [0, 255]."""
    pool = photo_pool() if use_photos else ()
    if pool and rng.random() < photo_probability:
        tex = photo_crop(rng, pool[int(rng.integers(len(pool)))], h, w)
        m = rng.uniform(0.0, noise_mix) if rng.random() < 0.5 else 0.0
        if m > 0:
            tex = (1.0 - m) * tex + m * noise_texture(rng, h, w)
    else:
        tex = noise_texture(rng, h, w)
    if grain > 0:
        tex = tex + np.float32(grain) * rng.standard_normal((h, w, 1), dtype=np.float32)
    return np.clip(tex, 0.0, 255.0).astype(np.float32, copy=False)

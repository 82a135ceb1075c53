"""Stable Diffusion inpainting (diffusers ``StableDiffusionInpaintPipeline``), batched, composited back.

* ``model``: a hub id (needs network / the HF cache) or a local directory written by ``save_pretrained``.
* Images are padded (edge replicate) to multiples of 8 on each side, batched by padded size, inpainted
  with one ``torch.Generator`` per image seeded from its sample seed, cropped back, and only the hole
  pixels are taken from the SD output; every other pixel is the warped input, exactly.
* GPU: fp16 when CUDA is present (``dtype="auto"``), fp32 on CPU.
"""

from __future__ import annotations

import numpy as np

from booster.errors import ConfigError


def pad_to_multiple(arr: np.ndarray, m: int = 8) -> tuple[np.ndarray, tuple[int, int]]:
    """Edge-pad (H, W[, C]) at the bottom/right to multiples of ``m``; returns (padded, (H, W))."""
    h, w = arr.shape[:2]
    ph, pw = (-h) % m, (-w) % m
    pad = [(0, ph), (0, pw)] + [(0, 0)] * (arr.ndim - 2)
    return (np.pad(arr, pad, mode="edge") if (ph or pw) else arr), (h, w)


def resolve_device(device: str = "auto") -> str:
    import torch

    if device == "auto":
        return "cuda" if torch.cuda.is_available() else "cpu"
    return device


def resolve_dtype(dtype: str, device: str):
    import torch

    if dtype == "auto":
        return torch.float16 if device.startswith("cuda") else torch.float32
    return {"float32": torch.float32, "fp32": torch.float32, "float16": torch.float16, "fp16": torch.float16,
            "bfloat16": torch.bfloat16, "bf16": torch.bfloat16}[dtype]


def load_sd_pipeline(model: str, device: str = "auto", dtype: str = "auto"):
    """``StableDiffusionInpaintPipeline.from_pretrained(model)`` with a clear error when it cannot load."""
    from diffusers import StableDiffusionInpaintPipeline

    dev = resolve_device(device)
    try:
        pipe = StableDiffusionInpaintPipeline.from_pretrained(
            model, dtype=resolve_dtype(dtype, dev), safety_checker=None, requires_safety_checker=False)
    except Exception as err:  # noqa: BLE001 - re-raised as a user error naming the model
        raise ConfigError(
            f"could not load the Stable Diffusion inpainting model '{model}' ({type(err).__name__}: "
            f"{str(err).splitlines()[0] if str(err) else ''}). Give a local directory saved with save_pretrained "
            "or a hub id that is in the Hugging Face cache (HF_HUB_OFFLINE blocks downloads), or choose "
            "inpaint: telea") from None
    pipe = pipe.to(dev)
    pipe.set_progress_bar_config(disable=True)
    return pipe


class SDInpainter:
    name = "sd"

    def __init__(self, model: str = "stabilityai/stable-diffusion-2-inpainting", steps: int = 25,
                 guidance: float = 7.5, prompt: str = "", batch_size: int = 4, device: str = "auto",
                 dtype: str = "auto", pipe=None):
        self.model, self.steps, self.guidance, self.prompt = model, int(steps), float(guidance), prompt
        self.batch_size = max(1, int(batch_size))
        self.device = resolve_device(device)
        self.pipe = pipe if pipe is not None else load_sd_pipeline(model, self.device, dtype)

    def _run(self, imgs: list[np.ndarray], masks: list[np.ndarray], seeds: list[int]) -> np.ndarray:
        import torch
        from PIL import Image

        h, w = imgs[0].shape[:2]
        gens = [torch.Generator(device="cpu").manual_seed(int(s) % (2**63)) for s in seeds]
        out = self.pipe(
            prompt=[self.prompt] * len(imgs),
            image=[Image.fromarray(im) for im in imgs],
            mask_image=[Image.fromarray(m.astype(np.uint8) * 255) for m in masks],
            height=h, width=w, num_inference_steps=self.steps, guidance_scale=self.guidance,
            generator=gens, output_type="np",
        ).images  # (B, h, w, 3) float in [0, 1]
        return np.clip(np.rint(np.asarray(out) * 255.0), 0, 255).astype(np.uint8)

    def __call__(self, images, holes, seeds=None, donors=None):
        seeds = list(seeds) if seeds is not None else [0] * len(images)
        results: list[np.ndarray | None] = [None] * len(images)
        todo: dict[tuple[int, int], list[int]] = {}
        for i, (im, hm) in enumerate(zip(images, holes)):
            if not np.asarray(hm).any():
                results[i] = np.asarray(im).copy()
                continue
            todo.setdefault(pad_to_multiple(np.asarray(hm))[0].shape, []).append(i)
        for _, idxs in todo.items():
            for s in range(0, len(idxs), self.batch_size):
                chunk = idxs[s:s + self.batch_size]
                pimgs = [pad_to_multiple(np.asarray(images[i], np.uint8))[0] for i in chunk]
                # the mask is padded like the image: a hole touching the border stays a hole in the padding,
                # so SD never sees replicated hole pixels as known
                pmasks = [pad_to_multiple(np.asarray(holes[i], bool))[0] for i in chunk]
                filled = self._run(pimgs, pmasks, [seeds[i] for i in chunk])
                for k, i in enumerate(chunk):
                    h, w = holes[i].shape
                    res = np.asarray(images[i], np.uint8).copy()
                    hm = np.asarray(holes[i], bool)
                    res[hm] = filled[k, :h, :w][hm]
                    results[i] = res
        return results  # type: ignore[return-value]

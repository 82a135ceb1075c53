"""Train a tiny model with the project's own training code on random-dot scenes whose disparity is known,
and score it against the best constant of each held-out scene.

The scenes are built here, independently of the project's generators, from the one convention the project
relies on (``booster.data.sample``: ``x_right = x_left - disp``): a smooth random texture seen by the right
camera, a slanted background plane (random level, slope and direction) and a nearer fronto-parallel rectangle.
The training run is the real one: the scenes are written with ``StoreWriter``, trained by
``booster.train.loop.train_worker`` (BatchStream, the model's own supervision from ``booster.losses``,
AdamW + OneCycle, gradient clipping) and the model is read back from its final checkpoint with
``booster.models.checkpoint.load_checkpoint``, as a user would. Only the scoring is done here, in numpy.

Used by tests/models/test_learning.py (booster, stereobase) and the learning tests of test_psmnet.py,
test_cfnet.py and test_igev.py (through the names test_learning.py re-exports).
"""

from __future__ import annotations

import tempfile
from pathlib import Path

import cv2
import numpy as np

HEIGHT, WIDTH = 64, 128
RECT_H, RECT_W = 24, 28
MARGIN = 32  # texture columns left of the right view: what the left view's border shows (no partner there)
CROP = (64, 96)  # training crop (the project's random crop): a different window of each scene every epoch
TRAIN_SCENES = 128
VAL_SCENES = 8
#: peak rates of the OneCycle schedule (it decays linearly to ~0 by the last step, so the mean rate is about
#: half). Measured, crop 64x96, seed 0: at 5e-4 (StereoBase, L1 terms only) / 1e-3 (booster, with the
#: cross-entropy) and the paper's clip of 0.1, both were still near the constant plateau (~1.9 px) at step 200
#: (val EPE 1.36 / 1.69 px); at 2e-3, clip 1.0 and the cross-entropy for both, StereoBase reached 0.60 px by step
#: 240. CFNet: its paper's 1e-3. PSMNet and IGEV (tests/models/test_igev.py) at 2e-3 too: with the per-scene
#: baseline on these scenes, PSMNet at 1e-3 for 150 steps and IGEV at 5e-4 for 240 did not beat 0.85x of it
#: (IGEV 1.303 px against 1.487, 0.88x); at 2e-3, seed 0: PSMNet 0.846 px (0.57x), IGEV 0.776 px (0.52x)
LEARNING_RATES = {"stereobase": 2e-3, "booster": 2e-3, "psmnet": 2e-3, "cfnet": 1e-3}
#: LossConfig.init_ce_weight per model (0 when absent): the cross-entropy on the initial disparity distribution
#: (booster.losses.init_distribution_ce_per_sample) lets the refinement models leave the constant plateau early
#: (the booster with the L1 terms alone stayed on it for a whole run on one CPU: tests' history, 18 Dec)
INIT_CE_WEIGHTS = {"stereobase": 1.0, "booster": 1.0}
GRAD_CLIP = 1.0  # the paper's 0.1 slows these few steps of a tiny model (see LEARNING_RATES)
DEFAULT_STEPS = 240


def _texture(rng: np.random.Generator, h: int, w: int) -> np.ndarray:
    """(h, w, 3) float in [0, 255): uniform noise at half resolution, bilinearly upsampled (smooth enough to
    survive the 1/4 resolution of the cost volumes)."""
    coarse = rng.random((h // 2, w // 2, 3), dtype=np.float32) * 255
    return cv2.resize(coarse, (w, h), interpolation=cv2.INTER_LINEAR)


def random_dot_scene(rng: np.random.Generator, index: int, h: int = HEIGHT, w: int = WIDTH):
    """One ``StereoSample`` with exact disparity: ``left[y, x] = right[y, x - disp[y, x]]`` (linear
    interpolation between right-view pixels), ``valid`` where ``x - disp >= 0``.

    Background: ``b0 + s * t`` with ``b0 ~ U[7, 11]`` px, ``|s| ~ U[3, 8]`` px of random sign and ``t`` the
    position in [-0.5, 0.5] along x or y (random): no position prior predicts it, only matching does.
    Rectangle: 24x28 px, a whole number 3..6 px nearer than the background's nearest point under it, pasted
    into both views (the background it hides in the right view stays visible in the left: occlusion)."""
    from booster.data.sample import StereoSample

    world = _texture(rng, h, w + MARGIN)  # (h, w + MARGIN, 3): the right view is world[:, MARGIN:]
    b0, slope = rng.uniform(7, 11), rng.uniform(3, 8) * rng.choice([-1.0, 1.0])
    if rng.random() < 0.5:
        t = np.linspace(-0.5, 0.5, h)[:, None]
    else:
        t = np.linspace(-0.5, 0.5, w)[None, :]
    disp = np.broadcast_to(b0 + slope * t, (h, w)).astype(np.float64).copy()  # (h, w) px
    cols = np.arange(w + MARGIN, dtype=np.float64)
    src = MARGIN + np.arange(w)[None, :] - disp  # (h, w) world column each left pixel sees
    left = np.stack([np.stack([np.interp(src[y], cols, world[y, :, c]) for c in range(3)], axis=-1)
                     for y in range(h)])  # (h, w, 3)
    right = world[:, MARGIN:].copy()
    y0, x0 = int(rng.integers(8, h - RECT_H - 7)), int(rng.integers(28, w - RECT_W - 1))
    box = (slice(y0, y0 + RECT_H), slice(x0, x0 + RECT_W))
    fg = int(np.ceil(disp[box].max())) + int(rng.integers(3, 7))
    patch = _texture(rng, RECT_H, RECT_W)
    left[box] = patch
    right[y0:y0 + RECT_H, x0 - fg:x0 - fg + RECT_W] = patch
    disp[box] = fg
    valid = np.arange(w)[None, :] - disp >= 0  # (h, w): the left pixels whose partner is inside the right view

    def rgb8(a: np.ndarray) -> np.ndarray:
        return np.clip(np.rint(a), 0, 255).astype(np.uint8)

    return StereoSample(id=f"dots/{index:05d}", source="dots", left=rgb8(left), right=rgb8(right),
                        disp=disp.astype(np.float32), valid=valid).validate()


def scenes(seed: int, n: int) -> list:
    rng = np.random.default_rng(seed)
    return [random_dot_scene(rng, i) for i in range(n)]


def write_store(path: Path, samples: list) -> str:
    from booster.data.store import StoreWriter

    with StoreWriter(path, config_hash=f"random-dots-{len(samples)}", shard_size=64) as writer:
        for s in samples:
            writer.add(s)
    return str(path)


def per_scene_scores(pred: np.ndarray, samples: list) -> tuple[float, float]:
    """(mean over scenes of the EPE of ``pred`` (N, H, W), mean over scenes of the EPE of that scene's best
    constant: the median of its valid ground truth), both over each scene's valid pixels."""
    epe, best_constant = [], []
    for p, s in zip(pred, samples, strict=True):
        gt, m = s.disp[s.valid], s.valid
        epe.append(np.abs(p[m] - gt).mean())
        best_constant.append(np.abs(gt - np.median(gt)).mean())
    return float(np.mean(epe)), float(np.mean(best_constant))


def train_and_score(name: str, steps: int = DEFAULT_STEPS, seed: int = 0) -> tuple[float, float]:
    """Train the tiny ``name`` model ``steps`` steps (batch 2 of :data:`CROP` crops, 3 GRU iterations, its own
    loss) on :data:`TRAIN_SCENES` scenes through ``train_worker``; returns ``(EPE, best constant's EPE)`` on
    :data:`VAL_SCENES` held-out scenes, each a mean over scenes (:func:`per_scene_scores`). ``seed``: the
    scenes and the run (model init, sampler order). Deterministic on one torch thread."""
    import torch

    from booster.config import parse_config
    from booster.models.checkpoint import load_checkpoint
    from booster.train.config import TrainConfig
    from booster.train.loop import WorkerContext, train_worker

    held_out = scenes(10_000 + seed, VAL_SCENES)
    with tempfile.TemporaryDirectory(prefix="booster-learning-") as tmp:
        store = write_store(Path(tmp) / "train", scenes(seed, TRAIN_SCENES))
        cfg = parse_config(TrainConfig, dict(
            model={"name": name, "config": {"size": "tiny"}},
            stores=[{"path": store, "ratio": 1}],
            augment={"crop_size": CROP, "spatial_prob": 0.0, "color_prob": 0.0, "erase_prob": 0.0},
            batch_size=2, steps=steps, lr=LEARNING_RATES.get(name, 1e-3), grad_clip=GRAD_CLIP, iters=3, valid_iters=3,
            loss={"init_ce_weight": INIT_CE_WEIGHTS.get(name, 0.0)},
            checkpoint_every=steps, keep_checkpoints=1, num_workers=0, workers=1, seed=seed,
            output_dir=str(Path(tmp) / "out"), mlflow={"enabled": False}, progress=False,
        ), source="learning test config")
        final: list[str] = []
        train_worker(cfg, WorkerContext(checkpoint_root=str(Path(tmp) / "ckpt"),
                                        report=lambda metrics, path: final.append(path)))
        model = load_checkpoint(final[-1])
    left = torch.stack([torch.from_numpy(s.left).permute(2, 0, 1).float() for s in held_out])  # (N,3,H,W)
    right = torch.stack([torch.from_numpy(s.right).permute(2, 0, 1).float() for s in held_out])
    with torch.no_grad():
        pred = model(left, right, iters=3)["disp"][:, 0].numpy()  # (N, H, W) px
    return per_scene_scores(pred, held_out)

"""How hard DSSI pulls, and whether it helps: the evidence behind ``LossConfig.dssi_units`` and ``beta``.

1. **Gradient ratio** ``||d(beta L_DSSI)/d pred|| / ||d L_sparse/d pred||`` on sparse-labelled batches
   (procedural scenes, 5 % LiDAR-like labels from ``lidar_mask`` with none in the top ``--top-gap`` (0.3) of the
   rows, as above a KITTI-like LiDAR's field of view; the scenes' dense given mono), for the
   DSSI units ``mono`` (the paper's formula as written: squared units of the [0, 1] mono map) and
   ``disparity`` (that loss times sg(var(pred) / var(mono)): squared pixels, like L_sparse's pixels), at
   three predictions: an untrained ``small`` booster model, the ground truth plus 1 px of smooth noise, and
   the model after the sparse-only arm of the ablation.
2. **Ablation** on the same kind of data: the ``small`` booster model trained from scratch with sparse
   labels only (beta = 0) against sparse + DSSI (each unit, each beta), two seeds each, scored on held-out
   scenes over **all** pixels (labelled in training or not): dense EPE and the > 1 px / > 3 px rates, and the
   EPE of the top rows (above the LiDAR's field of view: no label there in training) and of the rows below,
   apart. The arm ``dense`` trains on the dense ground truth instead: the upper bound of any label completion.

The ablation arms share everything but the loss (same scenes, same model init and batch order per seed),
so the EPE ratio against the sparse-only arm of the same seed is the measure. A run is deterministic on one
machine, but not across CPUs: their float kernels differ in the last bits, and 200 steps from scratch turn
that into different models (docs/notes/train.md, "20 Dec").

    PYTHONPATH=$PWD .venv/bin/python benchmarks/dssi.py --arms sparse,dense,disparity:1,disparity:4 --threads 2
    PYTHONPATH=$PWD .venv/bin/python benchmarks/dssi.py --size tiny --arms sparse,dense,disparity:1,disparity:0.5
    PYTHONPATH=$PWD .venv/bin/python benchmarks/dssi.py --steps 60 --arms sparse,disparity:1
"""

from __future__ import annotations

import argparse
import time
from dataclasses import dataclass

import numpy as np
import torch

DENSITY = 0.05  # LiDAR-like: 5 % of the pixels labelled
ROW_SPACING = 4
TOP_GAP = 0.3  # rows above the LiDAR's vertical field of view (a KITTI / DrivingStereo frame: about 0.3)
ABLATION_STEPS = 200  # per run (the recorded ablation in docs/notes/train.md)


@dataclass(frozen=True)
class Arm:
    """One training recipe: ``beta == 0`` is sparse-only."""

    units: str
    beta: float

    @property
    def name(self) -> str:
        if self.units == "dense":
            return "dense gt (oracle)"
        return "sparse only" if self.beta == 0 else f"sparse + {self.beta:g} DSSI[{self.units}]"

    @classmethod
    def parse(cls, text: str) -> "Arm":
        """``sparse``, ``dense`` (the dense ground truth itself: the upper bound) or ``UNITS:BETA``
        (e.g. ``disparity:1``, ``mono:1``)."""
        if text == "sparse":
            return cls("disparity", 0.0)
        if text == "dense":
            return cls("dense", 0.0)
        units, _, beta = text.partition(":")
        return cls(units, float(beta or 1.0))


# ------------------------------------------------------------------------------------------ data
def make_batch(seeds: list[int], height: int = 64, width: int = 128, max_disp: float = 16.0,
               top_gap: float = TOP_GAP) -> dict[str, torch.Tensor]:
    """Procedural scenes as one batch: ``left``/``right`` (B,3,H,W) [0,255], ``gt`` (B,1,H,W) dense px,
    ``disp``/``valid`` (B,1,H,W) the 5 % LiDAR-like labels (0 / False elsewhere; none in the top
    ``top_gap`` of the rows), ``mono`` (B,1,H,W) the scene's dense given mono (normalised disparity,
    [0, 1]), ``dssi`` (B,) True."""
    from booster.data.procedural import ProceduralConfig, render_scene
    from booster.data.sparsify import lidar_mask
    from booster.data.torch_dataset import sample_to_item

    cfg = ProceduralConfig(height=height, width=width, max_disp=max_disp, min_objects=2, max_objects=6)
    items = []
    for s in seeds:
        sample = render_scene(s, cfg)
        item = sample_to_item(sample)
        keep = lidar_mask(sample.shape, DENSITY, ROW_SPACING, seed=10_007 * s + 1, top_gap=top_gap)
        item["gt"] = item["disp"]
        item["valid"] = torch.from_numpy(keep)[None].float()
        item["disp"] = item["gt"] * item["valid"]
        items.append(item)
    batch = {k: torch.stack([it[k] for it in items]) for k in ("left", "right", "gt", "disp", "valid", "mono")}
    batch["dssi"] = torch.ones(len(seeds), dtype=torch.bool)
    batch["has_mono"] = torch.ones(len(seeds), dtype=torch.bool)
    return batch


def take(batch: dict[str, torch.Tensor], idx) -> dict[str, torch.Tensor]:
    return {k: v[idx] for k, v in batch.items()}


# ------------------------------------------------------------------------------- gradient ratio
def grad_ratio(pred: torch.Tensor, batch: dict[str, torch.Tensor], units: str, beta: float = 1.0) -> float:
    """``||d(beta L_DSSI)/d pred|| / ||d L_sparse/d pred||`` at ``pred`` (B,1,H,W); both batch means as in training."""
    from booster.losses import dssi_loss_per_sample, sequence_loss_per_sample

    p = pred.detach().float().clone().requires_grad_(True)
    sparse = sequence_loss_per_sample({"disp": p}, batch["disp"], batch["valid"])["sequence"].mean()
    (g_sparse,) = torch.autograd.grad(sparse, p)
    p2 = pred.detach().float().clone().requires_grad_(True)
    dssi = beta * dssi_loss_per_sample(p2, batch["mono"], None, units=units)[0].mean()
    (g_dssi,) = torch.autograd.grad(dssi, p2)
    return float(g_dssi.norm() / g_sparse.norm().clamp_min(1e-30))


def noisy_gt(gt: torch.Tensor, sigma_px: float, seed: int) -> torch.Tensor:
    """gt + smooth noise of std ``sigma_px`` (white noise blurred 7x7, rescaled): a 'good' prediction."""
    g = torch.Generator().manual_seed(seed)
    n = torch.nn.functional.avg_pool2d(torch.randn(gt.shape, generator=g), 7, stride=1, padding=3)
    return gt + sigma_px * n / n.std()


# ------------------------------------------------------------------------------------- ablation
def build(seed: int, size: str = "small"):
    from booster.models.registry import build_model

    torch.manual_seed(seed)
    return build_model("booster", {"size": size})


def train_arm(arm: Arm, train: dict[str, torch.Tensor], seed: int, steps: int, batch_size: int = 2,
              lr: float = 1e-3, iters: int = 3, size: str = "small", init_state: dict | None = None):
    """Train a fresh ``size`` booster model (init and batch order from ``seed``) with ``arm``'s loss on the
    sparse-labelled ``train`` batch: AdamW (wd 0.05), gradient norm clipped at 1, linear warm-up 10 % then
    constant lr. ``init_state``: start from these weights (a warm start) instead of the seed's init.
    Returns the model (eval mode)."""
    from booster.losses import total_loss
    from booster.train.config import LossConfig

    model = build(seed, size)
    if init_state is not None:
        model.load_state_dict(init_state)
    model.train()
    if arm.units == "dense":  # the oracle: every pixel's ground truth, no DSSI
        train = {**train, "disp": train["gt"], "valid": torch.ones_like(train["gt"])}
    loss_cfg = LossConfig(beta=arm.beta, dssi_units="disparity" if arm.units == "dense" else arm.units)
    opt = torch.optim.AdamW(model.parameters(), lr=lr, weight_decay=0.05)
    warm = max(1, steps // 10)
    sched = torch.optim.lr_scheduler.LambdaLR(opt, lambda s: min(1.0, (s + 1) / warm))
    rng = np.random.default_rng(seed)
    n = train["left"].shape[0]
    order: list[int] = []
    for _ in range(steps):
        if len(order) < batch_size:
            order += rng.permutation(n).tolist()
        idx, order = order[:batch_size], order[batch_size:]
        b = take(train, idx)
        out = model(b["left"], b["right"], iters=iters)
        loss, _ = total_loss(out, b, loss_cfg)
        opt.zero_grad(set_to_none=True)
        loss.backward()
        torch.nn.utils.clip_grad_norm_(model.parameters(), 1.0)
        opt.step()
        sched.step()
    model.eval()
    return model


@torch.no_grad()
def predict(model, batch: dict[str, torch.Tensor], iters: int = 6, chunk: int = 4) -> torch.Tensor:
    preds = [model(batch["left"][i:i + chunk], batch["right"][i:i + chunk], iters=iters)["disp"]
             for i in range(0, batch["left"].shape[0], chunk)]
    return torch.cat(preds)


def dense_scores(pred: torch.Tensor, gt: torch.Tensor, top_gap: float = 0.0) -> dict[str, float]:
    """Over every pixel of every scene (procedural ground truth is dense): EPE px, > 1 px and > 3 px rates %;
    and the EPE of the rows above the LiDAR's field of view (``epe_gap``: the top ``top_gap`` of the rows, as
    ``lidar_mask`` cuts them; NaN without a gap) and of the rows inside it (``epe_fov``)."""
    err = (pred - gt).abs()  # (B, 1, H, W)
    first = int(np.ceil(top_gap * gt.shape[-2]))  # lidar_mask's first row inside the field of view
    return {"epe": float(err.mean()), "d1": 100 * float((err > 1).float().mean()),
            "d3": 100 * float((err > 3).float().mean()),
            "epe_gap": float(err[..., :first, :].mean()) if first else float("nan"),
            "epe_fov": float(err[..., first:, :].mean())}


def run_ablation(arms: list[Arm], seeds: list[int], steps: int, n_train: int = 24, n_test: int = 8,
                 size: str = "small", height: int = 64, width: int = 128, warm_start: int = 0,
                 top_gap: float = TOP_GAP, log=print) -> list[dict]:
    """Every arm x seed -> rows ``{arm, seed, epe, d1, d3, epe_ratio (vs the sparse-only arm of that seed),
    seconds, model}``; the first arm should be sparse-only (beta 0) for the ratios.

    ``warm_start`` > 0: each seed's model is first trained that many steps on *dense* ground truth of other
    procedural scenes (a SceneFlow stand-in, no DSSI), and every arm fine-tunes from those weights: the
    regime in which the paper applies DSSI (a model that already matches, meeting sparse real data)."""
    import copy

    train = make_batch(list(range(n_train)), height, width, top_gap=top_gap)
    test = make_batch(list(range(100_000, 100_000 + n_test)), height, width, top_gap=top_gap)
    dense = None
    if warm_start:
        dense = make_batch(list(range(50_000, 50_000 + n_train)), height, width)
        dense["disp"], dense["valid"] = dense["gt"], torch.ones_like(dense["gt"])
        dense["dssi"] = torch.zeros_like(dense["dssi"])
    rows = []
    for seed in seeds:
        base, base_gap, init = None, None, None
        if warm_start:
            t = time.perf_counter()
            init = copy.deepcopy(train_arm(Arm("disparity", 0.0), dense, seed, warm_start, size=size).state_dict())
            log(f"  seed {seed}  warm start: {warm_start} dense steps ({time.perf_counter() - t:.0f} s)")
        for arm in arms:
            t = time.perf_counter()
            model = train_arm(arm, train, seed, steps, size=size, init_state=init)
            scores = dense_scores(predict(model, test), test["gt"], top_gap)
            if arm.beta == 0 and arm.units != "dense" and base is None:
                base, base_gap = scores["epe"], scores["epe_gap"]
            row = {"arm": arm.name, "units": arm.units, "beta": arm.beta, "seed": seed, **scores,
                   "epe_ratio": scores["epe"] / base if base else float("nan"),
                   "gap_ratio": scores["epe_gap"] / base_gap if base else float("nan"),
                   "seconds": time.perf_counter() - t, "model": model}
            log(f"  seed {seed}  {arm.name:<28} dense EPE {scores['epe']:.3f} px  >1px {scores['d1']:5.1f} %  "
                f">3px {scores['d3']:5.1f} %  EPE above / inside the LiDAR's view {scores['epe_gap']:.3f} / "
                f"{scores['epe_fov']:.3f} px  ({row['seconds']:.0f} s)")
            rows.append(row)
    return rows


# ------------------------------------------------------------------------------------------ main
def ratio_table(models: dict[str, torch.nn.Module | None], batch: dict[str, torch.Tensor],
                betas: list[float]) -> list[dict]:
    """Gradient ratios for each prediction source x units x beta."""
    preds = {name: (noisy_gt(batch["gt"], 1.0, 0) if m is None else predict(m, batch)) for name, m in models.items()}
    return [{"prediction": name, "units": u, "beta": b, "ratio": grad_ratio(p, batch, u, b)}
            for name, p in preds.items() for u in ("mono", "disparity") for b in betas]


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--steps", type=int, default=ABLATION_STEPS, help="training steps per ablation run")
    ap.add_argument("--seeds", default="0,1")
    ap.add_argument("--arms", default="sparse,disparity:1,disparity:4",
                    help="comma list: sparse | UNITS:BETA")
    ap.add_argument("--size", default="small", choices=["tiny", "small"])
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--warm-start", type=int, default=0, help="dense (SceneFlow-like) steps before the arms fine-tune")
    ap.add_argument("--top-gap", type=float, default=TOP_GAP, help="unlabelled top fraction of the rows (0: uniform)")
    ap.add_argument("--train-scenes", type=int, default=24)
    ap.add_argument("--test-scenes", type=int, default=8)
    args = ap.parse_args(argv)
    torch.set_num_threads(args.threads)
    arms = [Arm.parse(a) for a in args.arms.split(",")]
    seeds = [int(s) for s in args.seeds.split(",")]
    print(f"DSSI benchmark: booster '{args.size}', 64x128 procedural scenes, {DENSITY:.0%} LiDAR-like labels "
          f"(none in the top {args.top_gap:.0%} of the rows), "
          f"dense given mono; torch threads {args.threads} (machine shared: times are indicative only)")

    print(f"\nablation: {args.steps} steps, batch 2, {len(seeds)} seeds; held-out dense scores over all pixels")
    rows = run_ablation(arms, seeds, args.steps, n_train=args.train_scenes, n_test=args.test_scenes, size=args.size,
                        warm_start=args.warm_start, top_gap=args.top_gap)

    probe = make_batch(list(range(4)), top_gap=args.top_gap)  # sparse-labelled training scenes
    sparse_model = next(r["model"] for r in rows if r["beta"] == 0 and r["units"] != "dense" and r["seed"] == seeds[0])
    models = {"untrained model": build(seeds[0], args.size).eval(), "gt + 1 px smooth noise": None,
              f"sparse-only model ({args.steps} steps)": sparse_model}
    table = ratio_table(models, probe, sorted({1.0} | {a.beta for a in arms if a.beta > 0}))
    print("\ngradient ratio ||d(beta L_DSSI)/d pred|| / ||d L_sparse/d pred|| (4 sparse-labelled scenes)")
    print(f"| {'prediction':<28} | {'units':<9} | {'beta':>4} | {'ratio':>9} |")
    print(f"|{'-' * 30}|{'-' * 11}|{'-' * 6}|{'-' * 11}|")
    for r in table:
        print(f"| {r['prediction']:<28} | {r['units']:<9} | {r['beta']:>4g} | {r['ratio']:>9.2e} |")

    print("\nablation (dense EPE over all held-out pixels; ratio = EPE / sparse-only EPE of the same seed)")
    print(f"| {'arm':<28} | " + " | ".join(f"seed {s} EPE | ratio" for s in seeds) + " | mean >3px % |")
    print(f"|{'-' * 30}|" + "".join(f"{'-' * 13}|{'-' * 7}|" for _ in seeds) + f"{'-' * 13}|")
    for arm in arms:
        rs = [r for r in rows if r["arm"] == arm.name]
        cells = " | ".join(f"{r['epe']:>11.3f} | {r['epe_ratio']:.3f}" for r in rs)
        print(f"| {arm.name:<28} | {cells} | {np.mean([r['d3'] for r in rs]):>11.1f} |")

    if args.top_gap > 0:
        print(f"\nthe same runs, EPE of the top {args.top_gap:.0%} of the rows (no LiDAR label there in training) / "
              "of the rows below; ratio = top-rows EPE / sparse-only top-rows EPE of the same seed")
        print(f"| {'arm':<28} | " + " | ".join(f"seed {s} top / below | ratio" for s in seeds) + " |")
        print(f"|{'-' * 30}|" + "".join(f"{'-' * 21}|{'-' * 7}|" for _ in seeds))
        for arm in arms:
            rs = [r for r in rows if r["arm"] == arm.name]
            cells = " | ".join(f"{r['epe_gap']:>8.3f} / {r['epe_fov']:>8.3f} | {r['gap_ratio']:.3f}" for r in rs)
            print(f"| {arm.name:<28} | {cells} |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

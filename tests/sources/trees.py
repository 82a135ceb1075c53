"""Builders of tiny fake dataset trees in the public releases' layouts (8x12 images)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from booster.io import write_disparity_png, write_image, write_pfm

H, W = 8, 12


def rgb(seed: int) -> np.ndarray:
    return np.random.default_rng(seed).integers(0, 256, (H, W, 3), dtype=np.uint8)


def smooth(seed: int) -> np.ndarray:
    """(H, W, 3) uint8: a per-seed colour plus a gentle ramp, so JPEG keeps it within a few levels."""
    base = np.random.default_rng(seed).integers(40, 200, 3)
    ramp = np.linspace(0, 20, W)[None, :, None]
    return np.broadcast_to(base + ramp, (H, W, 3)).round().astype(np.uint8)


def gray(seed: int) -> np.ndarray:
    return np.random.default_rng(seed).integers(0, 256, (H, W), dtype=np.uint8)


def sparse_disp(seed: int, scale: float = 256.0, density: float = 0.5) -> np.ndarray:
    """(H, W) float32 disparity with ~density valid pixels, values exactly representable at ``scale``."""
    rng = np.random.default_rng(seed)
    raw = rng.integers(1, 60 * int(scale), (H, W)).astype(np.float32)
    raw[rng.random((H, W)) > density] = 0
    return raw / np.float32(scale)


def put_image(path: Path, arr: np.ndarray) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    return write_image(path, arr)


def put_png_disp(path: Path, disp: np.ndarray, scale: float = 256.0) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    return write_disparity_png(path, disp, scale)


def put_pfm(path: Path, arr: np.ndarray) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    return write_pfm(path, arr)


def kitti_tree(root: Path, year: int, frames: list[int]) -> dict[str, dict[str, np.ndarray]]:
    """training/{colored_0|image_2}/..._10.png and _11.png, right images, disp_occ/disp_noc PNGs; testing/."""
    names = {
        2012: ("colored_0", "colored_1", "disp_occ", "disp_noc"),
        2015: ("image_2", "image_3", "disp_occ_0", "disp_noc_0"),
    }[year]
    li, ri, occ_d, noc_d = names
    truth = {}
    for i in frames:
        stem = f"{i:06d}_10"
        left, right = rgb(i), rgb(1000 + i)
        occ = sparse_disp(i)
        noc = occ.copy()
        noc[:, : W // 3] = 0  # drop the occluded strip: noc ⊂ occ
        put_image(root / "training" / li / f"{stem}.png", left)
        put_image(root / "training" / ri / f"{stem}.png", right)
        put_image(root / "training" / li / f"{i:06d}_11.png", rgb(5000 + i))  # no GT: must be skipped
        put_png_disp(root / "training" / occ_d / f"{stem}.png", occ)
        put_png_disp(root / "training" / noc_d / f"{stem}.png", noc)
        put_image(root / "testing" / li / f"{stem}.png", left)
        put_image(root / "testing" / ri / f"{stem}.png", right)
        truth[stem] = {"left": left, "right": right, "occ": occ, "noc": noc}
    return truth


def eth3d_tree(root: Path, scenes: list[str], gt_in_scene_dir: bool = False) -> dict[str, dict[str, np.ndarray]]:
    """two_view_training/<scene>/im0.png, im1.png (gray) + two_view_training_gt/<scene>/disp0GT.pfm, mask0nocc.png."""
    truth = {}
    for k, s in enumerate(scenes):
        left, right = gray(k), gray(100 + k)
        d = sparse_disp(k, density=0.7)
        d_file = d.copy()
        d_file[d == 0] = np.inf  # ETH3D marks no-GT pixels with inf
        mask = np.where(d > 0, 255, 0).astype(np.uint8)
        mask[:, :3] = 0  # occluded strip
        scene = root / "two_view_training" / s
        put_image(scene / "im0.png", left)
        put_image(scene / "im1.png", right)
        (scene / "calib.txt").write_text("cam0=[1 0 0; 0 1 0; 0 0 1]\n")
        gt = scene if gt_in_scene_dir else root / "two_view_training_gt" / s
        put_pfm(gt / "disp0GT.pfm", d_file)
        put_image(gt / "mask0nocc.png", mask)
        put_image(root / "two_view_test" / f"test_{s}" / "im0.png", left)
        put_image(root / "two_view_test" / f"test_{s}" / "im1.png", right)
        truth[s] = {"left": left, "right": right, "disp": d, "mask": mask}
    return truth


def middlebury_tree(root: Path, res: str, scenes: list[str]) -> dict[str, dict[str, np.ndarray]]:
    """MiddEval3/training<res>/<scene>/im0.png, im1.png, disp0GT.pfm (inf = unknown), mask0nocc.png (255/128/0)."""
    truth = {}
    for k, s in enumerate(scenes):
        left, right = rgb(10 + k), rgb(200 + k)
        d = sparse_disp(50 + k, density=0.9)
        d_file = d.copy()
        d_file[d == 0] = np.inf
        mask = np.where(d > 0, 255, 0).astype(np.uint8)
        mask[:2, :] = np.where(d[:2, :] > 0, 128, 0)  # occluded rows
        sd = root / "MiddEval3" / f"training{res}" / s
        put_image(sd / "im0.png", left)
        put_image(sd / "im1.png", right)
        put_pfm(sd / "disp0GT.pfm", d_file)
        put_image(sd / "mask0nocc.png", mask)
        truth[s] = {"left": left, "right": right, "disp": d, "mask": mask}
    return truth


def drivingstereo_train_tree(root: Path, seqs: dict[str, int]) -> dict[str, dict[str, np.ndarray]]:
    """train-left-image/<seq>/<seq>_<t>.jpg, train-right-image/..., train-disparity-map/<seq>/<seq>_<t>.png."""
    truth = {}
    k = 0
    for seq, n in seqs.items():
        for t in range(n):
            name = f"{seq}_{seq}-{t:03d}"
            left, right = smooth(300 + k), smooth(400 + k)  # stored as JPEG
            d = sparse_disp(500 + k, scale=256.0, density=0.3)
            put_image(root / "train-left-image" / seq / f"{name}.jpg", left)
            put_image(root / "train-right-image" / seq / f"{name}.jpg", right)
            put_png_disp(root / "train-disparity-map" / seq / f"{name}.png", d, 256.0)
            truth[f"{seq}/{name}"] = {"left": left, "right": right, "disp": d}
            k += 1
    return truth


def drivingstereo_test_full_tree(root: Path, seq: str, n: int) -> dict[str, np.ndarray]:
    """test-*/{left-image,right-image,disparity-map}-full-size/<seq>/..., disparity at scale 128."""
    truth = {}
    for t in range(n):
        name = f"{seq}_{t:03d}"
        d = sparse_disp(700 + t, scale=128.0, density=0.3)
        put_image(root / "test-left-image" / "left-image-full-size" / seq / f"{name}.png", rgb(600 + t))
        put_image(root / "test-right-image" / "right-image-full-size" / seq / f"{name}.png", rgb(650 + t))
        put_png_disp(root / "test-disparity-map" / "disparity-map-full-size" / seq / f"{name}.png", d, 128.0)
        truth[f"{seq}/{name}"] = d
    return truth


def drivingstereo_weather_tree(root: Path, weather: str, n: int) -> dict[str, np.ndarray]:
    """<weather>/left-image-half-size/<frame>.jpg, right-image-half-size/, disparity-map-half-size/<frame>.png."""
    truth = {}
    for t in range(n):
        name = f"2018-10-25-07-37-26_2018-10-25-07-40-{t:02d}-000"
        d = sparse_disp(800 + t, density=0.4)
        put_image(root / weather / "left-image-half-size" / f"{name}.jpg", rgb(810 + t))
        put_image(root / weather / "right-image-half-size" / f"{name}.jpg", rgb(820 + t))
        put_png_disp(root / weather / "disparity-map-half-size" / f"{name}.png", d)
        truth[name] = d
    return truth


def dense_disp(seed: int) -> np.ndarray:
    return np.random.default_rng(seed).uniform(0.5, 80.0, (H, W)).astype(np.float32)


def sceneflow_tree(root: Path, frames: str = "finalpass") -> dict[str, np.ndarray]:
    """FlyingThings3D TRAIN/TEST A/B, Monkaa scene, Driving nested folders; returns id-key -> disparity."""
    rels = [
        ("FlyingThings3D", "TRAIN/A/0000", "0006"),
        ("FlyingThings3D", "TRAIN/A/0000", "0007"),
        ("FlyingThings3D", "TRAIN/B/0001", "0006"),
        ("FlyingThings3D", "TEST/C/0002", "0010"),
        ("Monkaa", "a_rain_of_stones_x2", "0000"),
        ("Monkaa", "eating_x2", "0001"),
        ("Driving", "15mm_focallength/scene_backwards/fast", "0001"),
    ]
    truth = {}
    for k, (subset, mid, frame) in enumerate(rels):
        s = root / subset
        d = dense_disp(900 + k)
        put_image(s / f"frames_{frames}" / mid / "left" / f"{frame}.png", rgb(910 + k))
        put_image(s / f"frames_{frames}" / mid / "right" / f"{frame}.png", rgb(920 + k))
        put_pfm(s / "disparity" / mid / "left" / f"{frame}.pfm", d)
        put_pfm(s / "disparity" / mid / "right" / f"{frame}.pfm", d + 1)  # right-view GT exists, unused
        truth[f"{subset.lower()}/{frames}/{mid}/{frame}"] = d
    return truth

"""`booster predict LEFT [RIGHT] (--checkpoint CKPT | --onnx FILE) --out DIR`: disparity, and with a
calibration metric depth and point clouds, for one pair or a folder of pairs."""

from __future__ import annotations

import argparse
import sys
from collections import defaultdict

NAME = "predict"
HELP = "predict disparity (and metric depth / point clouds) for stereo pairs with a checkpoint or ONNX graph"
DESCRIPTION = (
    "Writes, per pair, NAME.pfm (float disparity in px), NAME.png (16-bit, value = disparity x 256, "
    "0 = invalid; larger disparities are clipped to 255.99) and NAME_color.png (colourised, with a colour bar). "
    "With a calibration (--calib, or --focal and --baseline) also NAME_depth.pfm (metres, 0 = invalid) and "
    "NAME_depth.png (16-bit millimetres, 0 = invalid or beyond 65.535 m), and with --ply NAME.ply (binary, "
    "coloured points of the valid pixels, metres, camera frame x right / y down / z forward). "
    "LEFT and RIGHT are two image files or two folders paired by file name; LEFT alone is a folder in a "
    "detected layout: KITTI (image_2/ + image_3/), Middlebury/ETH3D scenes (im0/im1), or NAME_left/NAME_right "
    "(NAME_L/NAME_R) images. Files without a partner, or ambiguous ones, are named in a warning."
)
PNG_MAX = 65535 / 256.0


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("left", help="left image, a folder of left images, or one folder in a detected pair layout")
    p.add_argument("right", nargs="?", default=None,
                   help="right image, or a folder of right images with the same file names (omit for a layout folder)")
    src = p.add_mutually_exclusive_group(required=True)
    src.add_argument("--checkpoint", help="checkpoint folder (model.safetensors + model.json)")
    src.add_argument("--onnx", help="ONNX graph written by `booster export`, run with onnxruntime")
    p.add_argument("--out", required=True, help="output folder (created; a local path, s3://... or gs://...)")
    p.add_argument("--iters", type=int, default=None,
                   help="refinement iterations (default: the model's test_iters; an ONNX graph has its own)")
    p.add_argument("--scale", type=float, default=1.0,
                   help="inference scale in (0, 1]: run the model on the pair resized by it and return the disparity "
                        "at full size, in full-size pixels (for disparities beyond the model's training range)")
    p.add_argument("--left-right-check", type=float, default=None, metavar="PX",
                   help="also predict the right view's disparity (the mirrored pair) and give left pixels that "
                        "disagree with it by more than PX the background's disparity (occlusions; twice the "
                        "inference; default off)")
    p.add_argument("--device", default="auto",
                   help="auto (default: CUDA when present, else CPU), cpu, cuda or cuda:N; with --onnx, cuda is "
                        "onnxruntime's CUDA provider")
    p.add_argument("--half", action="store_true",
                   help="reduced precision: float16 autocast on CUDA, bfloat16 on a CPU that supports it")
    p.add_argument("--batch-size", type=int, default=4, help="pairs of the same size predicted together (default 4)")
    cal = p.add_argument_group("metric depth")
    cal.add_argument("--calib", help="calibration file: Middlebury calib.txt, KITTI calib_cam_to_cam.txt or P2/P3 "
                                     "calib, or JSON/YAML with fx, fy, cx, cy, baseline [m] (, doffs [px])")
    cal.add_argument("--focal", type=float, help="focal length in px (instead of --calib; needs --baseline)")
    cal.add_argument("--baseline", type=float, help="baseline in metres (with --focal)")
    cal.add_argument("--cx", type=float, help="principal point x in px (with --focal; default: image centre)")
    cal.add_argument("--cy", type=float, help="principal point y in px (with --focal; default: image centre)")
    cal.add_argument("--doffs", type=float, default=0.0, help="cx_right - cx_left in px (with --focal; default 0)")
    cal.add_argument("--ply", action="store_true", help="also write a coloured binary PLY point cloud per pair")


def calibration_source(args: argparse.Namespace):
    """A function (H, W) -> StereoCalibration, or None when no depth was asked for; bad flags -> UserError."""
    from booster.api import calibration_at
    from booster.errors import UserError
    from booster.io.calibration import read_calibration

    flags = [f"--{n}" for n in ("focal", "baseline", "cx", "cy") if getattr(args, n) is not None]
    if args.doffs:
        flags.append("--doffs")
    if args.calib and flags:
        raise UserError(f"give either --calib or --focal/--baseline, not both (got --calib and {', '.join(flags)})")
    if args.calib:
        calib = read_calibration(args.calib)
        return lambda h, w: calib
    if flags:
        if args.focal is None or args.baseline is None:
            raise UserError("metric depth from flags needs both --focal PX and --baseline M")
        values = dict(fx=args.focal, fy=args.focal, cx=args.cx, cy=args.cy, baseline=args.baseline, doffs=args.doffs)
        calibration_at(values, 64, 64)  # refuse bad values before any prediction
        return lambda h, w: calibration_at(values, h, w)
    if args.ply:
        raise UserError("--ply needs a calibration: --calib FILE, or --focal PX --baseline M")
    return None


def make_predictor(args: argparse.Namespace):
    """The :class:`booster.api.StereoPredictor` of ``--checkpoint`` / ``--onnx`` with the flags applied."""
    from booster.api import load_model
    from booster.errors import UserError

    if args.batch_size < 1:
        raise UserError(f"--batch-size must be >= 1 (got {args.batch_size})")
    return load_model(args.onnx or args.checkpoint, device=args.device, iters=args.iters, half=args.half,
                      scale=args.scale, left_right_check=args.left_right_check, batch_size=args.batch_size)


def run(args: argparse.Namespace) -> int:
    from booster.errors import UserError
    from booster.io.pairs import find_pairs
    from booster.workflow.staging import local_output

    if args.batch_size < 1:
        raise UserError(f"--batch-size must be >= 1 (got {args.batch_size})")
    calib_at = calibration_source(args)
    scan = find_pairs(args.left, args.right)
    for w in scan.warnings:
        print(f"booster predict: warning: {w}", file=sys.stderr)
    predictor = make_predictor(args)
    label = predictor.label  # "torch cpu", "onnx model.onnx cuda", ...: the device --device auto resolved to
    with local_output(args.out) as out:  # the folder itself; for a URI a temporary one, uploaded when all is done
        stats = _predict_into(out, args, scan, predictor, calib_at, label)
    extras = []
    if stats["clipped"]:
        extras.append(f"{stats['clipped']} clipped to {PNG_MAX:.2f} px in the 16-bit PNG")
    if calib_at is not None:
        extras.append("metric depth" + (f", {stats['points']} points in PLY" if args.ply else ""))
    if stats["far"]:
        extras.append(f"{stats['far']} depth pixels beyond 65.535 m written as 0 in the mm PNG")
    print(f"wrote {len(scan.pairs)} disparity map(s) to {args.out} [{scan.layout}, {label}]"
          + (f" ({'; '.join(extras)})" if extras else ""))
    return 0


def _predict_into(out, args: argparse.Namespace, scan, predictor, calib_at, label: str) -> dict[str, int]:
    """Predict every pair of ``scan`` and write its files into the local folder ``out`` (a ``pathlib.Path``);
    the counts the summary line reports."""
    import numpy as np
    from tqdm import tqdm

    from booster.errors import UserError
    from booster.io import read_image, write_disparity_png, write_pfm
    from booster.io.depth import write_depth_png_mm
    from booster.io.pointcloud import write_ply
    from booster.viz import save_disparity_with_colorbar

    stats = {"clipped": 0, "far": 0, "points": 0}

    def write(name: str, left: np.ndarray, disp: np.ndarray) -> None:
        write_pfm(out / f"{name}.pfm", disp)
        if np.nanmax(disp) > PNG_MAX:
            stats["clipped"] += 1
        write_disparity_png(out / f"{name}.png", np.minimum(disp, PNG_MAX))
        save_disparity_with_colorbar(out / f"{name}_color.png", disp, title=f"{name}: disparity [px]")
        if calib_at is None:
            return
        calib = calib_at(*disp.shape)
        depth = predictor.to_depth(disp, calib)  # (H, W) metres, NaN invalid
        write_pfm(out / f"{name}_depth.pfm", np.nan_to_num(depth, nan=0.0))
        stats["far"] += write_depth_png_mm(out / f"{name}_depth.png", depth)
        if args.ply:
            pts, colors = predictor.to_pointcloud(disp, calib, left)
            write_ply(out / f"{name}.ply", pts, colors)
            stats["points"] += len(pts)

    pending: dict[tuple, list] = defaultdict(list)  # image shape -> [(name, left, right)], same-size batches

    def flush(shape: tuple) -> None:
        group = pending.pop(shape)
        disps = predictor.predict_batch(np.stack([g[1] for g in group]), np.stack([g[2] for g in group]))  # (B,H,W)
        for (name, left, _), disp in zip(group, disps):
            write(name, left, disp)

    with tqdm(total=len(scan.pairs), desc=f"predict ({label})", unit="pair", disable=len(scan.pairs) < 2) as bar:
        for pair in scan.pairs:
            left, right = read_image(pair.left), read_image(pair.right)
            if left.shape != right.shape:
                raise UserError(f"{pair.left} and {pair.right} differ in size: {left.shape[:2]} vs {right.shape[:2]}")
            pending[left.shape].append((pair.name, left, right))
            if len(pending[left.shape]) >= args.batch_size:
                n = len(pending[left.shape])
                flush(left.shape)
                bar.update(n)
        for shape in list(pending):
            n = len(pending[shape])
            flush(shape)
            bar.update(n)
    return stats

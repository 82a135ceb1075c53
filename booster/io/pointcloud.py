"""Coloured point clouds from metric depth: back-projection through the left camera, binary PLY.

Camera frame (OpenCV convention): x right, y down, z forward, metres; pixel (u, v) at depth Z is
``X = (u - cx) Z / fx``, ``Y = (v - cy) Z / fy``. Only pixels with finite positive depth become points.
"""

from __future__ import annotations

import os

import numpy as np

from booster import storage
from booster.io._files import check_writable_location
from booster.io.calibration import StereoCalibration


def backproject(depth_m: np.ndarray, calib: StereoCalibration,
                image: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray | None]:
    """depth (H, W) metres [+ uint8 RGB image (H, W, 3)] -> points (N, 3) float32 metres and colours
    (N, 3) uint8 (or None), for the N valid pixels in row-major order."""
    h, w = depth_m.shape
    v, u = np.mgrid[0:h, 0:w]
    ok = np.isfinite(depth_m) & (depth_m > 0)
    z = depth_m[ok].astype(np.float64)
    x = (u[ok] - calib.cx) * z / calib.fx
    y = (v[ok] - calib.cy) * z / calib.fy
    points = np.stack([x, y, z], axis=1).astype(np.float32)
    colors = None
    if image is not None:
        if image.shape[:2] != depth_m.shape:
            raise ValueError(f"image {image.shape[:2]} and depth {depth_m.shape} differ in size")
        colors = np.ascontiguousarray(image[ok][:, :3]).astype(np.uint8)
    return points, colors


def write_ply(path: str | os.PathLike, points: np.ndarray, colors: np.ndarray | None = None) -> os.PathLike | str:
    """Binary little-endian PLY: ``vertex`` elements with float x, y, z [and uchar red, green, blue]; written whole
    or not at all (``storage.write_bytes``). Returns the local Path, or the URI of a remote file."""
    p = check_writable_location(path)
    pts = np.asarray(points, dtype="<f4").reshape(-1, 3)
    fields = [("x", "<f4"), ("y", "<f4"), ("z", "<f4")]
    props = ["property float x", "property float y", "property float z"]
    if colors is not None:
        if len(colors) != len(pts):
            raise ValueError(f"{len(colors)} colours for {len(pts)} points")
        fields += [("red", "u1"), ("green", "u1"), ("blue", "u1")]
        props += ["property uchar red", "property uchar green", "property uchar blue"]
    rec = np.empty(len(pts), dtype=fields)
    rec["x"], rec["y"], rec["z"] = pts[:, 0], pts[:, 1], pts[:, 2]
    if colors is not None:
        c = np.asarray(colors, dtype=np.uint8).reshape(-1, 3)
        rec["red"], rec["green"], rec["blue"] = c[:, 0], c[:, 1], c[:, 2]
    header = "\n".join(["ply", "format binary_little_endian 1.0", "comment written by booster predict",
                        f"element vertex {len(pts)}", *props, "end_header"]) + "\n"
    storage.write_bytes(p, header.encode("ascii") + rec.tobytes())
    return storage.local_or_uri(p)

"""Render the motorcycle pair's point cloud (docs/img/motorcycle_pointcloud.png).

    .venv/bin/python scripts/motorcycle_pointcloud.py [--out docs/img/motorcycle_pointcloud.png]

Disparity: scikit-image's ground truth for the down-sampled Middlebury motorcycle pair (a trained model's
output goes through the same path). Calibration: the one scikit-image documents for these images.
Path: disparity -> booster.io.depth.depth_from_disparity -> booster.io.pointcloud.backproject ->
write_ply -> the PLY is read back from disk and drawn with matplotlib from an oblique and a side view.
"""

from __future__ import annotations

import argparse
import tempfile
from pathlib import Path

import numpy as np


def read_ply_xyzrgb(path: Path) -> tuple[np.ndarray, np.ndarray]:
    """Binary little-endian PLY with float x,y,z + uchar r,g,b (what write_ply writes)."""
    data = path.read_bytes()
    end = data.index(b"end_header\n") + len(b"end_header\n")
    rec = np.frombuffer(data[end:], dtype=[("p", "<f4", 3), ("c", "u1", 3)])
    return rec["p"], rec["c"]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="docs/img/motorcycle_pointcloud.png")
    ap.add_argument("--points", type=int, default=60000, help="points drawn (a random subset)")
    args = ap.parse_args()

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from skimage.data import stereo_motorcycle

    from booster.io.calibration import StereoCalibration
    from booster.io.depth import depth_from_disparity
    from booster.io.pointcloud import backproject, write_ply

    left, _, disp = stereo_motorcycle()
    calib = StereoCalibration(fx=994.978, fy=994.978, cx=311.193, cy=254.877, baseline=0.193001, doffs=31.086)
    depth = depth_from_disparity(disp, calib)
    with tempfile.TemporaryDirectory() as tmp:
        ply = write_ply(Path(tmp) / "motorcycle.ply", *backproject(depth, calib, left))
        pts, col = read_ply_xyzrgb(ply)
    rng = np.random.default_rng(0)
    pick = rng.choice(len(pts), size=min(args.points, len(pts)), replace=False)
    p, c = pts[pick], col[pick] / 255.0
    fig = plt.figure(figsize=(15, 5.5))
    grid = fig.add_gridspec(1, 3, width_ratios=[1, 1.4, 1])
    ax0 = fig.add_subplot(grid[0])
    ax0.imshow(left)
    ax0.set_title("left view (741x500)")
    ax0.axis("off")
    ax = fig.add_subplot(grid[1], projection="3d")
    # camera frame x right, y down, z forward -> plot (x, z, -y): up is up, depth goes into the picture
    ax.scatter(p[:, 0], p[:, 2], -p[:, 1], c=c, s=0.4, linewidths=0)
    ax.view_init(elev=18, azim=-58)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("z (depth) [m]")
    ax.set_zlabel("up [m]")
    ax.set_box_aspect((np.ptp(p[:, 0]), np.ptp(p[:, 2]), np.ptp(p[:, 1])))
    ax.set_title("oblique view")
    ax2 = fig.add_subplot(grid[2])
    ax2.scatter(p[:, 2], -p[:, 1], c=c, s=0.3, linewidths=0)
    ax2.set_aspect("equal")
    ax2.set_xlabel("z (depth) [m]")
    ax2.set_ylabel("up [m]")
    ax2.set_title("side view (camera on the left)")
    fig.suptitle(f"motorcycle point cloud: {len(pts)} valid pixels -> binary PLY, f=994.978 px, B=193.001 mm, "
                 f"doffs=31.086 px; depth {np.nanmin(depth):.2f}-{np.nanmax(depth):.2f} m")
    fig.tight_layout()
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=110)
    print(f"wrote {out} ({len(pts)} points, {len(pick)} drawn)")


if __name__ == "__main__":
    main()

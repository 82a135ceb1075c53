"""scikit-image's Middlebury motorcycle pair (down-sampled x4) and the calibration it documents for it."""

from __future__ import annotations

# skimage.data.stereo_motorcycle docstring: focal length, principal point, doffs ("principal point dx"), baseline.
FOCAL_PX = 994.978
CX_PX = 311.193
CY_PX = 254.877
DOFFS_PX = 31.086
BASELINE_MM = 193.001


def calib_txt() -> str:
    """The calibration as a Middlebury calib.txt (cam1's cx = cam0's cx + doffs)."""
    k0 = f"[{FOCAL_PX} 0 {CX_PX}; 0 {FOCAL_PX} {CY_PX}; 0 0 1]"
    k1 = f"[{FOCAL_PX} 0 {CX_PX + DOFFS_PX:.3f}; 0 {FOCAL_PX} {CY_PX}; 0 0 1]"
    return (f"cam0={k0}\ncam1={k1}\ndoffs={DOFFS_PX}\nbaseline={BASELINE_MM}\nwidth=741\nheight=500\n"
            "ndisp=70\nisint=0\nvmin=7\nvmax=62\n")


def pair():
    """(left, right, ground-truth disparity) uint8 (500, 741, 3) x2 and float32 (500, 741), inf = unknown."""
    from skimage.data import stereo_motorcycle

    return stereo_motorcycle()

"""depth = f·B/(d + doffs) on known pixels, the millimetre PNG, and the binary PLY's header and vertices."""

import numpy as np
import pytest

from booster.io import read_disparity_png
from booster.io.calibration import StereoCalibration
from booster.io.depth import depth_from_disparity, encode_depth_mm, write_depth_png_mm
from booster.io.pointcloud import backproject, write_ply
from tests.predict import motorcycle as moto

MOTO = StereoCalibration(fx=moto.FOCAL_PX, fy=moto.FOCAL_PX, cx=moto.CX_PX, cy=moto.CY_PX,
                         baseline=moto.BASELINE_MM / 1000, doffs=moto.DOFFS_PX)


def test_depth_on_known_pixels_and_invalid_ones():
    disp = np.array([[40.0, 0.0, np.inf], [np.nan, -3.0, 100.0]], dtype=np.float32)
    z = depth_from_disparity(disp, MOTO)
    # 994.978 px * 0.193001 m / (40 + 31.086) px = 2.7014 m (hand-computed)
    assert z[0, 0] == pytest.approx(994.978 * 0.193001 / 71.086, rel=1e-6)
    assert z[0, 0] == pytest.approx(2.7014, abs=1e-4)
    assert z[1, 2] == pytest.approx(994.978 * 0.193001 / 131.086, rel=1e-6)
    assert np.isnan(z[0, 1]) and np.isnan(z[0, 2]) and np.isnan(z[1, 0]) and np.isnan(z[1, 1])


def test_motorcycle_depth_is_the_same_at_full_and_quarter_resolution():
    """Down-sampling by 4 divides f, disparity and doffs by 4 alike; metric depth must not change. The
    full-size Middlebury 2014 calibration of this scene is f = 4 x 994.978 px, doffs = 4 x 31.086 px."""
    _, _, gt = moto.pair()
    full = MOTO.model_copy(update=dict(fx=4 * MOTO.fx, fy=4 * MOTO.fy, doffs=4 * MOTO.doffs))
    z = depth_from_disparity(gt, MOTO)
    ok = np.isfinite(z)
    assert ok.mean() > 0.8
    np.testing.assert_allclose(depth_from_disparity(4 * gt, full)[ok], z[ok], rtol=1e-6)
    # an indoor scene: everything between 0.5 m and 10 m of the rig
    assert z[ok].min() > 0.5 and z[ok].max() < 10.0


def test_depth_png_is_millimetres_with_zero_invalid(tmp_path):
    z = np.array([[1.2342, np.nan], [70.0, 0.0004]], dtype=np.float32)
    mm, far = encode_depth_mm(z)
    assert mm.dtype == np.uint16 and mm.tolist() == [[1234, 0], [0, 1]]
    assert far == 1  # 70 m does not fit 65.535 m: written as 0, counted
    write_depth_png_mm(tmp_path / "d.png", z)
    back = read_disparity_png(tmp_path / "d.png", scale=1.0)  # raw uint16 values
    assert back.tolist() == mm.astype(np.float32).tolist()


def test_backprojection_puts_pixels_on_their_rays():
    z = np.full((4, 5), np.nan, dtype=np.float32)
    z[1, 3] = 2.0
    z[3, 0] = 4.0
    img = np.zeros((4, 5, 3), np.uint8)
    img[1, 3] = (10, 20, 30)
    img[3, 0] = (200, 100, 50)
    cal = StereoCalibration(fx=100, fy=50, cx=2, cy=1, baseline=0.1)
    pts, col = backproject(z, cal, img)
    np.testing.assert_allclose(pts, [[(3 - 2) * 2 / 100, 0.0, 2.0], [(0 - 2) * 4 / 100, (3 - 1) * 4 / 50, 4.0]],
                               rtol=1e-6)
    assert col.tolist() == [[10, 20, 30], [200, 100, 50]]


def test_ply_header_vertex_count_and_payload(tmp_path):
    rng = np.random.default_rng(0)
    pts = rng.normal(size=(37, 3)).astype(np.float32)
    col = rng.integers(0, 256, (37, 3), dtype=np.uint8)
    path = write_ply(tmp_path / "c.ply", pts, col)
    data = path.read_bytes()
    end = data.index(b"end_header\n") + len(b"end_header\n")
    header = data[:end].decode("ascii").splitlines()
    assert header[0] == "ply" and header[1] == "format binary_little_endian 1.0"
    assert "element vertex 37" in header
    assert [h for h in header if h.startswith("property")] == [
        "property float x", "property float y", "property float z",
        "property uchar red", "property uchar green", "property uchar blue"]
    assert len(data) - end == 37 * (3 * 4 + 3)  # nothing else after the vertices
    rec = np.frombuffer(data[end:],
                        dtype=[("x", "<f4"), ("y", "<f4"), ("z", "<f4"), ("r", "u1"), ("g", "u1"), ("b", "u1")])
    np.testing.assert_array_equal(np.stack([rec["x"], rec["y"], rec["z"]], 1), pts)
    np.testing.assert_array_equal(np.stack([rec["r"], rec["g"], rec["b"]], 1), col)

"""Protocols on real reader layouts: which pixels count (KITTI all valid vs ETH3D-style non-occluded)."""

import numpy as np
import pytest

from booster.data.sample import StereoSample
from booster.errors import DataError
from booster.evaluate.config import EvalConfig
from booster.evaluate.predictors import OraclePredictor
from booster.evaluate.protocols import get_protocol
from booster.evaluate.runner import evaluate_model

LOCAL = EvalConfig(local=True, mlflow=False, figures=False)


def fake_kitti2015(root, n=2, h=64, w=128):
    """training/image_2, image_3, disp_occ_0, disp_noc_0 with sparse dyadic gt; noc = occ minus a band."""
    from booster.io import write_disparity_png, write_image

    base = root / "kitti2015" / "training"
    rng = np.random.default_rng(0)
    for d in ("image_2", "image_3", "disp_occ_0", "disp_noc_0"):
        (base / d).mkdir(parents=True)
    counts = []
    for i in range(n):
        name = f"{i:06d}_10.png"
        write_image(base / "image_2" / name, rng.integers(0, 256, (h, w, 3), dtype=np.uint8))
        write_image(base / "image_3" / name, rng.integers(0, 256, (h, w, 3), dtype=np.uint8))
        occ = np.where(rng.random((h, w)) < 0.3, 8 + rng.integers(0, 64 * 4, (h, w)) / 4.0, 0).astype(np.float32)
        noc = occ.copy()
        noc[:, :20] = 0  # "occluded" band: in occ, not in noc
        write_disparity_png(base / "disp_occ_0" / name, occ)
        write_disparity_png(base / "disp_noc_0" / name, noc)
        counts.append((int((occ > 0).sum()), int((noc > 0).sum())))
    return counts


def test_kitti15_scores_all_valid_lidar_pixels(tmp_path):
    counts = fake_kitti2015(tmp_path)
    r = evaluate_model(OraclePredictor(offset=1.0), "kitti15", LOCAL, root=tmp_path)  # root/kitti2015 found
    assert list(r.per_image["n_valid"]) == [c[0] for c in counts]  # occ map, not the noc subset
    assert r.summary["pooled"]["epe"] == 1.0 and r.summary["pooled"]["bad_1"] == 0.0
    assert r.summary["pooled"]["bad_0.5"] == 100.0


def test_nonocc_protocol_masks_and_requires_the_mask():
    proto = get_protocol("eth3d")
    disp = np.full((4, 4), 5.0, np.float32)
    nonocc = np.zeros((4, 4), bool)
    nonocc[:2] = True
    s = StereoSample(id="x", source="eth3d", left=np.zeros((4, 4, 3), np.uint8), right=np.zeros((4, 4, 3), np.uint8),
                     disp=disp, nonocc=nonocc)
    assert proto.mask_for(s).sum() == 8
    s.nonocc = None
    with pytest.raises(DataError, match="non-occluded"):
        proto.mask_for(s)
    assert get_protocol("kitti15").mask_for(s).sum() == 16  # all-valid protocol ignores occlusion


def test_missing_root_names_the_path(tmp_path):
    with pytest.raises(DataError, match="nowhere"):
        evaluate_model(OraclePredictor(), "kitti15", LOCAL, root=tmp_path / "nowhere")

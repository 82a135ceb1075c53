"""`booster predict` writes PFM, 16-bit PNG and a colourised PNG per pair, for files and folders."""

import numpy as np
import torch

from booster.cli import main
from booster.io import read_disparity_png, read_image, read_pfm, write_image
from booster.models import build_model, load_checkpoint, save_checkpoint
from booster.models.inference import predict_pair


def _images(d, names, h=64, w=80):
    rng = np.random.default_rng(0)
    d.mkdir(parents=True, exist_ok=True)
    for n in names:
        write_image(d / n, rng.integers(0, 255, (h, w, 3), dtype=np.uint8))


def test_predict_folders_of_pairs(tmp_path, capsys):
    torch.manual_seed(0)
    save_checkpoint(build_model("stereobase", {"size": "tiny"}), tmp_path / "ck")
    _images(tmp_path / "L", ["a.png", "b.png"])
    _images(tmp_path / "R", ["a.png", "b.png"])
    rc = main(["predict", str(tmp_path / "L"), str(tmp_path / "R"), "--checkpoint", str(tmp_path / "ck"),
               "--out", str(tmp_path / "out"), "--iters", "2"])
    assert rc == 0
    model = load_checkpoint(tmp_path / "ck")
    for n in ("a", "b"):
        pfm = read_pfm(tmp_path / "out" / f"{n}.pfm")
        expect = predict_pair(model, read_image(tmp_path / "L" / f"{n}.png"), read_image(tmp_path / "R" / f"{n}.png"),
                              iters=2)
        # alone vs batched with the other pair: float32 sums in another order (a few ulp of the value)
        np.testing.assert_allclose(pfm, expect, rtol=2e-6, atol=1e-5)
        png = read_disparity_png(tmp_path / "out" / f"{n}.png")
        ok = expect > 0
        np.testing.assert_allclose(png[ok], np.minimum(expect[ok], 65535 / 256), atol=1 / 256)
        color = read_image(tmp_path / "out" / f"{n}_color.png")
        assert color.shape[0] > 0 and color.std() > 0
    assert "wrote 2" in capsys.readouterr().out


def test_predict_single_pair_and_unmatched_folder(tmp_path, capsys):
    save_checkpoint(build_model("stereobase", {"size": "tiny"}), tmp_path / "ck")
    _images(tmp_path / "L", ["a.png", "c.png"])
    _images(tmp_path / "R", ["a.png"])
    rc = main(["predict", str(tmp_path / "L" / "a.png"), str(tmp_path / "R" / "a.png"),
               "--checkpoint", str(tmp_path / "ck"), "--out", str(tmp_path / "o1"), "--iters", "1"])
    assert rc == 0 and (tmp_path / "o1" / "a.pfm").is_file()
    rc = main(["predict", str(tmp_path / "L"), str(tmp_path / "R"), "--checkpoint", str(tmp_path / "ck"),
               "--out", str(tmp_path / "o2"), "--iters", "1"])
    # the partnerless c.png is named in a warning; the matched pair is still predicted
    assert rc == 0 and "c.png" in capsys.readouterr().err
    assert (tmp_path / "o2" / "a.pfm").is_file() and not (tmp_path / "o2" / "c.pfm").exists()

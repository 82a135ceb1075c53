"""ONNX export of both models, run by onnxruntime on the motorcycle pair, against `booster predict` (torch).

Parity bound from the issue: 0.05 px max abs difference. Each export takes about a minute on 2 shared cores,
so the two models are exported once per module, side by side, and the tests are marked slow.
"""

from pathlib import Path

import numpy as np
import pytest
import torch

from booster.cli import main
from booster.io import read_pfm, write_image
from booster.models import build_model, save_checkpoint
from tests.parallel import map_in_processes
from tests.predict import motorcycle as moto

PARITY_PX = 0.05
ITERS = 4


@pytest.fixture(scope="module")
def motorcycle_dir(tmp_path_factory):
    d = tmp_path_factory.mktemp("moto")
    left, right, _ = moto.pair()
    write_image(d / "im0.png", left)
    write_image(d / "im1.png", right)
    (d / "calib.txt").write_text(moto.calib_txt())
    return d


def export_small(name: str, d: str) -> None:
    """A seeded ``small`` ``name`` checkpoint in ``d``/ck, exported by ``booster export`` to ``d``/model.onnx."""
    d = Path(d)
    torch.manual_seed(0)
    save_checkpoint(build_model(name, {"size": "small"}), d / "ck")
    assert main(["export", "--checkpoint", str(d / "ck"), "--out", str(d / "model.onnx"), "--iters", str(ITERS),
                 "--height", "128", "--width", "160"]) == 0


@pytest.fixture(scope="module")
def exports(tmp_path_factory):
    """{name: folder} for both models, exported side by side (one process and one torch thread each)."""
    names = ["booster", "stereobase"]
    dirs = [tmp_path_factory.mktemp(n) for n in names]
    map_in_processes(export_small, [(n, str(d)) for n, d in zip(names, dirs, strict=True)])
    return dict(zip(names, dirs, strict=True))


@pytest.fixture(params=["booster", "stereobase"])
def exported(request, exports):
    d = exports[request.param]
    assert not (d / "model.onnx.data").exists()  # one self-contained file
    return d


@pytest.mark.slow
def test_onnxruntime_matches_torch_on_motorcycle(exported, motorcycle_dir, capsys):
    calib = ["--calib", str(motorcycle_dir / "calib.txt")]
    assert main(["predict", str(motorcycle_dir), "--checkpoint", str(exported / "ck"), "--out",
                 str(exported / "torch"), "--iters", str(ITERS), *calib]) == 0
    assert main(["predict", str(motorcycle_dir), "--onnx", str(exported / "model.onnx"), "--out",
                 str(exported / "ort"), *calib]) == 0
    name = motorcycle_dir.name  # a single scene folder: the pair is named after it
    a = read_pfm(exported / "torch" / f"{name}.pfm")
    b = read_pfm(exported / "ort" / f"{name}.pfm")
    assert a.shape == b.shape == (500, 741)  # 500x741 is padded to 512x768 and cropped back in both
    diff = np.abs(a - b)
    print(f"\n{exported.name}: onnxruntime vs torch on motorcycle: max |diff| {diff.max():.3g} px, "
          f"mean {diff.mean():.3g} px, disparity range {a.min():.2f}..{a.max():.2f} px")
    assert diff.max() <= PARITY_PX
    za, zb = read_pfm(exported / "torch" / f"{name}_depth.pfm"), read_pfm(exported / "ort" / f"{name}_depth.pfm")
    ok = (za > 0) & (zb > 0)
    assert ok.mean() > 0.5
    np.testing.assert_allclose(zb[ok], za[ok], rtol=1e-3)


@pytest.mark.slow
def test_one_graph_serves_a_batch_of_two_sizes(exported):
    from booster.export.onnx_runtime import OnnxPredictor
    from booster.models import load_checkpoint
    from booster.models.inference import predict_batch

    ort = OnnxPredictor(exported / "model.onnx")
    assert ort.static_size is None and ort.metadata["booster.iters"] == str(ITERS)
    model = load_checkpoint(exported / "ck")
    rng = np.random.default_rng(0)
    for b, h, w in ((2, 70, 100), (1, 96, 200)):
        lefts = rng.integers(0, 255, (b, h, w, 3), dtype=np.uint8)
        rights = np.roll(lefts, -3, axis=2)
        got = ort.predict_batch(lefts, rights)
        assert got.shape == (b, h, w)
        assert np.abs(got - predict_batch(model, lefts, rights, iters=ITERS)).max() <= PARITY_PX

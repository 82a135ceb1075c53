"""ONNX export of both models, run by onnxruntime on the motorcycle pair, against `booster predict` (torch).

Parity bound from the issue: 0.05 px max abs difference. Three graphs are exported once per module, in two
processes side by side: each model as a static graph at the pair's padded size (500x741 pads to 512x768),
which is what the parity on the pair needs, and one dynamic graph (the booster model) for the test that one
file serves every size. A dynamic export costs about 3.4x a static one here (torch.export's symbolic-shape
reasoning: igev tiny, 82 s against 24 s on an idle machine), so only one is dynamic. StereoBase's dynamic
graph is not exported here: its encoder is plain convolutions, and the shape-dependent parts (padding, the
volumes, the refinement) are the booster model's; PSMNet's and IGEV's dynamic exports are tested in tests/models/.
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
DYNAMIC_ITERS = 1  # the dynamic graph: each unrolled iteration repeats the same ops at the same symbolic shapes
PADDED = (512, 768)  # the motorcycle pair (500x741) padded to multiples of 32


@pytest.fixture(scope="module")
def motorcycle_dir(tmp_path_factory):
    d = tmp_path_factory.mktemp("moto")
    left, right, _ = moto.pair()
    write_image(d / "im0.png", left)
    write_image(d / "im1.png", right)
    (d / "calib.txt").write_text(moto.calib_txt())
    return d


def export_small(name: str, d: str, static: bool) -> None:
    """A seeded ``small`` ``name`` checkpoint in ``d``/ck, exported by ``booster export`` to ``d``/model.onnx:
    a static graph at :data:`PADDED` with :data:`ITERS` iterations, or a dynamic one (example size 128x160)
    with :data:`DYNAMIC_ITERS`."""
    d = Path(d)
    torch.manual_seed(0)
    save_checkpoint(build_model(name, {"size": "small"}), d / "ck")
    size, iters = (PADDED, ITERS) if static else ((128, 160), DYNAMIC_ITERS)
    assert main(["export", "--checkpoint", str(d / "ck"), "--out", str(d / "model.onnx"), "--iters", str(iters),
                 "--height", str(size[0]), "--width", str(size[1]), *(["--static"] if static else [])]) == 0


def _export_all(calls: list[tuple[str, str, bool]]) -> None:
    for call in calls:
        export_small(*call)


@pytest.fixture(scope="module")
def exports(tmp_path_factory):
    """{(name, static): folder}: booster and stereobase static, booster dynamic; the dynamic export in one
    process, the two static ones one after another in the other (one torch thread each)."""
    keys = [("booster", False), ("booster", True), ("stereobase", True)]
    dirs = {k: tmp_path_factory.mktemp(f"{k[0]}-{'static' if k[1] else 'dynamic'}") for k in keys}
    calls = [(n, str(dirs[(n, st)]), st) for n, st in keys]
    map_in_processes(_export_all, [(calls[:1],), (calls[1:],)])
    return dirs


@pytest.fixture(params=["booster", "stereobase"])
def exported(request, exports):
    d = exports[(request.param, True)]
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
def test_one_graph_serves_a_batch_of_two_sizes(exports):
    from booster.export.onnx_runtime import OnnxPredictor
    from booster.models import load_checkpoint
    from booster.models.inference import predict_batch

    exported = exports[("booster", False)]
    assert not (exported / "model.onnx.data").exists()
    ort = OnnxPredictor(exported / "model.onnx")
    assert ort.static_size is None and ort.metadata["booster.iters"] == str(DYNAMIC_ITERS)
    model = load_checkpoint(exported / "ck")
    rng = np.random.default_rng(0)
    for b, h, w in ((2, 70, 100), (1, 96, 200)):
        lefts = rng.integers(0, 255, (b, h, w, 3), dtype=np.uint8)
        rights = np.roll(lefts, -3, axis=2)
        got = ort.predict_batch(lefts, rights)
        assert got.shape == (b, h, w)
        assert np.abs(got - predict_batch(model, lefts, rights, iters=DYNAMIC_ITERS)).max() <= PARITY_PX

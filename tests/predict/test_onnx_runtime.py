"""OnnxPredictor's contract on hand-built graphs (fast): padding to /32 and cropping back, batches,
static graphs, and refusal of files that are not booster stereo graphs."""

import numpy as np
import pytest

from booster.errors import DataError
from booster.export.onnx_runtime import OnnxPredictor


def _graph(path, in_names=("left", "right"), out_name="disparity", hw=("H", "W"), batch="B"):
    """disparity = left[:, 0:1] - right[:, 1:2] (+ the padded size encoded nowhere): a graph whose output is
    known pixel by pixel."""
    import onnx
    from onnx import TensorProto, helper

    shape = [batch, 3, *hw]
    inputs = [helper.make_tensor_value_info(n, TensorProto.FLOAT, shape) for n in in_names]
    out = helper.make_tensor_value_info(out_name, TensorProto.FLOAT, [batch, 1, *hw])
    const = lambda name, v: helper.make_node("Constant", [], [name], value=helper.make_tensor(  # noqa: E731
        name, TensorProto.INT64, [len(v)], v))
    nodes = [const("s0", [0]), const("e1", [1]), const("s1", [1]), const("e2", [2]), const("ax", [1]),
             helper.make_node("Slice", [in_names[0], "s0", "e1", "ax"], ["l0"]),
             helper.make_node("Slice", [in_names[1], "s1", "e2", "ax"], ["r1"]),
             helper.make_node("Sub", ["l0", "r1"], [out_name])]
    model = helper.make_model(helper.make_graph(nodes, "g", inputs, [out]), opset_imports=[helper.make_opsetid("", 18)])
    onnx.checker.check_model(model)
    onnx.save(model, str(path))
    return path


def test_pads_runs_and_crops_back(tmp_path):
    ort = OnnxPredictor(_graph(tmp_path / "g.onnx"))
    rng = np.random.default_rng(0)
    lefts = rng.integers(0, 255, (3, 70, 100, 3), dtype=np.uint8)
    rights = rng.integers(0, 255, (3, 70, 100, 3), dtype=np.uint8)
    got = ort.predict_batch(lefts, rights)
    assert got.shape == (3, 70, 100) and got.dtype == np.float32
    np.testing.assert_array_equal(got, lefts[..., 0].astype(np.float32) - rights[..., 1])


def test_graph_sees_sizes_padded_to_multiples_of_32(tmp_path):
    seen = []
    ort = OnnxPredictor(_graph(tmp_path / "g.onnx"))
    run = ort.run_padded
    ort.run_padded = lambda left, right: seen.append(left) or run(left, right)
    img = np.zeros((1, 65, 90, 3), np.uint8)
    img[:, -1] = 200  # the last row and column are replicated into the padding (bottom/right)
    img[:, :, -1] = 100
    ort.predict_batch(img, img)
    (padded,) = seen
    assert padded.shape == (1, 3, 96, 96)
    assert (padded[:, :, 64:, :89] == 200).all() and (padded[:, :, :64, 89:] == 100).all()
    np.testing.assert_array_equal(padded[0, :, :65, :90], img[0].transpose(2, 0, 1))
    with pytest.raises(DataError, match="at least 64"):
        ort.predict_batch(img[:, :63], img[:, :63])


def test_static_graph_runs_one_by_one_and_refuses_other_sizes(tmp_path):
    ort = OnnxPredictor(_graph(tmp_path / "s.onnx", hw=(64, 96), batch=1))
    assert ort.static_size == (64, 96) and ort.static_batch == 1
    x = np.full((2, 64, 90, 3), 7, np.uint8)
    assert (ort.predict_batch(x, x) == 0).all()
    with pytest.raises(DataError, match="exported for 64x96 only"):
        ort.predict_batch(np.zeros((1, 64, 128, 3), np.uint8), np.zeros((1, 64, 128, 3), np.uint8))


def test_not_a_stereo_graph_is_refused(tmp_path):
    with pytest.raises(DataError, match="not a booster stereo graph"):
        OnnxPredictor(_graph(tmp_path / "x.onnx", in_names=("a", "b")))
    (tmp_path / "junk.onnx").write_bytes(b"not onnx")
    with pytest.raises(DataError, match="onnxruntime cannot load it"):
        OnnxPredictor(tmp_path / "junk.onnx")

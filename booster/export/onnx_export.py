"""``export_onnx``: a StereoModel -> a two-input ONNX graph (see :mod:`booster.export.graph`).

Exporter: ``torch.onnx.export(..., dynamo=True)`` (torch.export, non-strict, then onnxscript), opset
:data:`~booster.export.graph.OPSET`. The GRU loop runs a fixed number of iterations and is unrolled
into the graph; the cost-volume loops over disparity are unrolled too (max_disp/4 slices). Batch and the
H/W multiples of 32 are symbolic dimensions (``Dim`` objects with H = 32·h32), so one file serves every
size, or a fixed (1, 3, H, W) with ``static=True``.

After writing, the file is checked by ``onnx.checker`` and, unless ``verify=False``, run once by
onnxruntime on the example input; the largest absolute difference to torch is returned.
"""

from __future__ import annotations

import logging
import os
from dataclasses import dataclass

import numpy as np
import torch

from booster import storage
from booster.errors import UserError
from booster.export.graph import INPUT_NAMES, OPSET, OUTPUT_NAME, DisparityGraph
from booster.models.stereo_model import MIN_SIDE, MULTIPLE

log = logging.getLogger(__name__)

MAX_BATCH = 64
MAX_SIDE = 8192


@dataclass(frozen=True)
class ExportResult:
    path: os.PathLike  # the local file written
    opset: int
    iters: int
    example_size: tuple[int, int]
    dynamic: bool
    max_abs_diff: float | None  # onnxruntime vs torch on the example input, px (None: not verified)


def _example(height: int, width: int, seed: int = 0) -> tuple[torch.Tensor, torch.Tensor]:
    """A smooth random-texture pair (1,3,H,W) in [0,255]: the right view is the left shifted by 4 px."""
    g = torch.Generator().manual_seed(seed)
    base = torch.rand(1, 3, height // 8 + 1, width // 8 + 2, generator=g) * 255
    img = torch.nn.functional.interpolate(base, size=(height, width + 4), mode="bilinear", align_corners=False)
    return img[..., 4:].contiguous(), img[..., :width].contiguous()


def _dynamic_shapes():
    from torch.export import Dim

    batch = Dim("batch", min=1, max=MAX_BATCH)
    h32 = Dim("h32", min=MIN_SIDE // MULTIPLE, max=MAX_SIDE // MULTIPLE)
    w32 = Dim("w32", min=MIN_SIDE // MULTIPLE, max=MAX_SIDE // MULTIPLE)
    spec = {0: batch, 2: MULTIPLE * h32, 3: MULTIPLE * w32}
    return {"left": spec, "right": spec}


def export_onnx(model: torch.nn.Module, path: str | os.PathLike, iters: int | None = None, height: int = 256,
                width: int = 320, static: bool = False, verify: bool = True) -> ExportResult:
    """Write ``model`` (a StereoModel, put in eval mode) as ONNX to ``path``.

    ``iters``: refinement iterations baked into the graph (default: the model's test_iters).
    ``height``/``width``: the example size, multiples of 32 (the only size when ``static``).
    """
    try:
        import onnx
    except ImportError:
        raise UserError("ONNX export needs the [onnx] extra: pip install 'booster[onnx]'") from None
    if height % MULTIPLE or width % MULTIPLE or min(height, width) < MIN_SIDE:
        raise UserError(f"--height/--width must be multiples of {MULTIPLE}, at least {MIN_SIDE} (got {height}x{width})")
    out = storage.local_path(path)  # torch and onnx write the graph to a local file
    if not out.parent.is_dir():
        raise UserError(f"{out}: cannot write, directory {out.parent} does not exist")
    one_size = getattr(model, "static_export_reason", None)
    if one_size and not static:
        raise UserError(f"model '{getattr(model, 'name', type(model).__name__)}' exports at one size only "
                        f"({one_size}); add --static (the graph then takes --height x --width)")
    model = model.eval()
    refinement = getattr(model, "refinement", None)  # PSMNet / CFNet have no iterations: 0 in the metadata
    default_iters = refinement.cfg.test_iters if refinement is not None else 0
    iters = int(iters if iters is not None else default_iters)
    graph = DisparityGraph(model, iters).eval()
    left, right = _example(height, width)
    with torch.inference_mode():
        expect = graph(left, right).numpy()
    program = torch.onnx.export(
        graph, (left, right), dynamo=True, opset_version=OPSET, input_names=list(INPUT_NAMES),
        output_names=[OUTPUT_NAME], dynamic_shapes=None if static else _dynamic_shapes(), verbose=False)
    program.save(str(out))
    proto = onnx.load(str(out))
    meta = {"booster.model": getattr(model, "name", type(model).__name__), "booster.iters": str(iters),
            "booster.multiple": str(MULTIPLE), "booster.input_range": "RGB float32 in [0, 255]",
            "booster.output": "disparity (B,1,H,W) float32 px, left view"}
    for k, v in meta.items():
        entry = proto.metadata_props.add()
        entry.key, entry.value = k, v
    # torch writes the weights beside the graph (model.onnx.data); onnx.load read them in, so save one
    # self-contained file (graphs of these models are far below protobuf's 2 GB) and drop the side file
    onnx.save(proto, str(out))
    side = out.with_name(out.name + ".data")
    if side.is_file():
        storage.remove(side)
    onnx.checker.check_model(str(out))
    diff = None
    if verify:
        from booster.export.onnx_runtime import OnnxPredictor

        got = OnnxPredictor(out).run_padded(left.numpy(), right.numpy())
        diff = float(np.abs(got - expect).max())
        log.info("onnxruntime vs torch on the %dx%d example: max |diff| %.3g px", height, width, diff)
    return ExportResult(out, OPSET, iters, (height, width), not static, diff)

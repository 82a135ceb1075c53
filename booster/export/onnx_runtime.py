"""Running an exported stereo graph with onnxruntime (see :mod:`booster.export.graph` for the contract).

:class:`OnnxPredictor` takes uint8 RGB batches (B, H, W, 3) of any size >= 64, replicate-pads them to
multiples of 32 at the bottom/right (the same policy as the torch model), runs the graph and crops the
disparity back: (B, H, W) float32 px.
"""

from __future__ import annotations

import os

import numpy as np

from booster import storage
from booster.errors import DataError, UserError
from booster.export.graph import INPUT_NAMES, OUTPUT_NAME, pad_batch, padded_size


class OnnxPredictor:
    """An onnxruntime session over a ``booster export`` graph."""

    def __init__(self, path: str | os.PathLike, providers: list[str] | None = None, threads: int | None = None):
        try:
            import onnxruntime as ort
        except ImportError:
            raise UserError("--onnx needs the [onnx] extra: pip install 'booster[onnx]'") from None
        p = storage.local_path(path)  # onnxruntime opens the graph (and any weights beside it) by name
        if not p.is_file():
            raise UserError(f"ONNX model not found: {p} (write one with `booster export`)")
        opts = ort.SessionOptions()
        if threads:
            opts.intra_op_num_threads = int(threads)
        opts.log_severity_level = 3
        try:
            self.session = ort.InferenceSession(str(p), sess_options=opts,
                                                providers=providers or ["CPUExecutionProvider"])
        except Exception as err:  # noqa: BLE001 - onnxruntime raises its own Fail/InvalidGraph types
            raise DataError(f"{p}: onnxruntime cannot load it ({str(err).splitlines()[0][:200]})") from None
        names = tuple(i.name for i in self.session.get_inputs())
        if names != INPUT_NAMES or self.session.get_outputs()[0].name != OUTPUT_NAME:
            raise DataError(f"{p}: not a booster stereo graph "
                            f"(inputs {names}, expected {INPUT_NAMES} -> {OUTPUT_NAME})")
        self.path = p
        self.metadata = dict(self.session.get_modelmeta().custom_metadata_map)
        shape = self.session.get_inputs()[0].shape  # [B, 3, H, W]; ints where static, names where dynamic
        self.static_size = tuple(shape[2:]) if all(isinstance(s, int) for s in shape[2:]) else None
        self.static_batch = shape[0] if isinstance(shape[0], int) else None

    def run_padded(self, left: np.ndarray, right: np.ndarray) -> np.ndarray:
        """(B,3,H,W) float32 in [0,255], H, W multiples of 32 -> (B,1,H,W) float32 disparity."""
        feed = {INPUT_NAMES[0]: np.ascontiguousarray(left, dtype=np.float32),
                INPUT_NAMES[1]: np.ascontiguousarray(right, dtype=np.float32)}
        return self.session.run([OUTPUT_NAME], feed)[0]

    def predict_batch(self, lefts: np.ndarray, rights: np.ndarray) -> np.ndarray:
        """uint8 RGB (B, H, W, 3) x2 -> disparity (B, H, W) float32 px of the left views."""
        if lefts.shape != rights.shape or lefts.ndim != 4 or lefts.shape[-1] != 3:
            raise DataError("expected left/right batches (B, H, W, 3) of one shape, "
                            f"got {lefts.shape} and {rights.shape}")
        b, h, w, _ = lefts.shape
        try:
            size = padded_size(h, w)
        except ValueError as err:
            raise DataError(str(err)) from None
        if self.static_size is not None and size != self.static_size:
            raise DataError(f"{self.path} was exported for {self.static_size[0]}x{self.static_size[1]} only; "
                            f"this pair pads to {size[0]}x{size[1]} (export without --static for any size)")
        to_nchw = lambda x: pad_batch(x, size).transpose(0, 3, 1, 2).astype(np.float32)  # noqa: E731
        left, right = to_nchw(lefts), to_nchw(rights)  # (B,3,Hp,Wp)
        if self.static_batch is not None and self.static_batch != b:
            disp = np.concatenate([self.run_padded(left[i:i + 1], right[i:i + 1]) for i in range(b)])
        else:
            disp = self.run_padded(left, right)  # (B,1,Hp,Wp)
        return np.ascontiguousarray(disp[:, 0, :h, :w])

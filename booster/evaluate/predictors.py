"""Things that turn a stereo pair into a disparity map, as the runner sees them.

A :class:`Predictor` is a small picklable object: built on the driver, shipped to Ray actors, and made
ready there by :meth:`Predictor.setup` (heavy loading happens there, once per actor). The runner calls
:meth:`Predictor.predict_sample`; all predictors except the test oracle only look at ``left``/``right``.

* :class:`CheckpointPredictor`: a saved BooSTer/StereoBase checkpoint (``model.safetensors`` + ``model.json``).
* :class:`ModulePredictor`: an in-memory ``torch.nn.Module`` with the model forward contract.
* :class:`SGBMPredictor`: OpenCV StereoSGBM, the classical baseline (parameters in ``SGBMConfig``).
* :class:`OraclePredictor` / :class:`CallablePredictor`: known answers for tests of the whole runner.

:func:`predict_cropped` is the one way to run any predictor on a pair of any size (pad, predict, crop back).
"""

from __future__ import annotations

import copy
import io
import json
import math
import os
from dataclasses import replace
from typing import Any, Callable

import numpy as np

from booster import storage
from booster.data.manifest import sha256_file  # one checksum helper for stores and weights
from booster.data.sample import StereoSample
from booster.errors import UserError
from booster.evaluate.config import SGBMConfig
from booster.evaluate.padding import crop_back, pad_image, pads_for
from booster.runtime.digest import digest_chunks


class Predictor:
    name: str = "predictor"
    multiple: int = 1  # the runner pads inputs to this multiple and crops the output back
    uses_gpu: bool = False
    train_run_id: str | None = None

    def bind(self, protocol) -> "Predictor":
        """A copy configured for a benchmark (e.g. SGBM's search range). Default: self."""
        return self

    def setup(self) -> None:
        """Load heavy state (weights, ...). Called once per worker before the first prediction."""

    def predict(self, left: np.ndarray, right: np.ndarray) -> np.ndarray:
        """(H, W, 3) uint8 left, right -> (H, W) float32 disparity of the left view, px."""
        raise NotImplementedError

    def predict_sample(self, sample: StereoSample) -> np.ndarray:
        return self.predict(sample.left, sample.right)

    def identity(self) -> dict[str, Any]:
        """What makes two evaluations the same predictor (hashed into the MLflow reuse key)."""
        return {"kind": type(self).__name__, "name": self.name}




def _torch_device(device: str | None) -> str:
    """None / "auto" -> cuda if present, else cpu (:mod:`booster.runtime.device`, resolved where it runs)."""
    from booster.runtime.device import torch_device

    return torch_device(device)


def _run_model(model, left: np.ndarray, right: np.ndarray, iters: int | None, device: str,
               scale: float = 1.0, left_right_check: float | None = None) -> np.ndarray:
    """(H, W) float32 disparity of one pair: the one inference path, :func:`booster.models.inference.predict_pair`
    (eval mode for the call, the model's test-time iterations unless ``iters``, at inference ``scale``, with the
    left-right check when ``left_right_check`` px is given)."""
    from booster.models.inference import predict_pair

    return predict_pair(model, left, right, iters=iters, device=device, scale=scale,
                        left_right_check=left_right_check).astype(np.float32)


TRAIN_RUN_KEYS = ("train_run_id", "mlflow_run_id", "run_id")


def _run_id_in(scopes) -> str | None:
    for scope in scopes:
        if isinstance(scope, dict):
            for key in TRAIN_RUN_KEYS:
                if isinstance(scope.get(key), str) and scope[key]:
                    return scope[key]
    return None


def read_train_run_id(ckpt_dir: str | os.PathLike) -> str | None:
    """The MLflow run id of the training that wrote a checkpoint, if recorded: a key ``train_run_id`` /
    ``mlflow_run_id`` / ``run_id`` at the top level or under ``metadata`` of ``model.json`` or
    ``metadata.json``, else at the top level or under ``extra`` of ``state.pt`` (booster.train's training
    checkpoint, read with ``weights_only=True``). ``ckpt_dir`` is a local folder or a URI."""
    d = storage.normalize(ckpt_dir)
    for name in ("model.json", "metadata.json"):
        p = storage.join(d, name)
        if not storage.exists(p) or storage.is_dir(p):
            continue
        try:
            data = json.loads(storage.read_text(p))
        except (storage.StorageError, UnicodeDecodeError, json.JSONDecodeError):
            continue
        found = _run_id_in([data, data.get("metadata") if isinstance(data, dict) else None])
        if found:
            return found
    state = storage.join(d, "state.pt")
    if storage.exists(state) and not storage.is_dir(state):
        try:
            import torch

            st = torch.load(io.BytesIO(storage.read_bytes(state)), map_location="cpu", weights_only=True)
        except Exception:  # noqa: BLE001 - unreadable training state: no link, the evaluation still runs
            return None
        if isinstance(st, dict):
            return _run_id_in([st, st.get("extra")])
    return None


def _with_settings(ident: dict, scale: float, left_right_check: float | None) -> dict:
    """A model predictor's identity with its inference scale and left-right check; identities at full scale
    without the check stay as they were, so evaluations made before either existed are still reused."""
    if scale != 1.0:
        ident = {**ident, "scale": scale}
    if left_right_check is not None:
        ident = {**ident, "left_right_check": left_right_check}
    return ident


class CheckpointPredictor(Predictor):
    """A checkpoint directory written by ``booster.models.save_checkpoint`` (a local folder or a URI)."""

    def __init__(self, ckpt_dir: str | os.PathLike, iters: int | None = None, device: str | None = None,
                 name: str | None = None, scale: float = 1.0, left_right_check: float | None = None):
        d = storage.normalize(ckpt_dir)
        weights, meta_file = storage.join(d, "model.safetensors"), storage.join(d, "model.json")
        if not all(storage.exists(f) and not storage.is_dir(f) for f in (weights, meta_file)):
            raise UserError(f"--checkpoint {d}: expected a directory with model.safetensors and model.json "
                            f"(written by booster train / save_checkpoint)")
        self.ckpt_dir = d
        self.iters = iters
        self.scale = float(scale)
        self.left_right_check = left_right_check
        self.device = device
        self.weights_sha256 = sha256_file(weights)
        self.train_run_id = read_train_run_id(d)
        meta = json.loads(storage.read_text(meta_file))
        self.model_name = str(meta.get("name", "model"))
        self.name = name or f"{self.model_name}:{storage.basename(d)}"
        self.uses_gpu = True
        self._model = None

    def __getstate__(self):
        state = self.__dict__.copy()
        state["_model"] = None  # weights are reloaded on the worker
        return state

    def setup(self) -> None:
        if self._model is None:
            from booster.models import load_checkpoint

            self._device = _torch_device(self.device)
            self._model = load_checkpoint(self.ckpt_dir, map_location=self._device).eval()

    def predict(self, left, right):
        self.setup()
        return _run_model(self._model, left, right, self.iters, self._device, self.scale, self.left_right_check)

    def identity(self):
        return _with_settings({"kind": "checkpoint", "model": self.model_name, "weights_sha256": self.weights_sha256,
                               "iters": self.iters}, self.scale, self.left_right_check)


class ModulePredictor(Predictor):
    """An in-memory model (``model(left, right, iters) -> {"disp": (B,1,H,W)}``), e.g. a tiny test model."""

    def __init__(self, model, name: str = "module", iters: int | None = None, device: str | None = None,
                 scale: float = 1.0, left_right_check: float | None = None):
        self.model, self.name, self.iters, self.device, self.scale = model, name, iters, device, float(scale)
        self.left_right_check = left_right_check
        self.uses_gpu = True

    def setup(self):
        self._device = _torch_device(self.device)
        self.model = self.model.to(self._device).eval()

    def predict(self, left, right):
        if not hasattr(self, "_device"):
            self.setup()
        return _run_model(self.model, left, right, self.iters, self._device, self.scale, self.left_right_check)

    def identity(self):
        state = sorted(self.model.state_dict().items())
        weights = digest_chunks(b for k, v in state
                                for b in (k.encode(), v.detach().cpu().contiguous().numpy().tobytes()))
        return _with_settings({"kind": "module", "name": self.name, "weights_sha256": weights, "iters": self.iters},
                              self.scale, self.left_right_check)


_SGBM_MODES = {"sgbm": "STEREO_SGBM_MODE_SGBM", "hh": "STEREO_SGBM_MODE_HH",
               "3way": "STEREO_SGBM_MODE_SGBM_3WAY", "hh4": "STEREO_SGBM_MODE_HH4"}


def fill_invalid_nearest_left(disp: np.ndarray, invalid: np.ndarray) -> np.ndarray:
    """Each invalid pixel takes the nearest valid value to its left in the row (or to its right at the
    row start); rows with no valid pixel become 0."""
    h, w = disp.shape
    cols = np.broadcast_to(np.arange(w), (h, w))
    idx = np.where(~invalid, cols, -1)
    idx = np.maximum.accumulate(idx, axis=1)  # last valid column at or left of x, -1 if none
    first = np.where((~invalid).any(axis=1), np.argmax(~invalid, axis=1), 0)
    idx = np.where(idx < 0, first[:, None], idx)
    out = np.take_along_axis(disp, idx, axis=1)
    out[~(~invalid).any(axis=1)] = 0.0
    return out.astype(np.float32)


class SGBMPredictor(Predictor):
    """OpenCV StereoSGBM. Invalid outputs (SGBM's ``min_disparity - 1``) become 0 by default, so they count
    as errors under every protocol (``invalid_fill="nearest"`` fills them from the left instead)."""

    def __init__(self, cfg: SGBMConfig | None = None, search_range: int | None = None):
        self.cfg = cfg or SGBMConfig()
        self.search_range = search_range
        # non-default settings get their own row name so two SGBM variants never share a table row
        self.name = "SGBM" if self.cfg == SGBMConfig() else f"SGBM-{self.cfg.config_hash(6)}"

    def num_disparities(self) -> int:
        n = self.cfg.num_disparities or self.search_range or 128
        return int(16 * math.ceil(n / 16))

    def bind(self, protocol):
        bound = copy.copy(self)
        bound.search_range = protocol.search_range
        return bound

    def predict(self, left, right):
        import cv2

        c = self.cfg
        ch = 1 if c.gray else 3
        matcher = cv2.StereoSGBM_create(
            minDisparity=c.min_disparity, numDisparities=self.num_disparities(), blockSize=c.block_size,
            P1=c.p1_factor * ch * c.block_size ** 2, P2=c.p2_factor * ch * c.block_size ** 2,
            disp12MaxDiff=c.disp12_max_diff, uniquenessRatio=c.uniqueness_ratio,
            speckleWindowSize=c.speckle_window_size, speckleRange=c.speckle_range,
            preFilterCap=c.pre_filter_cap, mode=getattr(cv2, _SGBM_MODES[c.mode]))
        if c.gray:
            left_in, right_in = cv2.cvtColor(left, cv2.COLOR_RGB2GRAY), cv2.cvtColor(right, cv2.COLOR_RGB2GRAY)
        else:
            left_in, right_in = np.ascontiguousarray(left), np.ascontiguousarray(right)
        raw = matcher.compute(left_in, right_in)  # (H, W) int16, disparity * 16; invalid = (min_disparity - 1) * 16
        invalid = raw < c.min_disparity * 16
        disp = raw.astype(np.float32) / 16.0
        if c.invalid_fill == "nearest":
            return fill_invalid_nearest_left(disp, invalid)
        disp[invalid] = 0.0
        return disp

    def identity(self):
        return {"kind": "sgbm", "config": self.cfg.model_dump(mode="json"), "num_disparities": self.num_disparities()}


class OraclePredictor(Predictor):
    """Returns the ground truth, plus ``offset`` px everywhere, plus ``outlier_add`` px inside the box
    ``outlier_box = (y0, y1, x0, x1)``: evaluations with numbers known in advance."""

    def __init__(self, offset: float = 0.0, outlier_box: tuple[int, int, int, int] | None = None,
                 outlier_add: float = 10.0, name: str = "oracle", multiple: int = 1):
        self.offset, self.outlier_box, self.outlier_add = float(offset), outlier_box, float(outlier_add)
        self.name, self.multiple = name, multiple

    def predict_sample(self, sample):
        if sample.disp is None:
            raise UserError(f"oracle predictor needs ground truth; sample '{sample.id}' has none")
        if self.multiple > 1 and (sample.shape[0] % self.multiple or sample.shape[1] % self.multiple):
            raise AssertionError(f"oracle got {sample.shape}, not a multiple of {self.multiple}")
        out = sample.disp.astype(np.float64) + self.offset
        if self.outlier_box is not None:
            y0, y1, x0, x1 = self.outlier_box
            out[y0:y1, x0:x1] += self.outlier_add
        return out.astype(np.float32)

    def identity(self):
        return {"kind": "oracle", "offset": self.offset, "outlier_box": self.outlier_box,
                "outlier_add": self.outlier_add}


class CallablePredictor(Predictor):
    """Wraps ``fn(sample) -> (H, W) disparity``; ``fn`` must be picklable (module-level) for Ray."""

    def __init__(self, fn: Callable[[StereoSample], np.ndarray], name: str = "callable", multiple: int = 1):
        self.fn, self.name, self.multiple = fn, name, multiple

    def predict_sample(self, sample):
        return np.asarray(self.fn(sample), dtype=np.float32)

    def identity(self):
        return {"kind": "callable", "name": self.name, "fn": getattr(self.fn, "__qualname__", repr(self.fn))}


def _pad_sample(sample: StereoSample, multiple: int) -> tuple[StereoSample, tuple[int, int, int, int]]:
    pads = pads_for(*sample.shape, multiple)
    if not any(pads):
        return sample, pads
    pad = lambda a: None if a is None else pad_image(a, pads)  # noqa: E731
    return replace(sample, left=pad(sample.left), right=pad(sample.right), disp=pad(sample.disp),
                   valid=pad(sample.valid), nonocc=pad(sample.nonocc), mono=pad(sample.mono)), pads


def predict_cropped(predictor: Predictor, sample: StereoSample) -> np.ndarray:
    """(H, W) float32 prediction for ``sample``: inputs padded (edge) to ``predictor.multiple`` and the
    output cropped back; non-finite predictions become 0 (so they count as errors)."""
    padded, pads = _pad_sample(sample, int(getattr(predictor, "multiple", 1) or 1))
    pred = np.asarray(predictor.predict_sample(padded), dtype=np.float32)
    if pred.ndim == 3 and pred.shape[0] == 1:
        pred = pred[0]
    if pred.shape != padded.shape:
        raise UserError(f"predictor {predictor.name} returned shape {pred.shape} for input {padded.shape}; "
                        f"it must return an (H, W) disparity of the left view")
    pred = crop_back(pred, pads)
    return np.nan_to_num(pred, nan=0.0, posinf=0.0, neginf=0.0).astype(np.float32)

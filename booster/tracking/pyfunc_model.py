"""The trained model as MLflow loads and serves it: a **pyfunc** LoggedModel over the safetensors checkpoint.

    model = mlflow.pyfunc.load_model(f"models:/{model_id}")      # or models:/NAME/VERSION once registered
    disp = model.predict({"left": lefts, "right": rights})      # uint8 (B, H, W, 3) x2 -> float32 (B, H, W) px

``mlflow models serve -m models:/<id> --env-manager local`` serves the same contract over REST (``{"inputs":
{"left": [...], "right": [...]}}``) in an environment where booster is installed. The LoggedModel holds the
checkpoint under ``artifacts/checkpoint/`` (``model.safetensors`` + ``model.json``); :class:`StereoPyfuncModel`
loads it through :func:`booster.load_model` (device auto, or ``$BOOSTER_DEVICE``), the code path of
``booster predict``, so the served disparity is the one ``booster predict`` writes.

With ``onnx`` the ONNX graph (``booster export``'s contract: (B, 3, H, W) float32 in [0, 255] x2 ->
``disparity`` (B, 1, H, W)) is logged as a second LoggedModel of the ``onnx`` flavour, from the same run.
A ``register`` name registers the pyfunc model in the MLflow model registry (a new version per call).

Unlike the rest of :mod:`booster.tracking`, this module reaches :mod:`booster.api` (inside functions): it is
the one place where tracking needs the model itself.
"""

from __future__ import annotations

import importlib.util
import os
import tempfile
from dataclasses import dataclass

import mlflow.pyfunc
import numpy as np

CHECKPOINT_ARTIFACT = "checkpoint"  # the artifacts/ key (and folder) holding model.safetensors + model.json
MODEL_FILES = ("model.safetensors", "model.json")  # what a checkpoint folder holds for inference
DEVICE_ENV = "BOOSTER_DEVICE"  # where a served model runs: auto (default), cpu, cuda...
MODEL_TYPE = "booster-stereo"
ENTRY_FILE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "pyfunc_entry.py")  # the model's code file
#   (MLflow "models from code"; in the package, not a user location)
ONNX_MODEL_TYPE = "booster-stereo-onnx"


def signature():
    """Inputs ``left``/``right`` uint8 (B, H, W, 3), output ``disparity`` float32 (B, H, W) px."""
    from mlflow.models import ModelSignature
    from mlflow.types.schema import Schema, TensorSpec

    image = lambda name: TensorSpec(np.dtype(np.uint8), (-1, -1, -1, 3), name)  # noqa: E731
    return ModelSignature(inputs=Schema([image("left"), image("right")]),
                          outputs=Schema([TensorSpec(np.dtype(np.float32), (-1, -1, -1), "disparity")]))


def onnx_signature():
    """The exported graph's contract (:mod:`booster.export.graph`)."""
    from mlflow.models import ModelSignature
    from mlflow.types.schema import Schema, TensorSpec

    image = lambda name: TensorSpec(np.dtype(np.float32), (-1, 3, -1, -1), name)  # noqa: E731
    return ModelSignature(inputs=Schema([image("left"), image("right")]),
                          outputs=Schema([TensorSpec(np.dtype(np.float32), (-1, 1, -1, -1), "disparity")]))


class StereoPyfuncModel(mlflow.pyfunc.PythonModel):
    """``predict(context, {"left": (B,H,W,3) uint8, "right": ...}) -> (B,H,W) float32`` disparity of the
    left views in px, through :func:`booster.load_model` on the logged checkpoint."""

    def load_context(self, context) -> None:
        from booster.api import load_model

        self._predictor = load_model(context.artifacts[CHECKPOINT_ARTIFACT],
                                     device=os.environ.get(DEVICE_ENV, "auto"))

    def predict(self, context, model_input, params=None) -> np.ndarray:
        from booster.errors import DataError

        if not isinstance(model_input, dict) or not {"left", "right"} <= set(model_input):
            got = sorted(model_input) if isinstance(model_input, dict) else type(model_input).__name__
            raise DataError(f"expected {{'left': uint8 (B, H, W, 3), 'right': uint8 (B, H, W, 3)}}, got {got}")
        left, right = (np.asarray(model_input[k]) for k in ("left", "right"))
        if left.ndim != 4 or right.ndim != 4:
            raise DataError(f"left/right must be batches (B, H, W, 3), got {left.shape} and {right.shape}")
        return self._predictor.predict(left, right)  # (B, H, W) float32


def pip_requirements() -> list[str]:
    """The packages the served model imports, at the versions installed here (booster itself included:
    serve it where booster is installed, e.g. ``--env-manager local``)."""
    from importlib.metadata import PackageNotFoundError, version

    out = []
    for name in ("booster", "torch", "numpy", "safetensors", "pydantic", "mlflow"):
        try:
            out.append(f"{name}=={version(name)}")
        except PackageNotFoundError:
            out.append(name)
    return out


def onnx_available() -> bool:
    """The ``[onnx]`` extra (onnx + onnxruntime + onnxscript) is installed."""
    return all(importlib.util.find_spec(m) is not None for m in ("onnx", "onnxruntime", "onnxscript"))


@dataclass(frozen=True)
class LoggedStereoModel:
    model_id: str  # the pyfunc LoggedModel
    onnx_model_id: str | None = None  # the ONNX LoggedModel, when logged
    registered: str | None = None  # "NAME/VERSION" in the model registry, when registered


def _new_logged_model(client, run_id: str, name: str, tags: dict[str, str], model_type: str, step: int):
    from mlflow.entities import LoggedModelOutput

    exp = client.get_run(run_id).info.experiment_id
    model = client.create_logged_model(exp, name=name, source_run_id=run_id, tags=tags, model_type=model_type)
    client.log_outputs(run_id, models=[LoggedModelOutput(model.model_id, step)])
    return model


def log_stereo_model(client, run_id: str, checkpoint_dir: str | os.PathLike, *, name: str, step: int = 0,
                     tags: dict[str, str] | None = None, onnx: bool | str | os.PathLike = False,
                     register: str | None = None) -> LoggedStereoModel:
    """Log the checkpoint folder ``checkpoint_dir`` (a path or URI; ``model.safetensors`` + ``model.json``) of run
    ``run_id`` as a READY pyfunc LoggedModel called ``name`` (listed as the run's output at ``step``).

    ``onnx``: True exports the graph (:meth:`booster.api.StereoPredictor.export_onnx`, dynamic sizes; about a
    minute or more on a CPU) and logs it as a second LoggedModel when the ``[onnx]`` extra is installed; a
    path (a local path or a URI) logs that already exported graph. ``register``: also register the pyfunc model
    under this name."""
    from booster import storage

    tags = dict(tags or {})
    with tempfile.TemporaryDirectory(prefix="booster-pyfunc-") as tmp:
        files = storage.join(tmp, CHECKPOINT_ARTIFACT)  # the model files only (not a training state beside them)
        storage.makedirs(files)
        for f in MODEL_FILES:  # read through booster.storage: the checkpoint may be a URI (s3://...)
            storage.write_bytes(storage.join(files, f), storage.read_bytes(storage.join(str(checkpoint_dir), f)))
        model = _new_logged_model(client, run_id, name, tags, MODEL_TYPE, step)
        try:
            mlflow.pyfunc.log_model(name=name, python_model=str(ENTRY_FILE),
                                    artifacts={CHECKPOINT_ARTIFACT: str(files)}, signature=signature(),
                                    pip_requirements=pip_requirements(), model_id=model.model_id)
        except BaseException:
            client.finalize_logged_model(model.model_id, "FAILED")
            raise
        client.finalize_logged_model(model.model_id, "READY")
        onnx_id = None
        if onnx is not False and (onnx is not True or onnx_available()):
            onnx_id = _log_onnx(client, run_id, files, onnx, name, tags, step)
    registered = None
    if register:
        version = mlflow.register_model(f"models:/{model.model_id}", register)
        registered = f"{version.name}/{version.version}"
    return LoggedStereoModel(model.model_id, onnx_id, registered)


def _log_onnx(client, run_id: str, checkpoint_dir, onnx: bool | str | os.PathLike, name: str,
              tags: dict[str, str], step: int) -> str:
    import mlflow.onnx
    import onnx as onnx_lib

    from booster import storage

    with tempfile.TemporaryDirectory(prefix="booster-onnx-") as tmp:
        path = os.fspath(onnx) if onnx is not True else _export(checkpoint_dir, os.path.join(tmp, "model.onnx"))
        model = _new_logged_model(client, run_id, f"{name}-onnx", tags, ONNX_MODEL_TYPE, step)
        try:
            graph = (onnx_lib.load_model_from_string(storage.read_bytes(path)) if storage.is_remote(path)
                     else onnx_lib.load(path))
            mlflow.onnx.log_model(graph, name=f"{name}-onnx", signature=onnx_signature(),
                                  pip_requirements=["onnx", "onnxruntime"], model_id=model.model_id)
        except BaseException:
            client.finalize_logged_model(model.model_id, "FAILED")
            raise
    client.finalize_logged_model(model.model_id, "READY")
    return model.model_id


def _export(checkpoint_dir, path: str) -> str:
    from booster.api import load_model

    load_model(checkpoint_dir, device="cpu").export_onnx(path)
    return path

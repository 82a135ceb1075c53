"""Training: per-worker loop (plain function), Ray Train driver, checkpoints, MLflow logging.

Public API: ``TrainConfig`` (config.py), ``train_worker(cfg, ctx)`` (loop.py; the plain per-worker
function), ``train_loop(config_dict)`` (the Ray Train entry point), ``run_training(cfg) -> TrainResult``
(driver.py). Ray is imported only when the driver runs.
"""

from booster.train.config import LossConfig, ModelSpec, StoreSpec, TrainConfig

__all__ = ["LossConfig", "ModelSpec", "StoreSpec", "TrainConfig", "TrainResult", "run_training", "train_loop",
           "train_worker", "WorkerContext"]


def __getattr__(name):
    if name in ("run_training", "train_loop", "TrainResult"):
        from booster.train import driver

        return getattr(driver, name)
    if name in ("train_worker", "WorkerContext"):
        from booster.train import loop

        return getattr(loop, name)
    raise AttributeError(name)

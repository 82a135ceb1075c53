"""Training stage: the consumed stores (with their mixture ratios) -> a checkpoint, through
``booster.train.run_training`` (Ray Train) or, with ``local: true``, the same per-worker loop in this
process (``booster.train.local.run_local``). Either way a cut-off run resumes from its last checkpoint."""

from __future__ import annotations

import posixpath
from typing import Any, ClassVar

from pydantic import Field, model_validator

from booster import storage
from booster.config import Config, parse_config
from booster.train.config import TrainConfig
from booster.workflow.placement import Bundle
from booster.workflow.registry import Resources, stage

RUN_NAME = "run"
#: TrainConfig fields the stage sets itself (from its inputs and the workflow run)
STAGE_OWNED = ("stores", "validation_store", "output_dir", "name")
#: stage kinds whose stores get DSSI unless ``dssi:`` says otherwise: the pseudo-labelled sparse real data
#: (the paper's DrivingStereo). Dense sources (SceneFlow, procedural, DiffMFS, whose dense ground truth is
#: itself an affine map of its mono) default to off, so mixtures and Table 1's arms differ only in data.
DSSI_KINDS = ("sparse_real",)


class TrainStageConfig(Config):
    train: dict[str, Any] = Field(default_factory=dict,
                                  description="booster.train.TrainConfig fields (not stores/output_dir/name)")
    ratios: dict[str, float] = Field(default_factory=dict, description="sampling ratio per input stage id (default 1)")
    dssi: dict[str, bool] = Field(
        default_factory=dict, description="DSSI on/off per input stage id; default: on for the output of a "
        "sparse_real stage (the sparse real source), off for every other (dense) source")
    local: bool = Field(False, description="single process instead of Ray Train (small machines, tests)")

    @model_validator(mode="after")
    def _valid_train_config(self) -> "TrainStageConfig":
        bad = [k for k in STAGE_OWNED if k in self.train]
        if bad:
            raise ValueError(f"train.{bad[0]} is set by the workflow from the stage's inputs; remove it")
        self.build(["<input>"])  # raises with the TrainConfig field path
        return self

    def sources(self, names: list[str], kinds: list[str | None]) -> list[dict[str, Any]]:
        """Per data input (stage id, its stage kind): ``{"name", "ratio", "dssi"}`` as training will use them."""
        return [{"name": n, "ratio": self.ratios.get(n, 1.0), "dssi": self.dssi.get(n, k in DSSI_KINDS)}
                for n, k in zip(names, kinds)]

    def build(self, store_paths: list[str], names: list[str] | None = None, kinds: list[str | None] | None = None,
              **extra: Any) -> TrainConfig:
        """The TrainConfig for these input stores (``kinds``: the stage kind that made each, for DSSI's default)."""
        names = names or [posixpath.basename(posixpath.dirname(p.rstrip("/"))) for p in store_paths]
        kinds = kinds or [None] * len(names)
        stores = [{"path": p, **src} for p, src in zip(store_paths, self.sources(names, kinds))]
        return parse_config(TrainConfig, {**self.train, "stores": stores, **extra}, "train")


class TrainStageEffective(Config):
    """What a train stage runs with: the TrainConfig its inputs make (each store path stands for the input
    stage that writes it, ``<stage id>``; ratios and DSSI flags per store) and whether it runs in-process."""

    EXECUTION_FIELDS: ClassVar[tuple[str, ...]] = ("local",)
    train: TrainConfig
    local: bool = False


def effective_train_config(cfg: TrainStageConfig, inputs: dict[str, list[str]],
                           kinds: dict[str, str]) -> TrainStageEffective:
    """The stage's TrainConfig with every default filled, the model config resolved from its preset."""
    from booster.models.registry import parse_model_config

    data = inputs.get("data", [])
    extra: dict[str, Any] = {"output_dir": "<stage output dir>", "name": RUN_NAME}
    if inputs.get("validation"):
        extra["validation_store"] = f"<{inputs['validation'][0]}>"
    tcfg = cfg.build([f"<{sid}>" for sid in data], list(data), [kinds.get(sid) for sid in data], **extra)
    model_cfg = parse_model_config(tcfg.model.name, tcfg.model.config).model_dump(mode="json")
    tcfg = tcfg.model_copy(update={"model": tcfg.model.model_copy(update={"config": model_cfg})})
    return TrainStageEffective(train=tcfg, local=cfg.local)


def _experiment_of(ctx) -> str | None:
    if not (ctx.run_id and ctx.tracking_uri):
        return None
    from booster.tracking.evaluation import stage_experiment

    return stage_experiment(ctx.tracking_uri, ctx.run_id)


def train_demand(eff: TrainStageEffective) -> list[Bundle]:
    """Ray Train's worker group (booster.train.driver): ``workers`` x (``cpus_per_worker`` CPUs, one GPU with
    ``use_gpu``, ``worker_resources``); nothing beyond the task with ``local: true``."""
    t = eff.train
    if eff.local:
        return []
    return [Bundle("train worker", cpu=t.cpus_per_worker, gpu=1.0 if t.use_gpu else 0.0,
                   custom=dict(t.worker_resources), count=t.workers)]


@stage("train", config=TrainStageConfig, inputs=("data",), optional_inputs=("validation",), version="1",
       resumable=True, resources=Resources(cpu=0.5), effective=effective_train_config, demand=train_demand)
def train(cfg: TrainStageConfig, inputs, ctx):
    """Train a stereo model on the mixture of the input stores -> checkpoint (+ MLflow training run)."""
    data = inputs["data"] if isinstance(inputs["data"], list) else [inputs["data"]]
    paths = [o.file(o.result.get("dataset", "store")) for o in data]
    names = [o.stage_id for o in data]
    for field in ("ratios", "dssi"):
        unknown = sorted(set(getattr(cfg, field)) - set(names))
        if unknown:
            raise ValueError(f"{field} name {unknown} but the stage's data inputs are {names}")
    mlflow: dict[str, Any] = {"enabled": False}
    exp = _experiment_of(ctx)
    if exp:
        mlflow = {**cfg.train.get("mlflow", {}), "enabled": True, "tracking_uri": ctx.tracking_uri,
                  "experiment": exp, "parent_run_id": ctx.run_id, "run_name": f"{ctx.stage_id}-train"}
    extra: dict[str, Any] = {"output_dir": str(ctx.out_dir), "name": RUN_NAME, "mlflow": mlflow}
    if "validation" in inputs:
        v = inputs["validation"]
        extra["validation_store"] = v.file(v.result.get("dataset", "store"))
    tcfg = cfg.build(paths, names, [o.kind for o in data], **extra)
    run_dir = ctx.path(RUN_NAME)
    ctx.log(f"training {tcfg.model.name} for {tcfg.steps} steps on "
            + ", ".join(f"{n} x{s.ratio:g}{' +DSSI' if s.dssi else ''}" for n, s in zip(names, tcfg.stores)))
    if cfg.local:
        from booster.train.local import run_local as run
    else:
        from booster.train import run_training as run
    # either writes its run file and checkpoints to the output itself, a local folder or s3:// alike
    if ctx.resume and storage.exists(storage.join(run_dir, "booster_run.json")):
        ctx.log(f"resuming the cut-off training run in {run_dir}")
        result = run(None, resume=run_dir)
    else:
        storage.remove_tree(run_dir, missing_ok=True)
        result = run(tcfg)
    if not result.checkpoint_dir:
        raise RuntimeError("training finished without a checkpoint")
    ckpt = storage.normalize(result.checkpoint_dir)
    root = storage.normalize(ctx.out_dir).rstrip("/") + "/"
    rel = ckpt[len(root):] if ckpt.startswith(root) else ckpt  # relative to the output, so it moves with it
    metrics = {k: float(v) for k, v in (result.metrics or {}).items()
               if isinstance(v, (int, float)) and not isinstance(v, bool)}
    return {"checkpoint": str(rel), "train_run_id": result.mlflow_run_id, "model": tcfg.model.name,
            "metrics": {f"train/{k}": v for k, v in metrics.items()}}

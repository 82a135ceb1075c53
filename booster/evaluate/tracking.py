"""The evaluation stage's side of MLflow: an EvalResult to tags, params, metrics and files, and a logged
run back to an EvalResult. Creating, finding and linking the runs is :mod:`booster.tracking.evaluation`
(linking to the training run and the workflow stage run is described there).

Reuse: the tag ``booster.eval_key`` (runner.eval_key: predictor identity incl. the sha256 of the weights
file, protocol hash, pair-list hash) finds a FINISHED earlier run with identical inputs; its logged
per-image table and summary are returned instead of evaluating again (unless ``--force``).
"""

from __future__ import annotations

import json
import math
import os
import tempfile

import numpy as np

from booster import storage
from booster.runtime.dicts import flatten
from booster.tracking.evaluation import (
    download_artifacts,
    find_evaluation,
    list_artifacts,
    log_evaluation_run,
)
from booster.tracking.tags import (
    TAG_BENCHMARK,
    TAG_CONFIG_HASH,
    TAG_EVAL_KEY,
    TAG_MODEL,
    TAG_PREDICTOR_KIND,
    TAG_TRAIN_RUN,
    TAG_WEIGHTS,
)

__all__ = ["find_evaluation", "load_evaluation", "log_evaluation"]

#: longest param value logged (characters)
PARAM_VALUE_CHARS = 5000


def load_evaluation(run, protocol, tracking_uri: str | None = None, figures_to: str | os.PathLike | None = None):
    """Rebuild an EvalResult (reused=True) from a logged run's per_image.parquet and summary.json;
    the run's figures are copied into ``figures_to`` (a local folder or a URI) when given."""
    import pandas as pd

    from booster.evaluate.result import EvalResult

    run_id = run.info.run_id
    with tempfile.TemporaryDirectory() as tmp:
        table = pd.read_parquet(download_artifacts(run_id, "per_image.parquet", tmp, tracking_uri))
        summary = json.loads(download_artifacts(run_id, "summary.json", tmp, tracking_uri).read_text())
    figures: list[os.PathLike | str] = []
    if figures_to is not None and list_artifacts(run_id, "figures", tracking_uri):
        storage.makedirs(figures_to)
        with tempfile.TemporaryDirectory() as tmp:
            local = download_artifacts(run_id, "figures", tmp, tracking_uri)  # a local Path
            for f in sorted(local.iterdir()):
                target = storage.join(figures_to, f.name)
                storage.write_bytes(target, f.read_bytes())
                figures.append(storage.local_or_uri(target))
    nanify = {a: {k: (math.nan if v is None else float(v)) for k, v in m.items()}
              for a, m in summary["summary"].items()}
    return EvalResult(benchmark=summary["benchmark"], protocol=protocol, predictor=summary["predictor"],
                      identity=summary["identity"], per_image=table, summary=nanify,
                      hist_counts=np.asarray(summary["hist_counts"], np.int64),
                      hist_max_err=float(summary["hist_max_err"]), eval_key=summary["eval_key"],
                      run_id=run_id, reused=True, train_run_id=run.data.tags.get(TAG_TRAIN_RUN),
                      figures=figures)


def log_evaluation(result, tracking_uri: str | None = None, experiment: str = "booster-evaluate") -> str:
    """Log ``result`` as a new run (metrics of both aggregations, protocol, per-image table, figures);
    returns the run id."""
    from booster.evaluate.protocols import describe_protocols
    from booster.evaluate.result import write_result_files

    tags = {TAG_BENCHMARK: result.benchmark, TAG_CONFIG_HASH: result.protocol.config_hash(),
            TAG_EVAL_KEY: result.eval_key, TAG_MODEL: result.predictor,
            TAG_PREDICTOR_KIND: str(result.identity.get("kind", ""))}
    if result.identity.get("weights_sha256"):
        tags[TAG_WEIGHTS] = result.identity["weights_sha256"]
    params = {**flatten(result.protocol.model_dump(mode="json"), "protocol."),
              **flatten(result.identity, "predictor.")}
    params = {k: str(v)[:PARAM_VALUE_CHARS] for k, v in params.items()}
    params["n_pairs"] = str(len(result.per_image))
    metrics = {f"{agg}.{k}": float(v) for agg, vals in result.summary.items() for k, v in vals.items()
               if not math.isnan(v)}
    metrics["n_pairs_no_valid"] = float((result.per_image["n_valid"] == 0).sum())
    metrics["mean_time_s"] = float(result.per_image["time_s"].mean())
    with tempfile.TemporaryDirectory() as tmp:  # one upload of everything
        write_result_files(result, tmp)
        storage.write_text(storage.join(tmp, "protocol.txt"), describe_protocols([result.protocol]) + "\n")
        if result.figures:
            storage.makedirs(storage.join(tmp, "figures"))
            for fig in result.figures:  # local files or URIs
                storage.write_bytes(storage.join(tmp, "figures", storage.basename(fig)), storage.read_bytes(fig))
        return log_evaluation_run(
            run_name=f"eval-{result.benchmark}-{result.predictor}", tags=tags, params=params, metrics=metrics,
            artifact_dir=tmp, train_run_id=result.train_run_id, experiment=experiment, tracking_uri=tracking_uri)

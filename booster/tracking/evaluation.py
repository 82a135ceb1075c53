"""MLflow for evaluation runs: find an earlier identical one, fetch its files, log a new one linked to
its training run, and attach it to the workflow stage run that made it.

Linking (the choice made here): an evaluation of a checkpoint carries ``booster.train_run_id`` = the
training run id read from the checkpoint and ``booster.input_runs`` = the same id. When that training run
is in the same tracking store, the evaluation run is also made its **child**: it is created in the
training run's experiment with ``mlflow.parentRunId`` (the tag MLflow's UI nests by; the run need not be
active). Runs with no training run (SGBM, tests) go to the ``experiment`` given.

Model metrics: when that training run logged its final weights as a LoggedModel (``booster.logged_model_id``),
the evaluation's metrics are logged against that model too (``model_id``; dataset = the benchmark, digest = the
protocol's config hash), the model is the run's input and the run carries the same tag, so MLflow's model view
lists each model's zero-shot scores.

This module knows nothing of EvalResult: ``booster.evaluate.tracking`` turns a result into tags, params,
metrics and a directory of files, and back.
"""

from __future__ import annotations

import os

from booster import storage
from booster.tracking.client import (
    experiment_id,
    get_client,
    log_metrics,
    log_params,
    run_experiment_id,
    source_tags,
)
from booster.tracking.tags import (
    PARENT_RUN_TAG,
    TAG_BENCHMARK,
    TAG_CONFIG_HASH,
    TAG_EVAL_KEY,
    TAG_INPUT_RUNS,
    TAG_LOGGED_MODEL,
    TAG_STAGE,
    TAG_TRAIN_RUN,
    TAG_WORKFLOW_STAGE_RUN,
)

STAGE = "evaluate"  # the booster.stage of an evaluation run


def find_evaluation(eval_key: str, tracking_uri: str | None = None):
    """The newest FINISHED evaluation run tagged ``booster.eval_key = eval_key`` in any active experiment,
    or None."""
    client = get_client(tracking_uri)
    exp_ids: list[str] = []
    token = None
    while True:
        page = client.search_experiments(page_token=token)
        exp_ids += [e.experiment_id for e in page]
        token = page.token
        if not token:
            break
    if not exp_ids:
        return None
    runs = client.search_runs(
        exp_ids, f"tags.`{TAG_EVAL_KEY}` = '{eval_key}' and attributes.status = 'FINISHED'",
        max_results=1, order_by=["attributes.start_time DESC"])
    return runs[0] if runs else None


def download_artifacts(run_id: str, path: str, dst: str | os.PathLike, tracking_uri: str | None = None) -> os.PathLike:
    """Artifact ``path`` (a file or a directory) of ``run_id`` downloaded under the local folder ``dst``; its local
    path (a ``pathlib.Path``). MLflow downloads to the local disk only: a URI ``dst`` is refused (StorageError)."""
    local = str(storage.local_path(dst))
    return storage.local_path(get_client(tracking_uri).download_artifacts(run_id, path, local))


def list_artifacts(run_id: str, path: str | None = None, tracking_uri: str | None = None) -> list[str]:
    """Paths of the artifacts directly under ``path`` of ``run_id``."""
    return [f.path for f in get_client(tracking_uri).list_artifacts(run_id, path)]


def log_evaluation_run(
    *,
    run_name: str,
    tags: dict[str, str],
    params: dict,
    metrics: dict[str, float],
    artifact_dir: str | os.PathLike,
    train_run_id: str | None = None,
    experiment: str = "booster-evaluate",
    tracking_uri: str | None = None,
) -> str:
    """A new FINISHED evaluation run (``booster.stage=evaluate``, the git tags and MLflow's user/source
    tags, then ``tags``) holding ``params`` (flattened), ``metrics`` at step 0 and the files under
    ``artifact_dir`` at the artifact root; linked to ``train_run_id`` as described in the module
    docstring. FAILED, and the error raised, when logging fails part way. Returns the run id."""
    from mlflow.tracking.context.registry import resolve_tags

    local_dir = str(storage.local_path(artifact_dir))  # MLflow logs a local folder: a URI is refused before the run
    client = get_client(tracking_uri)
    train_exp = run_experiment_id(client, train_run_id)
    exp_id = train_exp if train_exp is not None else experiment_id(client, experiment)
    all_tags = {**source_tags(), TAG_STAGE: STAGE, **tags}
    if train_run_id:
        all_tags[TAG_TRAIN_RUN] = train_run_id
        all_tags[TAG_INPUT_RUNS] = train_run_id
        if train_exp is not None:
            all_tags[PARENT_RUN_TAG] = train_run_id
    model_id = logged_model_of(client, train_run_id) if train_exp is not None else None
    if model_id:
        all_tags[TAG_LOGGED_MODEL] = model_id
    run_id = client.create_run(exp_id, run_name=run_name, tags=resolve_tags(all_tags)).info.run_id
    try:
        log_params(client, run_id, params)
        dataset = (tags[TAG_BENCHMARK], tags.get(TAG_CONFIG_HASH, "")[:16] or "-") if TAG_BENCHMARK in tags else None
        log_metrics(client, run_id, metrics, model_id=model_id, dataset=dataset if model_id else None)
        if model_id:
            from mlflow.entities import LoggedModelInput

            client.log_inputs(run_id, models=[LoggedModelInput(model_id)])
        client.log_artifacts(run_id, local_dir)
    except BaseException:
        client.set_terminated(run_id, status="FAILED")
        raise
    client.set_terminated(run_id, status="FINISHED")
    return run_id


def logged_model_of(client, train_run_id: str | None) -> str | None:
    """The LoggedModel of a training run's final weights (its ``booster.logged_model_id`` tag), or None."""
    if not train_run_id:
        return None
    try:
        return client.get_run(train_run_id).data.tags.get(TAG_LOGGED_MODEL) or None
    except Exception:  # noqa: BLE001 - not in this store: no model to link
        return None


def stage_experiment(tracking_uri: str | None, stage_run_id: str) -> str:
    """The experiment name of a workflow stage run (where its evaluation runs without a training run go)."""
    client = get_client(tracking_uri)
    return client.get_experiment(client.get_run(stage_run_id).info.experiment_id).name


def link_to_stage_run(tracking_uri: str | None, eval_run_id: str, stage_run_id: str) -> None:
    """Tag an evaluation run with the workflow stage run that made it; an evaluation with no parent (an
    SGBM baseline: no training run) becomes the stage run's child, so it sits inside its workflow run."""
    client = get_client(tracking_uri)
    client.set_tag(eval_run_id, TAG_WORKFLOW_STAGE_RUN, stage_run_id)
    if PARENT_RUN_TAG not in client.get_run(eval_run_id).data.tags:
        client.set_tag(eval_run_id, PARENT_RUN_TAG, stage_run_id)

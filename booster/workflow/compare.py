"""`booster compare`: the paper's tables from MLflow runs, with each arm's delta against its baseline.

Where the numbers come from (``collect_records``): the newest workflow run of the experiment (a parent
run tagged ``booster.workflow``); its evaluation stages (``booster.kind`` = ``evaluate``) carry the tags
``booster.arm``, ``booster.group`` and ``booster.baseline`` from the workflow file, and metrics named
``<benchmark>/<metric>``. A stage served from cache has no metrics of its own: they are read from the run
named by its ``booster.cached_from`` tag. Everything goes through ``MlflowClient.search_runs`` /
``get_run``, so a SQLite store and a tracking server behave the same.

Paper tables: an evaluation tagged ``booster.paper`` (the workflow stage tag ``paper: Table N``) reproduces the
row ``(group, arm)`` of that paper table; :func:`build_paper_tables` lays each such table out in the paper's
order with the published figures (``booster.workflow.paper_tables``) beside, as plain data (``paper_tables``
in :func:`compare`'s result), and the Markdown shows them before the arm-against-baseline tables.

Pure part (``records_frame``, ``group_tables``, ``build_paper_tables``, ``to_markdown``, ``bar_charts``) works on
plain rows.
"""

from __future__ import annotations

import io
import math
import os
from dataclasses import dataclass
from typing import Any

from booster import storage
from booster import tracking as T
from booster.errors import UserError
from booster.storage.location import local_or_uri
from booster.workflow import paper_tables as P

#: shown unless ``metrics`` says otherwise (``["all"]`` keeps every logged metric)
DEFAULT_METRICS = ("epe", "bad_2", "d1")


@dataclass
class Record:
    group: str
    arm: str
    baseline: str | None
    benchmark: str
    metric: str
    value: float
    run_id: str
    paper: str | None = None  # the paper table this evaluation reproduces (stage tag ``paper``)


def latest_workflow_run(client, experiment: str, workflow_run_id: str | None = None):
    exp = client.get_experiment_by_name(experiment)
    if exp is None:
        names = ", ".join(e.name for e in client.search_experiments()) or "none"
        raise UserError(f"no MLflow experiment '{experiment}' in this store (experiments: {names})")
    if workflow_run_id:
        return exp, client.get_run(workflow_run_id)
    runs = client.search_runs(
        [exp.experiment_id], f"tags.`{T.TAG_WORKFLOW}` != ''", order_by=["attributes.start_time DESC"], max_results=200
    )
    parents = [r for r in runs if T.PARENT_RUN_TAG not in r.data.tags]
    if not parents:
        raise UserError(f"experiment '{experiment}' has no workflow runs (run `booster workflow run FILE` first)")
    return exp, parents[0]


def collect_records(client, experiment: str, workflow_run_id: str | None = None) -> tuple[list[Record], Any]:
    exp, parent = latest_workflow_run(client, experiment, workflow_run_id)
    kids = client.search_runs(
        [exp.experiment_id],
        f"tags.`{T.PARENT_RUN_TAG}` = '{parent.info.run_id}' and tags.`{T.TAG_KIND}` = 'evaluate'",
        max_results=5000,
        order_by=["attributes.start_time ASC"],
    )
    records: list[Record] = []
    kids = sorted(kids, key=lambda r: int(r.data.tags.get(T.TAG_STAGE_INDEX, 10**6)))
    for r in kids:
        tags = r.data.tags
        src = r
        if tags.get(T.TAG_CACHED_FROM):
            src = client.get_run(tags[T.TAG_CACHED_FROM])
        arm = tags.get(T.TAG_ARM) or tags.get(T.TAG_STAGE_ID, r.info.run_name)
        for name, value in src.data.metrics.items():
            if "/" not in name:
                continue
            bench, metric = name.split("/", 1)
            records.append(
                Record(tags.get(T.TAG_GROUP, "results"), arm, tags.get(T.TAG_BASELINE), bench, metric, float(value),
                       src.info.run_id, tags.get(f"booster.{P.PAPER_TAG}"))
            )
    if not records:
        raise UserError(
            f"workflow run {parent.info.run_id} of '{experiment}' has no evaluation metrics "
            "(did its evaluate stages finish? see `booster workflow status`)"
        )
    return records, parent


def records_frame(records: list[Record]):
    """Long table: group, arm, baseline, benchmark, metric, value, delta (vs the arm's baseline), run_id."""
    import pandas as pd

    df = pd.DataFrame([r.__dict__ for r in records])
    base = df.set_index(["group", "arm", "benchmark", "metric"])["value"]
    base = base[~base.index.duplicated(keep="first")]

    def delta(row) -> float:
        if not row["baseline"] or row["baseline"] == row["arm"]:
            return 0.0 if row["baseline"] == row["arm"] else math.nan
        return row["value"] - base.get((row["group"], row["baseline"], row["benchmark"], row["metric"]), math.nan)

    df["delta"] = df.apply(delta, axis=1) if len(df) else []
    # groups and arms keep the order of the workflow file (records arrive in stage declaration order)
    group_rank = {g: i for i, g in enumerate(dict.fromkeys(df["group"]))}
    df["_g"], df["_o"] = df["group"].map(group_rank), range(len(df))
    return df.sort_values(["_g", "benchmark", "metric", "_o"]).drop(columns=["_g", "_o"]).reset_index(drop=True)


def _arm_order(sub) -> list[str]:
    """Baselines first, then arms in the order they appear."""
    arms = list(dict.fromkeys(sub["arm"]))
    bases = [a for a in dict.fromkeys(sub["baseline"].dropna()) if a in arms]
    return bases + [a for a in arms if a not in bases]


def group_tables(df) -> dict[str, Any]:
    """Per group: rows = arms, columns = (benchmark, metric) values and deltas."""

    out = {}
    for group, sub in df.groupby("group", sort=False):
        arms = _arm_order(sub)
        wide = sub.pivot_table(index="arm", columns=["benchmark", "metric"], values=["value", "delta"], aggfunc="first")
        wide = wide.reindex(arms)
        out[group] = (wide, sub.drop_duplicates("arm").set_index("arm")["baseline"].reindex(arms))
    return out


def _fmt(v: float, signed: bool = False) -> str:
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "–"
    return f"{v:+.3f}" if signed else f"{v:.3f}"


def to_markdown(df, title: str) -> str:
    lines = [f"# {title}", ""]
    metric_order = {m: i for i, m in enumerate(dict.fromkeys([*DEFAULT_METRICS, *sorted(df["metric"].unique())]))}
    for group, (wide, baselines) in group_tables(df).items():
        cols = sorted({(b, m) for (_, b, m) in wide.columns}, key=lambda bm: (bm[0], metric_order[bm[1]]))
        lines.append(f"## {group}")
        lines.append("")
        header = "| arm | baseline | " + " | ".join(f"{b} {m}" for b, m in cols) + " |"
        lines += [header, "|" + "---|" * (2 + len(cols))]
        for arm in wide.index:
            cells = []
            for b, m in cols:
                v = wide.get(("value", b, m), {}).get(arm, math.nan) if ("value", b, m) in wide.columns else math.nan
                d = wide[("delta", b, m)].get(arm, math.nan) if ("delta", b, m) in wide.columns else math.nan
                is_base = baselines.get(arm) in (None, arm) or (isinstance(baselines.get(arm), float))
                cells.append(_fmt(v) if is_base or math.isnan(d) else f"{_fmt(v)} ({_fmt(d, True)})")
            base = baselines.get(arm)
            base_s = "—" if not isinstance(base, str) or base == arm else base
            lines.append(f"| {arm} | {base_s} | " + " | ".join(cells) + " |")
        lines.append("")
    lines.append("Values: lower is better for every error metric (EPE in px; d1 / bad_N in %). "
                 "(±x): the arm minus its baseline on the same benchmark.")
    return "\n".join(lines) + "\n"


def build_paper_tables(records: list[Record], published: list[P.PublishedValue],
                       metrics: list[str] | None = None) -> list[dict[str, Any]]:
    """One :func:`~booster.workflow.paper_tables.paper_table` per paper table the records name (in the order
    they first appear), restricted to ``metrics`` (None: all). Records without a ``paper`` tag are not in any."""
    if metrics is not None:
        published = [p for p in published if p.metric in metrics]
    tables = list(dict.fromkeys(r.paper for r in records if r.paper))
    out = []
    for table in tables:
        rows = [r.__dict__ for r in records if r.paper == table]
        out.append(P.paper_table(rows, published, table))
    return out


def bar_charts(df, out_dir: str | os.PathLike) -> list:
    """One PNG per benchmark: a panel per metric, bars = arms (grouped by table group), written under
    ``out_dir`` (a local path or a URI); their locations (:func:`~booster.storage.location.local_or_uri`: a
    ``pathlib.Path`` for a local file, the URI for a remote one)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    storage.makedirs(out_dir)
    paths = []
    for bench, sub in df.groupby("benchmark"):
        rank = {m: i for i, m in enumerate(DEFAULT_METRICS)}
        metrics = sorted(dict.fromkeys(sub["metric"]), key=lambda m: (rank.get(m, len(rank)), m))
        panel_w = max(4.0, 1.0 + 0.55 * sub["arm"].nunique())  # inches
        fig, axes = plt.subplots(1, len(metrics), figsize=(panel_w * len(metrics) ** 0.5 + 2.5 * len(metrics), 3.8),
                                 squeeze=False)
        for ax, metric in zip(axes[0], metrics):
            m = sub[sub["metric"] == metric]
            labels, vals, colors = [], [], []
            for gi, (group, g) in enumerate(m.groupby("group", sort=False)):
                for arm in _arm_order(g):
                    labels.append(f"{arm}" if m["group"].nunique() == 1 else f"{group}: {arm}")
                    vals.append(float(g[g["arm"] == arm]["value"].iloc[0]))
                    colors.append(f"C{gi}")
            ax.bar(range(len(vals)), vals, color=colors)
            for i, v in enumerate(vals):
                ax.text(i, v, f"{v:.2f}", ha="center", va="bottom", fontsize=7)
            ax.set_xticks(range(len(vals)), labels, rotation=35, ha="right", fontsize=7)
            ax.set_title(f"{bench}: {metric}", fontsize=9)
            ax.set_ylabel(metric + (" (px)" if metric == "epe" else " (%)"), fontsize=8)
        fig.tight_layout()
        p = storage.join(out_dir, f"{bench.replace('/', '_')}.png")
        png = io.BytesIO()
        fig.savefig(png, format="png", dpi=110)
        plt.close(fig)
        storage.write_bytes(p, png.getvalue())
        paths.append(local_or_uri(p))
    return paths


def refuse_unfinished(parent, allow_partial: bool) -> None:
    """A workflow run that is still RUNNING, or ended FAILED/KILLED, gives a partial table: refuse it,
    naming the run, unless ``allow_partial``."""
    status = parent.info.status
    if status != "FINISHED" and not allow_partial:
        raise UserError(f"workflow run {parent.info.run_id} ({parent.info.run_name}) is {status}: its table "
                        "would be partial; wait for it / rerun the workflow, or pass --allow-partial")


def compare(experiment: str, *, tracking_uri: str | None = None, out_dir: str | os.PathLike | None = None,
            workflow_run_id: str | None = None, metrics: list[str] | None = None,
            allow_partial: bool = False) -> dict[str, Any]:
    """Build the tables (Markdown + CSV) and charts; returns {"markdown", "frame", "paper_tables", "csv", "charts",
    "workflow_run"} (``paper_tables``: :func:`build_paper_tables`, plain data). With ``out_dir`` (a local path
    or a URI) ``tables.md``, ``tables.csv`` and ``charts/<benchmark>.png`` are written there; ``csv`` and
    ``charts`` are their locations (a ``pathlib.Path`` locally, else the URI).
    Refuses a workflow run that is not FINISHED unless ``allow_partial`` (:func:`refuse_unfinished`)."""
    client = T.get_client(tracking_uri)
    records, parent = collect_records(client, experiment, workflow_run_id)
    refuse_unfinished(parent, allow_partial)
    metrics = list(DEFAULT_METRICS) if metrics is None else metrics
    if metrics != ["all"]:
        records = [r for r in records if r.metric in metrics]
        if not records:
            raise UserError(f"none of the metrics {metrics} were logged in '{experiment}'")
    df = records_frame(records)
    papers = build_paper_tables(records, P.load_published(), None if metrics == ["all"] else metrics)
    md = to_markdown(df, f"{experiment} (workflow run {parent.info.run_id})")
    if papers:
        head, rest = md.split("\n", 1)
        md = "\n".join([head, "", *(P.paper_table_markdown(t) for t in papers),
                         "# Measured arms against their baselines", rest])
    result: dict[str, Any] = {"markdown": md, "frame": df, "paper_tables": papers, "workflow_run": parent.info.run_id,
                              "charts": []}
    if out_dir is not None:
        out = storage.normalize(out_dir)
        storage.makedirs(out)
        storage.write_text(storage.join(out, "tables.md"), md)
        storage.write_text(storage.join(out, "tables.csv"), df.to_csv(index=False))
        result["csv"] = local_or_uri(storage.join(out, "tables.csv"))
        result["charts"] = bar_charts(df, storage.join(out, "charts"))
    return result

"""Summary tables in the paper's layout: rows = models, columns = dataset x metric (EPE px, D1 %, >2px %)."""

from __future__ import annotations

import math
import os
from typing import Any, Iterable

from booster import storage

METRIC_LABELS = {"epe": "EPE", "d1": "D1", "bad_0.5": ">0.5px", "bad_1": ">1px", "bad_2": ">2px", "bad_3": ">3px"}
PAPER_METRICS = ("epe", "d1", "bad_2")
CONSOLE_METRICS = ("epe", "d1", "bad_1", "bad_2", "bad_3")
AGG_LABELS = {"per_image": "mean over images (OpenStereo)", "pooled": "pooled over all scored pixels"}


def summary_table(results: Iterable[Any], metrics: tuple[str, ...] = PAPER_METRICS, aggregation: str = "per_image"):
    """pandas DataFrame, index = predictor names (first-seen order), MultiIndex columns (dataset title, metric
    label); datasets in first-seen order. A (model, dataset) never evaluated is NaN."""
    import pandas as pd

    results = list(results)
    models = list(dict.fromkeys(r.predictor for r in results))
    datasets = list(dict.fromkeys(r.protocol.title for r in results))
    cols = pd.MultiIndex.from_tuples([(d, METRIC_LABELS[m]) for d in datasets for m in metrics],
                                     names=["dataset", "metric"])
    table = pd.DataFrame(math.nan, index=pd.Index(models, name="model"), columns=cols)
    for r in results:
        for m in metrics:
            table.loc[r.predictor, (r.protocol.title, METRIC_LABELS[m])] = r.summary[aggregation][m]
    return table


def table_header(aggregation: str) -> str:
    return (f"EPE in px; D1 (|d-gt| > 3 px and > 5 % of gt) and >Npx in % of scored pixels; "
            f"aggregation: {AGG_LABELS[aggregation]}.")


def _fmt(v: float, digits: int) -> str:
    return "-" if v is None or (isinstance(v, float) and math.isnan(v)) else f"{v:.{digits}f}"


def to_markdown(table, aggregation: str = "per_image", digits: int = 2) -> str:
    """GitHub Markdown: a two-level header flattened as 'Dataset EPE', with the aggregation stated above."""
    heads = ["Model"] + [f"{d} {m}" for d, m in table.columns]
    lines = [f"_{table_header(aggregation)}_", "", "| " + " | ".join(heads) + " |",
             "|" + "|".join(["---"] + ["---:"] * (len(heads) - 1)) + "|"]
    for model, row in table.iterrows():
        lines.append("| " + " | ".join([str(model)] + [_fmt(v, digits) for v in row.tolist()]) + " |")
    return "\n".join(lines) + "\n"


def to_text(table, aggregation: str = "per_image", digits: int = 2) -> str:
    """Fixed-width console rendering with a dataset row over a metric row."""
    datasets = list(dict.fromkeys(d for d, _ in table.columns))
    metric_labels = [m for _, m in table.columns]
    cells = [[_fmt(v, digits) for v in row.tolist()] for _, row in table.iterrows()]
    names = [str(m) for m in table.index]
    wname = max([len("model")] + [len(n) for n in names])
    wcol = max([len(m) for m in metric_labels] + [len(c) for r in cells for c in r] + [6])
    per = len(metric_labels) // max(len(datasets), 1)
    group_w = per * (wcol + 2) - 2
    top = " " * wname + "  " + "  ".join(f"{d[:group_w]:^{group_w}}" for d in datasets)
    mid = f"{'model':<{wname}}  " + "  ".join(f"{m:>{wcol}}" for m in metric_labels)
    lines = [table_header(aggregation), top, mid, "-" * len(mid)]
    for n, r in zip(names, cells):
        lines.append(f"{n:<{wname}}  " + "  ".join(f"{c:>{wcol}}" for c in r))
    return "\n".join(lines)


def write_reports(results: list[Any], out_dir: str | os.PathLike,
                  aggregation: str = "per_image") -> list[os.PathLike | str]:
    """summary.md (paper metrics, both aggregations), summary.csv (all metrics, both aggregations), in ``out_dir``
    (a local folder or a URI, through booster.storage)."""
    import pandas as pd

    storage.makedirs(out_dir)
    md_file, csv_file = storage.join(out_dir, "summary.md"), storage.join(out_dir, "summary.csv")
    other = "pooled" if aggregation == "per_image" else "per_image"
    from booster.evaluate.protocols import describe_protocols

    protocols = list({r.protocol.name: r.protocol for r in results}.values())
    md = ["# Zero-shot evaluation", "", to_markdown(summary_table(results, aggregation=aggregation), aggregation),
          "", to_markdown(summary_table(results, aggregation=other), other), "", "## Protocols", "",
          "```", describe_protocols(protocols), "```", ""]
    storage.write_text(md_file, "\n".join(md))
    rows = []
    for r in results:
        for agg, vals in r.summary.items():
            rows.append({"model": r.predictor, "benchmark": r.benchmark, "dataset": r.protocol.title,
                         "aggregation": agg, "n_pairs": len(r.per_image), **vals,
                         "mlflow_run_id": r.run_id, "reused": r.reused})
    storage.write_text(csv_file, pd.DataFrame(rows).to_csv(index=False))
    return [storage.local_or_uri(md_file), storage.local_or_uri(csv_file)]

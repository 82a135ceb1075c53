"""The outcome of one evaluation (predictor x benchmark) and the files it is written to.

    per_image.csv / per_image.parquet   one row per pair: id, size, sums and counts, that image's metrics
    summary.json                        benchmark, predictor, identity, eval key, summaries, error histogram
    protocol.json                       the protocol the pairs were scored under

Pure data and files: no Ray, no MLflow (``tracking.py`` logs these files; ``runner.py`` makes them).
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from booster.evaluate.protocols import Protocol


@dataclass
class EvalResult:
    benchmark: str
    protocol: Protocol
    predictor: str  # display name (a row of the summary table)
    identity: dict[str, Any]
    per_image: Any  # pandas.DataFrame, one row per pair (see evaluate_pair)
    summary: dict[str, dict[str, float]]  # aggregation ('per_image' | 'pooled') -> metric -> value
    hist_counts: np.ndarray  # (bins + 1,) pooled |error| histogram, last bin = overflow
    hist_max_err: float
    eval_key: str
    out_dir: Path | None = None
    figures: list[Path] = field(default_factory=list)
    run_id: str | None = None
    reused: bool = False
    train_run_id: str | None = None

    def metric(self, name: str, aggregation: str = "per_image") -> float:
        return self.summary[aggregation][name]


def safe_name(pair_id: str) -> str:
    """A pair id as a file name ('kitti2015/000000_10' -> 'kitti2015__000000_10')."""
    return "".join(c if c.isalnum() or c in "-_." else "_" for c in pair_id.replace("/", "__"))


def write_result_files(result: EvalResult, out_dir: Path) -> list[Path]:
    """per_image.csv / per_image.parquet / summary.json / protocol.json under ``out_dir``."""
    out_dir.mkdir(parents=True, exist_ok=True)
    paths = [out_dir / "per_image.csv", out_dir / "per_image.parquet", out_dir / "summary.json",
             out_dir / "protocol.json"]
    result.per_image.to_csv(paths[0], index=False)
    result.per_image.to_parquet(paths[1], index=False)

    def clean(d):  # JSON has no NaN
        return {a: {k: (None if isinstance(v, float) and math.isnan(v) else v) for k, v in m.items()}
                for a, m in d.items()}

    paths[2].write_text(json.dumps({"benchmark": result.benchmark, "predictor": result.predictor,
                                    "identity": result.identity, "eval_key": result.eval_key,
                                    "summary": clean(result.summary),
                                    "hist_counts": result.hist_counts.tolist(),
                                    "hist_max_err": result.hist_max_err}, indent=2, default=str))
    paths[3].write_text(result.protocol.model_dump_json(indent=2))
    return paths

"""The outcome of one evaluation (predictor x benchmark) and the files it is written to.

    per_image.csv / per_image.parquet   one row per pair: id, size, sums and counts, that image's metrics
    summary.json                        benchmark, predictor, identity, eval key, summaries, error histogram
    protocol.json                       the protocol the pairs were scored under

Pure data and files: no Ray, no MLflow (``tracking.py`` logs these files; ``runner.py`` makes them). The files go
through :mod:`booster.storage`: ``out_dir`` is a local folder, ``s3://`` or ``gs://``.
"""

from __future__ import annotations

import io
import json
import math
import os
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from booster import storage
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
    out_dir: os.PathLike | str | None = None  # a local Path, or the URI of a remote folder (storage.local_or_uri)
    figures: list[os.PathLike | str] = field(default_factory=list)
    run_id: str | None = None
    reused: bool = False
    train_run_id: str | None = None

    def metric(self, name: str, aggregation: str = "per_image") -> float:
        return self.summary[aggregation][name]


def safe_name(pair_id: str) -> str:
    """A pair id as a file name ('kitti2015/000000_10' -> 'kitti2015__000000_10')."""
    return "".join(c if c.isalnum() or c in "-_." else "_" for c in pair_id.replace("/", "__"))


def npy_bytes(arr: np.ndarray) -> bytes:
    """``arr`` as the bytes of a ``.npy`` file (what ``np.save`` writes)."""
    buf = io.BytesIO()
    np.save(buf, arr)
    return buf.getvalue()


def read_npy(location: str | os.PathLike) -> np.ndarray:
    """A ``.npy`` file at a location (local or remote), never unpickling objects."""
    return np.load(io.BytesIO(storage.read_bytes(location)), allow_pickle=False)


def write_result_files(result: EvalResult, out_dir: str | os.PathLike) -> list[os.PathLike | str]:
    """per_image.csv / per_image.parquet / summary.json / protocol.json under ``out_dir`` (each written whole or
    not at all, ``storage.write_bytes``); returns them as ``storage.local_or_uri`` gives."""
    storage.makedirs(out_dir)
    paths = [storage.join(out_dir, name) for name in ("per_image.csv", "per_image.parquet", "summary.json",
                                                       "protocol.json")]
    storage.write_text(paths[0], result.per_image.to_csv(index=False))
    parquet = io.BytesIO()
    result.per_image.to_parquet(parquet, index=False)
    storage.write_bytes(paths[1], parquet.getvalue())

    def clean(d):  # JSON has no NaN
        return {a: {k: (None if isinstance(v, float) and math.isnan(v) else v) for k, v in m.items()}
                for a, m in d.items()}

    summary = {"benchmark": result.benchmark, "predictor": result.predictor, "identity": result.identity,
               "eval_key": result.eval_key, "summary": clean(result.summary),
               "hist_counts": result.hist_counts.tolist(), "hist_max_err": result.hist_max_err}
    storage.write_text(paths[2], json.dumps(summary, indent=2, default=str))
    storage.write_text(paths[3], result.protocol.model_dump_json(indent=2))
    return [storage.local_or_uri(p) for p in paths]

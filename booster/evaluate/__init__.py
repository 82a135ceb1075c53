"""Zero-shot evaluation: metrics, benchmark protocols, predictors, the runner, reports, figures, MLflow runs.

    metrics.py     EPE, D1, bad-N over a mask; per-image and pixel-pooled aggregation
    protocols.py   the table of benchmark protocols (which pairs, which pixels count)
    datasets.py    pair loaders (benchmark readers, the motorcycle pair, procedural scenes, in-memory)
    predictors.py  checkpoint / in-memory model, OpenCV SGBM baseline, oracle / callable (tests)
    padding.py     pad to a predictor's multiple and crop back
    result.py      EvalResult and its files (per-image tables, summary, protocol)
    runner.py      evaluate_model / evaluate_benchmarks (plain loop or Ray actors)
    report.py      summary tables in the paper's layout (Markdown, CSV, console)
    figures.py     best / median / worst grids, error histogram
    tracking.py    MLflow runs linked to the training run, reuse of identical evaluations
    config.py      EvalConfig, SGBMConfig

Heavy imports (ray, torch, mlflow, matplotlib) happen inside the functions that use them.
"""

from __future__ import annotations

_EXPORTS = {
    "evaluate_model": "booster.evaluate.runner",
    "evaluate_benchmarks": "booster.evaluate.runner",
    "EvalResult": "booster.evaluate.result",
    "EvalConfig": "booster.evaluate.config",
    "SGBMConfig": "booster.evaluate.config",
    "get_protocol": "booster.evaluate.protocols",
    "PROTOCOLS": "booster.evaluate.protocols",
    "CheckpointPredictor": "booster.evaluate.predictors",
    "SGBMPredictor": "booster.evaluate.predictors",
    "summary_table": "booster.evaluate.report",
}


def __getattr__(name: str):
    if name in _EXPORTS:
        import importlib

        return getattr(importlib.import_module(_EXPORTS[name]), name)
    raise AttributeError(f"module 'booster.evaluate' has no attribute {name!r}")


__all__ = sorted(_EXPORTS)

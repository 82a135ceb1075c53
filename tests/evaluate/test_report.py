"""Summary tables in the paper's layout and the best/median/worst pick."""

import math

import pandas as pd

from booster.evaluate.config import EvalConfig
from booster.evaluate.datasets import InMemoryLoader
from booster.evaluate.figures import pick_best_median_worst
from booster.evaluate.predictors import OraclePredictor
from booster.evaluate.protocols import get_protocol
from booster.evaluate.report import summary_table, to_markdown, to_text, write_reports
from booster.evaluate.runner import evaluate_model
from tests.evaluate.helpers import MEMORY_PROTOCOL, three_samples

LOCAL = EvalConfig(local=True, mlflow=False, figures=False)


def results():
    out = []
    other = MEMORY_PROTOCOL.model_copy(update={"name": "memory2", "title": "Memory2"})
    for pred in (OraclePredictor(name="exact"), OraclePredictor(offset=1.0, name="plus1")):
        for proto in (MEMORY_PROTOCOL, other):
            out.append(evaluate_model(pred, proto, LOCAL, loader=InMemoryLoader(three_samples())))
    return out


def test_paper_layout_rows_models_columns_dataset_metric(tmp_path):
    rs = results()
    t = summary_table(rs)
    assert list(t.index) == ["exact", "plus1"]
    assert list(t.columns) == [("Memory", "EPE"), ("Memory", "D1"), ("Memory", ">2px"),
                               ("Memory2", "EPE"), ("Memory2", "D1"), ("Memory2", ">2px")]
    assert t.loc["plus1", ("Memory2", "EPE")] == 1.0 and t.loc["exact", ("Memory", "D1")] == 0.0
    md = to_markdown(t)
    assert "aggregation: mean over images (OpenStereo)" in md and "| plus1 | 1.00 | 0.00 | 0.00 |" in md
    assert "pooled over all scored pixels" in to_text(summary_table(rs, aggregation="pooled"), "pooled")
    paths = write_reports(rs, tmp_path)
    csv = pd.read_csv(paths[1])
    assert len(csv) == 8 and set(csv["aggregation"]) == {"per_image", "pooled"}


def test_missing_cell_is_nan():
    rs = results()[:3]  # plus1 was not run on Memory2
    t = summary_table(rs)
    assert math.isnan(t.loc["plus1", ("Memory2", "EPE")])
    assert "| plus1 | 1.00 | 0.00 | 0.00 | - | - | - |" in to_markdown(t)


def test_best_median_worst_skips_images_without_pixels():
    df = pd.DataFrame({"id": ["a", "b", "c", "d", "e"], "n_valid": [5, 5, 0, 5, 5],
                       "epe": [3.0, 1.0, float("nan"), 2.0, 4.0]})
    assert pick_best_median_worst(df) == [("best", "b"), ("median", "d"), ("worst", "e")]
    one = df.iloc[:1]
    assert pick_best_median_worst(one) == [("best", "a")]


def test_iters_from_config_reach_the_predictor():
    seen = []

    class Spy(OraclePredictor):
        iters = None

        def predict_sample(self, sample):
            seen.append(self.iters)
            return super().predict_sample(sample)

    evaluate_model(Spy(), get_protocol(MEMORY_PROTOCOL), EvalConfig(local=True, mlflow=False, figures=False, iters=7),
                   loader=InMemoryLoader(three_samples()))
    assert seen == [7, 7, 7]

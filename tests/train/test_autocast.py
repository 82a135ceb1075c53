"""Which autocast the training step runs under: bf16 on CPU only when asked (``amp: bf16``)."""

import torch

from booster.train.config import TrainConfig
from booster.train.loop import _autocast


def _cfg(amp: str) -> TrainConfig:
    return TrainConfig.model_validate({"stores": [{"path": "/nonexistent"}], "amp": amp,
                                       "model": {"config": {"size": "tiny"}}})


def test_cpu_runs_bf16_only_when_asked():
    conv = torch.nn.Conv2d(3, 4, 3)
    x = torch.randn(1, 3, 8, 8)
    dtypes = {}
    for amp in ("auto", "bf16", "off"):
        with _autocast(_cfg(amp), torch.device("cpu")):
            dtypes[amp] = conv(x).dtype
    assert dtypes == {"auto": torch.float32, "bf16": torch.bfloat16, "off": torch.float32}

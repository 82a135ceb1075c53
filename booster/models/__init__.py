"""Stereo models: BooSTer (VGG19 + DINOv2 hybrid encoder) and the StereoBase baseline, both with the
StereoBase refinement head. ``build_model(name, config)``, ``save_checkpoint`` / ``load_checkpoint``.

Importing this package does not import transformers; the ``booster`` builder does when it runs.
"""

from booster.models.checkpoint import load_checkpoint, save_checkpoint
from booster.models.config import BoosterConfig, StereoBaseConfig
from booster.models.registry import MODELS, build_model

__all__ = ["MODELS", "BoosterConfig", "StereoBaseConfig", "build_model", "load_checkpoint", "save_checkpoint"]

"""End-to-end check of the geometric conventions and of the training code: a tiny StereoBase, and a tiny
BooSTer (the hybrid VGG19 + DINOv2 encoder on the same refinement), trained by the project's own loop
(``train_worker``: store, batch stream, the model's own loss from ``booster.losses``, AdamW + OneCycle) on
random-dot scenes with exact disparity (a slanted background plane and a nearer rectangle;
tests/models/learning_harness.py), must match them well beyond the best constant of each held-out scene.

The bound. A model that has learnt nothing about matching cannot beat one constant per scene, and the best
one is that scene's median ground truth (it cannot even find that level, or the rectangle, without matching):
its EPE, averaged over the held-out scenes, is the baseline (1.49 px on seed 0's scenes: the background's slope
alone spans 3-8 px; one pooled median for all scenes: 1.86 px). Matching recovers the slant and the rectangle,
leaving sub-pixel error and the rectangle's edges smoothed at the cost volumes' 1/4 resolution. The test asks
for EPE < 0.75x the baseline: a quarter below anything a non-matching model scores. Measured (one thread, seeds
0 / 1 of scenes and run): trained, StereoBase 0.40x / 0.33x after 240 steps (~0.6 px) and the booster 0.58x /
0.41x after 300 (0.87 / 0.77 px); broken on purpose (seed 0, StereoBase), the views swapped (a sign error in the
disparity convention) 1.15x, the loss's sign flipped 11700x, no learning rate (1e-12) 13x.
"""

import pytest

from tests.models.learning_harness import INIT_CE_WEIGHTS, LEARNING_RATES, train_and_score  # noqa: F401
from tests.parallel import map_in_processes

# test_psmnet.py, test_cfnet.py and test_igev.py reach the harness through this module's names above

#: optimizer steps per model; the booster's random VGG/DINOv2 stand-ins leave the constant plateau later
#: (measured at 2e-3: val EPE 1.75 px at step 200, 0.97 at 240, still falling)
STEPS = {"stereobase": 240, "booster": 300}
MODELS = list(STEPS)
#: EPE < BOUND x the mean per-scene best constant's EPE (see the module docstring)
BOUND = 0.75


@pytest.fixture(scope="module")
def learned_errors():
    """{name: (held-out EPE, per-scene best constant's EPE)}, the models trained side by side (one thread
    each)."""
    return dict(zip(MODELS, map_in_processes(train_and_score, [(n, STEPS[n]) for n in MODELS]), strict=True))


@pytest.mark.slow
@pytest.mark.timeout(600)
@pytest.mark.parametrize("name", MODELS)
def test_tiny_model_learns_to_match(name, learned_errors):
    epe, best_constant = learned_errors[name]
    assert epe < BOUND * best_constant, (name, epe, best_constant)

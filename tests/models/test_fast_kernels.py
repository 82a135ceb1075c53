"""The fast kernels (``refinement.kernels: fast``) compute the same function as the reference ones, with the
same parameters: a checkpoint trained with either loads into the other and predicts the same."""

import torch

from booster.models import build_model
from booster.models.update import ConvGRU


def test_fused_gru_gates_equal_separate_gates_in_value_and_gradient():
    torch.manual_seed(0)
    ref, fast = ConvGRU(6, 5, fused_gates=False).double(), ConvGRU(6, 5, fused_gates=True).double()
    fast.load_state_dict(ref.state_dict())  # same parameter names
    h = torch.randn(2, 6, 7, 9, dtype=torch.float64)
    ctx = tuple(torch.randn(2, 6, 7, 9, dtype=torch.float64) for _ in range(3))
    x = torch.randn(2, 5, 7, 9, dtype=torch.float64)
    out_ref, out_fast = ref(h, ctx, x), fast(h, ctx, x)
    torch.testing.assert_close(out_fast, out_ref)
    g = torch.randn_like(out_ref)
    grads_ref = torch.autograd.grad(out_ref, list(ref.parameters()), g)
    grads_fast = torch.autograd.grad(out_fast, list(fast.parameters()), g)
    for a, b in zip(grads_fast, grads_ref):
        torch.testing.assert_close(a, b)


def test_fast_and_reference_models_share_parameters_and_predictions():
    torch.manual_seed(0)
    ref = build_model("stereobase", {"size": "tiny", "refinement": {"kernels": "reference"}})
    fast = build_model("stereobase", {"size": "tiny", "refinement": {"kernels": "fast"}})
    assert list(ref.state_dict()) == list(fast.state_dict())
    fast.load_state_dict(ref.state_dict())
    ref.eval(), fast.eval()
    g = torch.Generator().manual_seed(1)
    left = torch.rand(1, 3, 64, 128, generator=g) * 255
    right = torch.roll(left, -3, dims=-1)
    with torch.no_grad():
        a, b = ref(left, right, iters=3), fast(left, right, iters=3)
    torch.testing.assert_close(b["disp"], a["disp"], atol=1e-3, rtol=1e-4)

"""`booster export --checkpoint CKPT --out model.onnx`: a trained stereo model as a two-input ONNX graph."""

from __future__ import annotations

import argparse

NAME = "export"
HELP = "export a checkpoint as an ONNX graph (left, right -> disparity) for onnxruntime and other runtimes"
DESCRIPTION = (
    "Writes an ONNX graph with inputs left, right (B,3,H,W) float32 RGB in [0,255] and output disparity "
    "(B,1,H,W) float32 px. B is dynamic, and H, W are dynamic multiples of 32 (>= 64) unless --static. "
    "The graph does no padding: pad to multiples of 32 (bottom/right, replicate) and crop back, as "
    "`booster predict --onnx` does. Needs the [onnx] extra."
)


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--checkpoint", required=True, help="checkpoint folder (model.safetensors + model.json)")
    p.add_argument("--out", required=True, help="ONNX file to write (its folder must exist)")
    p.add_argument("--iters", type=int, default=None,
                   help="refinement iterations fixed in the graph (default: the model's test_iters)")
    p.add_argument("--height", type=int, default=256, help="example height, a multiple of 32 (default 256)")
    p.add_argument("--width", type=int, default=320, help="example width, a multiple of 32 (default 320)")
    p.add_argument("--static", action="store_true",
                   help="fix the graph to (1, 3, HEIGHT, WIDTH) instead of a dynamic batch and size")
    p.add_argument("--no-verify", action="store_true",
                   help="skip the onnxruntime-vs-torch check on the example input")


def run(args: argparse.Namespace) -> int:
    from booster.errors import UserError
    from booster.export.onnx_export import export_onnx
    from booster.models import load_checkpoint

    if args.iters is not None and args.iters < 1:
        raise UserError(f"--iters must be >= 1 (got {args.iters})")
    model = load_checkpoint(args.checkpoint)
    res = export_onnx(model, args.out, iters=args.iters, height=args.height, width=args.width,
                      static=args.static, verify=not args.no_verify)
    shape = "(1, 3, %d, %d)" % res.example_size if not res.dynamic else "(B, 3, 32k, 32m), dynamic"
    check = f"; onnxruntime vs torch max |diff| {res.max_abs_diff:.2g} px" if res.max_abs_diff is not None else ""
    print(f"wrote {res.path}: {model.name}, {res.iters} iterations, opset {res.opset}, inputs {shape}{check}")
    return 0

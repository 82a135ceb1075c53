"""Deployment formats for trained stereo models: ONNX export (:mod:`booster.export.onnx_export`) and an
onnxruntime predictor (:mod:`booster.export.onnx_runtime`). onnx / onnxruntime / onnxscript are the
``[onnx]`` extra, imported where used."""

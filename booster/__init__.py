"""BooSTer: zero-shot stereo matching trained on large mixed image sources.

Data flow (one subpackage per stage):
    io/        image + disparity files
    data/      sample schema, sources (benchmark readers), procedural scenes, Parquet store, mixing, augmentation
    generate/  DiffMFS: mono depth -> scale -> edge-aware mask -> forward warp -> inpaint -> store
    models/    encoders (VGG19, DINOv2, hybrid, MobileNetV2) + StereoBase refinement, registry
    losses.py  sequence L1, sparse L1, DSSI
    train/     per-worker loop, Ray Train driver, checkpoints
    evaluate/  metrics, benchmark protocols, runner, reports and figures
    workflow/  DAG of cached stages run on Ray
    tracking.py MLflow runs and lineage
"""

__version__ = "0.1.0"

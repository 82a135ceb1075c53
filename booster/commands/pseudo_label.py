"""`booster pseudo-label STORE`: add Depth Anything pseudo-labels (the mono column) to a store."""

from __future__ import annotations

import argparse

NAME = "pseudo-label"
HELP = "add monocular pseudo-labels (Depth Anything on each left image) to an existing store, safely"
DESCRIPTION = (
    "Run Depth Anything on every left image of STORE and write the store with the mono column filled. With "
    "--out, the labelled store goes to a new location (a local folder, file://, s3:// or gs://) and STORE is left "
    "as it is; without it, a local STORE is rewritten in place by a safe swap (a store on object storage needs "
    "--out). Rerun the same command after an interruption: it resumes. With --workers N, N Ray actors (on GPUs "
    "when the cluster has them) label and write the shards; --workers 0 labels in this process, without Ray."
)


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("store", metavar="STORE", help="store to label: a local folder, or an s3:// or gs:// URI")
    p.add_argument("--out", metavar="URI", help="write the labelled store here (a new or resumed store: local, "
                   "file://, s3://, gs://) and leave STORE untouched; default: rewrite a local STORE in place")
    p.add_argument("--workers", type=int, metavar="N", help="Ray actors that label and write shards (joins "
                   "$RAY_ADDRESS, else starts a local Ray); 0 = this process, no Ray (default: the config's "
                   "workers, 1)")
    p.add_argument("--config", metavar="YAML", help="PseudoLabelConfig YAML (model, short_side, batch_size, ...)")
    p.add_argument("--model", help="Depth Anything hub id or local directory (overrides the config)")
    p.add_argument("--overwrite", action="store_true", help="recompute mono where a sample already has one")
    p.add_argument("--set", metavar="KEY=VALUE", action="append", default=[], help="override a config field")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")


def run(args: argparse.Namespace) -> int:
    from booster.config import load_config
    from booster.errors import UserError
    from booster.generate.config import PseudoLabelConfig
    from booster.generate.pseudo_label import pseudo_label_store

    overrides = list(args.set)
    if args.model:
        overrides.append(f"model={args.model}")
    if args.overwrite:
        overrides.append("overwrite=true")
    if args.workers is not None:
        if args.workers < 0:
            raise UserError(f"--workers must be >= 0 (0 = this process, no Ray), got {args.workers}")
        overrides.append(f"workers={args.workers}")
    cfg = load_config(PseudoLabelConfig, args.config, overrides)
    m = pseudo_label_store(args.store, cfg, progress=not args.no_progress, out=args.out)
    print(f"{args.out or args.store}: {m.rows} samples with mono pseudo-labels in {len(m.shards)} shards")
    return 0

"""`booster ingest`: turn a dataset (or procedural scenes) into a Parquet stereo store."""

from __future__ import annotations

import argparse

from booster.data.sources.registry import SOURCE_NAMES  # the names only; the readers import when used

NAME = "ingest"
HELP = "turn a dataset reader's data (or procedural scenes) into a Parquet stereo store"
DESCRIPTION = (
    "Read SOURCE (a dataset layout under --root, or `procedural` scenes generated on the fly) and write a "
    "Parquet stereo store to --out: shards of --shard-size samples plus manifest.json. Samples that cannot "
    "be read or are inconsistent (corrupt file, left/right size mismatch, disparity size != image size) are "
    "recorded as rejects with their reason and the ingest goes on. Re-run with --resume after an interruption. "
    "With --workers N, N Ray workers decode, check and write the "
    "shards (the listing and the manifest stay in this process)."
)

SOURCES = ("procedural", *SOURCE_NAMES)


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("source", metavar="SOURCE", help=f"what to ingest: one of {', '.join(SOURCES)}")
    p.add_argument("--root", metavar="DIR", help="dataset root in the public release's layout: a local folder, or "
                   "an s3:// or gs:// URI (not needed for procedural and motorcycle)")
    p.add_argument("--out", metavar="STORE", required=True,
                   help="store to create (or resume): a local folder, or an s3:// or gs:// URI")
    p.add_argument("--n", type=int, metavar="N", help="ingest at most N samples (required for procedural)")
    p.add_argument("--shard-size", type=int, default=64, metavar="K", help="samples per Parquet shard (default 64)")
    p.add_argument("--resume", action="store_true",
                   help="continue a store in --out written with the same settings (keeps complete shards)")
    p.add_argument("--option", action="append", default=[], metavar="KEY=VALUE",
                   help="a source option, e.g. --option frames=cleanpass, --option resolution=F "
                        "(repeatable; see the source's docs)")
    g = p.add_argument_group("procedural scenes")
    g.add_argument("--height", type=int, default=256, help="image height in pixels (default 256)")
    g.add_argument("--width", type=int, default=512, help="image width in pixels (default 512)")
    g.add_argument("--max-disp", type=float, default=48.0, help="largest disparity in pixels (default 48)")
    g.add_argument("--seed", type=int, default=0, help="base seed; the same seed gives the same scenes (default 0)")
    p.add_argument("--max-pixels", type=int, default=None, metavar="N",
                   help="reject images whose header claims more than N pixels, before decoding them "
                        "(default: $BOOSTER_MAX_IMAGE_PIXELS or 100 MP)")
    p.add_argument("--min-side", type=int, default=None, metavar="PX",
                   help="reject images with a side shorter than PX pixels (default 8)")
    p.add_argument("--workers", type=int, default=0, metavar="N",
                   help="Ray workers that decode, check and write shards (joins $RAY_ADDRESS, else starts a local "
                        "Ray); 0 = ingest in this process without Ray (default 0)")
    p.add_argument("--quiet", action="store_true", help="no progress bar")


def _options(items: list[str]) -> dict:
    import yaml

    from booster.errors import UserError

    out = {}
    for item in items:
        if "=" not in item:
            raise UserError(f"--option '{item}' is not of the form KEY=VALUE")
        k, v = item.split("=", 1)
        out[k.strip()] = yaml.safe_load(v) if v else ""
    return out


def run(args: argparse.Namespace) -> int:
    from booster import storage
    from booster.config import parse_config
    from booster.data.ingest import IngestConfig, ingest
    from booster.errors import UserError

    if args.source.strip().lower() not in SOURCES:
        raise UserError(f"unknown SOURCE '{args.source}'; choose one of: {', '.join(SOURCES)}")
    if args.shard_size < 1:
        raise UserError(f"--shard-size must be >= 1, got {args.shard_size}")
    if args.n is not None and args.n < 1:
        raise UserError(f"--n must be >= 1, got {args.n}")
    if args.workers < 0:
        raise UserError(f"--workers must be >= 0 (0 = this process, no Ray), got {args.workers}")
    data = {
        "source": args.source.strip().lower(),
        "root": storage.normalize(args.root) if args.root else None,  # absolute, or the s3:// / gs:// URI
        "options": _options(args.option),
        "n": args.n,
        "seed": args.seed,
        "shard_size": args.shard_size,
        "workers": args.workers,
    }
    if args.max_pixels is not None:
        data["max_pixels"] = args.max_pixels
    if args.min_side is not None:
        data["min_side"] = args.min_side
    if data["source"] == "procedural":
        data["procedural"] = {"height": args.height, "width": args.width, "max_disp": args.max_disp}
    cfg = parse_config(IngestConfig, data, source="ingest options")
    manifest = ingest(cfg, args.out, resume=args.resume, progress=not args.quiet)
    print(f"store {args.out}: {manifest.rows} samples in {len(manifest.shards)} shard(s), "
          f"{len(manifest.rejected)} rejected; sources {manifest.source_counts}")
    for r in manifest.rejected[:10]:
        print(f"  rejected {r.id}: {r.reason}")
    if len(manifest.rejected) > 10:
        print(f"  ... {len(manifest.rejected) - 10} more (see {storage.join(args.out, 'manifest.json')})")
    return 0

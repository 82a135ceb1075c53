"""What every store-writing stage returns: the store lives in ``<out_dir>/store`` and its result names it
(``"dataset"``, which marks the output as an MLflow dataset) with its row and reject counts as metrics."""

from __future__ import annotations

from typing import Any

STORE = "store"


def store_result(manifest, ctx, what: str = "samples") -> dict[str, Any]:
    """The stage result for a finished store (``manifest``: its Manifest); logs a one-line summary."""
    rows = sum(s.rows for s in manifest.shards)
    ctx.log(f"store: {rows} {what} in {len(manifest.shards)} shards, {len(manifest.rejected)} rejected")
    return {"dataset": STORE, "rows": rows, "rejected": len(manifest.rejected),
            "metrics": {"rows": rows, "rejected": len(manifest.rejected)}}

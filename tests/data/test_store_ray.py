"""Streaming a store through Ray Data."""

from __future__ import annotations

import pytest

from booster.data.schema import decode_row
from booster.data.store import StereoStore, StoreWriter, read_ray_dataset
from tests.data.helpers import assert_same, procedural


@pytest.mark.ray
@pytest.mark.timeout(180)
def test_read_ray_dataset_streams_complete_shards(tmp_path, ray_session):
    out = tmp_path / "st"
    samples = [procedural(i) for i in range(5)]
    with StoreWriter(out, "h", shard_size=2) as w:
        for s in samples:
            w.add(s)
    (out / "shard-00009.parquet.tmp").write_bytes(b"half a shard")  # not in the manifest: never read
    ds = read_ray_dataset(out)
    rows = sorted(ds.take_all(), key=lambda r: r["id"])
    assert len(rows) == 5
    by_id = {s.id: s for s in samples}
    for row in rows:
        assert_same(decode_row(row), by_id[row["id"]])
    assert len(StereoStore(out)) == 5

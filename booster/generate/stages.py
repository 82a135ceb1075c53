"""The generator's pipeline stages as plain batch functions / callable classes (Ray Data calls them).

A batch is a dict of equal-length columns (numpy arrays; Ray Data keeps them as Arrow tensor columns,
variable-shaped where the images differ in size). Every batch has ``id`` (str) and ``error`` ('' or the
reason the input was rejected); a rejected row passes through later stages untouched (its arrays are
empty placeholders) and becomes a reject of the store. Columns per stage:

============== ===================================================================================
after          columns besides id, error
============== ===================================================================================
read_batch     image (H, W, 3) uint8, depth (H, W) float32 (empty when a model computes it), prov (JSON)
DepthStage     the same, depth filled
warp_batch     image, prov, and ``w_<field>`` for every field of :class:`~booster.generate.single_view.Warped`
InpaintStage   the store row (:data:`~booster.data.schema.SCHEMA` columns, encoded here, in the worker);
               with ``write_to``, the classical fills' actors also write it (write_batch's columns)
write_batch    what was written: one row per shard (kind="shard") or reject (kind="reject")
============== ===================================================================================

Each stage is usable without Ray (tests call them directly).
"""

from __future__ import annotations

import dataclasses
import json
import time

import numpy as np

from booster.data.schema import COLUMNS, encode_sample
from booster.generate import backends
from booster.generate.config import GenerateConfig
from booster.generate.inputs import InputRejected, load_item
from booster.generate.single_view import (
    Warped,
    assemble,
    donor_index,
    inpaint_seed,
    scale_and_warp,
)


def _reason(err: Exception) -> str:
    msg = str(err).splitlines()[0] if str(err) else ""
    return f"{type(err).__name__}: {msg}"[:300]


def array_column(arrays: list) -> np.ndarray:
    """(B,) object array holding one ndarray per row (shapes may differ; Ray Data makes it a tensor column)."""
    col = np.empty(len(arrays), dtype=object)
    for i, a in enumerate(arrays):
        col[i] = a
    return col


def _text(values) -> np.ndarray:
    return np.array([str(v) for v in values], dtype=object)


def _empty_placeholder(a: np.ndarray) -> np.ndarray:
    return np.zeros((0,) * a.ndim if a.ndim < 3 else (0, 0) + a.shape[2:], a.dtype)


def read_batch(batch: dict, cfg_json: str, proc_shape: tuple[int, int] = (256, 512)) -> dict:
    """items (id, path, proc_seed) -> id, error, image, depth, prov."""
    cfg = GenerateConfig.model_validate_json(cfg_json)
    ids, errs, imgs, depths, provs = [], [], [], [], []
    for i in range(len(batch["id"])):
        item = {"id": str(batch["id"][i]), "path": str(batch["path"][i]), "proc_seed": int(batch["proc_seed"][i])}
        ids.append(item["id"])
        img, depth, prov, err = np.zeros((0, 0, 3), np.uint8), None, {}, ""
        try:
            img, depth, prov = load_item(item, cfg, tuple(proc_shape))
        except InputRejected as e:
            err = str(e)
        except Exception as e:  # noqa: BLE001 - never let one input stop the job
            err = f"cannot read: {_reason(e)}"
        imgs.append(img)
        depths.append(np.zeros((0, 0), np.float32) if depth is None else np.asarray(depth, np.float32))
        provs.append(json.dumps(prov, sort_keys=True))
        errs.append(err)
    return {"id": _text(ids), "error": _text(errs), "image": array_column(imgs), "depth": array_column(depths),
            "prov": _text(provs)}


class DepthStage:
    """Fills ``depth`` (relative, [0, 1]): Depth Anything, or checks that the given depth is there."""

    def __init__(self, cfg_json: str):
        self.cfg = GenerateConfig.model_validate_json(cfg_json)
        self.backend = backends.depth_backend(self.cfg)

    def __call__(self, batch: dict) -> dict:
        n = len(batch["id"])
        errs = [str(e) for e in batch["error"]]
        depths = [batch["depth"][i] for i in range(n)]
        provs = [str(p) for p in batch["prov"]]
        live = [i for i in range(n) if not errs[i]]
        if self.backend is not None and live:
            try:
                monos = self.backend([batch["image"][i] for i in live])
            except Exception:  # noqa: BLE001 - retry one by one to isolate a bad input
                monos = []
                for i in live:
                    try:
                        monos.append(self.backend([batch["image"][i]])[0])
                    except Exception as err:  # noqa: BLE001
                        monos.append(err)
            for i, m in zip(live, monos):
                if isinstance(m, Exception):
                    errs[i] = f"depth failed: {_reason(m)}"
                    continue
                depths[i] = np.asarray(m, np.float32)
                provs[i] = json.dumps({**json.loads(provs[i]), "depth_model": self.cfg.depth.model}, sort_keys=True)
        for i in live:
            if not errs[i] and np.asarray(depths[i]).size == 0:
                errs[i] = "no depth for this input (depth: given needs depth files)"
        return {**batch, "error": _text(errs), "depth": array_column(depths), "prov": _text(provs)}


_WARP_FIELDS = tuple(f.name for f in dataclasses.fields(Warped))


def _warp_template(cfg: GenerateConfig) -> Warped:
    """A Warped of a 4x8 image: which fields are arrays (their dtype and ndim) and which scalars."""
    img = np.zeros((4, 8, 3), np.uint8)
    depth = np.tile(np.linspace(0, 1, 8, dtype=np.float32), (4, 1))
    return scale_and_warp(img, depth, cfg, "template")


def warp_batch(batch: dict, cfg_json: str) -> dict:
    """Scale (alpha from seed + id), edge mask, forward warp + EA carry -> ``w_<field>`` columns of Warped."""
    cfg = GenerateConfig.model_validate_json(cfg_json)
    template = _warp_template(cfg)
    n = len(batch["id"])
    errs = [str(e) for e in batch["error"]]
    cols: dict[str, list] = {f: [] for f in _WARP_FIELDS}
    for i in range(n):
        wp = None
        if not errs[i]:
            try:
                wp = scale_and_warp(batch["image"][i], batch["depth"][i], cfg, str(batch["id"][i]))
            except Exception as e:  # noqa: BLE001
                errs[i] = f"warp failed: {_reason(e)}"
        for f in _WARP_FIELDS:
            t = getattr(template, f)
            if wp is not None:
                v = getattr(wp, f)
            else:
                v = _empty_placeholder(t) if isinstance(t, np.ndarray) else type(t)(0)
            cols[f].append(v)
    out = {"id": batch["id"], "error": _text(errs), "image": batch["image"], "prov": batch["prov"]}
    for f in _WARP_FIELDS:
        t = getattr(template, f)
        out[f"w_{f}"] = array_column(cols[f]) if isinstance(t, np.ndarray) else np.array(cols[f])
    return out


def warped_of(batch: dict, i: int) -> Warped:
    """Row ``i`` of a warp_batch output as a Warped."""
    return Warped(**{f: (v.item() if isinstance(v, np.generic) else v)
                     for f in _WARP_FIELDS for v in [batch[f"w_{f}"][i]]})


def _row_placeholder(sid: str) -> dict:
    return {"id": sid, "source": "", "height": 0, "width": 0, "left": b"", "right": b"", "disp": None,
            "valid": None, "nonocc": None, "mono": None, "provenance": ""}


class InpaintStage:
    """Fills the remaining holes, assembles the StereoSample and encodes its store row (PNG encoding runs
    here, in the worker; the writer only writes).

    ``donor_items`` (background backend): all input items, or an ObjectRef of that list (put in the object
    store once by the driver, fetched once per actor). The donor of a sample is chosen by
    :func:`donor_index` from (seed, id), skipping itself and unreadable inputs.
    """

    def __init__(self, cfg_json: str, donor_items=None, proc_shape=(256, 512), write_to: dict | None = None):
        self.cfg = GenerateConfig.model_validate_json(cfg_json)
        self.write_to = write_to  # {out_dir, store_hash}: this actor writes its rows' shard (write_batch)
        self.inpainter = backends.inpainter(self.cfg)
        if donor_items is not None and not isinstance(donor_items, list):  # an ObjectRef
            import ray

            donor_items = ray.get(donor_items)
        self.donor_items = donor_items or []
        self.proc_shape = tuple(proc_shape)

    def _donor(self, sid: str) -> tuple[np.ndarray, str]:
        n = len(self.donor_items)
        if n < 2:
            raise InputRejected("inpaint: background needs at least two inputs (the fill comes from another image)")
        start = donor_index(self.cfg, sid, n)
        for k in range(n):
            item = self.donor_items[(start + k) % n]
            if item["id"] == sid:
                continue
            try:
                return load_item(item, self.cfg, self.proc_shape)[0], item["id"]
            except InputRejected:
                continue
        raise InputRejected("no readable donor image for the background fill")

    def samples(self, batch: dict) -> tuple[list, list[str]]:
        """-> (StereoSample or None per row, error per row)."""
        n = len(batch["id"])
        ids = [str(s) for s in batch["id"]]
        errs = [str(e) for e in batch["error"]]
        live = [i for i in range(n) if not errs[i]]
        donors, donor_ids = None, {}
        if self.cfg.inpaint.method == "background":
            donors = []
            for i in list(live):
                try:
                    img, did = self._donor(ids[i])
                    donors.append(img)
                    donor_ids[i] = did
                except InputRejected as err:
                    errs[i] = str(err)
                    live.remove(i)
        out: list = [None] * n
        if live:
            wps = {i: warped_of(batch, i) for i in live}
            filled = self.inpainter([wps[i].right for i in live], [wps[i].holes for i in live],
                                    [inpaint_seed(self.cfg, ids[i]) for i in live], donors)
            depth_name = backends.depth_name(self.cfg)
            for i, right in zip(live, filled):
                prov = json.loads(str(batch["prov"][i]))
                if i in donor_ids:
                    prov["donor"] = donor_ids[i]
                try:
                    out[i] = assemble(ids[i], batch["image"][i], wps[i], right, self.cfg, depth_name, prov)
                except Exception as err:  # noqa: BLE001
                    errs[i] = f"assemble failed: {_reason(err)}"
        return out, errs

    def __call__(self, batch: dict) -> dict:
        """-> the encoded store rows, or, with ``write_to``, what :func:`write_batch` wrote of them."""
        rows = self.encoded_rows(batch)
        return write_batch(rows, **self.write_to) if self.write_to else rows

    def encoded_rows(self, batch: dict) -> dict:
        samples, errs = self.samples(batch)
        rows = []
        for i, s in enumerate(samples):
            row = None
            if s is not None and not errs[i]:
                try:
                    row = encode_sample(s, store_mono=self.cfg.store_mono)
                except Exception as err:  # noqa: BLE001
                    errs[i] = f"encode failed: {_reason(err)}"
            rows.append(row or _row_placeholder(str(batch["id"][i])))
        out = {c: np.array([r[c] for r in rows], dtype=object) for c in COLUMNS}
        out["height"] = np.array([r["height"] for r in rows], np.int32)
        out["width"] = np.array([r["width"] for r in rows], np.int32)
        out["error"] = _text(errs)
        return out


_NULLABLE = ("disp", "valid", "nonocc", "mono")


def _cell(col: str, v):
    """A value of an encoded-row column as it came through Ray (numpy scalar, bytes, or NaN for a null in
    an all-null column) -> the plain Python value of the store row."""
    if isinstance(v, np.generic):
        v = v.item()
    if col in _NULLABLE and not isinstance(v, (bytes, bytearray, memoryview)):
        return None
    return v


def write_batch(batch: dict, out_dir: str, store_hash: str) -> dict:
    """Encoded rows -> one complete shard under a name unique without coordination, rejects for rows
    with an error. Returns one row per shard (kind ``shard``: name, rows, sha256, size_bytes, ids and
    sources as JSON lists) and per reject (kind ``reject``: name = the input id, reason), plus
    ``write_s`` and ``write_cpu_s``, the wall and CPU seconds (this thread) this call spent writing, spread
    over its output rows. Wall time includes waiting for a core when more processes than cores are busy."""
    from booster.data.shard_sink import shard_results

    t0, c0 = time.perf_counter(), time.thread_time()
    n = len(batch["id"])
    good = [i for i in range(n) if not str(batch["error"][i])]
    rejects = [(str(batch["id"][i]), str(batch["error"][i])) for i in range(n) if str(batch["error"][i])]
    rows = [{c: _cell(c, batch[c][i]) for c in COLUMNS} for i in good]
    out = shard_results(out_dir, rows, store_hash, rejects)  # the shard whole or absent (storage.open_output)
    k = max(1, len(out["kind"]))
    out["write_s"] = np.full(len(out["kind"]), (time.perf_counter() - t0) / k)
    out["write_cpu_s"] = np.full(len(out["kind"]), (time.thread_time() - c0) / k)
    return out


def process_items_locally(items: list[dict], cfg: GenerateConfig, proc_shape=(256, 512), donor_items=None):
    """All stages in this process, one batch: -> [(id, StereoSample or None, error)] (tests, references)."""
    cj = cfg.model_dump_json()
    batch = {"id": np.array([i["id"] for i in items], dtype=object),
             "path": np.array([i["path"] for i in items], dtype=object),
             "proc_seed": np.array([i["proc_seed"] for i in items])}
    b = read_batch(batch, cj, proc_shape)
    b = DepthStage(cj)(b)
    b = warp_batch(b, cj)
    samples, errs = InpaintStage(cj, donor_items if donor_items is not None else items, proc_shape).samples(b)
    return [(str(sid), s if not e else None, e) for sid, s, e in zip(b["id"], samples, errs)]

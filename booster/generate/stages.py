"""The generator's pipeline stages as plain batch functions / callable classes (Ray Data calls them).

A batch is a dict of equal-length columns: ``id`` (str), ``payload`` (pickled dict of numpy arrays) and
``error`` ('' or the reason the input was rejected). A rejected row passes through later stages untouched,
so the driver can record its reason. Each stage is usable without Ray (tests call them directly).
"""

from __future__ import annotations

import pickle

import numpy as np

from booster.data.schema import encode_sample
from booster.generate.config import GenerateConfig
from booster.generate.inputs import InputRejected, load_item
from booster.generate.single_view import assemble, donor_index, inpaint_seed, scale_and_warp


def _out(ids, payloads, errors) -> dict:
    return {"id": np.array(list(ids), dtype=object), "payload": np.array(list(payloads), dtype=object),
            "error": np.array(list(errors), dtype=object)}


def _rows(batch: dict):
    return list(zip(batch["id"], batch["payload"], batch["error"]))


def _reason(err: Exception) -> str:
    msg = str(err).splitlines()[0] if str(err) else ""
    return f"{type(err).__name__}: {msg}"[:300]


def read_batch(batch: dict, cfg_json: str, proc_shape: tuple[int, int] = (256, 512)) -> dict:
    """items (id, path, proc_seed) -> rows with {image, depth, prov} payloads or a rejection reason."""
    cfg = GenerateConfig.model_validate_json(cfg_json)
    ids, pays, errs = [], [], []
    for i in range(len(batch["id"])):
        item = {"id": str(batch["id"][i]), "path": str(batch["path"][i]), "proc_seed": int(batch["proc_seed"][i])}
        ids.append(item["id"])
        try:
            img, depth, prov = load_item(item, cfg, tuple(proc_shape))
            pays.append(pickle.dumps({"image": img, "depth": depth, "prov": prov}, protocol=5))
            errs.append("")
        except InputRejected as err:
            pays.append(b"")
            errs.append(str(err))
        except Exception as err:  # noqa: BLE001 - never let one input stop the job
            pays.append(b"")
            errs.append(f"cannot read: {_reason(err)}")
    return _out(ids, pays, errs)


class DepthStage:
    """Adds ``depth`` (relative, [0, 1]) to every payload: Depth Anything, or the given depth."""

    def __init__(self, cfg_json: str):
        self.cfg = GenerateConfig.model_validate_json(cfg_json)
        self.backend = None
        if self.cfg.depth == "depth_anything":
            from booster.generate.depth import build_depth_backend

            self.backend = build_depth_backend("depth_anything", model=self.cfg.depth_model,
                                               short_side=self.cfg.depth_short_side,
                                               batch_size=self.cfg.depth_batch_size, device=self.cfg.device,
                                               dtype=self.cfg.dtype if self.cfg.dtype != "auto" else "auto")

    def __call__(self, batch: dict) -> dict:
        rows = _rows(batch)
        ids, pays, errs = [r[0] for r in rows], [r[1] for r in rows], [r[2] for r in rows]
        live = [i for i, r in enumerate(rows) if not r[2]]
        data = {i: pickle.loads(pays[i]) for i in live}
        if self.backend is not None and live:
            try:
                monos = self.backend([data[i]["image"] for i in live])
            except Exception:  # noqa: BLE001 - retry one by one to isolate a bad input
                monos = []
                for i in live:
                    try:
                        monos.append(self.backend([data[i]["image"]])[0])
                    except Exception as err:  # noqa: BLE001
                        monos.append(err)
            for i, m in zip(live, monos):
                if isinstance(m, Exception):
                    errs[i], pays[i] = f"depth failed: {_reason(m)}", b""
                    continue
                data[i]["depth"] = m
                data[i]["prov"]["depth_model"] = self.cfg.depth_model
        for i in live:
            if errs[i]:
                continue
            if data[i].get("depth") is None:
                errs[i], pays[i] = "no depth for this input (depth: given needs depth files)", b""
                continue
            pays[i] = pickle.dumps(data[i], protocol=5)
        return _out(ids, pays, errs)


def warp_batch(batch: dict, cfg_json: str) -> dict:
    """Scale (alpha from seed + id), edge mask, forward warp + EA carry: adds the ``warped`` record."""
    cfg = GenerateConfig.model_validate_json(cfg_json)
    ids, pays, errs = [], [], []
    for sid, pay, err in _rows(batch):
        ids.append(sid)
        if err:
            pays.append(b"")
            errs.append(err)
            continue
        try:
            d = pickle.loads(pay)
            d["warped"] = scale_and_warp(d["image"], d["depth"], cfg, str(sid))
            pays.append(pickle.dumps(d, protocol=5))
            errs.append("")
        except Exception as e:  # noqa: BLE001
            pays.append(b"")
            errs.append(f"warp failed: {_reason(e)}")
    return _out(ids, pays, errs)


class InpaintStage:
    """Fills the remaining holes and assembles the StereoSample.

    The payload is the pickled store row (:func:`~booster.data.schema.encode_sample`: the PNG encoding
    runs here, in the worker, and the single writer only writes), or the pickled sample when
    ``encode=False`` (local use). ``donor_items`` (background backend): all input items; the donor of a
    sample is chosen by :func:`donor_index` from (seed, id), skipping itself and unreadable inputs.
    """

    def __init__(self, cfg_json: str, donor_items: list[dict] | None = None, proc_shape=(256, 512),
                 encode: bool = True):
        from booster.generate.inpaint import build_inpainter

        self.cfg = GenerateConfig.model_validate_json(cfg_json)
        c = self.cfg
        self.inpainter = build_inpainter(c.inpaint, radius=c.inpaint_radius, model=c.sd_model, steps=c.sd_steps,
                                         guidance=c.sd_guidance, prompt=c.sd_prompt, batch_size=c.sd_batch_size,
                                         device=c.device, dtype=c.dtype)
        self.donor_items = donor_items or []
        self.proc_shape = tuple(proc_shape)
        self.encode = encode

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

    def __call__(self, batch: dict) -> dict:
        rows = _rows(batch)
        ids, pays, errs = [r[0] for r in rows], [r[1] for r in rows], [r[2] for r in rows]
        live = [i for i, r in enumerate(rows) if not r[2]]
        data = {i: pickle.loads(pays[i]) for i in live}
        donors, donor_ids = None, {}
        if self.cfg.inpaint == "background":
            donors = []
            for i in list(live):
                try:
                    img, did = self._donor(str(ids[i]))
                    donors.append(img)
                    donor_ids[i] = did
                except InputRejected as err:
                    errs[i], pays[i] = str(err), b""
                    live.remove(i)
        if live:
            filled = self.inpainter([data[i]["warped"].right for i in live], [data[i]["warped"].holes for i in live],
                                    [inpaint_seed(self.cfg, str(ids[i])) for i in live], donors)
            for i, right in zip(live, filled):
                d = data[i]
                prov = dict(d["prov"])
                if i in donor_ids:
                    prov["donor"] = donor_ids[i]
                try:
                    sample = assemble(str(ids[i]), d["image"], d["warped"], right, self.cfg,
                                      self.cfg.depth_model if self.cfg.depth == "depth_anything" else "given", prov)
                except Exception as err:  # noqa: BLE001
                    errs[i], pays[i] = f"assemble failed: {_reason(err)}", b""
                    continue
                try:
                    pays[i] = pickle.dumps(encode_sample(sample) if self.encode else sample, protocol=5)
                except Exception as err:  # noqa: BLE001
                    errs[i], pays[i] = f"encode failed: {_reason(err)}", b""
        return _out(ids, pays, errs)


def process_items_locally(items: list[dict], cfg: GenerateConfig, proc_shape=(256, 512), donor_items=None):
    """All stages in this process, one batch: the plain-loop reference (benchmarks, tests)."""
    cj = cfg.model_dump_json()
    batch = {"id": np.array([i["id"] for i in items], dtype=object), "path": np.array([i["path"] for i in items], dtype=object),
             "proc_seed": np.array([i["proc_seed"] for i in items])}
    b = read_batch(batch, cj, proc_shape)
    b = DepthStage(cj)(b)
    b = warp_batch(b, cj)
    b = InpaintStage(cj, donor_items if donor_items is not None else items, proc_shape, encode=False)(b)
    return [(sid, pickle.loads(p) if not e else None, e) for sid, p, e in _rows(b)]

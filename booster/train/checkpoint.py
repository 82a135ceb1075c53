"""Training checkpoints: a folder that a later run (or a restarted worker group) resumes from.

Layout::

    <dir>/model.safetensors   weights (booster.models.save_checkpoint)
    <dir>/model.json          model name + config (ditto)
    <dir>/state.pt            optimizer, scheduler, sampler position, RNG states, step, MLflow run id
    <dir>/train_config.json   the TrainConfig (canonical JSON)
    <dir>/checkpoint.json     the manifest: format version, step, and size + sha256 of every file above

A checkpoint is *complete* when its manifest is there and every file it lists has the listed size and
sha256. How a save gets there without a moment in which a crash loses the last complete checkpoint:

* local disk: the files are written into ``<dir>.tmp``, each file and the folder are fsynced, the folder
  is renamed to ``<dir>`` and the parent is fsynced. A ``<dir>`` that already exists is first renamed to
  ``<dir>.superseded`` and removed only after the new one is durable (a reader accepts a verified
  ``.superseded`` folder, so a crash between the two renames loses nothing);
* object storage (``s3://``, ``gs://``): the folder is built on local disk, then every file is uploaded
  as one object and the manifest object last — each PUT is whole or absent, and the manifest written last
  is what makes the set of objects a checkpoint.

:func:`prune_checkpoints` (``keep_checkpoints``) runs only after a save returned, so an older checkpoint
is never removed before its successor is durable. :func:`scan_checkpoints` picks the newest complete,
verified checkpoint of a folder and names every newer one it skipped, and why.

``state.pt`` holds only tensors, numbers, strings, lists and dicts, and is read with
``torch.load(weights_only=True)``: loading a checkpoint never unpickles arbitrary objects.
RNG states are converted to tensors / plain lists for that reason (numpy's state is an ndarray).

Fault injection (tests only): ``BOOSTER_CHECKPOINT_FAULT=<point>@<step>`` makes the process SIGKILL itself
at ``point`` of the save of ``step``; the points are :data:`FAULT_POINTS`.
"""

from __future__ import annotations

import contextlib
import io
import json
import logging
import os
import random
import re
import shutil
import signal
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Iterator

import numpy as np
import torch

from booster import storage
from booster.errors import DataError
from booster.runtime.digest import digest_bytes, digest_file
from booster.storage.files import fsync_dir, fsync_file, write_synced

log = logging.getLogger(__name__)

STATE_FILE = "state.pt"
CONFIG_FILE = "train_config.json"
MANIFEST_FILE = "checkpoint.json"
WEIGHTS_FILE = "model.safetensors"
META_FILE = "model.json"
FORMAT_VERSION = 1
STAGING_SUFFIX = ".tmp"
SUPERSEDED_SUFFIX = ".superseded"
#: ``checkpoint_<8-digit step>``, optionally ``.superseded`` (an older copy of the same step, see above)
CHECKPOINT_RE = re.compile(r"^checkpoint_(\d{8})(\.superseded)?$")

FAULT_ENV = "BOOSTER_CHECKPOINT_FAULT"
#: where a save can be killed by the test hook: after the weights (before ``state.pt``), after every file is
#: written and fsynced (before the rename), after the rename (before the parent fsync and any pruning)
FAULT_POINTS = ("after_weights", "before_rename", "after_rename")


def checkpoint_name(step: int) -> str:
    return f"checkpoint_{int(step):08d}"


# ------------------------------------------------------------------------------------- RNG state
def capture_rng_state() -> dict[str, Any]:
    """torch (CPU + CUDA), numpy global and python ``random`` states as weights_only-safe values."""
    kind, keys, pos, has_gauss, cached = np.random.get_state()
    py_version, py_state, py_gauss = random.getstate()
    state = {
        "torch": torch.get_rng_state(),
        "numpy": {"kind": kind, "keys": torch.from_numpy(keys.astype(np.int64)), "pos": int(pos),
                  "has_gauss": int(has_gauss), "cached_gaussian": float(cached)},
        "python": {"version": int(py_version), "state": list(py_state),
                   "gauss": None if py_gauss is None else float(py_gauss)},
    }
    if torch.cuda.is_available():
        state["cuda"] = torch.cuda.get_rng_state_all()
    return state


def restore_rng_state(state: dict[str, Any]) -> None:
    torch.set_rng_state(state["torch"])
    n = state["numpy"]
    np.random.set_state((n["kind"], n["keys"].numpy().astype(np.uint32), n["pos"], n["has_gauss"],
                         n["cached_gaussian"]))
    p = state["python"]
    random.setstate((p["version"], tuple(p["state"]), p["gauss"]))
    if "cuda" in state and torch.cuda.is_available():
        torch.cuda.set_rng_state_all(state["cuda"])


# ----------------------------------------------------------------------------------- fault hook
def _fault_point(point: str, step: int) -> None:
    """Test hook: SIGKILL this process at ``point`` of the save of ``step`` when FAULT_ENV asks for it."""
    if os.environ.get(FAULT_ENV) == f"{point}@{int(step)}":
        log.warning("fault injection: SIGKILL at %s of the checkpoint of step %d", point, step)
        os.kill(os.getpid(), signal.SIGKILL)


# ------------------------------------------------------------------------------------------ save
def save_training_checkpoint(
    directory: str | Path,
    model: torch.nn.Module,
    optimizer: torch.optim.Optimizer,
    scheduler: Any,
    step: int,
    sampler_state: dict[str, int],
    config_json: str,
    extra: dict[str, Any] | None = None,
) -> str:
    """Write a complete, durable checkpoint to ``directory`` (a local path or a remote URI; see the module
    docstring for how). Returns the normalised location. An OSError while writing becomes a
    :class:`booster.storage.StorageError` naming the path and the cause (full disk, read-only, permission);
    checkpoints written before stay as they were."""
    target = storage.normalize(directory)
    remote = storage.is_remote(target)
    staging = tempfile.mkdtemp(prefix="booster-ckpt-") if remote else target + STAGING_SUFFIX
    try:
        _write_files(staging, model, optimizer, scheduler, step, sampler_state, config_json, extra, remote)
        if remote:
            _upload(staging, target)
        else:
            _commit_local(staging, target, step)
    except BaseException as err:
        shutil.rmtree(staging, ignore_errors=True)  # unfinished: never read; its space is given back
        if isinstance(err, storage.StorageError) and err.reason:  # a file of the staging folder: name the checkpoint
            raise storage.StorageError(f"{target}: writing the checkpoint failed: {err.reason}",
                                       reason=err.reason) from None
        os_error = _as_os_error(err)
        if os_error is None:
            raise
        from booster.storage.messages import translate

        raise translate(os_error, target, "writing the checkpoint") from None
    if remote:
        shutil.rmtree(staging, ignore_errors=True)
    return target


_OS_ERROR_RE = re.compile(r"\(os error (\d+)\)")


def _as_os_error(err: BaseException) -> OSError | None:
    """``err`` as an OSError when it is one, or when it reports one in words: safetensors (Rust) raises a
    ``SafetensorError`` "... I/O error: No space left on device (os error 28)" for a failed write."""
    if isinstance(err, OSError):
        return err
    m = _OS_ERROR_RE.search(str(err)) if isinstance(err, Exception) else None
    return OSError(int(m.group(1)), os.strerror(int(m.group(1)))) if m else None


def _write_files(staging: str, model, optimizer, scheduler, step: int, sampler_state, config_json: str,
                 extra, remote: bool) -> None:
    """model.safetensors, model.json, state.pt, train_config.json and last the manifest, in ``staging``."""
    from booster.models import save_checkpoint

    if os.path.lexists(staging) and not remote:
        shutil.rmtree(staging)  # a leftover of a killed save of this step: never complete, never read
    os.makedirs(staging, exist_ok=True)
    save_checkpoint(_unwrap(model), staging)
    _fault_point("after_weights", step)
    state = {
        "format_version": FORMAT_VERSION,
        "step": int(step),
        "optimizer": optimizer.state_dict(),
        "scheduler": scheduler.state_dict(),
        "sampler": dict(sampler_state),
        "rng": capture_rng_state(),
        "extra": extra or {},
    }
    buf = io.BytesIO()
    torch.save(state, buf)
    write_synced(os.path.join(staging, STATE_FILE), buf.getvalue())
    write_synced(os.path.join(staging, CONFIG_FILE), config_json.encode())
    files = {}
    for name in sorted(os.listdir(staging)):
        path = os.path.join(staging, name)
        fsync_file(path)  # the weights and model.json were written by save_checkpoint without a sync
        files[name] = {"size": os.path.getsize(path), "sha256": digest_file(path)}
    manifest = {"format_version": FORMAT_VERSION, "step": int(step), "files": files}
    write_synced(os.path.join(staging, MANIFEST_FILE), json.dumps(manifest, indent=1, sort_keys=True).encode())
    fsync_dir(staging)


def _commit_local(staging: str, target: str, step: int) -> None:
    """Rename the durable staging folder to ``target``; a previous ``target`` is kept aside until then."""
    _fault_point("before_rename", step)
    aside = None
    if os.path.lexists(target):
        aside = target + SUPERSEDED_SUFFIX
        if os.path.lexists(aside):
            shutil.rmtree(aside)
        os.replace(target, aside)
    os.replace(staging, target)
    _fault_point("after_rename", step)
    fsync_dir(os.path.dirname(target))
    if aside is not None:
        shutil.rmtree(aside)
        fsync_dir(os.path.dirname(target))


def _upload(staging: str, target: str) -> None:
    """Every file as one object, the manifest last (what makes the objects a checkpoint)."""
    if storage.exists(storage.join(target, MANIFEST_FILE)):
        storage.remove(storage.join(target, MANIFEST_FILE))  # rewriting a step: incomplete until the end
    names = sorted(n for n in os.listdir(staging) if n != MANIFEST_FILE)
    for name in [*names, MANIFEST_FILE]:
        with open(os.path.join(staging, name), "rb") as f:
            storage.write_bytes(storage.join(target, name), f.read())


# ---------------------------------------------------------------------------------- verification
def _read_file(directory: str, name: str) -> bytes:
    return storage.read_bytes(storage.join(directory, name))


def read_manifest(directory: str | Path) -> dict[str, Any]:
    """The checkpoint's manifest; DataError naming the file if it is missing or malformed."""
    loc = storage.join(directory, MANIFEST_FILE)
    if not storage.exists(loc):
        raise DataError(f"{loc} is missing: the save did not finish (or the checkpoint predates manifests)")
    try:
        manifest = json.loads(storage.read_text(loc))
        files = manifest["files"]
        ok = (manifest.get("format_version") == FORMAT_VERSION and isinstance(files, dict) and all(
            isinstance(v, dict) and isinstance(v.get("size"), int) and isinstance(v.get("sha256"), str)
            for v in files.values()))
    except (ValueError, KeyError, TypeError, UnicodeDecodeError) as err:
        raise DataError(f"{loc}: not a valid checkpoint manifest ({type(err).__name__}: {err})") from None
    if not ok:
        raise DataError(f"{loc}: not a valid checkpoint manifest (format {manifest.get('format_version')!r}, "
                        f"this booster writes {FORMAT_VERSION})")
    return manifest


def verify_checkpoint(directory: str | Path) -> str | None:
    """Why ``directory`` is not a complete checkpoint (one line), or None when it is: the manifest is
    there and every file it lists has the listed size and sha256."""
    directory = storage.normalize(directory)
    try:
        manifest = read_manifest(directory)
    except DataError as err:
        return str(err)
    for name in (WEIGHTS_FILE, META_FILE, STATE_FILE, CONFIG_FILE):
        if name not in manifest["files"]:
            return f"{storage.join(directory, MANIFEST_FILE)} does not list {name}"
    for name, want in sorted(manifest["files"].items()):
        loc = storage.join(directory, name)
        if not storage.exists(loc):
            return f"{loc} is missing"
        size = storage.size(loc)
        if size != want["size"]:
            return f"{loc} is {size} bytes, its manifest says {want['size']} (truncated or overwritten)"
        got = digest_file(storage.local_path(loc)) if not storage.is_remote(loc) else digest_bytes(
            storage.read_bytes(loc))
        if got != want["sha256"]:
            return f"{loc}: sha256 {got[:12]}... differs from its manifest's {want['sha256'][:12]}... (corrupt)"
    return None


@dataclass(frozen=True)
class SkippedCheckpoint:
    """A checkpoint folder :func:`scan_checkpoints` did not pick, and why (one line)."""

    location: str
    reason: str


@dataclass(frozen=True)
class CheckpointScan:
    """The newest complete, verified checkpoint of a folder (``chosen``, None when there is none), its step,
    and every newer folder that was skipped (newest first) with the reason."""

    chosen: str | None
    step: int | None
    skipped: tuple[SkippedCheckpoint, ...] = ()

    @property
    def name(self) -> str | None:
        return storage.basename(self.chosen) if self.chosen else None

    def describe(self) -> list[str]:
        """One line per skipped folder, for the caller to print."""
        return [f"skipped {s.location}: {s.reason}" for s in self.skipped]


def _candidates(root: str) -> list[tuple[int, int, str]]:
    """(step, 1 for a proper name / 0 for .superseded, name) of every checkpoint-named entry, newest first."""
    out = []
    for e in storage.list_dir(root):
        m = CHECKPOINT_RE.match(e.name)
        if m and (e.is_dir or storage.is_remote(root)):
            out.append((int(m.group(1)), 0 if m.group(2) else 1, e.name))
    return sorted(out, reverse=True)


def _legacy_ok(loc: str) -> str | None:
    """A local checkpoint written before checkpoints carried a manifest (format 1, rename-committed):
    accepted when all four files are there, ``state.pt`` loads and the weights file reads whole."""
    if storage.is_remote(loc):
        return f"{storage.join(loc, MANIFEST_FILE)} is missing: an unfinished upload"
    for name in (WEIGHTS_FILE, META_FILE, STATE_FILE, CONFIG_FILE):
        if not storage.exists(storage.join(loc, name)):
            return f"{storage.join(loc, MANIFEST_FILE)} is missing and so is {name}: an unfinished save"
    try:
        read_state(loc)
        from safetensors.torch import load_file

        load_file(str(storage.local_path(storage.join(loc, WEIGHTS_FILE))))
    except Exception as err:  # noqa: BLE001 - any failure to read means: not usable
        return f"{storage.join(loc, MANIFEST_FILE)} is missing and the files do not read ({err})"
    return None


def scan_checkpoints(root: str | Path) -> CheckpointScan:
    """The newest complete, verified checkpoint under ``root`` (``checkpoint_XXXXXXXX`` folders; a
    ``.superseded`` copy of a step counts when the proper folder of that step fails). Every newer folder that
    was passed over is named with the reason, logged as a warning and returned in ``skipped``; unfinished
    ``.tmp`` staging folders are named too. Legacy checkpoints without a manifest are accepted (logged)
    when they read whole."""
    root = storage.normalize(root)
    skipped: list[SkippedCheckpoint] = []
    for step, _, name in _candidates(root):
        loc = storage.join(root, name)
        reason = verify_checkpoint(loc)
        if reason is not None and not storage.exists(storage.join(loc, MANIFEST_FILE)):
            legacy = _legacy_ok(loc)
            if legacy is None:
                log.warning("%s has no manifest (written before checkpoints carried one); its files read whole, "
                            "so it is used", loc)
                reason = None
        if reason is None:
            for s in skipped:
                log.warning("checkpoint skipped: %s: %s", s.location, s.reason)
            return CheckpointScan(chosen=loc, step=step, skipped=tuple(_with_staging(root, step, skipped)))
        skipped.append(SkippedCheckpoint(loc, reason))
    for s in skipped:
        log.warning("checkpoint skipped: %s: %s", s.location, s.reason)
    return CheckpointScan(chosen=None, step=None, skipped=tuple(_with_staging(root, -1, skipped)))


def _with_staging(root: str, chosen_step: int, skipped: list[SkippedCheckpoint]) -> list[SkippedCheckpoint]:
    """``skipped`` plus the leftover ``.tmp`` staging folders newer than the chosen step (a save killed before
    its rename), newest first."""
    out = list(skipped)
    for e in storage.list_dir(root):
        if e.name.endswith(STAGING_SUFFIX) and (m := CHECKPOINT_RE.match(e.name[: -len(STAGING_SUFFIX)])):
            if int(m.group(1)) > chosen_step:
                s = SkippedCheckpoint(storage.join(root, e.name), "an unfinished save (staging folder, never renamed)")
                log.warning("checkpoint skipped: %s: %s", s.location, s.reason)
                out.append(s)
    return sorted(out, key=lambda s: storage.basename(s.location), reverse=True)


def prune_checkpoints(root: str | Path, keep: int) -> list[str]:
    """Keep the ``keep`` newest complete checkpoints under ``root``; remove older ones, and unfinished or
    damaged folders older than the newest complete one (staging leftovers, superseded copies). Call it only
    after a save returned: the newest checkpoint is then durable. Returns what was removed."""
    root = storage.normalize(root)
    if keep < 1:
        raise ValueError(f"keep={keep}: at least one checkpoint must be kept")
    removed: list[str] = []
    complete = []
    for step, proper, name in _candidates(root):
        if proper and _complete_cheap(storage.join(root, name)):
            complete.append((step, name))
    if not complete:
        return removed
    kept = {name for _, name in complete[:keep]}
    newest = complete[0][0]
    for e in storage.list_dir(root):
        base = e.name[: -len(STAGING_SUFFIX)] if e.name.endswith(STAGING_SUFFIX) else e.name
        m = CHECKPOINT_RE.match(base)
        if not m or e.name in kept:
            continue
        step = int(m.group(1))
        if step < newest or (step == newest and e.name != checkpoint_name(newest)):
            loc = storage.join(root, e.name)
            storage.remove_tree(loc) if e.is_dir else storage.remove(loc)
            removed.append(loc)
    if removed:
        log.info("pruned %d checkpoint folder(s) under %s (keep_checkpoints=%d)", len(removed), root, keep)
    return removed


def _complete_cheap(loc: str) -> bool:
    """Manifest present and every listed file of the listed size (no hashing: used when pruning)."""
    try:
        manifest = read_manifest(loc)
    except DataError:
        return False
    return all(storage.exists(storage.join(loc, n)) and storage.size(storage.join(loc, n)) == v["size"]
               for n, v in manifest["files"].items())


# ------------------------------------------------------------------------------------------ load
def read_state(directory: str | Path) -> dict[str, Any]:
    """``state.pt`` of a checkpoint, loaded with ``weights_only=True``."""
    loc = storage.join(directory, STATE_FILE)
    if not storage.exists(loc):
        raise DataError(f"{directory}: not a training checkpoint (no {STATE_FILE}); pass a checkpoint directory")
    try:
        state = torch.load(io.BytesIO(storage.read_bytes(loc)), map_location="cpu", weights_only=True)
    except storage.StorageError:
        raise
    except Exception as err:  # noqa: BLE001 - UnpicklingError for anything beyond tensors and plain containers
        first = str(err).strip().splitlines()[0] if str(err).strip() else ""
        raise DataError(f"{loc}: refused to load training state ({type(err).__name__}: {first[:160]}); "
                        "state files may hold only tensors and plain Python data") from None
    found = state.get("format_version") if isinstance(state, dict) else type(state).__name__
    if found != FORMAT_VERSION:
        raise DataError(f"{loc}: checkpoint format {found} != {FORMAT_VERSION}")
    return state


@contextlib.contextmanager
def _local_copy(directory: str) -> Iterator[str]:
    """``directory`` itself when local; a local temp copy of its files when remote."""
    if not storage.is_remote(directory):
        yield directory
        return
    with tempfile.TemporaryDirectory(prefix="booster-ckpt-") as tmp:
        for e in storage.list_dir(directory):
            if not e.is_dir:
                Path(tmp, e.name).write_bytes(storage.read_bytes(storage.join(directory, e.name)))
        yield tmp


def load_training_checkpoint(
    directory: str | Path,
    model: torch.nn.Module,
    optimizer: torch.optim.Optimizer | None = None,
    scheduler: Any = None,
    restore_rng: bool = True,
) -> dict[str, Any]:
    """Load weights (strict) into ``model`` and, if given, optimizer/scheduler state; restore RNGs.
    A checkpoint with a manifest is verified first (DataError naming the damaged file).

    Returns the state dict (``step``, ``sampler``, ``extra``, ...).
    """
    from booster.models.checkpoint import load_weights_into

    directory = storage.normalize(directory)
    with _local_copy(directory) as local:
        if storage.exists(storage.join(local, MANIFEST_FILE)):
            reason = verify_checkpoint(local)
            if reason is not None:
                raise DataError(f"checkpoint {directory} is damaged: {reason}")
        state = read_state(local)
        load_weights_into(_unwrap(model), local, map_location="cpu")
    if optimizer is not None:
        optimizer.load_state_dict(state["optimizer"])
    if scheduler is not None:
        sched = dict(state["scheduler"])
        if "total_steps" in sched and sched["total_steps"] != getattr(scheduler, "total_steps", sched["total_steps"]):
            # resumed with a different number of steps: keep the position, use the new schedule's shape
            sched.pop("total_steps")
            sched.pop("_schedule_phases", None)
        scheduler.load_state_dict(sched)
    if restore_rng:
        restore_rng_state(state["rng"])
    return state


def read_config_json(directory: str | Path) -> dict[str, Any]:
    return json.loads(storage.read_text(storage.join(directory, CONFIG_FILE)))


def _unwrap(model: torch.nn.Module) -> torch.nn.Module:
    return getattr(model, "module", model)

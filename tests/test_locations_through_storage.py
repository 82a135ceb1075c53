"""Every user location in the migrated layers goes through booster.storage (``docs/contracts.md``, "Commit
protocol"): no ``Path(...)`` of a location, no direct file calls, no commit primitive of its own (rename,
fsync, link, flock) outside ``booster/storage/``.

Each layer's engineer adds its files to ``MIGRATED`` once they are migrated; the goal is every file of the
package that touches a user's location. The last test walks the whole package: a file outside
``booster/storage/`` must pass the same check unless ``NOT_A_LOCATION`` exempts it with a reason, so a new file
cannot bring pathlib back unnoticed.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

PKG = Path(__file__).resolve().parents[1] / "booster"

MIGRATED = [
    # the data layer (stores): issue 29
    "data/store.py", "data/store_reader.py", "data/store_writer.py", "data/shard_sink.py", "data/manifest.py",
    "data/ingest.py", "data/torch_dataset.py", "data/store_summary.py", "runtime/file_lock.py",
    "generate/fanout.py", "commands/ingest.py", "commands/generate.py", "commands/pseudo_label.py",
    "commands/info.py", "generate/pseudo_label.py",
    # the read side: images, PFM, calibration, dataset roots, evaluation outputs, checkpoints, weights, ONNX
    "io/_files.py", "io/_oiio.py", "io/calibration.py", "io/depth.py", "io/disparity.py", "io/exr.py",
    "io/images.py", "io/limits.py", "io/pairs.py", "io/pfm.py", "io/png16.py", "io/pointcloud.py",
    "data/sources/base.py", "data/sources/drivingstereo.py", "data/sources/eth3d.py", "data/sources/kitti.py",
    "data/sources/middlebury.py", "data/sources/motorcycle.py", "data/sources/sceneflow.py",
    "data/sources/single_view.py", "generate/inputs.py",
    "evaluate/datasets.py", "evaluate/figures.py", "evaluate/predictors.py", "evaluate/report.py",
    "evaluate/result.py", "evaluate/runner.py", "evaluate/tracking.py", "viz.py",
    "export/onnx_export.py", "export/onnx_runtime.py",
    "models/checkpoint.py", "models/mobilenet_weights.py", "models/vgg19.py",
    # the orchestration side: workflow files, stage logs and locks, reports, configs, MLflow's local files
    "workflow/cluster_checks.py", "workflow/compare.py", "workflow/context.py", "workflow/execute.py",
    "workflow/lock.py", "workflow/packaged.py", "workflow/runner.py", "workflow/spec.py", "workflow/staging.py",
    "workflow/stages/toy.py", "tracking/client.py", "tracking/evaluation.py", "tracking/lineage.py",
    "tracking/pyfunc_model.py", "commands/compare.py", "commands/demo.py", "commands/evaluate.py",
    "commands/predict.py", "config.py",
    # training on object storage: run file, checkpoints, fault marker, final model (Ray Train and local)
    "train/driver.py", "train/local.py", "train/loop.py", "tracking/training.py", "workflow/stages/train.py",
]

FORBIDDEN = {
    "Path(...) of a location (use booster.storage; storage.local_path where a local file is required)":
        r"(?<![\w.])Path\(",
    "pathlib": r"\bpathlib\b",
    "a direct file open": r"(?<![\w.])open\(|\bos\.open\(|\bio\.open\(",
    "a rename (S3 has none: commit by writing the manifest last)": r"\bos\.(replace|rename)\(|\.rename\(",
    "an fsync or link of its own (storage.write_bytes / open_output / create_once do it)":
        r"\bos\.(fsync|link|fdatasync)\(",
    "a lock of its own (booster.storage.lock.locked)": r"\bfcntl\b",
    "a direct delete or mkdir (storage.remove / remove_tree / makedirs)":
        r"\bos\.(unlink|remove|makedirs|mkdir)\(|\bshutil\.|\.unlink\(|\.mkdir\(",
}


def _code_lines(text: str):
    """(line number, line) outside docstrings and comments."""
    in_doc = False
    for no, line in enumerate(text.splitlines(), 1):
        s = line.strip()
        quotes = s.count('"""') + s.count("'''")
        if in_doc:
            if quotes % 2:
                in_doc = False
            continue
        if s.startswith(('"""', "'''")):
            in_doc = quotes % 2 == 1
            continue
        yield no, line.split("#", 1)[0]


@pytest.mark.parametrize("rel", MIGRATED)
def test_a_migrated_file_reaches_locations_only_through_booster_storage(rel):
    path = PKG / rel
    assert path.is_file(), f"{rel} is listed in MIGRATED but does not exist"
    hits = [f"{rel}:{no}: {what}: {line.strip()}" for no, line in _code_lines(path.read_text())
            for what, pattern in FORBIDDEN.items() if re.search(pattern, line)]
    assert hits == [], "\n".join(hits)


def test_the_check_finds_what_it_forbids():
    bad = ('x = Path(out)\nos.replace(a, b)\nwith open(p) as f:\n    pass\n'
           '"""Path( in a docstring"""\n# Path( in a comment\n')
    found = {what for _, line in _code_lines(bad) for what, pat in FORBIDDEN.items() if re.search(pat, line)}
    assert len(found) == 3


WORKFLOW = "not migrated yet: workflow/tracking/commands/config/train engineer"
UNASSIGNED = "not migrated yet: unassigned"

#: files outside booster/storage/ that may still use pathlib or direct file calls, each with its reason. A file
#: that is not listed here must pass the check above, whether or not it is in MIGRATED.
NOT_A_LOCATION = {
    "cli.py": "redirects stdout to os.devnull (no user location)",
    "models/inference.py": "reads /proc/cpuinfo (no user location)",
    "runtime/digest.py": UNASSIGNED + " (digest_file opens a local file)",
    "workflow/code_version.py": "reads the package's own source files (the code version), no user location",
    **{rel: WORKFLOW for rel in ("commands/submit.py", "train/checkpoint.py", "workflow/submission.py")},
}


def _hits(rel: str) -> list[str]:
    return [f"{rel}:{no}: {what}: {line.strip()}" for no, line in _code_lines((PKG / rel).read_text())
            for what, pattern in FORBIDDEN.items() if re.search(pattern, line)]


def test_every_file_of_the_package_is_checked_or_exempted_with_a_reason():
    """Every ``booster/**/*.py`` outside booster/storage/ passes the check, unless NOT_A_LOCATION names it; an
    exemption that is no longer needed (the file passes) or names no file must be removed."""
    files = sorted(p.relative_to(PKG).as_posix() for p in PKG.rglob("*.py"))
    assert "storage/location.py" in files and len(files) > 100  # the walk found the package
    checked = [rel for rel in files if not rel.startswith("storage/") and rel not in NOT_A_LOCATION]
    hits = [h for rel in checked for h in _hits(rel)]
    assert hits == [], ("a file reaches a location without booster.storage (migrate it, or add it to "
                        "NOT_A_LOCATION with the reason):\n" + "\n".join(hits))
    missing = sorted(set(NOT_A_LOCATION) - set(files))
    assert missing == [], f"NOT_A_LOCATION names files that do not exist: {missing}"
    stale = sorted(rel for rel in NOT_A_LOCATION if rel in files and not _hits(rel))
    assert stale == [], f"these pass the check now: remove them from NOT_A_LOCATION (add them to MIGRATED): {stale}"
    both = sorted(set(NOT_A_LOCATION) & set(MIGRATED))
    assert both == [], f"listed both as MIGRATED and in NOT_A_LOCATION: {both}"

"""Rectified stereo calibration: the few numbers that turn disparity into metric depth.

:class:`StereoCalibration` holds fx, fy, cx, cy (px, of the left camera), the baseline (metres) and
``doffs`` (px, the principal-point offset cx_right - cx_left; 0 for most rigs). Depth is
``Z = fx * baseline / (d + doffs)`` (see :mod:`booster.io.depth`).

:func:`read_calibration` reads, by content:

* a Middlebury ``calib.txt`` (``cam0=[f 0 cx; 0 f cy; 0 0 1]``, ``cam1=...``, ``doffs=``, ``baseline=``
  in **mm**);
* a KITTI ``calib_cam_to_cam.txt`` (``P_rect_02:`` / ``P_rect_03:``) or an object-benchmark calib file
  (``P2:`` / ``P3:``): 3x4 projections whose (0, 3) entries differ by fx * baseline;
* a plain JSON or YAML mapping with ``fx, fy, cx, cy, baseline`` (baseline in **metres**) and optional
  ``doffs``.

A file that fails is refused with a :class:`~booster.errors.ConfigError` of one line naming the file and
the field.
"""

from __future__ import annotations

import json
import os
import re
from typing import Any

import numpy as np
from pydantic import Field, ValidationError, field_validator

from booster import storage
from booster.config import Config
from booster.errors import ConfigError


class StereoCalibration(Config):
    """Left-camera intrinsics of a rectified pair, and its baseline."""

    fx: float = Field(gt=0, description="focal length along x, px")
    fy: float = Field(gt=0, description="focal length along y, px")
    cx: float = Field(description="principal point x of the left camera, px")
    cy: float = Field(description="principal point y of the left camera, px")
    baseline: float = Field(gt=0, description="distance between the camera centres, metres")
    doffs: float = Field(0.0, description="cx_right - cx_left, px (Middlebury); 0 when both share cx")

    @field_validator("fx", "fy", "cx", "cy", "baseline", "doffs")
    @classmethod
    def _finite(cls, v: float) -> float:
        if not np.isfinite(v):
            raise ValueError("must be a finite number")
        return v


def make_calibration(values: dict[str, Any], source: str) -> StereoCalibration:
    """Validate into a calibration; the first problem becomes a one-line error naming the field."""
    try:
        return StereoCalibration.model_validate(values)
    except ValidationError as err:
        e = err.errors()[0]
        loc = ".".join(str(p) for p in e["loc"]) or "<root>"
        if e["type"] == "missing":
            raise ConfigError(f"{source}: field '{loc}' is required but missing") from None
        if e["type"] == "extra_forbidden":
            raise ConfigError(f"{source}: unknown field '{loc}' "
                              "(expected fx, fy, cx, cy, baseline [m], doffs)") from None
        got = repr(e.get("input"))
        got = got if len(got) <= 80 else got[:80] + "..."
        raise ConfigError(f"{source}: field '{loc}': {e['msg']} (got {got})") from None


def _numbers(text: str, source: str, field: str, count: int) -> list[float]:
    """``count`` numbers from ``text`` (separated by spaces, commas, semicolons, brackets)."""
    parts = [p for p in re.split(r"[\s,;\[\]]+", text.strip()) if p]
    try:
        vals = [float(p) for p in parts]
    except ValueError:
        got = text.strip()
        got = got if len(got) <= 80 else got[:80] + "..."  # one readable line, not a dump of the file
        raise ConfigError(f"{source}: field '{field}': expected {count} numbers, got {got!r}") from None
    if len(vals) != count:
        raise ConfigError(f"{source}: field '{field}': expected {count} numbers, got {len(vals)}")
    return vals


def _key_values(text: str, sep: str) -> dict[str, str]:
    out: dict[str, str] = {}
    for line in text.splitlines():
        if sep in line:
            k, v = line.split(sep, 1)
            out[k.strip()] = v.strip()
    return out


def parse_middlebury(text: str, source: str = "calib.txt") -> StereoCalibration:
    """Middlebury 2014/2021 ``calib.txt``: cam0/cam1 3x3 matrices, doffs (px), baseline (mm)."""
    kv = _key_values(text, "=")
    for field in ("cam0", "baseline"):
        if field not in kv:
            raise ConfigError(f"{source}: field '{field}' is required but missing (a Middlebury calib.txt has "
                              "cam0=[f 0 cx; 0 f cy; 0 0 1], cam1=..., doffs=, baseline= in mm)")
    k0 = _numbers(kv["cam0"], source, "cam0", 9)
    baseline_mm = _numbers(kv["baseline"], source, "baseline", 1)[0]
    if "doffs" in kv:
        doffs = _numbers(kv["doffs"], source, "doffs", 1)[0]
    elif "cam1" in kv:
        doffs = _numbers(kv["cam1"], source, "cam1", 9)[2] - k0[2]
    else:
        doffs = 0.0
    return make_calibration(dict(fx=k0[0], fy=k0[4], cx=k0[2], cy=k0[5], baseline=baseline_mm / 1000.0, doffs=doffs),
                            source)


def parse_kitti(text: str, source: str = "calib_cam_to_cam.txt") -> StereoCalibration:
    """KITTI raw ``calib_cam_to_cam.txt`` (P_rect_02 / P_rect_03) or object calib (P2 / P3).

    The left colour camera is cam 2, the right cam 3; with P = K [R | t], P[0, 3] = -fx * t_x, so the
    baseline is (P2[0, 3] - P3[0, 3]) / fx.
    """
    kv = _key_values(text, ":")
    names = ("P_rect_02", "P_rect_03") if "P_rect_02" in kv or "P_rect_03" in kv else ("P2", "P3")
    for field in names:
        if field not in kv:
            raise ConfigError(f"{source}: field '{field}' is required but missing (KITTI calibration needs "
                              "P_rect_02 and P_rect_03, or P2 and P3)")
    p2 = np.array(_numbers(kv[names[0]], source, names[0], 12)).reshape(3, 4)
    p3 = np.array(_numbers(kv[names[1]], source, names[1], 12)).reshape(3, 4)
    fx = float(p2[0, 0])
    if fx <= 0:
        raise ConfigError(f"{source}: field '{names[0]}': focal length P[0,0] must be > 0 (got {fx})")
    baseline = float(p2[0, 3] - p3[0, 3]) / fx
    if baseline <= 0:
        raise ConfigError(f"{source}: field '{names[1]}': gives baseline {baseline:.4f} m; the right camera must lie "
                          f"to the right (P3[0,3] < P2[0,3])")
    return make_calibration(dict(fx=fx, fy=float(p2[1, 1]), cx=float(p2[0, 2]), cy=float(p2[1, 2]), baseline=baseline,
                       doffs=float(p3[0, 2] - p2[0, 2])), source)


def parse_mapping(data: Any, source: str = "calibration") -> StereoCalibration:
    """A JSON/YAML mapping with fx, fy, cx, cy, baseline (metres) and optional doffs (px)."""
    if not isinstance(data, dict):
        raise ConfigError(f"{source}: expected a mapping with fx, fy, cx, cy, baseline [m], got {type(data).__name__}")
    return make_calibration(data, source)


def _first_line(err: BaseException, limit: int = 200) -> str:
    text = str(err).strip()
    first = text.splitlines()[0] if text else type(err).__name__
    return first if len(first) <= limit else first[:limit] + "..."


def read_calibration(path: str | os.PathLike) -> StereoCalibration:
    """Read a Middlebury, KITTI or JSON/YAML calibration file (the format is recognised by content), from a local
    path or an ``s3://`` / ``gs://`` URI."""
    p = os.fspath(path)
    if not storage.exists(p) or storage.is_dir(p):
        raise ConfigError(f"calibration file not found: {p}")
    try:
        text = storage.read_text(p)
    except storage.StorageError as err:  # names the file and the cause already
        raise ConfigError(f"not a readable text calibration file: {err}") from None
    except UnicodeDecodeError as err:
        raise ConfigError(f"{p}: not a readable text calibration file ({type(err).__name__})") from None
    source = p
    if re.search(r"^\s*cam0\s*=", text, re.MULTILINE):
        return parse_middlebury(text, source)
    if re.search(r"^\s*(P_rect_0[23]|P[23])\s*:", text, re.MULTILINE):
        return parse_kitti(text, source)
    if os.path.splitext(p)[1].lower() == ".json":
        try:
            data = json.loads(text)
        except json.JSONDecodeError as err:
            raise ConfigError(f"{source}: not valid JSON ({err.msg} at line {err.lineno})") from None
        except (ValueError, RecursionError) as err:  # an integer of thousands of digits; nesting past the stack
            raise ConfigError(f"{source}: not a usable JSON calibration ({_first_line(err)})") from None
        return parse_mapping(data, source)
    import yaml

    from booster import strict_yaml

    try:
        data = strict_yaml.load(text)
    except (yaml.YAMLError, ValueError) as err:
        raise ConfigError(f"{source}: not a Middlebury calib.txt, KITTI calibration, "
                          f"JSON or YAML file ({_first_line(err)})") from None
    if not isinstance(data, dict):
        raise ConfigError(f"{source}: not a Middlebury calib.txt (cam0=...), KITTI calibration (P_rect_02:/P2:) "
                          "or a JSON/YAML mapping with fx, fy, cx, cy, baseline [m]")
    return parse_mapping(data, source)

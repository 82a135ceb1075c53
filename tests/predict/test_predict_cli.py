"""`booster predict`: layouts, same-size batches, metric depth files and point clouds, --half."""

from pathlib import Path

import numpy as np
import pytest
import torch

from booster import storage
from booster.cli import main
from booster.errors import UserError
from booster.io import read_image, read_pfm, write_image
from booster.models import build_model, inference, load_checkpoint, save_checkpoint
from booster.models.inference import cpu_supports_bf16, half_dtype, predict_batch, predict_pair


@pytest.fixture(scope="module")
def ckpt(tmp_path_factory):
    torch.manual_seed(0)
    return save_checkpoint(build_model("stereobase", {"size": "tiny"}), tmp_path_factory.mktemp("ck") / "ck")


def _scene(rng, h=64, w=96, shift=3):
    """A textured pair whose right view is the left shifted by ``shift`` px (so disparity is positive)."""
    wide = rng.integers(0, 255, (h, w + shift, 3), dtype=np.uint8)
    return wide[:, shift:], wide[:, :w]


def test_batch_equals_one_by_one(ckpt):
    model = load_checkpoint(ckpt)
    rng = np.random.default_rng(1)
    pairs = [_scene(rng) for _ in range(3)]
    lefts, rights = np.stack([p[0] for p in pairs]), np.stack([p[1] for p in pairs])
    batch = predict_batch(model, lefts, rights, iters=2)
    assert batch.shape == (3, 64, 96)
    for i, (left, right) in enumerate(pairs):
        np.testing.assert_allclose(batch[i], predict_pair(model, left, right, iters=2), rtol=0, atol=1e-4)


def test_suffix_folder_mixed_sizes_depth_and_ply(ckpt, tmp_path, capsys):
    rng = np.random.default_rng(2)
    src = tmp_path / "caps"
    src.mkdir()
    for name, (h, w) in {"a": (64, 96), "b": (64, 96), "c": (96, 64)}.items():
        left, right = _scene(rng, h, w)
        write_image(src / f"{name}_left.png", left)
        write_image(src / f"{name}_right.png", right)
    write_image(src / "lonely_left.png", left)
    rc = main(["predict", str(src), "--checkpoint", str(ckpt), "--out", str(tmp_path / "out"), "--iters", "2",
               "--batch-size", "2", "--focal", "500", "--baseline", "0.1", "--doffs", "1.5", "--ply"])
    cap = capsys.readouterr()
    assert rc == 0, cap.err
    assert "lonely_left.png" in cap.err and "warning" in cap.err
    assert "wrote 3" in cap.out and "[suffix" in cap.out
    model = load_checkpoint(ckpt)
    for name in ("a", "b", "c"):
        left, right = read_image(src / f"{name}_left.png"), read_image(src / f"{name}_right.png")
        disp = read_pfm(tmp_path / "out" / f"{name}.pfm")
        np.testing.assert_allclose(disp, predict_pair(model, left, right, iters=2), rtol=0, atol=1e-4)
        depth = read_pfm(tmp_path / "out" / f"{name}_depth.pfm")
        ok = disp > 0
        np.testing.assert_allclose(depth[ok], 500 * 0.1 / (disp[ok] + 1.5), rtol=1e-5)
        assert (depth[~ok] == 0).all()
        # the point cloud: one vertex per pixel of positive, finite disparity, at that pixel's depth, in its colour
        ply = (tmp_path / "out" / f"{name}.ply").read_bytes()
        header, body = ply.split(b"end_header\n", 1)
        n_valid = int((np.isfinite(disp) & (disp > 0)).sum())
        assert f"element vertex {n_valid}\n".encode() in header
        verts = np.frombuffer(body, dtype=[("x", "<f4"), ("y", "<f4"), ("z", "<f4"),
                                           ("r", "u1"), ("g", "u1"), ("b", "u1")])
        assert len(verts) == n_valid
        np.testing.assert_allclose(np.sort(verts["z"]), np.sort(500 * 0.1 / (disp[ok] + 1.5)), rtol=1e-5)


def test_calib_file_drives_depth(ckpt, tmp_path, s3_bucket):
    rng = np.random.default_rng(3)
    left, right = _scene(rng)
    write_image(tmp_path / "l.png", left)
    write_image(tmp_path / "r.png", right)
    (tmp_path / "c.yaml").write_text("fx: 720\nfy: 720\ncx: 40\ncy: 30\nbaseline: 0.54\n")
    assert main(["predict", str(tmp_path / "l.png"), str(tmp_path / "r.png"), "--checkpoint", str(ckpt),
                 "--out", str(tmp_path / "o"), "--iters", "1", "--calib", str(tmp_path / "c.yaml")]) == 0
    disp = read_pfm(tmp_path / "o" / "l.pfm")
    depth = read_pfm(tmp_path / "o" / "l_depth.pfm")
    ok = disp > 0
    np.testing.assert_allclose(depth[ok], 720 * 0.54 / disp[ok], rtol=1e-5)
    assert not (tmp_path / "o" / "l.ply").exists()
    # --out on object storage: the same files, uploaded whole
    assert main(["predict", str(tmp_path / "l.png"), str(tmp_path / "r.png"), "--checkpoint", str(ckpt),
                 "--out", f"{s3_bucket}/pred", "--iters", "1", "--calib", str(tmp_path / "c.yaml")]) == 0
    local = sorted(p.name for p in (tmp_path / "o").iterdir())
    assert [e.name for e in storage.list_dir(f"{s3_bucket}/pred")] == local
    for name in ("l.pfm", "l_depth.pfm", "l.png", "l_depth.png"):
        assert storage.read_bytes(f"{s3_bucket}/pred/{name}") == (tmp_path / "o" / name).read_bytes()


def test_flags_refused_before_any_work(ckpt, tmp_path, capsys):
    args = ["predict", str(tmp_path), "--checkpoint", str(ckpt), "--out", str(tmp_path / "o")]
    assert main(args + ["--ply"]) == 2
    assert main(args + ["--focal", "500"]) == 2
    assert main(args + ["--focal", "500", "--baseline", "-1"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 3 and "--ply needs a calibration" in err[0] and "--baseline" in err[1] and "'baseline'" in err[2]


def _cpuinfo(tmp_path, flags_line):
    path = tmp_path / "cpuinfo"
    path.write_text(f"processor\t: 0\nvendor_id\t: X\n{flags_line}\n\nprocessor\t: 1\n{flags_line}\n")
    return str(path)


def test_bf16_detector_reads_the_cpu_flags(tmp_path):
    """Native bfloat16 is a CPU flag (x86 avx512_bf16 / amx_bf16, ARM bf16), on this machine as in constructed
    cpuinfo files; a flag that merely contains the letters, or no cpuinfo at all, is no support."""
    assert cpu_supports_bf16(_cpuinfo(tmp_path, "flags\t\t: fpu sse avx2 avx512f avx512_bf16 amx_tile"))
    assert cpu_supports_bf16(_cpuinfo(tmp_path, "flags\t\t: fpu sse avx2 amx_bf16"))
    assert cpu_supports_bf16(_cpuinfo(tmp_path, "Features\t: fp asimd bf16 i8mm"))
    assert not cpu_supports_bf16(_cpuinfo(tmp_path, "flags\t\t: fpu sse avx2 avx512f avx512_vnni xbf16x"))
    assert not cpu_supports_bf16(str(tmp_path / "absent"))
    try:
        words = Path("/proc/cpuinfo").read_text().split()
    except OSError:
        words = []
    assert cpu_supports_bf16() == any(f in words for f in ("avx512_bf16", "amx_bf16", "bf16"))


def test_half_on_cpu_follows_the_flags():
    """--half on a CPU: bfloat16 where it is native; elsewhere refused (emulated bf16 is slower than float32)."""
    if cpu_supports_bf16():
        assert half_dtype("cpu") == torch.bfloat16
    else:
        with pytest.raises(UserError, match="this CPU has no native bfloat16 support .* run without --half"):
            half_dtype("cpu")


def test_half_runs_bf16_on_cpu_close_to_fp32(ckpt, monkeypatch):
    """The bfloat16 autocast path on every CPU: where bf16 is not native torch emulates it (same rounding,
    slower), so the detector is overridden here to run the numbers everywhere."""
    monkeypatch.setattr(inference, "cpu_supports_bf16", lambda: True)
    model = load_checkpoint(ckpt)
    rng = np.random.default_rng(4)
    left, right = _scene(rng, 64, 96, shift=6)
    full = predict_pair(model, left, right, iters=2)
    half = predict_pair(model, left, right, iters=2, half=True)
    assert half.dtype == np.float32 and np.isfinite(half).all()
    assert not np.array_equal(half, full)  # autocast took effect
    # bf16 keeps 8 significant bits (relative step 2^-8); the network's mean output may not drift by more than
    # a few such steps of the disparity range
    assert abs(half.mean() - full.mean()) < 8 * 2**-8 * max(1.0, float(np.abs(full).max()))


def test_left_right_check_flag(ckpt, tmp_path, capsys):
    """--left-right-check PX writes what predict_pair(..., left_right_check=PX) gives; a bad value or an ONNX
    graph is refused with the flag named."""
    rng = np.random.default_rng(5)
    left, right = _scene(rng)
    write_image(tmp_path / "l.png", left)
    write_image(tmp_path / "r.png", right)
    base = ["predict", str(tmp_path / "l.png"), str(tmp_path / "r.png"), "--out", str(tmp_path / "o"), "--iters", "2"]
    rc = main(base + ["--checkpoint", str(ckpt), "--left-right-check", "2"])
    assert rc == 0, capsys.readouterr().err
    model = load_checkpoint(ckpt)
    want = predict_pair(model, left, right, iters=2, left_right_check=2.0)
    np.testing.assert_allclose(read_pfm(tmp_path / "o" / "l.pfm"), want, rtol=0, atol=1e-4)
    capsys.readouterr()
    assert main(base + ["--checkpoint", str(ckpt), "--left-right-check", "0"]) == 2
    assert "left-right check threshold must be > 0 px" in capsys.readouterr().err
    assert main(base + ["--onnx", str(tmp_path / "m.onnx"), "--left-right-check", "2"]) == 2
    assert "--left-right-check applies to --checkpoint models" in capsys.readouterr().err

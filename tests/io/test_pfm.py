"""PFM: byte-level layout (bottom-up rows, endianness from the scale sign), round trips, OIIO interop."""

from __future__ import annotations

import struct

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

from booster.errors import DataError
from booster.io import read_pfm, write_pfm


def _handmade_pfm(path, rows_top_first, little_endian: bool, magic: bytes = b"Pf"):
    """Write a PFM byte by byte, independently of booster.io: rows go to disk bottom row first."""
    h = len(rows_top_first)
    w = len(rows_top_first[0]) // (3 if magic == b"PF" else 1)
    fmt = "<f" if little_endian else ">f"
    body = b"".join(struct.pack(fmt, v) for row in reversed(rows_top_first) for v in row)
    scale = b"-1.0" if little_endian else b"1.0"
    path.write_bytes(magic + b"\n" + f"{w} {h}".encode() + b"\n" + scale + b"\n" + body)
    return path


@pytest.mark.parametrize("little_endian", [True, False])
def test_handmade_gray_pfm_reads_top_row_first(tmp_path, little_endian):
    rows = [[1.0, 2.0, 3.0], [4.0, 5.0, 6.0]]  # top row first
    p = _handmade_pfm(tmp_path / "g.pfm", rows, little_endian)
    d = read_pfm(p)
    assert d.dtype == np.float32 and d.shape == (2, 3)
    np.testing.assert_array_equal(d, np.array(rows, np.float32))


@pytest.mark.parametrize("little_endian", [True, False])
def test_handmade_colour_pfm(tmp_path, little_endian):
    # 2x2 RGB, top-left pixel (1, 2, 3)
    rows = [[1, 2, 3, 4, 5, 6], [7, 8, 9, 10, 11, 12]]
    p = _handmade_pfm(tmp_path / "c.pfm", rows, little_endian, magic=b"PF")
    d = read_pfm(p)
    assert d.shape == (2, 2, 3)
    np.testing.assert_array_equal(d[0, 0], [1, 2, 3])
    np.testing.assert_array_equal(d[1, 1], [10, 11, 12])


def test_oiio_backend_agrees_on_handmade_file(tmp_path):
    rows = [[0.5, -1.5, np.inf], [7.0, 8.0, 9.0], [10.0, 11.0, 12.0]]
    p = _handmade_pfm(tmp_path / "o.pfm", rows, little_endian=True)
    np.testing.assert_array_equal(read_pfm(p, backend="oiio"), read_pfm(p))


def test_writer_bytes_match_handmade(tmp_path):
    arr = np.array([[1, 2, 3], [4, 5, 6]], np.float32)
    for le in (True, False):
        ours = write_pfm(tmp_path / f"ours{le}.pfm", arr, little_endian=le).read_bytes()
        ref = _handmade_pfm(tmp_path / f"ref{le}.pfm", arr.tolist(), le).read_bytes()
        # identical float bytes in the same (bottom-up) order; header differs only in the scale spelling
        assert ours.endswith(ref.split(b"\n", 3)[3])
        assert ours.startswith(b"Pf\n3 2\n")


def test_oiio_written_pfm_reads_same_orientation(tmp_path):
    import OpenImageIO as oiio

    arr = np.arange(12, dtype=np.float32).reshape(3, 4)
    p = tmp_path / "oiio.pfm"
    out = oiio.ImageOutput.create(str(p))
    assert out.open(str(p), oiio.ImageSpec(4, 3, 1, "float"))
    out.write_image(arr[:, :, None])
    out.close()
    np.testing.assert_array_equal(read_pfm(p), arr)


def test_header_with_odd_whitespace(tmp_path):
    # some writers put width and height on separate lines
    body = struct.pack("<2f", 3.0, 4.0) + struct.pack("<2f", 1.0, 2.0)
    p = tmp_path / "ws.pfm"
    p.write_bytes(b"Pf\n2\n2\n-1.000000\n" + body)
    np.testing.assert_array_equal(read_pfm(p), [[1, 2], [3, 4]])


finite_or_special = st.floats(width=32, allow_nan=True, allow_infinity=True)


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(
    arr=hnp.arrays(np.float32, st.tuples(st.integers(1, 7), st.integers(1, 9)), elements=finite_or_special)
    | hnp.arrays(np.float32, st.tuples(st.integers(1, 5), st.integers(1, 6), st.just(3)), elements=finite_or_special),
    little_endian=st.booleans(),
)
def test_round_trip_bit_exact(tmp_path, arr, little_endian):
    p = write_pfm(tmp_path / "rt.pfm", arr, little_endian=little_endian)
    back = read_pfm(p)
    assert back.shape == arr.shape and back.dtype == np.float32
    np.testing.assert_array_equal(back.view(np.uint32), arr.view(np.uint32))  # bit-exact incl. NaN payloads


def test_h_w_1_written_as_gray(tmp_path):
    arr = np.arange(6, dtype=np.float32).reshape(2, 3, 1)
    p = write_pfm(tmp_path / "g.pfm", arr)
    assert p.read_bytes().startswith(b"Pf\n")
    np.testing.assert_array_equal(read_pfm(p), arr[:, :, 0])


@pytest.mark.parametrize(
    "content, reason",
    [
        (b"", "empty"),
        (b"hello world, this is text\n", "not a PFM"),
        (b"P6\n2 2\n255\n" + bytes(12), "not a PFM"),
        (b"Pf\n2 x\n-1\n" + bytes(16), "bad PFM header"),
        (b"Pf\n2 2\n0\n" + bytes(16), "scale"),
        (b"Pf\n-2 2\n-1\n" + bytes(16), "positive"),
        (b"Pf\n2 2\n-1\n" + bytes(15), "truncated"),
        (b"PF\n2 2\n-1\n" + bytes(16), "truncated"),
        (b"Pf\n2", "bad PFM header"),
    ],
)
def test_bad_files_raise_dataerror_with_path_and_reason(tmp_path, content, reason):
    p = tmp_path / "bad.pfm"
    p.write_bytes(content)
    with pytest.raises(DataError) as exc:
        read_pfm(p)
    assert str(p) in str(exc.value)
    assert reason in str(exc.value)


def test_missing_file(tmp_path):
    with pytest.raises(DataError, match="not found"):
        read_pfm(tmp_path / "nope.pfm")


def test_write_rejects_bad_shape(tmp_path):
    with pytest.raises(DataError, match="shape"):
        write_pfm(tmp_path / "x.pfm", np.zeros((2, 3, 2), np.float32))


def test_oiio_backend_big_endian_and_truncated(tmp_path):
    rows = [[1.0, 2.0], [3.0, 4.0], [5.0, 6.0]]
    p = _handmade_pfm(tmp_path / "be.pfm", rows, little_endian=False)
    np.testing.assert_array_equal(read_pfm(p, backend="oiio"), np.array(rows, np.float32))
    t = tmp_path / "t.pfm"
    t.write_bytes(p.read_bytes()[:-3])
    with pytest.raises(DataError) as exc:
        read_pfm(t, backend="oiio")
    assert str(t) in str(exc.value)

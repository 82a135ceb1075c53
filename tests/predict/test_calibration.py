"""Calibration files -> StereoCalibration, for Middlebury, KITTI and JSON/YAML; bad files refused in one line."""

import json

import pytest

from booster.cli import main
from booster.errors import ConfigError
from booster.io.calibration import read_calibration
from tests.predict import motorcycle as moto

# KITTI raw 2011_09_26 calib_cam_to_cam.txt rectified projections of cams 2 and 3 (published values).
KITTI_P2 = ("7.215377e+02 0.000000e+00 6.095593e+02 4.485728e+01 "
            "0.000000e+00 7.215377e+02 1.728540e+02 2.163791e-01 "
            "0.000000e+00 0.000000e+00 1.000000e+00 2.745884e-03")
KITTI_P3 = ("7.215377e+02 0.000000e+00 6.095593e+02 -3.395242e+02 "
            "0.000000e+00 7.215377e+02 1.728540e+02 2.199936e+00 "
            "0.000000e+00 0.000000e+00 1.000000e+00 2.729905e-03")


def test_middlebury_calib_txt_gives_mm_baseline_in_metres(tmp_path):
    p = tmp_path / "calib.txt"
    p.write_text(moto.calib_txt())
    c = read_calibration(p)
    assert (c.fx, c.fy, c.cx, c.cy) == (moto.FOCAL_PX, moto.FOCAL_PX, moto.CX_PX, moto.CY_PX)
    assert c.baseline == pytest.approx(moto.BASELINE_MM / 1000)
    assert c.doffs == pytest.approx(moto.DOFFS_PX)


def test_middlebury_without_doffs_takes_it_from_cam1(tmp_path):
    p = tmp_path / "calib.txt"
    p.write_text("\n".join(line for line in moto.calib_txt().splitlines() if not line.startswith("doffs")))
    assert read_calibration(p).doffs == pytest.approx(moto.DOFFS_PX, abs=1e-3)


@pytest.mark.parametrize("names", [("P_rect_02", "P_rect_03"), ("P2", "P3")])
def test_kitti_baseline_from_projections(tmp_path, names):
    p = tmp_path / "calib.txt"
    p.write_text(f"calib_time: 09-Jan-2012 13:57:47\nP0: {KITTI_P2}\n{names[0]}: {KITTI_P2}\n{names[1]}: {KITTI_P3}\n")
    c = read_calibration(p)
    assert c.fx == pytest.approx(721.5377) and c.cx == pytest.approx(609.5593) and c.cy == pytest.approx(172.854)
    # (44.85728 + 339.5242) / 721.5377 = 0.5327 m, KITTI's documented ~0.54 m stereo baseline
    assert c.baseline == pytest.approx((44.85728 + 339.5242) / 721.5377)
    assert c.doffs == 0


def test_json_and_yaml(tmp_path):
    vals = dict(fx=700.0, fy=701.0, cx=320.0, cy=240.0, baseline=0.12)
    (tmp_path / "c.json").write_text(json.dumps(vals))
    (tmp_path / "c.yaml").write_text("fx: 700\nfy: 701\ncx: 320\ncy: 240\nbaseline: 0.12\ndoffs: 2.5\n")
    assert read_calibration(tmp_path / "c.json").model_dump() == {**vals, "doffs": 0.0}
    assert read_calibration(tmp_path / "c.yaml").doffs == 2.5


@pytest.mark.parametrize("name,text,field", [
    ("c.json", '{"fx": 700, "fy": 700, "cx": 320, "cy": 240}', "baseline"),
    ("c.json", '{"fx": -1, "fy": 700, "cx": 320, "cy": 240, "baseline": 0.1}', "fx"),
    ("c.yaml", "fx: 700\nfy: 700\ncx: 320\ncy: 240\nbaseline: 0.1\nfocal: 3\n", "focal"),
    ("calib.txt", "cam0=[1000 0 300; 0 1000 200]\nbaseline=100\n", "cam0"),
    ("calib.txt", "cam0=[1000 0 300; 0 1000 200; 0 0 1]\ndoffs=3\n", "baseline"),
    ("calib.txt", "P2: 1 0 0 0 0 1 0 0 0 0 1 0\n", "P3"),
    ("calib.txt", f"P2: {KITTI_P3}\nP3: {KITTI_P2}\n", "P3"),
])
def test_bad_calibration_refused_in_one_line_naming_the_field(tmp_path, name, text, field):
    p = tmp_path / name
    p.write_text(text)
    with pytest.raises(ConfigError) as info:
        read_calibration(p)
    msg = str(info.value)
    assert "\n" not in msg and f"'{field}'" in msg and str(p) in msg


def test_cli_refuses_bad_calibration_with_status_2_before_predicting(tmp_path, capsys):
    p = tmp_path / "c.json"
    p.write_text('{"fx": 700, "fy": 700, "cx": 320, "cy": 240, "baseline": 0}')
    rc = main(["predict", str(tmp_path / "a.png"), str(tmp_path / "b.png"), "--checkpoint", str(tmp_path / "none"),
               "--out", str(tmp_path / "out"), "--calib", str(p)])
    err = capsys.readouterr().err.strip().splitlines()
    assert rc == 2 and len(err) == 1 and "'baseline'" in err[0]
    assert not (tmp_path / "out").exists()

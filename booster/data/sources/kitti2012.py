"""KITTI stereo 2012: training/colored_0, colored_1, disp_occ, disp_noc (see kitti.py)."""

from booster.data.sources.kitti import KittiSource


class Kitti2012(KittiSource):
    name = "kitti2012"
    left_dir = "colored_0"
    right_dir = "colored_1"
    occ_dir = "disp_occ"
    noc_dir = "disp_noc"

"""KITTI stereo 2015: training/image_2, image_3, disp_occ_0, disp_noc_0 (see kitti.py)."""

from booster.data.sources.kitti import KittiSource


class Kitti2015(KittiSource):
    name = "kitti2015"
    left_dir = "image_2"
    right_dir = "image_3"
    occ_dir = "disp_occ_0"
    noc_dir = "disp_noc_0"

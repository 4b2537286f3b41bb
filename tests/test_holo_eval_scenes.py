"""tools/holo_eval_scenes.py: held-out scenes built as hololens-000 is, from a training-like sequence."""

import cv2
import numpy as np
import pytest

from helpers import write_tiny_scene
from holo_eval_scenes import build, main
from train import HOLO_LOOSE_RANGE
from supermvs_deploy.formats import read_pfm
from supermvs_deploy.scene import read_cam, read_pair, read_scene


@pytest.fixture
def sequence(tmp_path):
    """A training-like sequence: 8 views (asymmetric intrinsics), 16-bit PNG depth in millimetres."""
    src = write_tiny_scene(tmp_path / "seq", n_views=8, height=48, width=64)
    rng = np.random.default_rng(1)
    (src / "depth_gt").mkdir()
    for i in range(8):
        mm = rng.integers(1500, 2500, (48, 64)).astype(np.uint16)
        mm[:4] = 0  # unknown
        cv2.imwrite(str(src / "depth_gt" / f"{i:08d}.png"), mm)
    return src


def test_frames_every_stride_with_the_loose_range_metres_and_overlap_ranking(sequence, tmp_path):
    out = tmp_path / "val"
    assert build(out, start=1, stride=2, views=3, src=sequence) == [1, 3, 5]
    scene = read_scene(out, warn=lambda m: None)
    assert scene.ids == [0, 1, 2]
    for k, i in enumerate((1, 3, 5)):
        cam, orig = read_cam(out / "cams" / f"{k:08d}_cam.txt"), read_cam(sequence / "cams" / f"{i:08d}_cam.txt")
        assert (cam.depth_min, cam.depth_max, cam.depth_num) == (*HOLO_LOOSE_RANGE, 192)
        np.testing.assert_allclose(cam.intrinsic, orig.intrinsic)
        mm = cv2.imread(str(sequence / "depth_gt" / f"{i:08d}.png"), cv2.IMREAD_UNCHANGED)
        np.testing.assert_allclose(read_pfm(out / "depth_gt" / f"{k:08d}.pfm"), mm / 1000.0, rtol=1e-6)
    pairs = read_pair(out / "pair.txt")
    for k, srcs in pairs.items():
        scores = [s for _, s in srcs]
        assert scores == sorted(scores, reverse=True) and all(0 < s <= 1000 for s in scores)
        assert k not in [j for j, _ in srcs]
    assert pairs[1][0][1] > 100  # neighbours see much of each other


def test_too_few_frames_is_one_line(sequence, tmp_path, capsys):
    with pytest.raises(SystemExit, match="fewer than 2 frames from id 7 every 3"):
        main(["--out", str(tmp_path / "x"), "--start", "7", "--src", str(sequence)])
    assert not (tmp_path / "x").exists()

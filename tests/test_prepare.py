import numpy as np
import pytest

from helpers import asym_camera
from supermvs_deploy.errors import OptionsError
from supermvs_deploy.geometry import project_points
from supermvs_deploy.prepare import check_network_size, network_size, prepare_view, stage_intrinsics, stage_projections


@pytest.mark.parametrize("hw,max_size,expect", [((360, 540), None, (320, 512)), ((1200, 1600), None, (1152, 1600)),
                                                ((1200, 1600), (600, 800), (576, 768)), ((1080, 1920), None, (1024, 1920)),
                                                ((100, 100), None, (64, 64)),
                                                ((238, 318), (192, 256), (192, 256)),  # was 128x256
                                                ((1600, 1200), (864, 1152), (832, 640))])
def test_network_size(hw, max_size, expect):
    assert network_size(*hw, max_size) == expect


def test_network_size_is_the_largest_one_scale_and_a_small_crop_give():
    """Within the limits, never upscaled, cropping under 64 scaled pixels a side, and never smaller
    than flooring each side of the image scaled to the limits (the rule before)."""
    rng = np.random.default_rng(0)
    for _ in range(3000):
        h, w = (int(x) for x in rng.integers(64, 2000, 2))
        limit = None if rng.random() < 0.2 else tuple(int(x) for x in rng.integers(64, 1600, 2))
        s = 1.0 if limit is None else min(1.0, limit[0] / h, limit[1] / w)
        floor = (int(h * s + 1e-6) // 64 * 64, int(w * s + 1e-6) // 64 * 64)
        if 0 in floor:
            continue
        th, tw = network_size(h, w, limit)
        cover = max(th / h, tw / w)
        assert th % 64 == tw % 64 == 0 and th <= h and tw <= w and cover <= 1
        assert limit is None or (th <= limit[0] and tw <= limit[1])
        assert h * cover - th < 64 and w * cover - tw < 64
        assert th * tw >= floor[0] * floor[1]


def test_network_size_too_small():
    with pytest.raises(OptionsError, match="size"):
        network_size(40, 500)
    with pytest.raises(OptionsError, match="both sides must be positive multiples of 64"):
        check_network_size(100, 128)


@pytest.mark.parametrize("size", [(320, 512), (128, 192)])
def test_prepared_camera_sees_the_prepared_image(size):
    """A dot drawn where a point projects lands, after resize and crop, where the new camera projects it."""
    import cv2

    cam = asym_camera(360, 540)
    point = np.array([[0.15, -0.1, 0.3]])
    (u, v), = project_points(point, cam.intrinsic, cam.extrinsic)[0]
    img = np.zeros((360, 540, 3), np.float32)
    cv2.circle(img, (int(round(u * 16)), int(round(v * 16))), 6 * 16, (1, 1, 1), -1, shift=4)
    out, cam2 = prepare_view(img, cam, size)
    assert out.shape == (*size, 3)
    (u2, v2), = project_points(point, cam2.intrinsic, cam2.extrinsic)[0]
    ys, xs = np.mgrid[0:size[0], 0:size[1]]
    w = out[..., 0]
    cx, cy = (w * xs).sum() / w.sum(), (w * ys).sum() / w.sum()  # centroid of the dot
    assert abs(cx - u2) < 0.3 and abs(cy - v2) < 0.3, (cx, u2, cy, v2)
    # (nearly) uniform scaling: only rounding to whole pixels separates the two axes
    assert cam2.intrinsic[0, 0] / cam2.intrinsic[1, 1] == pytest.approx(cam.intrinsic[0, 0] / cam.intrinsic[1, 1], rel=1e-2)


def test_nearest_resampling_keeps_pixel_centres():
    """A third of the size: output pixel i covers source pixels 3i..3i+2, so its centre is source 3i+1."""
    cam = asym_camera(192, 384)
    index = np.tile(np.arange(384, dtype=np.float32), (192, 1))
    out, cam2 = prepare_view(index, cam, (64, 128), nearest=True)
    np.testing.assert_array_equal(out[0], 3 * np.arange(128) + 1)
    # the camera agrees: the new pixel u sits at source u * 3 + 1 (integer pixel centres on both)
    assert cam2.intrinsic[0, 2] == pytest.approx((cam.intrinsic[0, 2] - 1) / 3)


def test_stage_projections_shapes_and_scaling():
    ref, src = asym_camera(), asym_camera(axis_angle=(0.2, 0, 0), t=(0.5, 0, 2))
    proj, kinv = stage_projections(ref, [src, src])
    assert proj.shape == (4, 2, 4, 4) and kinv.shape == (4, 3, 3) and proj.dtype == np.float32
    np.testing.assert_allclose(kinv[0] @ stage_intrinsics(ref.intrinsic, 8), np.eye(3), atol=1e-5)
    np.testing.assert_allclose(stage_intrinsics(ref.intrinsic, 2)[:2], ref.intrinsic[:2] / 2)

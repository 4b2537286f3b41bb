import numpy as np
import pytest

from helpers import asym_camera
from supermvs_deploy.errors import OptionsError
from supermvs_deploy.geometry import (depth_to_half_size, depth_to_normals, depth_to_points, points_to_voxel_ids,
                                      project_points, relative_projection, sample_bilinear)


def test_unproject_then_project_round_trip():
    cam = asym_camera(30, 40)
    depth = np.random.default_rng(0).uniform(1.0, 3.0, size=(30, 40))
    pts = depth_to_points(depth, cam.intrinsic, cam.extrinsic)
    uv, z = project_points(pts, cam.intrinsic, cam.extrinsic)
    v, u = np.mgrid[0:30, 0:40]
    np.testing.assert_allclose(uv[..., 0], u, atol=1e-9)  # u is the column
    np.testing.assert_allclose(uv[..., 1], v, atol=1e-9)
    np.testing.assert_allclose(z, depth, atol=1e-12)


def test_relative_projection_matches_composition():
    ref = asym_camera(30, 40)
    src = asym_camera(30, 40, axis_angle=(0.2, 0.1, -0.1), t=(-0.4, 0.2, 1.5))
    depth = np.full((30, 40), 2.0)
    pts = depth_to_points(depth, ref.intrinsic, ref.extrinsic).reshape(-1, 3)
    uv, z = project_points(pts, src.intrinsic, src.extrinsic)
    m = relative_projection(ref.extrinsic, src.intrinsic, src.extrinsic)
    v, u = np.mgrid[0:30, 0:40]
    x_ref = (np.stack([u.ravel(), v.ravel(), np.ones(u.size)], 1) @ np.linalg.inv(ref.intrinsic).T) * 2.0
    h = np.concatenate([x_ref, np.ones((len(x_ref), 1))], 1) @ m.T
    np.testing.assert_allclose(h[:, :2] / h[:, 2:3], uv, atol=1e-8)
    np.testing.assert_allclose(h[:, 2], z, atol=1e-10)


def test_sample_bilinear_is_exact_on_a_ramp():
    v, u = np.mgrid[0:5, 0:7].astype(np.float64)
    img = np.stack([2 * u + 3 * v, u - v], axis=-1)  # (H, W, 2), so a swapped axis fails
    su = np.array([0.0, 6.0, 2.25, 3.5, -0.1, 6.2])
    sv = np.array([0.0, 4.0, 1.75, 0.5, 2.0, 1.0])
    out = sample_bilinear(img, su, sv, fill=-1)
    np.testing.assert_allclose(out[:4, 0], 2 * su[:4] + 3 * sv[:4], atol=1e-5)
    np.testing.assert_allclose(out[:4, 1], su[:4] - sv[:4], atol=1e-5)
    assert (out[4:] == -1).all()


def _tilted_plane(cam, n_true, height=30, width=40):
    """Depth ``(H, W)`` of the plane ``n_true . x = -2`` in ``cam``'s frame (2 units in front of it)."""
    v, u = np.mgrid[0:height, 0:width].astype(np.float64)
    rays = np.stack([u, v, np.ones_like(u)], -1) @ np.linalg.inv(cam.intrinsic).T
    return -2.0 / (rays @ n_true)


N_TILTED = np.array([0.3, -0.2, -1.0]) / np.linalg.norm([0.3, -0.2, -1.0])  # camera frame, towards the camera


def test_normals_of_a_tilted_plane_face_the_camera():
    cam = asym_camera(30, 40)
    cam.intrinsic[0, 1] = 3.0  # skewed too
    depth = _tilted_plane(cam, N_TILTED)
    depth[10, 20] = 0  # a hole
    normals = depth_to_normals(depth, cam.intrinsic)
    inner = np.zeros((30, 40), bool)
    inner[1:-1, 1:-1] = True
    inner[9:12, 20] = inner[10, 19:22] = False  # the hole and its four neighbours have no normal
    np.testing.assert_allclose(normals[inner], np.broadcast_to(N_TILTED, (inner.sum(), 3)), atol=1e-9)
    assert not normals[~inner].any()
    wide = depth_to_normals(depth, cam.intrinsic, window=5)  # differences summed over 5x5: still the plane's,
    has = depth > 0                                          # and beside the hole and on the border too
    np.testing.assert_allclose(wide[has], np.broadcast_to(N_TILTED, (has.sum(), 3)), atol=1e-9)
    assert not wide[~has].any()


def test_a_window_averages_out_depth_noise():
    cam = asym_camera(120, 160)
    depth = _tilted_plane(cam, N_TILTED, 120, 160)
    noisy = (depth * (1 + 0.002 * np.random.default_rng(0).standard_normal(depth.shape))).astype(np.float32)
    inner = (slice(8, -8), slice(8, -8))

    def median_angle(window):
        n = depth_to_normals(noisy, cam.intrinsic, window)[inner]
        assert n.dtype == np.float32
        return np.degrees(np.median(np.arccos(np.clip(n @ N_TILTED, -1, 1))))

    one, thirteen = median_angle(1), median_angle(13)
    assert one > 10 and thirteen < one / 5, (one, thirteen)


def test_half_size_keeps_depth_and_camera_together():
    cam = asym_camera(31, 41)  # odd sizes: the last row and column are blocks of their own
    depth = _tilted_plane(cam, N_TILTED, 31, 41)
    depth[:2, :2] = [[0, 0], [0, 0]]   # a block without depth: none at half size
    depth[2, 2] = 0                    # a block with some: the mean of the rest
    half, k = depth_to_half_size(depth.astype(np.float32), cam.intrinsic)
    assert half.shape == (16, 21) and half.dtype == np.float32 and half[0, 0] == 0
    assert half[1, 1] == pytest.approx(np.mean([depth[2, 3], depth[3, 2], depth[3, 3]]), rel=1e-6)
    assert half[-1, -1] == pytest.approx(depth[-1, -1], rel=1e-6)
    # a block's mean depth lies on the plane along the ray through the block's centre (to second order),
    # and the half-size map's normals are the plane's: its intrinsic is that grid's
    from supermvs_deploy.scene import Camera

    small = Camera(extrinsic=cam.extrinsic, intrinsic=k, depth_min=0.5, depth_max=5.0, depth_num=64)
    whole = np.ones(half.shape, bool)
    whole[:2, :2] = whole[-1] = whole[:, -1] = False  # the blocks above, and the last row's and column's
    np.testing.assert_allclose(half[whole], _tilted_plane(small, N_TILTED, 16, 21)[whole], rtol=1e-4)
    n = depth_to_normals(half, k, window=3)
    np.testing.assert_allclose(n[2:-2, 2:-2].reshape(-1, 3) @ N_TILTED, 1, atol=1e-4)


def test_points_to_voxel_ids_group_by_cell_in_cell_order():
    pts = np.array([[0.1, 0, 0], [0.9, 0.2, 0.5], [1.2, 0, 0], [0.15, 2.5, 0]])  # cells from the corner (0.1, 0, 0)
    ids = points_to_voxel_ids(pts, 1.0)
    assert ids[0] == ids[1] and len(set(ids)) == 3 and ids[0] < ids[3] < ids[2]  # cells (0,0,0) (0,2,0) (1,0,0)
    corners = np.array([[x, y, z] for x in (0, 1e15) for y in (0, 1e15) for z in (0, 1)])  # lexicographic order
    shuffled = np.random.default_rng(0).permutation(8)  # more cells than one int64 numbers: the occupied ones
    ids = points_to_voxel_ids(np.concatenate([corners[shuffled], corners[shuffled]]), 1.0)
    assert list(ids[:8]) == list(ids[8:]) == list(shuffled)  # each corner's rank in (x, y, z) order
    assert len(points_to_voxel_ids(pts[:0], 1.0)) == 0
    with pytest.raises(OptionsError, match="down_sample: 1e-20 is too small for a cloud 2.5 across"):
        points_to_voxel_ids(pts, 1e-20, "down_sample")

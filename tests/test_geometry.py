import numpy as np
import pytest

from helpers import asym_camera
from supermvs_deploy.errors import OptionsError
from supermvs_deploy.geometry import (depth_to_normals, depth_to_points, points_to_voxel_ids, project_points,
                                      relative_projection, sample_bilinear)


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


def test_normals_of_a_tilted_plane_face_the_camera():
    cam = asym_camera(30, 40)
    n_true = np.array([0.3, -0.2, -1.0]) / np.linalg.norm([0.3, -0.2, -1.0])  # camera frame, towards the camera
    v, u = np.mgrid[0:30, 0:40].astype(np.float64)
    rays = np.stack([u, v, np.ones_like(u)], -1) @ np.linalg.inv(cam.intrinsic).T
    depth = -2.0 / (rays @ n_true)  # the plane n . x = -2 (2 units in front of the camera)
    depth[10, 20] = 0  # a hole
    normals = depth_to_normals(depth, cam.intrinsic)
    inner = np.zeros((30, 40), bool)
    inner[1:-1, 1:-1] = True
    inner[9:12, 20] = inner[10, 19:22] = False  # the hole and its four neighbours have no normal
    np.testing.assert_allclose(normals[inner], np.broadcast_to(n_true, (inner.sum(), 3)), atol=1e-9)
    assert not normals[~inner].any()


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

"""Camera maths on arrays: back-projection, projection, relative transforms.

Conventions: extrinsics ``E`` are 4x4 world-to-camera; intrinsics ``K`` 3x3 in pixels;
integer pixel coordinates are pixel centres, ``u`` the column and ``v`` the row; depth
is the camera-space z (not the distance along the ray), 0 meaning no depth.
"""

from __future__ import annotations

import numpy as np

from .errors import OptionsError


def pixel_grid(height: int, width: int) -> tuple[np.ndarray, np.ndarray]:
    """Integer pixel coordinates ``(u, v)``, each ``(H, W)`` float64: u the column, v the row."""
    v, u = np.mgrid[0:height, 0:width].astype(np.float64)
    return u, v


def depth_to_camera_points(depth: np.ndarray, intrinsic: np.ndarray) -> np.ndarray:
    """Back-project a depth map ``(H, W)`` into camera coordinates ``(H, W, 3)``."""
    h, w = depth.shape
    u, v = pixel_grid(h, w)
    kinv = np.linalg.inv(intrinsic)
    rays = np.stack([u, v, np.ones_like(u)], axis=-1) @ kinv.T
    return rays * depth[..., None]


def camera_to_world(points: np.ndarray, extrinsic: np.ndarray) -> np.ndarray:
    """Camera-space points ``(..., 3)`` to world space, with ``extrinsic`` world-to-camera."""
    r, t = extrinsic[:3, :3], extrinsic[:3, 3]
    return (points - t) @ r


def world_to_camera(points: np.ndarray, extrinsic: np.ndarray) -> np.ndarray:
    """World points ``(..., 3)`` into the camera's frame."""
    r, t = extrinsic[:3, :3], extrinsic[:3, 3]
    return points @ r.T + t


def depth_to_points(depth: np.ndarray, intrinsic: np.ndarray, extrinsic: np.ndarray) -> np.ndarray:
    """Back-project a depth map ``(H, W)`` to world points ``(H, W, 3)`` (rows of 0 depth give the centre)."""
    return camera_to_world(depth_to_camera_points(depth, intrinsic), extrinsic)


def project_points(points: np.ndarray, intrinsic: np.ndarray, extrinsic: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Project world points ``(..., 3)`` into a camera.

    Returns pixel coordinates ``(..., 2)`` as ``(u, v)`` and depths ``(...)``; points at or
    behind the camera get NaN coordinates.
    """
    cam = world_to_camera(points, extrinsic)
    z = cam[..., 2]
    pix = cam @ intrinsic.T
    with np.errstate(divide="ignore", invalid="ignore"):
        uv = pix[..., :2] / z[..., None]
    uv[z <= 0] = np.nan
    return uv, z


def relative_projection(e_ref: np.ndarray, k_src: np.ndarray, e_src: np.ndarray) -> np.ndarray:
    """The 4x4 matrix taking reference-camera points to source pixels (homogeneous, before division).

    ``[[K_src, 0], [0, 1]] @ E_src @ inv(E_ref)``: applied to ``[X_ref, 1]`` with
    ``X_ref = d K_ref^-1 p~`` it gives ``[d_src * p_src~, 1]``. Computed on the host (with
    ``K_ref^-1``) so the network graph needs no matrix inverse.
    """
    k = np.eye(4)
    k[:3, :3] = k_src
    return k @ e_src @ np.linalg.inv(e_ref)


def sample_bilinear(image: np.ndarray, u: np.ndarray, v: np.ndarray, fill: float = 0.0) -> np.ndarray:
    """Sample ``image`` ``(H, W)`` or ``(H, W, C)`` bilinearly at float pixel coordinates ``u, v``.

    ``u`` and ``v`` have any shape ``S``; the result is ``S`` or ``S + (C,)``. Coordinates
    outside ``[0, W-1] x [0, H-1]`` (beyond the border pixel centres) or NaN give ``fill``.
    """
    h, w = image.shape[:2]
    u = np.asarray(u, dtype=np.float64)
    v = np.asarray(v, dtype=np.float64)
    inside = (u >= 0) & (u <= w - 1) & (v >= 0) & (v <= h - 1)
    uc = np.where(inside, u, 0.0)
    vc = np.where(inside, v, 0.0)
    u0 = np.clip(np.floor(uc).astype(np.int64), 0, max(w - 2, 0))
    v0 = np.clip(np.floor(vc).astype(np.int64), 0, max(h - 2, 0))
    u1 = np.minimum(u0 + 1, w - 1)
    v1 = np.minimum(v0 + 1, h - 1)
    fu = uc - u0
    fv = vc - v0
    if image.ndim == 3:
        fu, fv, inside = fu[..., None], fv[..., None], inside[..., None]
    top = image[v0, u0] * (1 - fu) + image[v0, u1] * fu
    bottom = image[v1, u0] * (1 - fu) + image[v1, u1] * fu
    out = top * (1 - fv) + bottom * fv
    return np.where(inside, out, fill).astype(np.float32)


def depth_to_normals(depth: np.ndarray, intrinsic: np.ndarray, window: int = 1) -> np.ndarray:
    """Unit surface normals ``(H, W, 3)`` in camera coordinates from a depth map ``(H, W)``.

    From the cross product of the back-projected points' central differences along the row and the
    column, each summed over the ``window`` x ``window`` pixels around (only differences whose two
    pixels have depth), turned to face the camera (``n . x < 0``). Zero where the pixel has no depth
    or its window holds no difference along one of the two (``window`` 1: where one of its four
    neighbours has none, on the border too: there the surface is not known on both sides). Summing
    over a window averages out the depth's noise: per-pixel differences of a network's depth map
    are mostly noise (README, ``supermvs-fuse``).
    """
    import cv2

    dt = np.result_type(depth.dtype, np.float32)
    d = np.asarray(depth, dt)
    k = np.asarray(intrinsic, np.float64)
    # Differences of q = ((u - cx) d, (v - cy) d, d) = K0 x, K0 the intrinsic without its principal
    # point, turned into camera space once, on their cross product c:
    # (K0^-1 a) x (K0^-1 b) = det(K0^-1) K0^T (a x b), and n . x = c . q decides which way it faces.
    q = (d * (np.arange(d.shape[1], dtype=dt) - dt.type(k[0, 2])),
         d * (np.arange(d.shape[0], dtype=dt) - dt.type(k[1, 2]))[:, None], d)
    valid = d > 0
    pair_u = valid[:, 2:] & valid[:, :-2]
    pair_v = valid[2:] & valid[:-2]
    a, b = [], []
    for x in q:
        du, dv = np.zeros_like(d), np.zeros_like(d)
        np.subtract(x[:, 2:], x[:, :-2], out=du[:, 1:-1], where=pair_u)
        np.subtract(x[2:], x[:-2], out=dv[1:-1], where=pair_v)
        if window > 1:
            du, dv = (cv2.boxFilter(y, -1, (window, window), normalize=False, borderType=cv2.BORDER_CONSTANT)
                      for y in (du, dv))
        a.append(du)
        b.append(dv)
    c = (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])
    sign = np.where(c[0] * q[0] + c[1] * q[1] + c[2] * q[2] > 0, -1, 1).astype(dt)
    n = np.stack([k[0, 0] * c[0], k[0, 1] * c[0] + k[1, 1] * c[1], c[2]], axis=-1).astype(dt)  # K0^T c
    length = np.sqrt(np.einsum("hwc,hwc->hw", n, n))
    scale = np.divide(sign, length, out=np.zeros_like(length), where=valid & (length > 0))
    return n * scale[..., None]


def depth_to_half_size(depth: np.ndarray, intrinsic: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """A depth map ``(H, W)`` at half size, ``(ceil(H/2), ceil(W/2))``: each pixel the mean of the
    depths set among its 2x2 block (0 where none is), with the intrinsic ``(3, 3)`` of that grid
    (pixel centres: ``u' = (u + 0.5) / 2 - 0.5``). A block with some pixels unset puts the mean of
    the rest at its centre, up to half a pixel from where they lie: on a slope, the edges of what is
    set tilt a little."""
    h, w = depth.shape
    d = np.pad(depth, ((0, h % 2), (0, w % 2)))
    corners = (d[0::2, 0::2], d[0::2, 1::2], d[1::2, 0::2], d[1::2, 1::2])
    total = corners[0] + corners[1] + corners[2] + corners[3]
    count = sum((c > 0).view(np.uint8) for c in corners)
    half = np.divide(total, count, out=np.zeros_like(total), where=count > 0)
    k = np.asarray(intrinsic, np.float64).copy()
    k[:2] *= 0.5
    k[:2, 2] -= 0.25
    return half, k


def points_to_voxel_ids(points: np.ndarray, size: float, what: str = "voxel") -> np.ndarray:
    """The cubic voxel of side ``size`` (from the points' minimum corner) of each point, as one
    integer ``(N, 3) -> (N,)`` int64, ordered as the voxels' (x, y, z) cells. A size too fine for
    int64 cells (or NaN coordinates) is an :class:`OptionsError` naming ``what``."""
    if len(points) == 0:
        return np.zeros(0, np.int64)
    cells = np.floor((points - points.min(0)) / size)
    if not cells.max() < 2.0 ** 62:  # distinct cells would merge in the cast
        raise OptionsError(f"{what}: {size} is too small for a cloud {np.ptp(points, 0).max():.4g} across")
    cells = cells.astype(np.int64)
    try:  # one integer a voxel sorts far faster than rows of three
        return np.ravel_multi_index(cells.T, cells.max(0) + 1)
    except ValueError:  # more voxels than an int64 counts: number the occupied ones, in the same order
        return np.unique(cells, axis=0, return_inverse=True)[1].ravel()

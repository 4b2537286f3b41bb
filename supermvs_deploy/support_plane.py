"""Support plane: the plane an object stands on, found in a fused cloud and cut away
(``supermvs-fuse --drop-support-plane``).

An object capture (DTU's scans, a product on a table) sees the table about as much as the object,
and the table is a real surface, so every network puts points on it: on DTU scan 106, 34.7 % of the
fused points lie outside the object masks and 96 % of those within 3 mm of one plane. Where no
masks exist, the support is found from the geometry: the dominant plane of the cloud (RANSAC, Open3D's
``segment_plane``, on a sample) is the support when every camera is on one side of it and most of
the points off it are on that side too (an object standing on it, seen from above). Its points
and those beyond it are dropped. A room or a facade (cameras on both sides of its largest plane,
or most points behind it) has no support plane, and the cloud is left whole.

Conventions: world coordinates in the scene's units; camera centres from world-to-camera
extrinsics (:attr:`~supermvs_deploy.scene.Camera.center`); the plane as ``(n, c)``, unit normal
``n`` towards the cameras, signed distance ``n . x + c``. The distance threshold is a share of the
median camera-to-point distance, so no unit is assumed.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .errors import OptionsError

SAMPLE = 200_000          # points the plane is fitted on
ITERATIONS = 1000         # RANSAC draws
FIT_SEED = 0              # the same cloud always gives the same plane


@dataclass
class PlaneOptions:
    """Options of :func:`cloud_to_support_plane` (``FuseOptions.support_plane``); ``validate()`` names
    the first bad field."""

    distance: float = 0.005   # plane's thickness: this share of the median camera-to-point distance
    min_share: float = 0.05   # the plane must hold at least this share of the points
    above_share: float = 0.5  # and more than this share of the rest must lie on the cameras' side

    def validate(self) -> "PlaneOptions":
        if not (math.isfinite(self.distance) and 0 < self.distance < 1):
            raise OptionsError(f"support_plane.distance (--plane-distance): a share of the camera distance in "
                               f"(0, 1), got {self.distance}")
        if not 0 <= self.min_share < 1:
            raise OptionsError(f"support_plane.min_share: in [0, 1), got {self.min_share}")
        if not 0 <= self.above_share < 1:
            raise OptionsError(f"support_plane.above_share: in [0, 1), got {self.above_share}")
        return self


def fit_sample(n: int):
    """The points of a cloud of ``n`` that the plane is fitted on: an index of ``SAMPLE`` of them in
    order (the same for the same ``n``), or every point."""
    if n <= SAMPLE:
        return slice(None)
    return np.sort(np.random.default_rng(FIT_SEED).choice(n, SAMPLE, replace=False))


def cloud_to_support_plane(points: np.ndarray, centres: np.ndarray, opts: PlaneOptions | None = None):
    """The support plane of ``points`` ``(N, 3)`` seen from camera ``centres`` ``(V, 3)``, fitted on
    their :func:`fit_sample`: ``(normal (3,), offset, thickness)`` with every centre on the normal's
    side, or None where the dominant plane is no support (see the module's docstring) or fewer than 3
    sampled points are finite.
    ``thickness`` is in scene units."""
    from ._open3d import require_open3d

    o3d = require_open3d()
    opts = (opts or PlaneOptions()).validate()
    points = np.asarray(points).reshape(-1, 3)
    sample = points[fit_sample(len(points))].astype(np.float64)  # the sample only: a cloud can hold 10^7 points
    sample = sample[np.isfinite(sample).all(1)]
    centres = np.asarray(centres, np.float64).reshape(-1, 3)
    if len(sample) < 3 or not len(centres) or not np.isfinite(centres).all():
        return None
    rng = np.random.default_rng(FIT_SEED)
    near = sample[rng.choice(len(sample), min(len(sample), 2000), replace=False)]
    thickness = opts.distance * float(np.median(np.linalg.norm(near[:, None] - centres[None], axis=2)))
    o3d.utility.random.seed(FIT_SEED)
    cloud = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(sample))
    plane, inliers = cloud.segment_plane(distance_threshold=thickness, ransac_n=3, num_iterations=ITERATIONS)
    normal, offset = np.asarray(plane[:3], np.float64), float(plane[3])
    scale = np.linalg.norm(normal)
    if not scale > 0 or len(inliers) < opts.min_share * len(sample):
        return None
    normal, offset = normal / scale, offset / scale
    side = centres @ normal + offset
    if np.median(side) < 0:
        normal, offset, side = -normal, -offset, -side
    if not (side > thickness).all():  # cameras on both sides, or in the plane: a room, not a table
        return None
    rest = sample @ normal + offset
    rest = rest[np.abs(rest) > thickness]
    if not len(rest) or (rest > 0).mean() <= opts.above_share:
        return None
    return normal, offset, thickness


def points_above_plane(points: np.ndarray, plane) -> np.ndarray:
    """Whether each of ``points`` ``(N, 3)`` lies on the cameras' side of ``plane`` (as
    :func:`cloud_to_support_plane` gives it) beyond its thickness: ``(N,)`` bool (False for a point
    that is not finite)."""
    normal, offset, thickness = plane
    points = np.asarray(points)
    dtype = points.dtype if points.dtype in (np.float32, np.float64) else np.float64
    with np.errstate(invalid="ignore"):  # inf - inf: NaN, not above
        return points.astype(dtype, copy=False) @ normal.astype(dtype) + offset > thickness  # no float64 copy


def plane_text(record: dict) -> str:
    """A fusion report's ``support_plane`` record in words."""
    if record["found"]:
        return f"{record['removed']:,} points on or beyond it removed (thickness {record['thickness']:.4g} scene units)"
    return f"none ({record['why']}); the cloud is whole"

"""Support plane: the plane an object stands on, found in a fused cloud and cut away
(``supermvs-fuse --support-plane auto``, the default, or ``drop``).

An object capture (DTU's scans, a product on a table) sees the table about as much as the object,
and the table is a real surface, so every network puts points on it: on DTU scan 106, 34.7 % of the
fused points lie outside the object masks and 96 % of those within 3 mm of one plane. Where no
masks exist, the support is found from the geometry: the dominant plane of the cloud (RANSAC, Open3D's
``segment_plane``, on a sample) is the support when every camera is on one side of it and most of
the points off it are on that side too (an object standing on it, seen from above). Its points
and those beyond it are dropped. A room or a facade (cameras on both sides of its largest plane,
or most points behind it) has no support plane, and the cloud is left whole.

A room's floor and a relief's base pass that test too, so by default (``when="auto"``) the plane is
looked for only where the cameras ring one object (:func:`cameras_to_ring`): they aim at one point
and stand around it over a wide angle, as a turntable, a DTU rig or a walk around an object do; a
forward-facing set of views, a walk through a room or along a facade does not. The test sees only
the poses: any views converging on one point from 60 degrees apart or more count, a relief or a
room shot from far apart towards its middle too (``--support-plane keep`` for those).

Conventions: world coordinates in the scene's units; camera centres from world-to-camera
extrinsics (:attr:`~supermvs_deploy.scene.Camera.center`, optical axes
:attr:`~supermvs_deploy.scene.Camera.axis`); the plane as ``(n, c)``, unit normal ``n`` towards the
cameras, signed distance ``n . x + c``. The distance threshold is a share of the median
camera-to-point distance and the ring test is in angles, so no unit is assumed.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .errors import OptionsError

SAMPLE = 200_000          # points the plane is fitted on
ITERATIONS = 1000         # RANSAC draws
FIT_SEED = 0              # the same cloud always gives the same plane
WHEN = ("auto", "always")
RING_SAMPLE = 1000        # cameras the ring's spread and the depth scale are measured on (pairs grow with the square)
FRONT_SHARE = 0.9         # the ring's aim must be in front of this share of the cameras


@dataclass
class PlaneOptions:
    """Options of :func:`cloud_to_support_plane` (``FuseOptions.support_plane``); ``validate()`` names
    the first bad field."""

    when: str = "auto"        # "auto": only where the cameras ring one object (cameras_to_ring); "always"
    distance: float = 0.005   # plane's thickness: this share of the median camera-to-point distance
    min_share: float = 0.05   # the plane must hold at least this share of the points
    above_share: float = 0.5  # and more than this share of the rest must lie on the cameras' side
    min_spread: float = 60.0  # auto: two cameras at least this far apart (degrees) seen from their aim
    max_aim: float = 10.0     # auto: the median camera's axis within this angle (degrees) of the aim

    def validate(self) -> "PlaneOptions":
        if self.when not in WHEN:
            raise OptionsError(f"support_plane.when: 'auto' or 'always' (--support-plane auto or drop), "
                               f"got {self.when!r}")
        if not (math.isfinite(self.distance) and 0 < self.distance < 1):
            raise OptionsError(f"support_plane.distance (--plane-distance): a share of the camera distance in "
                               f"(0, 1), got {self.distance}")
        if not 0 <= self.min_share < 1:
            raise OptionsError(f"support_plane.min_share: in [0, 1), got {self.min_share}")
        if not 0 <= self.above_share < 1:
            raise OptionsError(f"support_plane.above_share: in [0, 1), got {self.above_share}")
        if not 0 < self.min_spread <= 180:
            raise OptionsError(f"support_plane.min_spread: degrees in (0, 180], got {self.min_spread}")
        if not 0 < self.max_aim < 90:
            raise OptionsError(f"support_plane.max_aim: degrees in (0, 90), got {self.max_aim}")
        return self


def evenly_sampled(rows: np.ndarray, most: int = RING_SAMPLE) -> np.ndarray:
    """At most ``most`` of ``rows`` ``(V, ...)``, evenly spread over them (all where fewer)."""
    return rows[np.linspace(0, len(rows) - 1, min(len(rows), most)).round().astype(int)]


def cameras_to_ring(centres: np.ndarray, axes: np.ndarray):
    """How cameras at ``centres`` ``(V, 3)`` with unit optical ``axes`` ``(V, 3)`` stand around what they
    aim at: ``(aim (3,), spread, off)``, the point nearest to every axis (least squares), the largest
    angle between two cameras seen from it and the median angle between a camera's axis and its
    direction to it (both in degrees). None with fewer than 2 cameras, for axes (near) parallel (no
    one point they aim at) and where the point is behind more than ``1 - FRONT_SHARE`` of the cameras
    (a stray photo of something else is not enough to undo a ring)."""
    centres = np.asarray(centres, np.float64).reshape(-1, 3)
    axes = np.asarray(axes, np.float64).reshape(-1, 3)
    if len(centres) < 2 or not (np.isfinite(centres).all() and np.isfinite(axes).all()):
        return None
    across = np.eye(3) - axes[:, :, None] * axes[:, None, :]  # (V, 3, 3): onto the plane normal to each axis
    normal_eq = across.sum(0)
    if np.linalg.cond(normal_eq) > 1e6:
        return None
    aim = np.linalg.solve(normal_eq, np.einsum("vij,vj->i", across, centres))
    to_aim = aim - centres
    dist = np.linalg.norm(to_aim, axis=1)
    ahead = (to_aim * axes).sum(1)
    if (ahead > 1e-9 * dist.max()).mean() < FRONT_SHARE:
        return None
    off = np.degrees(np.arccos(np.clip(ahead / dist, -1, 1)))
    seen = -to_aim / dist[:, None]  # the cameras' directions from the aim
    seen = evenly_sampled(seen)
    spread = np.degrees(np.arccos(np.clip(seen @ seen.T, -1, 1))).max()
    return aim, float(spread), float(np.median(off))


def ring_refusal(centres: np.ndarray, axes: np.ndarray, opts: PlaneOptions) -> str | None:
    """Why cameras at ``centres`` ``(V, 3)`` with ``axes`` ``(V, 3)`` do not ring one object
    (:func:`cameras_to_ring`, ``opts``' thresholds), in words; None where they do."""
    ring = cameras_to_ring(centres, axes)
    if ring is None:
        return "the cameras aim at no one point in front of them: not an object capture"
    _, spread, off = ring
    if off > opts.max_aim:
        return (f"the cameras do not aim at one point: their axes pass it {off:.0f} degrees off, "
                f"over {opts.max_aim:g}; not an object capture")
    if spread < opts.min_spread:
        return (f"the cameras span {spread:.0f} degrees around the point they aim at, under "
                f"{opts.min_spread:g}: not an object capture")
    return None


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
    # against at most RING_SAMPLE cameras: all of thousands would hold (2000, V, 3) differences
    thickness = opts.distance * float(np.median(np.linalg.norm(near[:, None] - evenly_sampled(centres)[None], axis=2)))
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
        return (f"{record['removed']:,} points on or beyond it removed (thickness {record['thickness']:.4g} "
                "scene units; --support-plane keep keeps them)")
    return f"none ({record['why']}); the cloud is whole"

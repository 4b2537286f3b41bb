"""Source views for each reference: the pair list's ranking, with the sources that image the scene
at another scale than the reference moved behind the others.

Conventions: extrinsics are 4x4 world-to-camera, intrinsics in pixels of the images the network
sees (after resizing to the reference's size), depth is the camera-space z.

Why: the network compares a reference pixel's features with the source's features at the
re-projected point, each computed at its own view's scale. A source much nearer the surface (or
zoomed in) images it larger, and there the features of the right depth no longer match: on DTU
scan 106, whose 15 views from an outer ring (about 870 mm from the object) are paired by the
scan's pair list with views from the inner ring (about 595 mm: 1.46x larger), the bundled model
put those views' surface 240-350 mm too near with confidence 0.5-0.8, where the teacher network
agreed within 1 % of the range on 83 % of the inner ring's labelled pixels. View selection for
multi-view stereo has long weighed scale for the same reason (Goesele et al., ICCV 2007). Two
groups, each in the pair list's order, and no source dropped: a reference whose sources all differ
in scale keeps them as listed. (Bands of scale change, each in the list's order, measured worse on
scan 106: among sources all too far in scale, the list's ranking of overlap mattered more than
which was nearest in scale.)
"""

from __future__ import annotations

import numpy as np

from .geometry import camera_to_world, world_to_camera
from .scene import Camera

DEPTH_SAMPLES = 16  # depths along the reference's principal ray, spaced evenly in log depth
DEFAULT_SCALE_LIMIT = 1.25


def focal(cam: Camera) -> float:
    """The geometric mean of the focal lengths in pixels."""
    return float(np.sqrt(cam.intrinsic[0, 0] * cam.intrinsic[1, 1]))


def magnification(ref: Camera, src: Camera, depths: np.ndarray) -> np.ndarray:
    """How much larger the source images a point than the reference does, for points on the
    reference's principal ray at ``depths`` ``(D,)``: ``(f_src / z_src) / (f_ref / d)`` -> ``(D,)``;
    NaN where the point is at or behind the source camera."""
    on_axis = np.stack([np.zeros_like(depths), np.zeros_like(depths), depths], 1)  # the principal point's ray
    points = camera_to_world(on_axis, ref.extrinsic.astype(np.float64))
    z = world_to_camera(points, src.extrinsic.astype(np.float64))[:, 2]
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(z > 0, (focal(src) / z) / (focal(ref) / depths), np.nan)


def scale_change(ref: Camera, src: Camera) -> float:
    """The factor (>= 1, either way) between the scales at which the two views image the
    reference's scene: ``exp(median |log m|)`` of the :func:`magnification` ``m`` at depths spaced
    in log depth across the reference's depth range; infinite where the source sees none of them."""
    m = magnification(ref, src, np.geomspace(ref.depth_min, ref.depth_max, DEPTH_SAMPLES))
    m = m[np.isfinite(m) & (m > 0)]
    return float(np.exp(np.median(np.abs(np.log(m))))) if m.size else float("inf")


def rank_by_scale(pairs: dict, camera, limit: float) -> dict:
    """``pairs`` (``{ref: [(source, score), ...]}``) with, in each list, the sources whose
    :func:`scale_change` from the reference exceeds ``limit`` moved after the others, both groups
    in the list's order. ``camera(view, ref)`` is the :class:`Camera` of ``view`` as the network
    sees it in ``ref``'s depth map (every view of a map is resized to the reference's size, so a
    photo of twice the resolution is no larger there; a longer focal length is). ``limit`` 0 keeps
    the lists as they are."""
    if not limit:
        return {ref: list(lst) for ref, lst in pairs.items()}
    out = {}
    for ref, lst in pairs.items():
        own = camera(ref, ref)
        near = [scale_change(own, camera(s, ref)) <= limit for s, _ in lst]
        out[ref] = [p for p, ok in zip(lst, near) if ok] + [p for p, ok in zip(lst, near) if not ok]
    return out

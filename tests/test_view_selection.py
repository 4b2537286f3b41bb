from dataclasses import replace

import numpy as np
import pytest

from helpers import asym_camera
from supermvs_deploy.view_selection import DEPTH_SAMPLES, magnification, rank_by_scale, scale_change


def _moved_along_axis(cam, distance):
    """The camera moved ``distance`` along its own optical axis (forward for > 0)."""
    e = cam.extrinsic.copy()
    e[2, 3] -= distance  # camera-space z of every point drops by distance
    return replace(cam, extrinsic=e)


def test_magnification_of_a_source_nearer_along_the_axis_and_of_a_longer_focal_length():
    ref = asym_camera()
    depths = np.array([1.0, 2.0, 4.0])
    # Half way to each point on the reference's principal ray: that point looks twice as large.
    for d in depths:
        m = magnification(ref, _moved_along_axis(ref, d / 2), np.array([d]))
        assert m[0] == pytest.approx(2.0, rel=1e-9)
    zoomed = replace(ref, intrinsic=ref.intrinsic * np.array([[2.0], [2.0], [1.0]]))
    assert np.allclose(magnification(ref, zoomed, depths), 2.0)
    # A point at or behind the source: no magnification
    assert np.isnan(magnification(ref, _moved_along_axis(ref, 3.0), np.array([2.0]))[0])


def test_scale_change_is_a_factor_either_way_and_infinite_for_a_source_that_sees_nothing():
    ref = replace(asym_camera(), depth_min=4.0, depth_max=4.0)  # one depth: the change is exact
    near, far = _moved_along_axis(ref, 2.0), _moved_along_axis(ref, -4.0)
    assert scale_change(ref, near) == pytest.approx(2.0)
    assert scale_change(ref, far) == pytest.approx(2.0)  # half the size: the same factor
    assert scale_change(ref, ref) == pytest.approx(1.0)
    assert scale_change(ref, _moved_along_axis(ref, 10.0)) == float("inf")


def test_scale_change_over_the_depth_range_of_sources_beside_and_ahead():
    ref = replace(asym_camera(), depth_min=1.0, depth_max=4.0)
    beside = replace(ref, extrinsic=ref.extrinsic.copy())
    beside.extrinsic[:3, 3] += np.array([0.7, -0.4, 0.0])  # a baseline across the axis: every depth as far
    assert scale_change(ref, beside) == pytest.approx(1.0)
    # Half a unit ahead with 0.8x the focal length: m(d) = 0.8 d / (d - 0.5), 1.6x at d = 1 and 0.91x at
    # d = 4, so the change is taken on |log m| (a median of log m would let the two sides cancel).
    ahead = _moved_along_axis(ref, 0.5)
    ahead = replace(ahead, intrinsic=ahead.intrinsic * np.array([[0.8], [0.8], [1.0]]))
    d = np.geomspace(1.0, 4.0, DEPTH_SAMPLES)
    assert scale_change(ref, ahead) == pytest.approx(np.exp(np.median(np.abs(np.log(0.8 * d / (d - 0.5))))))


def test_sources_at_the_reference_scale_come_first_and_none_is_dropped():
    """Two rings as DTU's: the outer ring's references get outer-ring sources first, both groups in
    the pair list's order; the inner ring's lists are unchanged; limit 0 keeps every list."""
    ref = replace(asym_camera(), depth_min=1.5, depth_max=3.0)
    cams = {0: ref, 1: _moved_along_axis(ref, 0.05), 2: _moved_along_axis(ref, -0.02),
            3: _moved_along_axis(ref, 1.0), 4: _moved_along_axis(ref, 0.9)}  # 3, 4: the inner ring
    pairs = {0: [(3, 9.0), (1, 8.0), (4, 7.0), (2, 6.0)], 3: [(4, 5.0), (0, 4.0), (1, 3.0)]}
    ranked = rank_by_scale(pairs, lambda v, ref: cams[v], 1.25)
    assert ranked[0] == [(1, 8.0), (2, 6.0), (3, 9.0), (4, 7.0)]
    assert ranked[3] == [(4, 5.0), (0, 4.0), (1, 3.0)]  # 0 and 1 both about 1.6x: as listed
    assert rank_by_scale(pairs, lambda v, ref: cams[v], 0) == pairs
    assert all(sorted(ranked[r]) == sorted(pairs[r]) for r in pairs)

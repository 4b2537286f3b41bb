import numpy as np
import pytest

from helpers import asym_camera
from supermvs_deploy.consensus import (ConsensusOptions, depth_to_consensus, depth_to_window_median, median_of_candidates,
                                       sorting_network)
from supermvs_deploy import consensus
from supermvs_deploy.errors import OptionsError
from supermvs_deploy.fusion import ViewMaps

H, W = 48, 64


def _plane_views(n=4, sizes=None):
    """``n`` views (asymmetric intrinsics, each posed differently; ``sizes`` ``(h, w)`` each, default
    ``(H, W)``) of one plane, 2 units in front of view 0."""
    sizes = sizes or [(H, W)] * n
    cams = [asym_camera(h, w, axis_angle=(0.1, -0.2 + 0.05 * i, 0.05), t=(0.3 + 0.1 * i, -0.1, 2.0))
            for i, (h, w) in enumerate(sizes)]
    r0, t0 = cams[0].extrinsic[:3, :3], cams[0].extrinsic[:3, 3]
    normal = r0.T @ np.array([0.0, 0.0, 1.0])
    offset = normal @ (r0.T @ (np.array([0.0, 0.0, 2.0]) - t0))
    views = []
    for cam, (h, w) in zip(cams, sizes):
        v, u = np.mgrid[0:h, 0:w].astype(np.float64)
        r, t = cam.extrinsic[:3, :3], cam.extrinsic[:3, 3]
        rays = np.linalg.inv(cam.intrinsic) @ np.stack([u.ravel(), v.ravel(), np.ones(h * w)])
        # world point R^T (d ray - t) on the plane: normal . X = offset
        d = (offset + normal @ (r.T @ t)) / (normal @ (r.T @ rays))
        views.append(ViewMaps(d.reshape(h, w).astype(np.float32), cam.intrinsic, cam.extrinsic))
    return views


def _with_depth(view, depth):
    return ViewMaps(depth.astype(np.float32), view.intrinsic, view.extrinsic)


def test_consistent_maps_come_back_as_they_were():
    views = _plane_views()
    out = depth_to_consensus(views[0], views[1:])
    np.testing.assert_allclose(out, views[0].depth, rtol=1e-4)


def test_a_wrong_patch_is_corrected_by_the_sources_and_a_far_one_is_left():
    views = _plane_views()
    truth = views[0].depth
    patch = (slice(16, 32), slice(20, 40))
    for factor, corrected in ((1.05, True), (1.3, False)):  # within max_diff (0.1) of the sources, and beyond it
        wrong = truth.copy()
        wrong[patch] *= factor
        out = depth_to_consensus(_with_depth(views[0], wrong), views[1:], window=1)  # across views only
        if corrected:  # three sources against the reference: the median is theirs
            np.testing.assert_allclose(out[patch], truth[patch], rtol=1e-3)
        else:  # the sources see another surface there: not counted
            np.testing.assert_array_equal(out[patch], wrong[patch])
        outside = np.ones_like(truth, bool)
        outside[16:32, 20:40] = False
        outside[12:36, 16:44] = False  # bilinear samples next to the patch mix it in
        np.testing.assert_allclose(out[outside], truth[outside], rtol=1e-4)


def test_sources_of_other_sizes_correct_the_reference_too():
    views = _plane_views(sizes=[(H, W), (36, 50), (64, 80), (40, 64)])  # views may differ in size
    wrong = views[0].depth.copy()
    wrong[16:32, 20:40] *= 1.05
    out = depth_to_consensus(_with_depth(views[0], wrong), views[1:])
    np.testing.assert_allclose(out[16:32, 20:40], views[0].depth[16:32, 20:40], rtol=1e-3)


def test_one_wrong_source_does_not_move_the_reference():
    views = _plane_views()
    bad = views[2].depth * 1.04
    out = depth_to_consensus(views[0], [views[1], _with_depth(views[2], bad), views[3]])
    np.testing.assert_allclose(out, views[0].depth, rtol=1e-3)


def test_pixels_without_depth_stay_without_and_sources_without_depth_count_nothing():
    views = _plane_views()
    ref = views[0].depth.copy()
    ref[:10] = 0
    wrong = ref * 1.05
    empty = [_with_depth(v, np.zeros_like(v.depth)) for v in views[1:]]
    out = depth_to_consensus(_with_depth(views[0], wrong), empty)
    assert (out[:10] == 0).all()
    np.testing.assert_array_equal(out, wrong.astype(np.float32))  # nothing to take from: the reference's own
    assert np.array_equal(depth_to_consensus(views[0], []), views[0].depth)


def test_the_window_median_removes_speckle_keeps_edges_and_pixels_without_depth():
    views = _plane_views()
    truth = views[0].depth
    speckled = truth.copy()
    speckled[10, 10], speckled[30, 41:43] = truth[10, 10] * 1.5, truth[30, 41:43] * 0.7  # 1 and 2 pixels
    step = speckled.copy()
    step[:, 40:] *= 1.3  # a depth edge: either side keeps its depth
    step[40:, :6] = 0  # no depth: stays so, and its neighbours keep their own depth
    out = depth_to_window_median(step, 5)
    expected = truth.copy()
    expected[:, 40:] *= 1.3
    inside = np.zeros_like(truth, bool)
    inside[2:-2, 2:-2] = True
    inside[38:, :8] = False  # the window reaches pixels without depth
    np.testing.assert_allclose(out[inside], expected[inside], rtol=1e-5)  # speckle gone, the edge where it was
    assert (out[40:, :6] == 0).all()
    near = np.zeros_like(truth, bool)
    near[38:, :8] = True
    near[40:, :6] = False
    np.testing.assert_array_equal(out[near], step[near])
    np.testing.assert_array_equal(depth_to_window_median(speckled, 1), speckled)
    v, u = np.mgrid[0:H, 0:W].astype(np.float32)
    sloped = 2 + 0.01 * u + 0.02 * v  # linear: a symmetric window's median is its centre
    for window in (3, 5):
        rough = sloped.copy()
        rough[20, 30], rough[0, 0], rough[H - 1, 17] = 9.0, 9.0, 0.5  # inside, at a corner, at an edge
        out = depth_to_window_median(rough, window)
        r = window // 2
        # inner pixels whose window holds no speckle (those are one rank off: the speckle takes a place)
        windows = np.lib.stride_tricks.sliding_window_view(rough == sloped, (window, window))
        clear = np.zeros_like(rough, bool)
        clear[r:-r, r:-r] = windows.all(axis=(2, 3))
        np.testing.assert_allclose(out[clear], sloped[clear], rtol=1e-6)
        for y, x in ((20, 30), (0, 0), (H - 1, 17)):  # each speckle replaced by a value of its slope
            assert abs(out[y, x] - sloped[y, x]) < 0.05
    damaged = sloped.copy()
    damaged[5, 5] = np.inf  # as a hole: it and its window keep their own values
    out = depth_to_window_median(damaged, 5)
    assert out[5, 5] == np.inf and np.array_equal(out[3:8, 3:8], damaged[3:8, 3:8])
    # in the consensus: a speckle no source corrects (beyond max_diff of them) goes in the window
    np.testing.assert_allclose(depth_to_consensus(_with_depth(views[0], speckled), views[1:])[10, 10], truth[10, 10],
                               rtol=1e-4)
    np.testing.assert_array_equal(depth_to_consensus(_with_depth(views[0], speckled), views[1:], window=1)[10, 10],
                                  speckled[10, 10])


def _gated_reference(depth, window, max_diff):
    """depth_to_window_median's wide window written out pixel by pixel."""
    m = depth_to_window_median(depth, 5)
    r, out = window // 2, m.copy()
    padded = np.pad(depth, r, mode="edge")
    for y in range(depth.shape[0]):
        for x in range(depth.shape[1]):
            if not (np.isfinite(m[y, x]) and m[y, x] > 0):
                continue
            near = padded[y:y + window:2, x:x + window:2].ravel()
            near = near[(near > 0) & (np.abs(near - m[y, x]) < max_diff * m[y, x])]
            out[y, x] = np.median(np.concatenate([[m[y, x]], near]))
    return out


def test_the_wide_window_is_gated_keeps_thin_structures_and_smooths_noise(monkeypatch):
    rng = np.random.default_rng(3)
    v, u = np.mgrid[0:H, 0:W].astype(np.float32)
    sloped = 2 + 0.01 * u + 0.02 * v
    np.testing.assert_allclose(depth_to_window_median(sloped, 11)[5:-5, 5:-5], sloped[5:-5, 5:-5], rtol=1e-6)
    scene = sloped.copy()
    scene[:, 30:34] *= 0.6  # a pole 4 pixels wide in front: a plain 11 x 11 median erases it
    noisy = scene * (1 + 0.01 * rng.standard_normal(scene.shape)).astype(np.float32)
    noisy[10, 10] *= 1.5  # speckle
    noisy[40:, :6] = 0  # no depth
    out = depth_to_window_median(noisy, 11)
    plain = np.median(np.lib.stride_tricks.sliding_window_view(np.pad(noisy, 5, mode="edge"), (11, 11)), axis=(2, 3))
    pole = np.s_[5:-5, 31:33]
    assert np.abs(plain[pole] / scene[pole] - 1).min() > 0.2  # what the gate is for
    np.testing.assert_allclose(out[pole], scene[pole], rtol=0.02)
    assert abs(out[10, 10] / scene[10, 10] - 1) < 0.02
    assert (out[40:, :6] == 0).all()
    inner = np.zeros_like(scene, bool)
    inner[5:-5, 5:-5] = True
    inner[:, 27:37] = False  # the gate leaves the pole's edges to the 5 x 5 median
    inner[35:, :11] = False
    assert np.abs(out / scene - 1)[inner].std() < 0.5 * np.abs(noisy / scene - 1)[inner].std()
    flat = np.full((H, W), 3.0, np.float32) * (1 + 0.01 * rng.standard_normal((H, W))).astype(np.float32)
    err = {k: np.abs(depth_to_window_median(flat, k)[5:-5, 5:-5] / 3 - 1).mean() for k in (5, 11)}
    assert err[11] < 0.9 * err[5]  # a median of 37 values, not 25: about sqrt(25 / 37) = 0.82 of the noise
    # depth_to_consensus gates its window with its own max_diff (sources all 10x too far: none counts)
    views = _plane_views()
    far = [_with_depth(v, v.depth * 10) for v in views[1:]]
    tight = depth_to_consensus(_with_depth(views[0], noisy), far, max_diff=0.001)
    np.testing.assert_array_equal(tight, depth_to_window_median(noisy, 11, max_diff=0.001))
    assert not np.array_equal(tight, out)
    # the vectorised blocks against the definition, holes, NaN and inf included, in small blocks
    noisy[3, 50], noisy[20, 0] = np.nan, np.inf
    monkeypatch.setattr(consensus, "WINDOW_BLOCK", 5 * W)  # 5 rows a block
    for window, threads in ((7, 1), (11, 2)):
        np.testing.assert_allclose(depth_to_window_median(noisy, window, threads=threads),
                                   _gated_reference(noisy, window, 0.1), rtol=1e-6)


def test_median_of_candidates():
    inf = np.inf
    cand = np.array([[1.0, 1.0, 5.0], [3.0, inf, 4.0], [2.0, inf, inf]], np.float32)
    np.testing.assert_array_equal(median_of_candidates(cand), [2.0, 1.0, 4.5])  # odd, one alone, even count
    rng = np.random.default_rng(0)
    for k in range(1, 14):  # the sorting network for every count of candidates, some of them none
        cand = rng.normal(size=(k, 3000)).astype(np.float32)
        cand[1:][rng.random((k - 1, 3000)) < 0.4] = inf
        expected = [np.median(col[np.isfinite(col)]) for col in cand.T]
        np.testing.assert_allclose(median_of_candidates(cand), expected, rtol=1e-6, atol=1e-7)
    assert [len(sorting_network(n)) for n in (5, 11)] == [9, 38]  # fewer passes than a transposition sort


def test_options_validate():
    ConsensusOptions().validate()
    ConsensusOptions(sources=0).validate()
    for kwargs, field in (({"sources": -1}, "--consensus-sources"), ({"max_diff": 0.0}, "max_diff"),
                          ({"max_diff": float("nan")}, "max_diff"), ({"max_diff": float("inf")}, "max_diff"),
                          ({"rounds": 0}, "--consensus-rounds"), ({"rounds": 11}, "1 to 10, got 11"),
                          ({"window": 2}, "--consensus-window"),
                          ({"window": 0}, "--consensus-window"), ({"window": 17}, "--consensus-window")):
        with pytest.raises(OptionsError, match=field):
            ConsensusOptions(**kwargs).validate()

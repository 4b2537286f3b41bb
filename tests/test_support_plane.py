"""The support plane of object captures: found where cameras look down on an object standing on
it, in any orientation and unit; refused for a facade and where cameras are on both sides. By
default looked for only where the cameras ring one object: a real DTU rig does, a real walk through
a room and forward-facing views do not."""

import numpy as np
import pytest

from helpers import DTU_SCAN, HOLOLENS, rotation
from supermvs_deploy.errors import OptionsError
from supermvs_deploy.scene import read_scene
from supermvs_deploy.support_plane import (PlaneOptions, cameras_to_ring, cloud_to_support_plane,
                                           points_above_plane, ring_refusal)


def _tabletop(seed=0):
    """A noisy table at z = 0 (radius 300), a box and a dome on it, a few points below it, and a ring
    of cameras 400-450 above it looking down: points (N, 3), a label per point, centres (V, 3)."""
    rng = np.random.default_rng(seed)
    r, a = 300 * np.sqrt(rng.uniform(size=40000)), rng.uniform(0, 2 * np.pi, 40000)
    table = np.stack([r * np.cos(a), r * np.sin(a), rng.normal(0, 0.5, 40000)], 1)
    box = rng.uniform([-60, -40, 0], [20, 40, 80], size=(15000, 3))
    box[:, 2] = np.maximum(box[:, 2], 8)
    u = rng.normal(size=(15000, 3))
    dome = 70 * u / np.linalg.norm(u, axis=1, keepdims=True)
    dome[:, 2] = np.abs(dome[:, 2]) + 10
    dome += [120, 30, 0]
    below = rng.uniform([-200, -200, -120], [200, 200, -20], size=(500, 3))
    points = np.concatenate([table, box, dome, below])
    label = np.repeat(["table", "object", "object", "below"], [40000, 15000, 15000, 500])
    t = np.linspace(0, 2 * np.pi, 12, endpoint=False)
    centres = np.stack([450 * np.cos(t), 380 * np.sin(t), 400 + 50 * np.sin(3 * t)], 1)
    return points, label, centres


def _aimed(centres, target=(0.0, 0.0, 40.0)):
    """Unit optical axes of cameras at ``centres`` (V, 3) looking at ``target``."""
    axes = np.asarray(target) - centres
    return axes / np.linalg.norm(axes, axis=1, keepdims=True)


def _moved(points, scale=1.0, axis_angle=(0.7, -0.4, 0.9), shift=(1000.0, -250.0, 40.0)):
    return (points @ rotation(axis_angle).T + shift) * scale


def test_the_table_and_what_lies_below_it_go_the_object_stays():
    points, label, centres = _tabletop()
    plane = cloud_to_support_plane(points, centres)
    assert plane is not None
    normal, offset, thickness = plane
    assert abs(abs(normal[2]) - 1) < 1e-3 and normal[2] > 0  # towards the cameras
    assert 1.0 < thickness < 5.0  # 0.5 % of the cameras' distance (about 500)
    keep = points_above_plane(points, plane)
    assert not keep[label == "table"].any() and not keep[label == "below"].any()
    assert keep[label == "object"].mean() > 0.99


def test_any_orientation_and_unit_give_the_same_points():
    points, label, centres = _tabletop(seed=1)
    base = points_above_plane(points, cloud_to_support_plane(points, centres))
    for scale in (1.0, 0.001, 1000.0):  # millimetres, metres, micrometres
        moved = cloud_to_support_plane(_moved(points, scale), _moved(centres, scale))
        assert moved is not None
        keep = points_above_plane(_moved(points, scale), moved)
        assert (keep != base).mean() < 1e-3, scale  # RANSAC's sample is the same; borderline points may flip


def test_a_facade_seen_from_the_front_is_no_support():
    """Most of the rest of the cloud behind the dominant plane (recessed windows): kept whole."""
    rng = np.random.default_rng(2)
    wall = np.stack([rng.uniform(-500, 500, 30000), rng.uniform(0, 600, 30000), rng.normal(0, 0.5, 30000)], 1)
    windows = np.stack([rng.uniform(-400, 400, 12000), rng.uniform(100, 500, 12000),
                        rng.uniform(-60, -20, 12000)], 1)
    centres = np.stack([np.linspace(-300, 300, 8), np.full(8, 300.0), np.full(8, 900.0)], 1)
    assert cloud_to_support_plane(np.concatenate([wall, windows]), centres) is None


def test_cameras_on_both_sides_of_the_plane_is_no_support():
    points, _, centres = _tabletop(seed=3)
    centres[::3, 2] *= -1  # some cameras below the table: a wall between them, not a table
    assert cloud_to_support_plane(points, centres) is None


def test_a_cloud_without_a_dominant_plane_is_no_support():
    rng = np.random.default_rng(4)
    u = rng.normal(size=(20000, 3))
    sphere = 100 * u / np.linalg.norm(u, axis=1, keepdims=True)
    centres = np.array([[0.0, 0.0, 600.0], [300.0, 0.0, 500.0], [0.0, 300.0, 500.0]])
    assert cloud_to_support_plane(sphere, centres) is None


def test_options_name_the_bad_field():
    with pytest.raises(OptionsError, match="support_plane.distance"):
        PlaneOptions(distance=0).validate()
    with pytest.raises(OptionsError, match="--plane-distance"):
        PlaneOptions(distance=float("nan")).validate()
    with pytest.raises(OptionsError, match="min_share"):
        PlaneOptions(min_share=1.0).validate()
    for kwargs, field in (({"above_share": -0.1}, "above_share"), ({"when": "never"}, "--support-plane"),
                          ({"min_spread": 0}, "min_spread"), ({"max_aim": 90}, "max_aim")):
        with pytest.raises(OptionsError, match=field):
            PlaneOptions(**kwargs).validate()


def test_points_that_are_not_finite_are_left_out_and_too_few_points_have_no_plane():
    points, label, centres = _tabletop(seed=5)
    plane = cloud_to_support_plane(points, centres)
    bad = points.copy()
    bad[::50] = [np.nan, np.inf, -np.inf]
    with np.errstate(all="raise"):  # no warning either
        assert cloud_to_support_plane(bad, centres) is not None
        keep = points_above_plane(bad, plane)
    assert not keep[::50].any() and keep[label == "object"].mean() > 0.97
    assert cloud_to_support_plane(points[:2], centres) is None
    assert cloud_to_support_plane(np.full((100, 3), np.nan), centres) is None


def test_a_ring_of_cameras_aimed_at_an_object_is_found_in_any_orientation_and_unit():
    _, _, centres = _tabletop()
    aim, spread, off = cameras_to_ring(centres, _aimed(centres))
    np.testing.assert_allclose(aim, [0, 0, 40], atol=1e-6)
    assert off < 1e-6 and 95 < spread < 110  # opposite cameras 400-450 above a table, 450 out
    assert ring_refusal(centres, _aimed(centres), PlaneOptions()) is None
    stray = _aimed(centres)
    stray[5] *= -1  # one photo of something else (under a tenth of them): still a ring
    assert ring_refusal(centres, stray, PlaneOptions()) is None
    stray[6] *= -1
    assert "no one point in front of them" in ring_refusal(centres, stray, PlaneOptions())
    turn = rotation((0.7, -0.4, 0.9))
    for scale in (0.001, 1000.0):
        moved = cameras_to_ring(_moved(centres, scale), _aimed(centres) @ turn.T)
        np.testing.assert_allclose(moved[0], _moved(np.array([[0.0, 0.0, 40.0]]), scale)[0], rtol=1e-6)
        assert moved[1] == pytest.approx(spread) and moved[2] < 1e-4


def test_forward_facing_parallel_and_diverging_cameras_ring_nothing():
    """A grid of cameras aimed at a wall (19 degrees corner to corner), parallel axes (no point they aim at),
    cameras looking outwards (the point behind them) and cameras aimed at points of their own."""
    x, y = np.meshgrid(np.linspace(-100, 100, 3), np.linspace(-60, 60, 3))
    grid = np.stack([x.ravel(), y.ravel(), np.full(9, -700.0)], 1)
    assert "span 19 degrees" in ring_refusal(grid, _aimed(grid, (0, 0, 0)), PlaneOptions())
    assert cameras_to_ring(grid, np.tile([0.0, 0.0, 1.0], (9, 1))) is None
    _, _, centres = _tabletop()
    assert cameras_to_ring(centres, -_aimed(centres)) is None
    rng = np.random.default_rng(0)
    scattered = _aimed(centres, (0, 0, 40)) + rng.normal(0, 0.4, centres.shape)
    scattered /= np.linalg.norm(scattered, axis=1, keepdims=True)
    assert "do not aim at one point" in ring_refusal(centres, scattered, PlaneOptions())
    assert cameras_to_ring(centres[:1], _aimed(centres)[:1]) is None
    assert cameras_to_ring(np.full((3, 3), np.nan), np.ones((3, 3))) is None


@pytest.mark.skipif(not (DTU_SCAN.is_dir() and HOLOLENS.is_dir()), reason="real scenes not present")
def test_a_real_dtu_rig_rings_its_object_and_a_walk_through_a_room_does_not():
    def rig(root):
        cams = [v.camera for v in read_scene(root, warn=lambda *a: None).views.values()]
        return np.array([c.center for c in cams]), np.array([c.axis for c in cams])

    assert ring_refusal(*rig(DTU_SCAN), PlaneOptions()) is None
    assert "not an object capture" in ring_refusal(*rig(HOLOLENS), PlaneOptions())

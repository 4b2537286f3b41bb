"""The pseudo-label filter of tools/pseudo_labels.py: only teacher depth that other views confirm survives."""

import numpy as np
import pytest

from pseudo_labels import filter_pseudo_depth, main
from supermvs_deploy.formats import read_pfm
from supermvs_deploy.fusion import ViewMaps
from supermvs_deploy.scene import read_scene


@pytest.fixture(scope="module")
def teacher_maps(synth_scene):
    """Exact depth as a perfect teacher, with view 0 deliberately wrong (5 % too far)."""
    scene = read_scene(synth_scene)
    maps = {}
    for vid in scene.ids:
        cam = scene.views[vid].camera
        depth = read_pfm(synth_scene / "depth_gt" / f"{vid:08d}.pfm")
        maps[vid] = ViewMaps(depth=depth * (1.05 if vid == 0 else 1.0), intrinsic=cam.intrinsic, extrinsic=cam.extrinsic)
    return scene, maps


def labelled(scene, maps, ref, **kw):
    conf = np.ones_like(maps[ref].depth)
    out = filter_pseudo_depth(maps[ref], conf, [maps[s] for s in scene.sources(ref)], **kw)
    return out, (out > 0).sum() / max((maps[ref].depth > 0).sum(), 1)


def test_a_wrong_view_is_filtered_out(teacher_maps):
    scene, maps = teacher_maps
    _, share = labelled(scene, maps, 0)
    assert share < 0.01


def test_consistent_views_keep_their_depth_exactly(teacher_maps):
    scene, maps = teacher_maps
    ref = next(r for r in scene.ids if r != 0 and 0 in scene.sources(r))  # the wrong view is one of its sources
    out, share = labelled(scene, maps, ref)
    assert share > 0.5
    kept = out > 0
    np.testing.assert_array_equal(out[kept], maps[ref].depth[kept])


def test_stricter_settings_never_keep_more(teacher_maps):
    scene, maps = teacher_maps
    ref = 2
    loose = labelled(scene, maps, ref, min_consistent=2)[0] > 0
    strict = labelled(scene, maps, ref, min_consistent=4)[0] > 0
    tight = labelled(scene, maps, ref, pixel_thresh=0.25, depth_thresh=0.002)[0] > 0
    base = labelled(scene, maps, ref)[0] > 0
    assert not (strict & ~loose).any() and not (tight & ~base).any() and strict.sum() < loose.sum()


def test_confidence_and_mask_gate_the_labels(teacher_maps):
    scene, maps = teacher_maps
    ref = 2
    srcs = [maps[s] for s in scene.sources(ref)]
    h, w = maps[ref].depth.shape
    conf = np.ones((h, w), np.float32)
    conf[:, : w // 2] = 0.2
    mask = np.zeros((h, w), bool)
    mask[: h // 2] = True
    out = filter_pseudo_depth(maps[ref], conf, srcs, mask=mask, conf_thresh=0.5)
    assert (out[:, : w // 2] == 0).all() and (out[h // 2:] == 0).all()
    assert (out[: h // 2, w // 2:] > 0).any()


def test_depth_pinned_at_the_range_ends_is_dropped(teacher_maps):
    scene, maps = teacher_maps
    ref = 2
    d = maps[ref].depth
    lo, hi = float(d[d > 0].min()) * 0.99, float(np.percentile(d[d > 0], 50))  # the far half lies beyond the range
    out, _ = labelled(scene, maps, ref, depth_range=(lo, hi))
    kept = out[out > 0]
    assert len(kept) > 0 and kept.max() < hi - 0.01 * (hi - lo)


def test_refiltering_without_teacher_outputs_names_the_file(synth_scene, tmp_path):
    with pytest.raises(SystemExit) as exc:
        main([str(synth_scene), "--out", str(tmp_path / "labels"), "--filter-only"])
    assert "teacher" in str(exc.value) and "00000000.pfm" in str(exc.value)
    assert not (tmp_path / "labels" / "depth" / "00000000.pfm").exists()  # nothing written before the fault

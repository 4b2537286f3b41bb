import re

import numpy as np
import pytest

from supermvs_deploy.errors import OptionsError, SceneError
from supermvs_deploy.formats import read_json_object, read_pfm, read_ply
from supermvs_deploy.geometry import depth_to_points, project_points, sample_bilinear
from supermvs_deploy.scene import read_image, read_scene
from supermvs_deploy.synth import SynthOptions, scale_to_units, synthesize

NUM = r"-?\d+(\.\d+)?(e[-+]?\d+)?"


def test_layout_follows_mvsnet_format(synth_scene):
    cam_lines = (synth_scene / "cams" / "00000000_cam.txt").read_text().split("\n")
    assert cam_lines[0] == "extrinsic" and cam_lines[5] == "" and cam_lines[6] == "intrinsic"
    assert all(re.fullmatch(" ".join([NUM] * 4), ln) for ln in cam_lines[1:5])
    assert all(re.fullmatch(" ".join([NUM] * 3), ln) for ln in cam_lines[7:10])
    assert cam_lines[10] == "" and re.fullmatch(f"{NUM} {NUM} 192 {NUM}", cam_lines[11])
    pair = (synth_scene / "pair.txt").read_text().split("\n")
    assert pair[0] == "6" and pair[1] == "0"
    srcs = pair[2].split()
    assert int(srcs[0]) == (len(srcs) - 1) // 2 >= 3
    scores = [float(x) for x in srcs[2::2]]
    assert scores == sorted(scores, reverse=True)
    scene = read_scene(synth_scene)
    assert scene.ids == list(range(6))


def test_ground_truth_agrees_across_views(synth_scene):
    """Back-project each view's depth, re-project into its best source: >= 90 % of co-visible pixels within 1 %."""
    scene = read_scene(synth_scene)
    for ref in scene.ids:
        src = scene.sources(ref)[0]
        cr, cs = scene.views[ref].camera, scene.views[src].camera
        dr = read_pfm(synth_scene / "depth_gt" / f"{ref:08d}.pfm")
        ds = read_pfm(synth_scene / "depth_gt" / f"{src:08d}.pfm")
        assert dr.shape == read_image(scene.views[ref].image_path).shape[:2]
        assert 0.3 < (dr > 0).mean() < 1.0  # objects and background both present
        pts = depth_to_points(dr, cr.intrinsic, cr.extrinsic)[dr > 0]
        uv, z = project_points(pts, cs.intrinsic, cs.extrinsic)
        h, w = ds.shape
        inside = (uv[:, 0] >= 0) & (uv[:, 0] <= w - 1) & (uv[:, 1] >= 0) & (uv[:, 1] <= h - 1)
        seen = sample_bilinear(ds, uv[inside, 0], uv[inside, 1])
        covisible = seen > 0
        rel = np.abs(seen[covisible] - z[inside][covisible]) / z[inside][covisible]
        assert inside.mean() > 0.5
        assert (rel < 0.01).mean() >= 0.90, (ref, src, (rel < 0.01).mean())
        assert cr.depth_min < dr[dr > 0].min() and dr.max() < cr.depth_max


def test_gt_cloud_lies_on_the_rendered_surface(synth_scene):
    scene = read_scene(synth_scene)
    cloud = read_ply(synth_scene / "gt.ply")
    assert len(cloud["points"]) > 10000 and cloud["colors"].shape == cloud["points"].shape
    for view in (0, 3):
        cam = scene.views[view].camera
        depth = read_pfm(synth_scene / "depth_gt" / f"{view:08d}.pfm")
        uv, z = project_points(cloud["points"].astype(np.float64), cam.intrinsic, cam.extrinsic)
        h, w = depth.shape
        ok = (uv[:, 0] >= 0) & (uv[:, 0] <= w - 1) & (uv[:, 1] >= 0) & (uv[:, 1] <= h - 1)
        d = sample_bilinear(depth, uv[ok, 0], uv[ok, 1])
        rel = (d - z[ok]) / z[ok]
        # Points visible here sit on the depth map; the others are behind it (occluded),
        # but for a few at silhouettes, where bilinear sampling mixes depths.
        assert (np.abs(rel) < 0.005).mean() > 0.75
        assert ((rel > 0.005) & (d > 0)).mean() < 0.05


def test_deterministic_per_seed(tmp_path):
    opts = SynthOptions(views=3, height=32, width=48, seed=11, gt_spacing=4.0)
    a = synthesize(tmp_path / "a", opts)
    b = synthesize(tmp_path / "b", opts)
    c = synthesize(tmp_path / "c", SynthOptions(views=3, height=32, width=48, seed=12, gt_spacing=4.0))
    for rel in ["images/00000001.png", "pair.txt", "cams/00000002_cam.txt", "depth_gt/00000000.pfm", "gt.ply"]:
        assert (a / rel).read_bytes() == (b / rel).read_bytes(), rel
    assert (a / "images/00000001.png").read_bytes() != (c / "images/00000001.png").read_bytes()


def test_a_scene_replaces_only_an_earlier_scene_and_whole(tmp_path, monkeypatch):
    import supermvs_deploy.synth as synth

    opts = SynthOptions(views=2, height=32, width=48, seed=4, gt_spacing=4.0)
    (tmp_path / "run" / "depth").mkdir(parents=True)  # someone's folder, e.g. an infer run
    with pytest.raises(SceneError, match="exists and was not written by this step"):
        synthesize(tmp_path / "run", opts)
    assert [p.name for p in (tmp_path / "run").iterdir()] == ["depth"]
    (tmp_path / "run" / "scene.json").write_text('{"objects": []}')  # another program's scene file
    with pytest.raises(SceneError, match="no scene.json of generator 'supermvs_deploy.synth'"):
        synthesize(tmp_path / "run", opts)
    (tmp_path / "run" / "scene.json").unlink()
    first = synthesize(tmp_path / "s", opts)
    monkeypatch.setattr(synth, "write_ply", lambda *a, **k: (_ for _ in ()).throw(OSError("disk full")))
    with pytest.raises(OSError):  # killed half-way: the earlier scene stays as it was, no temporaries
        synthesize(first, SynthOptions(views=3, height=32, width=48, seed=5, gt_spacing=4.0))
    assert len(read_scene(first).ids) == 2 and sorted(p.name for p in tmp_path.iterdir()) == ["run", "s"]
    monkeypatch.undo()
    assert len(read_scene(synthesize(first, SynthOptions(views=3, height=32, width=48, seed=5))).ids) == 3
    # an output that cannot be written is refused before the rendering
    monkeypatch.setattr(synth, "render", lambda *a, **k: pytest.fail("rendered"))
    (tmp_path / "file").write_text("")
    with pytest.raises(SceneError, match="is a file, not a folder"):
        synthesize(tmp_path / "file" / "s", opts)


def test_scale_changes_units_only(tmp_path):
    mm = synthesize(tmp_path / "mm", SynthOptions(views=2, height=32, width=48, seed=4, gt_spacing=4.0))
    m = synthesize(tmp_path / "m", SynthOptions(views=2, height=32, width=48, seed=4, gt_spacing=4.0, scale=0.001))
    np.testing.assert_allclose(read_pfm(m / "depth_gt/00000000.pfm"), read_pfm(mm / "depth_gt/00000000.pfm") * 0.001,
                               rtol=1e-6)
    cam_m, cam_mm = read_scene(m).views[1].camera, read_scene(mm).views[1].camera
    assert cam_m.depth_max == pytest.approx(cam_mm.depth_max * 0.001)
    assert (m / "images/00000000.png").read_bytes() == (mm / "images/00000000.png").read_bytes()
    assert len(read_ply(mm / "gt.ply")["points"]) > 0  # two views: the surface both see (3 by default emptied it)
    # the report labels depths with these ("mm x 0.001" before)
    assert [read_json_object(s / "scene.json")["units"] for s in (m, mm)] == ["m", "mm"]
    # a unit that has no name is its length ("mm x 1000" read as a thousand millimetres, not a thousandth)
    assert [scale_to_units(s) for s in (1000.0, 0.5, 0.001)] == ["0.001 mm", "2 mm", "m"]


@pytest.mark.parametrize("field,kw", [("views", {"views": 1}), ("scale", {"scale": 0.0}), ("size", {"height": 4}),
                                     ("gt_min_views", {"views": 3, "gt_min_views": 4}),  # an empty gt.ply
                                     ("seed", {"seed": -1}),
                                     # bounds above: each of these filled memory or ran for minutes
                                     ("size", {"height": 20000, "width": 20000}), ("views", {"views": 100000}),
                                     ("objects", {"objects": 100000}), ("gt_spacing", {"gt_spacing": 1e-6})])
def test_options_validate_names_field(field, kw):
    with pytest.raises(OptionsError, match=field):
        SynthOptions(**kw).validate()

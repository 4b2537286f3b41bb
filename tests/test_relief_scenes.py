"""tools/relief_scenes.py: the second generator's scenes open like ours, agree across views in depth
and colour, and its supersampling tiles each pixel."""

import numpy as np
import pytest

import relief_scenes
from relief_scenes import ReliefOptions, relief_scene, supersampled
from supermvs_deploy.errors import OptionsError
from supermvs_deploy.formats import read_pfm, read_ply
from supermvs_deploy.geometry import depth_to_points, project_points, sample_bilinear
from supermvs_deploy.scene import read_image, read_scene


@pytest.fixture(scope="module")
def relief(tmp_path_factory):
    return relief_scene(tmp_path_factory.mktemp("relief") / "r", ReliefOptions(views=4, height=96, width=128, seed=4,
                                                                               objects=3, gt_spacing=2.0))


def covisible(scene, root, ref, src):
    """Reference pixels ``(M, 2)`` (x, y) seen unoccluded by ``src``, and where ``src`` sees them ``(M, 2)``."""
    cr, cs = scene.views[ref].camera, scene.views[src].camera
    dr = read_pfm(root / "depth_gt" / f"{ref:08d}.pfm")
    ds = read_pfm(root / "depth_gt" / f"{src:08d}.pfm")
    ys, xs = np.nonzero(dr > 0)
    uv, z = project_points(depth_to_points(dr, cr.intrinsic, cr.extrinsic)[ys, xs], cs.intrinsic, cs.extrinsic)
    h, w = ds.shape
    inside = (uv[:, 0] >= 1) & (uv[:, 0] <= w - 2) & (uv[:, 1] >= 1) & (uv[:, 1] <= h - 2)
    seen = np.zeros(len(z), bool)
    seen[inside] = np.abs(sample_bilinear(ds, uv[inside, 0], uv[inside, 1]) - z[inside]) < 0.005 * z[inside]
    return np.stack([xs, ys], 1)[seen], uv[seen], inside


def test_scene_opens_like_ours_with_consistent_depth(relief):
    scene = read_scene(relief)
    assert scene.ids == [0, 1, 2, 3]
    for ref in scene.ids:
        cam = scene.views[ref].camera
        k = cam.intrinsic
        assert k[0, 0] != k[1, 1] and k[0, 2] != 64 and k[1, 2] != 48  # asymmetric: swapped axes would show
        depth = read_pfm(relief / "depth_gt" / f"{ref:08d}.pfm")
        assert depth.shape == read_image(scene.views[ref].image_path).shape[:2]
        assert (depth > 0).mean() > 0.95  # the wall fills the view
        assert cam.depth_min < depth[depth > 0].min() and depth.max() < cam.depth_max
        src = scene.sources(ref)[0]
        ref_px, _, inside = covisible(scene, relief, ref, src)
        assert inside.mean() > 0.6 and len(ref_px) > 0.8 * inside.sum()  # mostly co-visible, consistently


def test_colours_agree_across_views_and_carry_texture(relief):
    """Shading (two lights, cast shadows) is the surface's, not the view's: co-visible pixels have the
    same colour up to exposure and noise; a 3-pixel shift makes them differ several times more."""
    scene = read_scene(relief)
    ref, src = 0, scene.sources(0)[0]
    img_r = read_image(scene.views[ref].image_path)
    img_s = read_image(scene.views[src].image_path)
    ref_px, uv, _ = covisible(scene, relief, ref, src)
    here = img_r[ref_px[:, 1], ref_px[:, 0]]
    there = np.stack([sample_bilinear(img_s[..., c], uv[:, 0], uv[:, 1]) for c in range(3)], 1)
    gain = np.median(there.sum(1)) / np.median(here.sum(1))  # per-view exposure
    aligned = np.median(np.abs(there - gain * here))
    shifted = np.stack([sample_bilinear(img_s[..., c], np.clip(uv[:, 0] + 3, 0, 127), uv[:, 1]) for c in range(3)], 1)
    assert 0.8 < gain < 1.25
    assert aligned < 0.04 and np.median(np.abs(shifted - gain * here)) > 3 * aligned


def test_gt_cloud_lies_on_the_surface(relief):
    scene = read_scene(relief)
    cloud = read_ply(relief / "gt.ply")
    cam = scene.views[0].camera
    depth = read_pfm(relief / "depth_gt" / "00000000.pfm")
    uv, z = project_points(cloud["points"].astype(np.float64), cam.intrinsic, cam.extrinsic)
    inside = (uv[:, 0] >= 0) & (uv[:, 0] <= 127) & (uv[:, 1] >= 0) & (uv[:, 1] <= 95)
    d = sample_bilinear(depth, uv[inside, 0], uv[inside, 1])
    assert len(cloud["points"]) > 1000 and inside.mean() > 0.5
    assert (np.abs(d - z[inside]) < 0.005 * z[inside]).mean() > 0.8  # the rest: behind occluders in this view


@pytest.mark.parametrize("s", [2, 3])
def test_supersampled_pixels_tile_the_original(s):
    """The mean of a fine block's rays is the original pixel's centre ray, for asymmetric intrinsics."""
    k = np.array([[510.0, 0.0, 301.7], [0.0, 497.0, 233.1], [0.0, 0.0, 1.0]])
    fine = np.linalg.inv(supersampled(k, s))
    for u, v in ((0, 0), (17, 5), (319, 239)):
        block = [fine @ [s * u + i, s * v + j, 1.0] for i in range(s) for j in range(s)]
        np.testing.assert_allclose(np.mean(block, 0), np.linalg.inv(k) @ [u, v, 1.0], atol=1e-12)
        corner = fine @ [s * u, s * v, 1.0]  # the first fine pixel sits inside the original pixel
        assert np.all(np.abs((k @ corner)[:2] - [u, v]) < 0.5)


def test_bad_options_name_the_field(tmp_path, capsys):
    with pytest.raises(OptionsError, match="views"):
        ReliefOptions(views=1).validate()
    with pytest.raises(OptionsError, match="noise"):
        ReliefOptions(noise=-0.1).validate()
    assert relief_scenes.main(["--out", str(tmp_path / "r"), "--views", "1"]) == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and "views" in err and not (tmp_path / "r").exists()
    with pytest.raises(SystemExit, match="--size"):
        relief_scenes.main(["--out", str(tmp_path / "r"), "--size", "big"])

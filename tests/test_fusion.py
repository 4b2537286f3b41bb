import shutil
from dataclasses import replace

import numpy as np
import pytest

from helpers import HOLOLENS
from supermvs_deploy.errors import OptionsError, SceneError
from supermvs_deploy.evaluate import cloud_metrics
from supermvs_deploy.formats import read_pfm, read_ply, write_pfm
from supermvs_deploy.fusion import PLY_RECORD, PLY_RECORD_NORMALS, FuseOptions, fuse, records_to_voxel_means
from supermvs_deploy.geometry import depth_to_normals, project_points
from supermvs_deploy.scene import read_cam, write_image
from supermvs_deploy.support_plane import PlaneOptions


def _run_from_gt(scene_dir, dst, corrupt=None):
    """A run folder whose depth maps are the scene's ground truth (optionally corrupted per view)."""
    shutil.copytree(scene_dir, dst, ignore=shutil.ignore_patterns("gt.ply"))
    (dst / "depth_gt").rename(dst / "depth")
    for vid, fn in (corrupt or {}).items():
        p = dst / "depth" / f"{vid:08d}.pfm"
        write_pfm(p, fn(read_pfm(p)))
    return dst


def test_gt_depth_fuses_back_to_the_surface(synth_scene, tmp_path):
    run = _run_from_gt(synth_scene, tmp_path / "run")
    rep = fuse(run, tmp_path / "f.ply")
    pred = read_ply(tmp_path / "f.ply")
    gt = read_ply(synth_scene / "gt.ply")["points"]
    assert rep.points == len(pred["points"]) > 10000
    assert pred["colors"].shape == pred["points"].shape and pred["colors"].std() > 10
    m = cloud_metrics(pred["points"], gt, tau=2.0, max_dist=20.0)
    assert m["precision"] > 0.99 and m["recall"] > 0.95, m
    assert m["accuracy"] < 0.7  # gt.ply is sampled 1 mm apart here: about 0.5 mm to the nearest sample
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".")]  # no temporaries left



def test_a_georeferenced_run_keeps_its_coordinates_in_doubles(synth_scene, tmp_path):
    """The same run far from the origin (UTM-sized translations): the cloud is the same, moved, and
    written as doubles, where float32 would have rounded it to steps of 256 (the scene's mm)."""
    from supermvs_deploy.scene import write_cam

    fuse(_run_from_gt(synth_scene, tmp_path / "here"), tmp_path / "here.ply")
    far = _run_from_gt(synth_scene, tmp_path / "far")
    offset = np.array([5e8, 4e9, 1e5])
    for path in (far / "cams").glob("*_cam.txt"):
        cam = read_cam(path)
        e = cam.extrinsic.copy()
        e[:3, 3] -= e[:3, :3] @ offset  # the world moved by offset: x_c = R (x - offset) + t
        write_cam(path, replace(cam, extrinsic=e))
    fuse(far, tmp_path / "far.ply")
    here, moved = read_ply(tmp_path / "here.ply")["points"], read_ply(tmp_path / "far.ply")["points"]
    assert here.dtype == np.float32 and moved.dtype == np.float64
    assert b"property double x" in (tmp_path / "far.ply").read_bytes()[:400]
    assert len(moved) == len(here) > 10000
    err = np.abs(moved - offset - here).max(axis=1)  # a few points' sources differ at a threshold's edge
    assert np.percentile(err, 99.9) < 1e-3 and err.max() < 0.05
    with pytest.raises(OptionsError, match="coordinates: expected one of"):
        FuseOptions(coordinates="float16").validate()

def test_corrupted_views_are_filtered_out(synth_scene, tmp_path):
    rng = np.random.default_rng(0)
    run = _run_from_gt(synth_scene, tmp_path / "run", corrupt={
        2: lambda d: d * 1.08,
        4: lambda d: (d * (1 + rng.choice([-1, 1], d.shape) * rng.uniform(0.03, 0.1, d.shape))).astype(np.float32)})
    rep = fuse(run, tmp_path / "f.ply")
    clean = np.mean([rep.per_view[v] for v in (0, 1, 3, 5)])
    assert rep.per_view[2] < 0.02 * clean and rep.per_view[4] < 0.05 * clean
    pts = read_ply(tmp_path / "f.ply")["points"]
    gt = read_ply(synth_scene / "gt.ply")["points"]
    assert cloud_metrics(pts, gt, tau=2.0, max_dist=20.0)["precision"] > 0.98


def test_zero_depth_gives_no_points(synth_scene, tmp_path):
    run = _run_from_gt(synth_scene, tmp_path / "run", corrupt={v: (lambda d: d * 0) for v in range(6)})
    assert fuse(run, tmp_path / "f.ply").points == 0
    assert len(read_ply(tmp_path / "f.ply")["points"]) == 0


def test_depths_near_float32s_limit_fail_quietly(synth_scene, tmp_path):
    """A damaged map's huge depths overflow in the check: those pixels fail, with no NumPy warnings."""
    import warnings

    def damage(d):
        d[: d.shape[0] // 4] = 3e38
        return d

    run = _run_from_gt(synth_scene, tmp_path / "run", corrupt={2: damage})
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        rep = fuse(run, tmp_path / "f.ply", FuseOptions(workers=1))  # in this process, where warnings are seen
    pts = read_ply(tmp_path / "f.ply")["points"]
    assert rep.points == len(pts) > 10000 and np.isfinite(pts).all() and np.abs(pts).max() < 1e4


def test_the_networks_maps_are_fused_where_the_run_has_them(synth_scene, tmp_path):
    """supermvs-infer's run folders: network_depth/ (fused by default) beside depth/ (the consensus maps)."""
    run = _run_from_gt(synth_scene, tmp_path / "run")
    shutil.copytree(run / "depth", run / "network_depth")
    for p in (run / "depth").glob("*.pfm"):
        write_pfm(p, read_pfm(p) * 1.2)  # far off the ground truth: fused, these would give another cloud
    default = fuse(run, tmp_path / "a.ply")
    assert default.points == fuse(run, tmp_path / "b.ply", FuseOptions(depth_dir="network_depth")).points
    assert (tmp_path / "a.ply").read_bytes() == (tmp_path / "b.ply").read_bytes()
    fuse(run, tmp_path / "c.ply", FuseOptions(depth_dir="depth"))
    assert (tmp_path / "c.ply").read_bytes() != (tmp_path / "a.ply").read_bytes()


def test_the_consensus_refines_the_networks_maps_only_where_it_moved_them_little(synth_scene, tmp_path):
    import json
    import os

    from supermvs_deploy.evaluate import nearest_distances
    from supermvs_deploy.fusion import CONSENSUS_REFINE, RunMaps
    from supermvs_deploy.infer import current_consensus

    run = _run_from_gt(synth_scene, tmp_path / "run")  # depth/: the "consensus", here the exact depth
    rng = np.random.default_rng(0)
    (run / "network_depth").mkdir()
    for p in sorted((run / "depth").glob("*.pfm")):  # the network's: 0.1 % noise, view 0 on another surface
        gt = read_pfm(p)
        noisy = gt * (1 + 0.001 * rng.standard_normal(gt.shape)) * (1.05 if p.stem == "00000000" else 1)
        write_pfm(run / "network_depth" / p.name, noisy.astype(np.float32))
        os.utime(p, ns=(p.stat().st_atime_ns, (run / "network_depth" / p.name).stat().st_mtime_ns + 10**9))
    assert current_consensus(run) == set()  # no record of a pass: nothing refined
    (run / "consensus.json").write_text(json.dumps({"made_from": {str(v): {"draws_on": [v, (v + 1) % 6]}
                                                                  for v in range(6)}}))
    assert current_consensus(run) == set(range(6))
    net, cons = read_pfm(run / "network_depth" / "00000001.pfm"), read_pfm(run / "depth" / "00000001.pfm")
    maps = RunMaps(run, FuseOptions(depth_dir="network_depth"), 8, refined=frozenset(range(6)))
    moved = np.abs(cons - net) <= CONSENSUS_REFINE * net
    assert 0.9 < moved[net > 0].mean() < 1  # noise beyond 2.5 sigma stays the network's
    np.testing.assert_array_equal(maps.maps(1).depth, np.where(moved, cons, net))
    np.testing.assert_array_equal(maps.maps(0).depth, read_pfm(run / "network_depth" / "00000000.pfm"))  # not swapped
    np.testing.assert_array_equal(RunMaps(run, FuseOptions(depth_dir="network_depth"), 8).maps(1).depth, net)
    exact = fuse(run, tmp_path / "e.ply", FuseOptions(support_plane=None, depth_dir="depth"))  # every pixel's point
    refined = fuse(run, tmp_path / "r.ply", FuseOptions(support_plane=None, workers=1))
    plain = fuse(run, tmp_path / "p.ply", FuseOptions(support_plane=None, consensus_refine=0))
    off = [np.median(nearest_distances(read_ply(tmp_path / f)["points"], read_ply(tmp_path / "e.ply")["points"]))
           for f in ("r.ply", "p.ply")]
    assert off[0] < 0.5 * off[1] and plain.points <= refined.points <= exact.points
    fuse(run, tmp_path / "r2.ply", FuseOptions(support_plane=None, workers=2))  # the workers refine alike
    assert (tmp_path / "r2.ply").read_bytes() == (tmp_path / "r.ply").read_bytes()
    from click.testing import CliRunner

    from supermvs_cli.main import cli
    for flags, same in (([], "r.ply"), (["--consensus-refine", "0"], "p.ply")):  # the command's default is the option's
        res = CliRunner().invoke(cli, ["fuse", "--input", str(run), "--out", str(tmp_path / "c.ply"),
                                       "--support-plane", "keep", *flags])
        assert res.exit_code == 0 and (tmp_path / "c.ply").read_bytes() == (tmp_path / same).read_bytes()
    os.utime(run / "network_depth" / "00000003.pfm")  # a network map newer than the consensus maps drawing on it
    assert current_consensus(run) == {0, 1, 4, 5}
    said = []
    fuse(run, tmp_path / "s.ply", FuseOptions(support_plane=None), log=said.append)
    assert any("2 of 6 views have no consensus map made from the present network maps" in m for m in said)
    with pytest.raises(OptionsError, match="consensus_refine"):
        FuseOptions(consensus_refine=1.0).validate()


def test_tighter_thresholds_never_give_more_points(synth_scene, tmp_path):
    rng = np.random.default_rng(1)
    noisy = {v: (lambda d: np.where(d > 0, d * (1 + rng.normal(0, 0.004, d.shape)), 0).astype(np.float32))
             for v in range(6)}
    run = _run_from_gt(synth_scene, tmp_path / "run", corrupt=noisy)
    (run / "confidence").mkdir()
    for v in range(6):
        write_pfm(run / "confidence" / f"{v:08d}.pfm", rng.random(read_pfm(run / "depth" / f"{v:08d}.pfm").shape))
    counts = []
    for opts in [FuseOptions(conf=0.2, min_views=2, pixel_thresh=2.0, depth_thresh=0.02),
                 FuseOptions(conf=0.2, min_views=3, pixel_thresh=2.0, depth_thresh=0.02),
                 FuseOptions(conf=0.5, min_views=3, pixel_thresh=2.0, depth_thresh=0.02),
                 FuseOptions(conf=0.5, min_views=3, pixel_thresh=1.0, depth_thresh=0.02),
                 FuseOptions(conf=0.5, min_views=3, pixel_thresh=1.0, depth_thresh=0.005),
                 FuseOptions(conf=0.5, min_views=5, pixel_thresh=1.0, depth_thresh=0.005)]:
        counts.append(fuse(run, tmp_path / "f.ply", opts).points)
    assert counts == sorted(counts, reverse=True) and counts[-1] < counts[0], counts
    # every point carries its reference pixel's confidence, which passed the photometric filter
    quality = read_ply(tmp_path / "f.ply")["quality"]
    assert len(quality) == counts[-1] and quality.min() > 0.5 and quality.max() <= 1.0


def test_without_confidence_quality_is_one(synth_scene, tmp_path):
    run = _run_from_gt(synth_scene, tmp_path / "run")
    fuse(run, tmp_path / "f.ply")
    assert np.all(read_ply(tmp_path / "f.ply")["quality"] == 1.0)


def test_confidence_that_is_not_a_number_keeps_no_point(synth_scene, tmp_path):
    """inf (and NaN) confidence, another tool's way to mark a hole, reads as none: no point of it,
    no infinite quality; a file where the confidence folder belongs is no run without confidence."""
    run = _run_from_gt(synth_scene, tmp_path / "run")
    (run / "confidence").mkdir()
    shape = read_pfm(run / "depth" / "00000000.pfm").shape
    for v in range(6):
        write_pfm(run / "confidence" / f"{v:08d}.pfm", np.ones(shape, np.float32))
    whole = fuse(run, tmp_path / "a.ply").points
    bad = np.ones(shape, np.float32)
    bad[:, : shape[1] // 2] = np.inf
    bad[:8] = np.nan
    write_pfm(run / "confidence" / "00000001.pfm", bad)
    part = fuse(run, tmp_path / "b.ply").points
    assert 0 < part < whole and np.isfinite(read_ply(tmp_path / "b.ply")["quality"]).all()
    shutil.rmtree(run / "confidence")
    (run / "confidence").write_text("")
    with pytest.raises(SceneError, match="confidence: not a folder"):
        fuse(run, tmp_path / "c.ply")
    assert not (tmp_path / "c.ply").exists()


def test_dynamic_method_and_masks(synth_scene, tmp_path):
    run = _run_from_gt(synth_scene, tmp_path / "run")
    rep = fuse(run, tmp_path / "d.ply", FuseOptions(method="dynamic", mask_dir=tmp_path / "masks"))
    assert rep.points > 10000
    assert len(list((tmp_path / "masks").glob("*.png"))) == 6


def test_masks_folder_is_whole_or_as_it_was(synth_scene, tmp_path):
    run = _run_from_gt(synth_scene, tmp_path / "run")
    masks = tmp_path / "masks"
    fuse(run, tmp_path / "a.ply", FuseOptions(mask_dir=masks, workers=2))
    first = {p.name: p.read_bytes() for p in masks.iterdir()}
    assert len([n for n in first if n.endswith(".png")]) == 6 and "fuse_masks.json" in first
    looser = FuseOptions(mask_dir=tmp_path / "other", min_views=2, workers=1)  # other masks
    fuse(run, tmp_path / "o.ply", looser)
    assert (tmp_path / "other" / "00000000.png").read_bytes() != first["00000000.png"]
    # a fault at the fifth view, after four masks were made: the folder keeps the last whole fusion's
    image = next((run / "images").glob("00000004.*"))
    write_image(image, np.zeros((10, 10, 3), np.uint8))
    with pytest.raises(SceneError, match="00000004"):
        fuse(run, tmp_path / "b.ply", replace(looser, mask_dir=masks))
    assert {p.name: p.read_bytes() for p in masks.iterdir()} == first
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.ply", "masks", "o.ply", "other", "run"]  # no temporaries
    mine = tmp_path / "mine"
    mine.mkdir()
    (mine / "notes.txt").write_text("x")
    with pytest.raises(SceneError, match="mine: exists and was not written by this step"):
        fuse(run, tmp_path / "c.ply", FuseOptions(mask_dir=mine))
    assert [p.name for p in mine.iterdir()] == ["notes.txt"] and not (tmp_path / "c.ply").exists()
    for out, fault in ((masks / "cloud.ply", "lies in the --masks folder"), (masks / "sub" / "cloud.ply", "lies in the"),
                       (masks, "is a folder, not a file")):  # replaced with the folder: refused
        with pytest.raises(SceneError, match=fault):
            fuse(run, out, FuseOptions(mask_dir=masks))
    assert {p.name: p.read_bytes() for p in masks.iterdir()} == first


def test_voxel_downsampling_reduces_points_and_keeps_quality(synth_scene, tmp_path):
    run = _run_from_gt(synth_scene, tmp_path / "run")
    (run / "confidence").mkdir()
    for v in range(6):  # a confidence that varies, so that the means are seen
        write_pfm(run / "confidence" / f"{v:08d}.pfm",
                  np.linspace(0.6, 1, 128 * 160, dtype=np.float32).reshape(128, 160))
    full = fuse(run, tmp_path / "a.ply").points
    thin = fuse(run, tmp_path / "b.ply", FuseOptions(voxel=5.0, outlier_std=2.0)).points
    cloud = read_ply(tmp_path / "b.ply")
    assert 0 < thin < full and len(cloud["points"]) == thin
    assert cloud["quality"] is not None and 0.6 <= cloud["quality"].min() and cloud["quality"].max() <= 1.0
    assert len(np.unique(cloud["quality"])) > thin // 10  # means of different points, not one value
    kept = fuse(run, tmp_path / "c.ply", FuseOptions(outlier_std=2.0))  # no voxels: a subset of the points
    a, c = read_ply(tmp_path / "a.ply"), read_ply(tmp_path / "c.ply")
    assert 0 < kept.points < full and set(map(tuple, c["points"])) <= set(map(tuple, a["points"]))
    assert np.isin(c["quality"], a["quality"]).all()


def test_normals_are_the_surfaces_and_face_the_camera(synth_scene, tmp_path):
    """Fused with normals, the same points; each one's normal (points stream view by view, so the
    view is known) is the ground truth's surface normal at its pixel, turned to world axes."""
    run = _run_from_gt(synth_scene, tmp_path / "run")
    plain = fuse(run, tmp_path / "a.ply", FuseOptions(workers=1))
    rep = fuse(run, tmp_path / "n.ply", FuseOptions(normals=True))
    a, n = read_ply(tmp_path / "a.ply"), read_ply(tmp_path / "n.ply")
    assert "normals" not in a and rep.points == plain.points
    for key in ("points", "colors", "quality"):
        np.testing.assert_array_equal(a[key], n[key])
    normals, start, angles = n["normals"], 0, []
    assert np.all(np.abs(np.linalg.norm(normals, axis=1) - 1) < 1e-5)  # unit, none 0 (meshers call that bad data)
    for vid in sorted(rep.per_view):
        part = slice(start, start + rep.per_view[vid])
        start += rep.per_view[vid]
        cam = read_cam(run / "cams" / f"{vid:08d}_cam.txt")
        pts, nrm = n["points"][part].astype(np.float64), normals[part]
        assert np.all(np.sum(nrm * (cam.center - pts), axis=1) >= 0)  # towards the camera that saw it
        uv, _ = project_points(pts, cam.intrinsic, cam.extrinsic)
        col, row = np.round(uv).astype(int).T
        gt = depth_to_normals(read_pfm(run / "depth" / f"{vid:08d}.pfm"), cam.intrinsic) @ cam.extrinsic[:3, :3]
        truth = gt[row, col]
        has = np.any(truth != 0, axis=1) & np.any(nrm != 0, axis=1)
        angles.append(np.degrees(np.arccos(np.clip(np.sum(truth[has] * nrm[has], 1), -1, 1))))
    angles = np.concatenate(angles)
    # the window (14 pixels of 160) spans many of this small scene's edges: a third of the points lie near one
    assert np.median(angles) < 1.0 and np.mean(angles < 10) > 0.6, (np.median(angles), np.mean(angles < 10))
    fuse(run, tmp_path / "v.ply", FuseOptions(normals=True, voxel=4.0))
    thin = read_ply(tmp_path / "v.ply")
    length = np.linalg.norm(thin["normals"], axis=1)
    assert np.mean(np.abs(length - 1) < 1e-5) > 0.99 and np.all((np.abs(length - 1) < 1e-5) | (length == 0))


def test_a_point_without_neighbours_faces_its_camera():
    from helpers import asym_camera
    from supermvs_deploy.fusion import ViewMaps, view_points

    cam = asym_camera(30, 40)
    fused = np.zeros((30, 40), np.float32)
    fused[12, 21] = 2.5  # alone: no difference to take a normal from
    rec = view_points(fused, fused > 0, ViewMaps(fused, cam.intrinsic, cam.extrinsic),
                      np.zeros((30, 40, 3), np.uint8), opts=FuseOptions(normals=True))
    point = np.array([rec["x"][0], rec["y"][0], rec["z"][0]], np.float64)
    back = (cam.center - point) / np.linalg.norm(cam.center - point)
    np.testing.assert_allclose([rec["nx"][0], rec["ny"][0], rec["nz"][0]], back, atol=1e-5)


def test_poisson_meshes_a_cloud_with_normals(synth_scene, tmp_path):
    """COLMAP's own mesher takes the cloud with its normals, and its surface is the scene's."""
    pycolmap = pytest.importorskip("pycolmap")
    run = _run_from_gt(synth_scene, tmp_path / "run")
    fuse(run, tmp_path / "n.ply", FuseOptions(normals=True, voxel=2.0))
    opts = pycolmap.PoissonMeshingOptions()
    opts.depth, opts.trim = 8, 5  # a small cloud: COLMAP's default trim (10) leaves no face of it
    pycolmap.poisson_meshing(str(tmp_path / "n.ply"), str(tmp_path / "mesh.ply"), opts)
    mesh = read_ply(tmp_path / "mesh.ply")["points"]
    gt = read_ply(synth_scene / "gt.ply")["points"]
    m = cloud_metrics(mesh, gt, tau=2.0, max_dist=20.0)
    assert len(mesh) > 1000 and m["precision"] > 0.7 and m["recall"] > 0.9, m  # normals flipped at random: 0.43


def test_voxel_means_average_every_field():
    rec = np.zeros(5, PLY_RECORD)
    rec["x"] = [0.1, 0.2, 0.9, 1.1, 1.3]  # voxels of 1 from x = 0.1: [0.1, 1.1) and [1.1, 2.1)
    rec["red"] = [10, 20, 30, 100, 201]
    rec["quality"] = [0.2, 0.4, 0.6, 0.5, 1.0]
    out = records_to_voxel_means(rec, 1.0)
    assert len(out) == 2 and out.dtype == PLY_RECORD
    assert np.allclose(out["x"], [0.4, 1.2]) and list(out["red"]) == [20, 150]
    assert np.allclose(out["quality"], [0.4, 0.75])
    assert len(records_to_voxel_means(rec[:0], 1.0)) == 0
    with_normals = np.zeros(5, PLY_RECORD_NORMALS)
    with_normals["x"], with_normals["nz"] = rec["x"], 1
    with_normals["nx"][:2] = 1  # two of the first voxel's three tilted 45 degrees: its mean direction
    out = records_to_voxel_means(with_normals, 1.0)
    assert out.dtype == PLY_RECORD_NORMALS
    np.testing.assert_allclose(np.stack([out["nx"], out["ny"], out["nz"]], 1),
                               [[2 / np.sqrt(13), 0, 3 / np.sqrt(13)], [0, 0, 1]], atol=1e-6)
    rec["x"] = [0, 1e30, 2e30, 3e30, 4e30]  # more voxels than int64 keys count: refused, not merged
    with pytest.raises(OptionsError, match=r"voxel: 1.0 is too small for a cloud 4e\+30 across"):
        records_to_voxel_means(rec, 1.0)
    with pytest.raises(OptionsError, match="voxel: must be positive and finite"):
        FuseOptions(voxel=float("inf")).validate()


def test_missing_file_stops_before_writing(synth_scene, tmp_path):
    run = _run_from_gt(synth_scene, tmp_path / "run")
    (run / "depth" / "00000003.pfm").unlink()
    with pytest.raises(SceneError, match="00000003.pfm: missing"):
        fuse(run, tmp_path / "out" / "f.ply")
    assert not (tmp_path / "out" / "f.ply").exists()


def test_outputs_among_the_inputs_are_refused_before_writing(synth_scene, tmp_path):
    run = _run_from_gt(synth_scene, tmp_path / "run")
    cam = (run / "cams" / "00000001_cam.txt").read_text()
    for out, masks in ((run / "cams" / "00000001_cam.txt", None), (run / "depth" / "x.ply", None),
                       (run / "pair.txt", None), (tmp_path / "f.ply", run / "images"),
                       (tmp_path / "f.ply", run / "images" / "sub")):
        with pytest.raises(SceneError, match="is among what fusion reads") as err:
            fuse(run, out, FuseOptions(mask_dir=masks))
        assert str(err.value).startswith(str(masks or out))
    assert (run / "cams" / "00000001_cam.txt").read_text() == cam and not (tmp_path / "f.ply").exists()
    names = [sorted(p.name for p in (folder / "images").iterdir()) for folder in (run, synth_scene)]
    assert names[0] == names[1]


def test_maps_of_another_size_name_both_files(synth_scene, tmp_path):
    run = _run_from_gt(synth_scene, tmp_path / "run", corrupt={2: lambda d: d[:64, :80]})  # a depth map cut down
    (run / "confidence").mkdir()
    for v in range(6):
        write_pfm(run / "confidence" / f"{v:08d}.pfm", np.ones((128, 160), np.float32))
    with pytest.raises(SceneError, match=r"00000002.pfm: size \(128, 160\) differs from .*depth/00000002.pfm's \(64, 80\)"):
        fuse(run, tmp_path / "f.ply")


def test_options_validate():
    with pytest.raises(OptionsError, match=r"conf: must be in \[0, 1\) \(1 keeps nothing\)"):  # an empty cloud, exit 0
        FuseOptions(conf=1.0).validate()
    with pytest.raises(OptionsError, match="method"):
        FuseOptions(method="magic").validate()
    with pytest.raises(OptionsError, match="min_views"):
        FuseOptions(min_views=0).validate()
    with pytest.raises(OptionsError, match="min_views: 5 views cannot agree where 3 sources are checked"):
        FuseOptions(min_views=5, num_sources=3).validate()
    for field in ("pixel_thresh", "depth_thresh", "outlier_std"):
        with pytest.raises(OptionsError, match=f"{field}: must be positive and finite"):
            FuseOptions(**{field: float("inf")}).validate()
    with pytest.raises(OptionsError, match=r"sources are checked \(--num-sources\)"):
        FuseOptions(min_views=5, num_sources=3).validate()


def test_more_views_to_agree_than_any_pair_list_has_is_one_error(synth_scene, tmp_path):
    run = _run_from_gt(synth_scene, tmp_path / "run")  # six views: at most five sources each
    with pytest.raises(OptionsError, match="min_views: 7 views cannot agree: no view of .*pair.txt has more than 5"):
        fuse(run, tmp_path / "f.ply", FuseOptions(min_views=7))
    assert not (tmp_path / "f.ply").exists()
    assert fuse(run, tmp_path / "f.ply", FuseOptions(min_views=6)).points > 0


@pytest.mark.skipif(not HOLOLENS.is_dir(), reason=f"real test scene not present at {HOLOLENS}")
def test_real_scene_ground_truth_fuses_consistently(tmp_path):
    run = tmp_path / "holo"
    shutil.copytree(HOLOLENS, run)
    (run / "depth_gt").rename(run / "depth")
    rep = fuse(run, tmp_path / "h.ply", FuseOptions(min_views=2))
    valid = sum(int((read_pfm(run / "depth" / f"{v:08d}.pfm") > 0).sum()) for v in range(12))
    assert rep.points > 0.3 * valid  # real sensor depth is consistent across views on much of the scene
    pts = read_ply(tmp_path / "h.ply")["points"]
    extent = np.linalg.norm(pts.max(0) - pts.min(0))
    assert 0.5 < extent < 50  # metres: a room, not millimetres
    # corrupting a view's depth removes its points
    write_pfm(run / "depth" / "00000005.pfm", read_pfm(run / "depth" / "00000005.pfm") * 1.1)
    rep2 = fuse(run, tmp_path / "h2.ply", FuseOptions(min_views=2))
    assert rep2.per_view[5] < 0.1 * rep.per_view[5]


@pytest.mark.parametrize("group", [None, 4])
def test_parallel_workers_write_the_same_cloud(synth_scene, tmp_path, monkeypatch, group):
    """Workers taking one view or groups of consecutive views (4 + 2 of the 6 here) at a time."""
    import supermvs_deploy.fusion as fusion

    if group is not None:
        monkeypatch.setattr(fusion, "_group_size", lambda views, workers: group)
    run = _run_from_gt(synth_scene, tmp_path / "run", corrupt={3: lambda d: d * 1.05})
    one = fuse(run, tmp_path / "one.ply", FuseOptions(workers=1))
    two = fuse(run, tmp_path / "two.ply", FuseOptions(workers=2))
    assert one.points == two.points > 0 and one.per_view == two.per_view
    assert (tmp_path / "one.ply").read_bytes() == (tmp_path / "two.ply").read_bytes()


def test_a_fault_found_by_a_worker_is_one_error_naming_the_file(synth_scene, tmp_path):
    run = _run_from_gt(synth_scene, tmp_path / "run")
    (run / "depth" / "00000004.pfm").write_bytes(b"Pf\n16 16\n-1\n" + b"\0" * 10)  # truncated
    with pytest.raises(SceneError, match="00000004.pfm"):
        fuse(run, tmp_path / "f.ply", FuseOptions(workers=2))
    assert not (tmp_path / "f.ply").exists()


@pytest.mark.parametrize("method", ["filter", "dynamic"])
def test_checks_in_blocks_give_the_same_cloud(synth_scene, tmp_path, monkeypatch, method):
    """Pixels are checked and combined block by block (fusion.CHECK_BLOCK): blocks of 1000 pixels,
    a last one cut short, give the same cloud as one block holding every pixel."""
    import supermvs_deploy.fusion as fusion

    rng = np.random.default_rng(2)
    noisy = {v: (lambda d: np.where(d > 0, d * (1 + rng.normal(0, 0.003, d.shape)), 0).astype(np.float32))
             for v in range(6)}
    run = _run_from_gt(synth_scene, tmp_path / "run", corrupt=noisy)
    opts = FuseOptions(method=method, workers=1)
    clouds = []
    for block in (10 ** 9, 1000):
        monkeypatch.setattr(fusion, "CHECK_BLOCK", block)
        fuse(run, tmp_path / f"{block}.ply", opts)
        clouds.append(read_ply(tmp_path / f"{block}.ply"))
    assert len(clouds[0]["points"]) > 10000
    np.testing.assert_array_equal(clouds[0]["points"], clouds[1]["points"])
    np.testing.assert_array_equal(clouds[0]["colors"], clouds[1]["colors"])


def test_the_support_plane_goes_and_the_objects_on_it_stay(synth_scene, tmp_path):
    """The generator's objects stand on a flat ground at z = 0, its cameras above it (a ring 39 degrees
    wide at most: not an object capture by default, so whole unless asked or the ring test is looser)."""
    run = _run_from_gt(synth_scene, tmp_path / "run")
    whole = fuse(run, tmp_path / "whole.ply")
    assert not whole.support_plane["found"] and "not an object capture" in whole.support_plane["why"]
    assert whole.points == fuse(run, tmp_path / "kept.ply", FuseOptions(support_plane=None)).points
    rep = fuse(run, tmp_path / "cut.ply", FuseOptions(support_plane=PlaneOptions(when="always")))
    loose = fuse(run, tmp_path / "loose.ply", FuseOptions(support_plane=PlaneOptions(min_spread=30)))
    plane = rep.support_plane
    # seeded, yet once (a clean clone's suite beside other work) the two fits differed in the last digits:
    # Open3D's RANSAC runs its iterations on threads
    assert loose.support_plane["found"] and loose.support_plane["thickness"] == plane["thickness"]
    np.testing.assert_allclose(loose.support_plane["normal"], plane["normal"], atol=1e-4)
    assert abs(loose.support_plane["offset"] - plane["offset"]) < 0.1 * plane["thickness"]
    assert abs(loose.support_plane["removed"] - plane["removed"]) < 0.01 * plane["removed"]
    assert plane["found"] and plane["normal"][2] > 0.999 and abs(plane["offset"]) < 0.5
    cut, full = read_ply(tmp_path / "cut.ply"), read_ply(tmp_path / "whole.ply")
    assert rep.points == len(cut["points"]) == whole.points - plane["removed"]
    assert plane["removed"] > 0.3 * whole.points
    assert cut["points"][:, 2].min() > 0.5 * plane["thickness"]  # nothing of the ground, nothing below it
    high = 2 * plane["thickness"]  # the objects, clear of the ground: every point of them kept, quality too
    above, above_full = cut["points"][:, 2] > high, full["points"][:, 2] > high
    np.testing.assert_array_equal(cut["points"][above], full["points"][above_full])
    np.testing.assert_array_equal(cut["quality"][above], full["quality"][above_full])


def test_the_support_plane_is_cut_in_chunks_and_an_empty_cloud_has_none(synth_scene, tmp_path, monkeypatch):
    import supermvs_deploy.fusion as fusion

    run = _run_from_gt(synth_scene, tmp_path / "run")
    cut = FuseOptions(support_plane=PlaneOptions(when="always"))
    fuse(run, tmp_path / "one.ply", cut)
    monkeypatch.setattr(fusion, "CUT_CHUNK", 777)  # the cloud filtered 777 records at a time: the same file
    fuse(run, tmp_path / "chunks.ply", cut)
    assert (tmp_path / "one.ply").read_bytes() == (tmp_path / "chunks.ply").read_bytes()
    empty = _run_from_gt(synth_scene, tmp_path / "empty", {v: np.zeros_like for v in range(6)})
    rep = fuse(empty, tmp_path / "empty.ply", cut)
    assert rep.points == 0 and rep.support_plane == {"found": False, "why": "0 points, too few to fit a plane"}
    assert read_ply(tmp_path / "empty.ply")["points"].shape == (0, 3)


def test_a_fusion_killed_in_its_post_processing_leaves_the_cloud_before(synth_scene, tmp_path, monkeypatch):
    import supermvs_deploy.fusion as fusion

    run = _run_from_gt(synth_scene, tmp_path / "run")
    fuse(run, tmp_path / "f.ply", FuseOptions(support_plane=PlaneOptions(when="always")))
    before = (tmp_path / "f.ply").read_bytes()

    def killed(*args):
        raise KeyboardInterrupt

    monkeypatch.setattr(fusion, "cloud_to_support_plane", killed)
    with pytest.raises(KeyboardInterrupt):
        fuse(run, tmp_path / "f.ply", FuseOptions(support_plane=PlaneOptions(when="always", distance=0.01)))
    assert (tmp_path / "f.ply").read_bytes() == before  # not the uncut cloud under the final name
    assert sorted(p.name for p in tmp_path.iterdir()) == ["f.ply", "run"]  # no temporaries left


def test_a_huge_depth_gives_no_infinite_point_without_a_consistency_check(synth_scene, tmp_path):
    """A damaged map's finite but huge depth overflows float32 coordinates; at --min-views 1 no
    check between views rejects it, and the cloud held inf (supermvs-eval then refused it)."""
    scene = tmp_path / "scene"
    shutil.copytree(synth_scene, scene, ignore=shutil.ignore_patterns("gt.ply"))
    gt = read_pfm(scene / "depth_gt" / "00000001.pfm")
    gt[5, 7] = 3e38
    write_pfm(scene / "depth_gt" / "00000001.pfm", gt)
    opts = FuseOptions(depth_dir="depth_gt", min_views=1, support_plane=None)
    report = fuse(scene, tmp_path / "c.ply", opts)
    points = read_ply(tmp_path / "c.ply")["points"]
    assert len(points) and np.isfinite(points).all()
    assert report.points == len(points)

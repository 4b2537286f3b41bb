import json
import shutil

import numpy as np
import pytest
from scipy.spatial import cKDTree

from supermvs_deploy.colmap_export import ExportOptions, export_colmap
from supermvs_deploy.colmap_formats import read_dense_map, read_model, write_model
from supermvs_deploy.errors import OptionsError, SceneError
from supermvs_deploy.formats import read_pfm, read_ply, write_pfm
from supermvs_deploy.fusion import FuseOptions, fuse
from supermvs_deploy.scene import read_scene

pycolmap = pytest.importorskip("pycolmap")


@pytest.fixture(scope="module")
def gt_run(synth_scene, tmp_path_factory):
    """A run folder whose depth maps are the synthetic scene's exact depth, confidence 1 but in one corner."""
    run = tmp_path_factory.mktemp("gtrun") / "run"
    for sub in ("cams", "images"):
        shutil.copytree(synth_scene / sub, run / sub)
    shutil.copytree(synth_scene / "depth_gt", run / "depth")
    shutil.copy(synth_scene / "pair.txt", run / "pair.txt")
    for depth in (run / "depth").iterdir():
        conf = np.ones(read_pfm(depth).shape, np.float32)
        conf[:20, :20] = 0.1
        write_pfm(run / "confidence" / depth.name, conf)
    return run


@pytest.fixture(scope="module")
def exported(gt_run, tmp_path_factory):
    out = tmp_path_factory.mktemp("dense") / "ws"
    return out, export_colmap(gt_run, out, progress=False)


def test_depth_maps_read_back_identical_by_colmap(gt_run, exported):
    out, report = exported
    record = json.loads((out / "export.json").read_text())
    assert report.views == len(record["views"]) == len(list((gt_run / "depth").iterdir()))
    for vid, name in record["views"].items():
        path = out / "stereo" / "depth_maps" / f"{name}.geometric.bin"
        ours = read_dense_map(path)
        ref = pycolmap.DepthMap()
        ref.read(str(path))
        np.testing.assert_array_equal(ref.to_array(), ours)
        truth = read_pfm(gt_run / "depth" / f"{vid}.pfm")
        kept = ours > 0
        np.testing.assert_array_equal(ours[kept], truth[kept])  # depth is written as it was, or not at all
        assert not kept[:20, :20].any() and kept.sum() > 0.8 * (truth[20:, 20:] > 0).sum()
        normals = pycolmap.NormalMap()
        normals.read(str(out / "stereo" / "normal_maps" / f"{name}.geometric.bin"))
        n = normals.to_array().reshape(3, *ours.shape).transpose(1, 2, 0)  # COLMAP's buffer holds channel planes
        np.testing.assert_allclose(np.linalg.norm(n[kept], axis=1), 1, atol=1e-5)
    model = pycolmap.Reconstruction(str(out / "sparse"))  # COLMAP's reader takes our sparse model
    assert model.num_reg_images() == report.views and model.num_points3D() == report.points > 0


def test_colmap_fusion_puts_our_depths_on_the_surface(synth_scene, gt_run, exported, tmp_path):
    """COLMAP's own fusion of the exported exact depths lands on the surface as closely as our fusion does;
    with COLMAP's SfM half-pixel shift in the dense workspace's cameras it would not."""
    out, _ = exported
    tree = cKDTree(read_ply(synth_scene / "gt.ply")["points"])
    fuse(gt_run, tmp_path / "ours.ply", FuseOptions(conf=0.5))
    ours = np.median(tree.query(read_ply(tmp_path / "ours.ply")["points"])[0])
    with_colmap = pycolmap.stereo_fusion(str(tmp_path / "colmap.ply"), str(out), output_type="ply")
    assert with_colmap.num_points3D() > 1000
    theirs = np.median(tree.query(read_ply(tmp_path / "colmap.ply")["points"])[0])
    assert theirs < 1.1 * ours
    shutil.copytree(out, tmp_path / "shifted")
    model = read_model(tmp_path / "shifted" / "sparse")
    for cam in model.cameras.values():
        cam.params[2:4] += 0.5
    write_model(tmp_path / "shifted" / "sparse", model)
    pycolmap.stereo_fusion(str(tmp_path / "shifted.ply"), str(tmp_path / "shifted"), output_type="ply")
    assert np.median(tree.query(read_ply(tmp_path / "shifted.ply")["points"])[0]) > 1.5 * theirs


def test_export_bad_input_is_one_line_and_writes_nothing(gt_run, tmp_path):
    run = tmp_path / "run"
    shutil.copytree(gt_run, run)
    next((run / "depth").iterdir()).unlink()
    with pytest.raises(SceneError, match="missing depth map"):
        export_colmap(run, tmp_path / "ws", progress=False)
    assert not (tmp_path / "ws").exists()
    with pytest.raises(OptionsError, match="input_type"):
        ExportOptions(input_type="fused").validate()


def test_export_checks_every_view_before_writing(gt_run, tmp_path):
    run = tmp_path / "run"
    shutil.copytree(gt_run, run)
    (run / "confidence" / "00000002.pfm").unlink()  # the others are filtered: so must this one be, not skipped
    with pytest.raises(SceneError, match="confidence/00000002.pfm: cannot read"):
        export_colmap(run, tmp_path / "ws", progress=False)
    shutil.copy(gt_run / "confidence" / "00000002.pfm", run / "confidence")
    (run / "images" / "00000004.png").write_bytes(b"")  # copied as it was, it reached COLMAP undecodable
    with pytest.raises(SceneError, match="images/00000004.png"):
        export_colmap(run, tmp_path / "ws", progress=False)
    assert not (tmp_path / "ws").exists() and not list(tmp_path.glob(".ws.*"))


@pytest.mark.parametrize("record,fault", [('{"views": {"0": {"name": "../../escaped.jpg"}}}', "not a relative path"),
                                          ("[1]", "not a JSON object"), ('{"views": 3}', "not an import record")])
def test_an_import_record_cannot_name_files_elsewhere(tmp_path, record, fault):
    from supermvs_deploy.colmap_export import scene_names

    (tmp_path / "import.json").write_text(record)
    with pytest.raises(SceneError, match=fault) as err:
        scene_names(tmp_path)
    assert str(err.value).startswith(str(tmp_path / "import.json"))


def test_a_scene_folder_that_is_not_there_is_one_error(tmp_path):
    from supermvs_deploy.colmap_export import scene_names

    assert scene_names(tmp_path) == {}  # a scene not imported from COLMAP: names by view id
    with pytest.raises(SceneError, match="nope: no such folder"):
        scene_names(tmp_path / "nope")


def test_export_keeps_colmap_names(gt_run, synth_scene, tmp_path):
    names = {vid: f"photos/IMG_{vid:03d}.JPG" for vid in read_scene(synth_scene).ids}
    export_colmap(gt_run, tmp_path / "ws", ExportOptions(binary=False, min_confidence=0), names=names,
                  progress=False)
    assert (tmp_path / "ws" / "images" / "photos" / "IMG_000.png").is_file()
    assert (tmp_path / "ws" / "stereo" / "depth_maps" / "photos" / "IMG_000.png.geometric.bin").is_file()
    assert (tmp_path / "ws" / "sparse" / "images.txt").is_file()
    lines = (tmp_path / "ws" / "stereo" / "fusion.cfg").read_text().split()
    assert lines == [f"photos/IMG_{vid:03d}.png" for vid in sorted(names)]
    # COLMAP's text reader cuts a name at white space: pycolmap read 'sub' for 'sub dir/img 01.png'
    spaced = {**names, 1: "sub dir/img 01.jpg"}
    with pytest.raises(SceneError, match="view 1's name 'sub dir/img 01.png' holds white space"):
        export_colmap(gt_run, tmp_path / "ws2", ExportOptions(binary=False), names=spaced, progress=False)
    assert not (tmp_path / "ws2").exists()
    export_colmap(gt_run, tmp_path / "ws2", ExportOptions(min_confidence=0), names=spaced, progress=False)
    assert "sub dir/img 01.png" in {im.name for im in pycolmap.Reconstruction(str(tmp_path / "ws2" / "sparse")).images.values()}


def test_skew_that_colmap_cannot_hold_is_reported(gt_run, tmp_path):
    from supermvs_deploy.scene import read_cam, write_cam

    run = tmp_path / "run"
    shutil.copytree(gt_run, run)
    cam = read_cam(run / "cams" / "00000002_cam.txt")
    cam.intrinsic[0, 1] = 15.0
    write_cam(run / "cams" / "00000002_cam.txt", cam)
    report = export_colmap(run, tmp_path / "ws", ExportOptions(min_confidence=0), progress=False)
    (where, px), = report.skewed
    h = read_pfm(run / "depth" / "00000002.pfm").shape[0]
    assert where.endswith("00000002_cam.txt")
    assert px == pytest.approx(15.0 * max(cam.intrinsic[1, 2], h - 1 - cam.intrinsic[1, 2]) / cam.intrinsic[1, 1])


def test_an_exported_workspace_imports_back_with_its_own_cameras(exported, gt_run, tmp_path):
    """The export carries our pixel centres (COLMAP's MVS convention), not SfM's: read back as an
    SfM model, every principal point moved half a pixel."""
    from supermvs_deploy.colmap_import import import_colmap
    from supermvs_deploy.scene import read_cam

    out, _ = exported
    import_colmap(out / "sparse", out / "images", tmp_path / "back", progress=False, warn=lambda m: None)
    record = json.loads((tmp_path / "back" / "import.json").read_text())
    assert record["pixel_offset"] == 0.0
    names = json.loads((out / "export.json").read_text())["views"]
    by_name = {v["name"]: int(vid) for vid, v in record["views"].items()}
    for vid, name in names.items():
        ours = read_cam(gt_run / "cams" / f"{vid}_cam.txt")
        back = read_cam(tmp_path / "back" / "cams" / f"{by_name[name]:08d}_cam.txt")
        np.testing.assert_allclose(back.intrinsic, ours.intrinsic, atol=1e-6)
        np.testing.assert_allclose(back.extrinsic, ours.extrinsic, atol=1e-6)


def test_scene_names_refuse_a_run_of_another_scene(gt_run, synth_scene, tmp_path):
    from supermvs_deploy.colmap_export import scene_names

    assert scene_names(synth_scene, gt_run) == {}  # the run's own scene
    other = tmp_path / "other"
    shutil.copytree(synth_scene / "cams", other / "cams")
    cam = sorted((other / "cams").iterdir())[1]
    lines = cam.read_text().splitlines()
    lines[1] = " ".join(str(float(x) + (0.5 if i == 3 else 0)) for i, x in enumerate(lines[1].split()))
    cam.write_text("\n".join(lines) + "\n")
    with pytest.raises(SceneError, match=f"{cam.name}: the camera's pose is not that of .*another scene"):
        scene_names(other, gt_run)


def test_names_that_differ_only_in_the_suffix_are_named(gt_run, synth_scene, tmp_path):
    ids = sorted(read_scene(synth_scene).ids)
    names = {vid: f"v{vid}.jpg" for vid in ids}
    names[ids[1]] = f"v{ids[0]}.png"
    with pytest.raises(SceneError, match=f"views {ids[0]} and {ids[1]} would both be v{ids[0]}.png"):
        export_colmap(gt_run, tmp_path / "ws", names=names, progress=False)
    assert not (tmp_path / "ws").exists()

import json
import os
import shutil
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from scipy.spatial import cKDTree

from helpers import write_masks
from supermvs_cli.models import open_backend
from supermvs_deploy.colmap_formats import read_model
from supermvs_deploy.errors import OptionsError, SceneError
from supermvs_deploy.formats import read_pfm, read_ply
from supermvs_deploy.fusion import FuseOptions
from supermvs_deploy.reconstruct import ReconstructOptions, detect_input, format_summary, reconstruct
from supermvs_deploy.report import report_is_whole
from supermvs_deploy.support_plane import PlaneOptions


def _backend(calls):
    def opened():
        calls.append(1)
        return open_backend(None, log=lambda m: None)  # the bundled model
    return opened


@pytest.fixture(scope="module")
def reconstructed(photos, tmp_path_factory):
    pytest.importorskip("pycolmap")
    ws = tmp_path_factory.mktemp("rec") / "ws"
    calls, warnings = [], []
    summary = reconstruct(photos, ws, open_backend=_backend(calls), model_name="bundled", progress=False,
                          warn=warnings.append)
    return ws, summary, calls, warnings


def test_a_photo_replaced_under_its_name_is_another_sfm(reconstructed, photos, tmp_path):
    """sfm.json keeps the photos' sizes and times: a photo replaced under its own name kept the old
    model's pose for its new pixels, where only added or removed names counted."""
    from supermvs_deploy.reconstruct import _same_photos

    rec = json.loads((reconstructed[0] / "sfm" / "sfm.json").read_text())
    copy = tmp_path / "photos"
    shutil.copytree(photos, copy)  # sizes and times kept
    assert _same_photos(rec, copy)
    first, second = sorted(p for p in copy.iterdir() if p.suffix == ".png")[:2]
    shutil.copyfile(second, first)
    assert not _same_photos(rec, copy)
    del rec["inputs"]  # a record from before: names alone
    assert _same_photos(rec, copy)


def test_photos_to_a_cloud(reconstructed):
    ws, summary, calls, warnings = reconstructed
    assert summary.kind == "photos" and calls == [1]
    assert [summary.steps[s]["status"] for s in ("sfm", "import", "infer", "fuse", "report")] == ["ran"] * 5
    page = (ws / "report.html").read_text()
    assert page.count('<figure>') == 10  # one card per registered view
    names = json.loads((ws / "scene" / "import.json").read_text())["views"]  # views numbered anew: named by photo
    assert all(f'view {int(k):08d} ({v["name"]})' in page for k, v in names.items())
    assert (summary.photos, summary.registered, summary.unregistered) == (11, 10, ["zz_noise.png"])
    assert any("zz_noise.png" in w for w in warnings)
    assert summary.views == summary.depth_maps == 10
    cloud = read_ply(ws / "fused.ply")["points"]
    assert summary.points == len(cloud) > 10_000
    assert json.loads((ws / "summary.json").read_text()) == json.loads(json.dumps(summary.to_dict()))
    # The cloud sits where COLMAP triangulated the photos' features: import, inference and fusion kept its frame.
    model = read_model(ws / "sfm" / "sparse" / "0")
    centres = np.array([-im.extrinsic[:3, :3].T @ im.tvec for im in model.images.values()])
    extent = np.linalg.norm(np.ptp(centres, axis=0))
    assert np.median(cKDTree(cloud).query(model.points.xyz)[0]) < 0.005 * extent
    table = format_summary(summary)
    assert "sfm" in table and "not registered: zz_noise.png" in table and "registered 10 (91%)" in table


def test_a_second_run_does_nothing_and_a_changed_step_reruns_alone(reconstructed, photos, monkeypatch):
    pycolmap = pytest.importorskip("pycolmap")
    ws, first, _, _ = reconstructed
    calls = []
    again = reconstruct(photos, ws, open_backend=_backend(calls), model_name="bundled", progress=False,
                        warn=lambda m: None)
    assert calls == [] and {s["status"] for s in again.steps.values()} == {"done before"}
    with monkeypatch.context() as m:  # the same workspace named from elsewhere: the import and all after it ran
        m.chdir(ws.parent)
        spelled = reconstruct(Path(os.path.relpath(photos, ws.parent)), Path(ws.name), open_backend=_backend(calls),
                              model_name="bundled", progress=False, warn=lambda m: None)
    assert calls == [] and {s["status"] for s in spelled.steps.values()} == {"done before"}
    assert again.steps["infer"]["seconds"] == first.steps["infer"]["seconds"] and again.points == first.points
    depth = sorted((ws / "run" / "depth").iterdir())
    stamps = [p.stat().st_mtime_ns for p in depth]
    opts = ReconstructOptions(fuse=FuseOptions(conf=0.6))
    changed = reconstruct(photos, ws, opts, open_backend=_backend(calls), model_name="bundled", progress=False,
                          warn=lambda m: None)
    assert calls == [] and [changed.steps[s]["status"] for s in ("sfm", "import", "infer", "fuse", "report")] == \
        ["done before"] * 3 + ["ran"] * 2
    depth[0].unlink()  # an interrupted inference: the other views are kept
    (ws / "run" / "run.json").unlink()
    resumed = reconstruct(photos, ws, opts, open_backend=_backend(calls), model_name="bundled", progress=False,
                          warn=lambda m: None)
    assert calls == [1] and resumed.steps["infer"]["status"] == "ran" and resumed.depth_maps == 10
    assert [p.stat().st_mtime_ns for p in depth[1:]] == stamps[1:]
    opts = replace(opts, infer=replace(opts.infer, views=3))  # other inference options: every view again
    reconstruct(photos, ws, opts, open_backend=_backend(calls), model_name="bundled", progress=False,
                warn=lambda m: None)
    assert all(p.stat().st_mtime_ns != s for p, s in zip(depth[1:], stamps[1:]))
    network = sorted((ws / "run" / "network_depth").iterdir())
    stamps = [p.stat().st_mtime_ns for p in network]
    from supermvs_deploy.consensus import ConsensusOptions
    opts = replace(opts, infer=replace(opts.infer, consensus=ConsensusOptions(sources=1)))  # depth/ only
    other = reconstruct(photos, ws, opts, open_backend=_backend(calls), model_name="bundled", progress=False,
                        warn=lambda m: None)
    assert other.steps["infer"]["status"] == "ran" and [p.stat().st_mtime_ns for p in network] == stamps
    assert json.loads((ws / "run" / "consensus.json").read_text())["redone"] == 10
    dense = reconstruct(photos, ws, replace(opts, colmap_dense=True), open_backend=_backend(calls),
                        model_name="bundled", progress=False, warn=lambda m: None)
    assert [s for s, v in dense.steps.items() if v["status"] == "ran"] == ["export", "report"]
    assert len(json.loads((ws / "dense" / "export.json").read_text())["views"]) == 10
    assert pycolmap.Reconstruction(str(ws / "dense" / "sparse")).num_reg_images() == 10
    from supermvs_deploy.infer import write_consensus
    from supermvs_deploy.scene import read_pair

    def killed(*args, **kwargs):
        raise RuntimeError("killed")

    with pytest.raises(RuntimeError):  # a pass of other options (supermvs-infer by hand) killed on the run folder
        write_consensus(ws / "run", read_pair(ws / "run" / "pair.txt"),
                        replace(opts.infer, consensus=ConsensusOptions(sources=2)), make=killed)
    again = reconstruct(photos, ws, opts, open_backend=_backend(calls), model_name="bundled", progress=False,
                        warn=lambda m: None)
    assert again.steps["infer"]["status"] == "ran" and [p.stat().st_mtime_ns for p in network] == stamps
    for record in ('{"steps": {"sfm": 5}}', "[1]"):  # a summary of other types: what it held is not needed
        (ws / "summary.json").write_text(record)
        again = reconstruct(photos, ws, opts, open_backend=_backend(calls), model_name="bundled", progress=False,
                            warn=lambda m: None)
        assert {s["status"] for s in again.steps.values()} == {"done before"} and again.steps["sfm"]["seconds"] is None
    record = json.loads((ws / "fuse.json").read_text())
    del record["options"]["consensus_refine"]  # a cloud fused before fusion had the refinement: fused anew
    (ws / "fuse.json").write_text(json.dumps(record))
    again = reconstruct(photos, ws, opts, open_backend=_backend(calls), model_name="bundled", progress=False,
                        warn=lambda m: None)
    assert [s for s, v in again.steps.items() if v["status"] == "ran"] == ["fuse", "report"]
    record = json.loads((ws / "fuse.json").read_text())
    del record["points"]  # the cloud's count is read from it: fused anew, not a KeyError
    (ws / "fuse.json").write_text(json.dumps(record))
    again = reconstruct(photos, ws, opts, open_backend=_backend(calls), model_name="bundled", progress=False,
                        warn=lambda m: None)
    assert [s for s, v in again.steps.items() if v["status"] == "ran"] == ["fuse", "report"] and again.points > 0
    record = json.loads((ws / "sfm" / "sfm.json").read_text())
    del record["registered"]  # a record short of a field the summary reads: the model is made again
    (ws / "sfm" / "sfm.json").write_text(json.dumps(record))
    again = reconstruct(photos, ws, opts, open_backend=_backend(calls), model_name="bundled", progress=False,
                        warn=lambda m: None)
    assert again.steps["sfm"]["status"] == "ran" and again.registered == 10


def _column_masks(folder, names, shape, columns):
    return write_masks(folder, {name: np.arange(shape[1])[None].repeat(shape[0], 0) < columns for name in names})


def test_masks_reach_sfm_the_import_and_inference(reconstructed, photos, tmp_path):
    import shutil

    ws, first, _, _ = reconstructed
    shutil.copytree(ws, tmp_path / "ws")
    calls = []
    reconstruct(photos, tmp_path / "ws", open_backend=_backend(calls), model_name="bundled", progress=False,
                warn=lambda m: None)  # back to the default options (the test before changed them)
    for record in ("sfm/sfm.json", "scene/import.json", "run/run.json"):  # as written before masks existed: still done
        path = tmp_path / "ws" / record
        data = json.loads(path.read_text())
        del data["options"]["masks"]
        path.write_text(json.dumps(data))
    calls = []
    again = reconstruct(photos, tmp_path / "ws", open_backend=_backend(calls), model_name="bundled", progress=False,
                        warn=lambda m: None)
    assert calls == [] and {s["status"] for s in again.steps.values()} == {"done before"}
    masks = _column_masks(tmp_path / "masks", [p.name for p in sorted(photos.iterdir())], (240, 320), 160)
    calls = []
    masked = reconstruct(photos, tmp_path / "ws", ReconstructOptions(masks=str(masks)), open_backend=_backend(calls),
                         model_name="bundled", progress=False, warn=lambda m: None)
    assert [masked.steps[s]["status"] for s in ("sfm", "import", "infer", "fuse")] == ["ran"] * 4
    assert json.loads((tmp_path / "ws" / "sfm" / "sfm.json").read_text())["options"]["masks"] == str(masks)
    scene_masks = tmp_path / "ws" / "scene" / "masks"
    assert len(list(scene_masks.iterdir())) == masked.views == 10
    assert json.loads((tmp_path / "ws" / "run" / "run.json").read_text())["options"]["masks"] == str(scene_masks)
    assert 0 < masked.points < 0.75 * first.points  # half of each photo is left out
    with pytest.raises(OptionsError, match="masks: give them as ReconstructOptions.masks"):
        ReconstructOptions(infer=replace(ReconstructOptions().infer, masks=str(masks))).validate()


def test_an_mvsnet_scene_is_read_where_it_is(synth_scene, tmp_path):
    calls = []
    with pytest.raises(OptionsError, match=r"min_views: 7 views cannot agree: no view of .*pair.txt has more than 5"):
        reconstruct(synth_scene, tmp_path / "early", ReconstructOptions(fuse=FuseOptions(min_views=7)),
                    open_backend=_backend(calls), model_name="bundled", progress=False, warn=lambda m: None)
    assert calls == [] and not (tmp_path / "early").exists()  # before inference, not after it
    summary = reconstruct(synth_scene, tmp_path / "ws", open_backend=_backend(calls), model_name="bundled",
                          progress=False, warn=lambda m: None)
    assert summary.kind == "mvsnet" and list(summary.steps) == ["infer", "fuse", "report"] and summary.points > 0
    assert "depth against ground truth" in (tmp_path / "ws" / "report.html").read_text().lower()  # its depth_gt
    assert not (tmp_path / "ws" / "scene").exists()
    drop = ReconstructOptions(fuse=FuseOptions(support_plane=PlaneOptions(when="always")))
    cut = reconstruct(synth_scene, tmp_path / "ws", drop,
                      open_backend=_backend(calls), model_name="bundled", progress=False, warn=lambda m: None)
    assert [cut.steps[s]["status"] for s in ("infer", "fuse")] == ["done before", "ran"]  # the ground cut away
    assert 0 < cut.points < 0.8 * summary.points and cut.support_plane["found"]
    assert "removed" in format_summary(cut) and "support plane: none (the cameras span" in format_summary(summary)
    again = reconstruct(synth_scene, tmp_path / "ws", drop,
                        open_backend=_backend(calls), model_name="bundled", progress=False, warn=lambda m: None)
    assert again.steps["fuse"]["status"] == "done before" and again.support_plane == cut.support_plane
    masks = _column_masks(tmp_path / "masks", [f"{v:08d}" for v in range(6)], (128, 160), 80)
    reconstruct(synth_scene, tmp_path / "ws", ReconstructOptions(masks=str(masks)), open_backend=_backend(calls),
                model_name="bundled", progress=False, warn=lambda m: None)
    assert json.loads((tmp_path / "ws" / "run" / "run.json").read_text())["options"]["masks"] == str(masks)
    depth = read_pfm(tmp_path / "ws" / "run" / "depth" / "00000000.pfm")  # 128x160 -> 128x128, 16 columns cropped
    assert (depth[:, 80 - 16:] == 0).all() and (depth[:, : 80 - 16] > 0).any()


def test_what_is_not_an_input_is_one_line(tmp_path):
    (tmp_path / "empty").mkdir()
    with pytest.raises(SceneError, match="empty: not a folder of photos"):
        reconstruct(tmp_path / "empty", tmp_path / "ws", progress=False)
    assert not (tmp_path / "ws").exists()
    (tmp_path / "empty" / "images").mkdir()
    (tmp_path / "empty" / "images" / "a.jpg").write_bytes(b"x")
    assert detect_input(tmp_path / "empty") == ("photos", tmp_path / "empty" / "images")
    (tmp_path / "empty" / "sparse").mkdir()
    (tmp_path / "empty" / "sparse" / "cameras.bin").write_bytes(b"")
    with pytest.raises(SceneError, match="images.bin: missing model file"):  # a broken model is not photos
        detect_input(tmp_path / "empty")



def test_a_model_whose_images_lie_elsewhere_takes_them_as_images(tmp_path, sfm_workspace, photos, synth_scene):
    import shutil

    ws, _, _ = sfm_workspace
    shutil.copytree(ws / "sparse" / "0", tmp_path / "colmap" / "sparse" / "0")  # no images/, no sfm.json
    with pytest.raises(SceneError, match=r"no images/ folder beside it; pass the images folder \(--images\)"):
        detect_input(tmp_path / "colmap")
    assert detect_input(tmp_path / "colmap", photos) == ("colmap", tmp_path / "colmap")
    for other in (synth_scene, photos):
        with pytest.raises(OptionsError, match="images: only for a COLMAP model"):
            detect_input(other, photos)
    with pytest.raises(OptionsError, match="images: not a folder"):
        ReconstructOptions(images=str(tmp_path / "none")).validate()

def test_photos_that_cannot_be_read_leave_no_workspace(tmp_path, capfd):
    pytest.importorskip("pycolmap")
    (tmp_path / "photos").mkdir()
    for name in "abc":
        (tmp_path / "photos" / f"{name}.jpg").write_text("not a photo")
    with pytest.raises(SceneError, match="only 0 readable photo"):
        reconstruct(tmp_path / "photos", tmp_path / "ws", progress=False, warn=lambda m: None)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["photos"]  # the empty workspace went with the fault
    assert "BITMAP_ERROR" not in capfd.readouterr().err  # COLMAP's own line per photo, before our one line
    (tmp_path / "ws").mkdir()  # the user's own, empty: kept
    with pytest.raises(SceneError, match="only 0 readable photo"):
        reconstruct(tmp_path / "photos", tmp_path / "ws", progress=False, warn=lambda m: None)
    assert (tmp_path / "ws").is_dir()


def test_an_interrupted_inference_with_other_options_is_redone_not_refused(synth_scene, tmp_path):
    """Killed during inference (no run.json yet), then run with other --views: reconstruct passes
    --overwrite itself (maps.json says how the maps were made); killed during that overwrite, a run
    with the first options again redoes the maps instead of keeping a mix."""
    from supermvs_deploy.infer import InferOptions, read_made_with

    ws = tmp_path / "ws"
    opts = ReconstructOptions()
    reconstruct(synth_scene, ws, opts, open_backend=_backend([]), model_name="bundled", progress=False,
                warn=lambda m: None)
    (ws / "run" / "run.json").unlink()  # as if inference had been killed ...
    (ws / "run" / "depth" / "00000002.pfm").unlink()  # ... before its last map
    four = replace(opts, infer=InferOptions(views=4))
    summary = reconstruct(synth_scene, ws, four, open_backend=_backend([]), model_name="bundled", progress=False,
                          warn=lambda m: None)
    run = json.loads((ws / "run" / "run.json").read_text())
    assert summary.steps["infer"]["status"] == "ran" and run["views"]["processed"] == list(range(6))
    assert read_made_with(ws / "run")["made_with"]["views"] == 4
    record = read_made_with(ws / "run")  # as if a run back to 5 views had been killed after its first map
    (ws / "run" / "maps.json").write_text(json.dumps({**record, "overwriting": True}))
    again = reconstruct(synth_scene, ws, four, open_backend=_backend([]), model_name="bundled", progress=False,
                        warn=lambda m: None)
    assert again.steps["infer"]["status"] == "ran"
    assert json.loads((ws / "run" / "run.json").read_text())["views"]["processed"] == list(range(6))
    assert read_made_with(ws / "run")["overwriting"] is False


def test_maps_from_a_toolkit_before_the_source_ranking_are_redone(synth_scene, tmp_path):
    """An interrupted inference whose maps.json predates the ranking (no source_scale): reconstruct
    redoes every map rather than keep maps whose sources it cannot vouch for (or stop with advice
    about flags it does not have)."""
    from supermvs_deploy.infer import read_made_with

    ws = tmp_path / "ws"
    opts = ReconstructOptions()
    reconstruct(synth_scene, ws, opts, open_backend=_backend([]), model_name="bundled", progress=False,
                warn=lambda m: None)
    (ws / "run" / "run.json").unlink()
    (ws / "run" / "depth" / "00000002.pfm").unlink()
    record = read_made_with(ws / "run")
    del record["made_with"]["source_scale"]
    (ws / "run" / "maps.json").write_text(json.dumps(record))
    summary = reconstruct(synth_scene, ws, opts, open_backend=_backend([]), model_name="bundled", progress=False,
                          warn=lambda m: None)
    assert summary.steps["infer"]["status"] == "ran"
    assert json.loads((ws / "run" / "run.json").read_text())["views"]["processed"] == list(range(6))
    assert "source_scale" in read_made_with(ws / "run")["made_with"]


def test_a_file_left_short_by_a_crash_is_made_again(synth_scene, tmp_path):
    ws = tmp_path / "ws"
    reconstruct(synth_scene, ws, open_backend=_backend([]), model_name="bundled", progress=False, warn=lambda m: None)
    for path in (ws / "run" / "confidence" / "00000004.pfm", ws / "run" / "images" / "00000002.png"):
        path.write_bytes(path.read_bytes()[:100])  # renamed, but the disk had not written its data
    warnings = []
    summary = reconstruct(synth_scene, ws, open_backend=_backend([]), model_name="bundled", progress=False,
                          warn=warnings.append)
    assert summary.steps["infer"]["status"] == "ran" and summary.depth_maps == 6
    assert json.loads((ws / "run" / "run.json").read_text())["views"]["processed"] == [2, 4]
    run = ws / "run"
    assert read_pfm(run / "confidence" / "00000004.pfm").shape == read_pfm(run / "depth" / "00000004.pfm").shape
    assert [w for w in warnings if "not whole" in w] == [
        f"warning: {run / p} is missing or not whole; computing view {v} again"
        for v, p in ((2, "images/00000002.png"), (4, "confidence/00000004.pfm"))]
    # a short cloud or page is made again, though its record says it was made
    for name, step in (("fused.ply", "fuse"), ("report.html", "report")):
        path = ws / name
        path.write_bytes(path.read_bytes()[:-10])
        again = reconstruct(synth_scene, ws, open_backend=_backend([]), model_name="bundled", progress=False,
                            warn=lambda m: None)
        assert again.steps[step]["status"] == "ran" and again.steps["infer"]["status"] == "done before"
        assert again.points == summary.points and report_is_whole(ws / "report.html")


def test_a_folder_of_other_files_is_refused_as_the_workspace(tmp_path, photos):
    """The photos' own folder, or one holding a user's files, would get sfm/, scene/ and run/ among them."""
    mine = tmp_path / "mine"
    mine.mkdir()
    (mine / "thesis.txt").write_text("keep")
    for ws, shown in ((photos, "00000000.png"), (mine, "thesis.txt")):
        with pytest.raises(SceneError, match=f"holds {shown!r}.*nothing of a reconstruct workspace"):
            reconstruct(photos, ws, progress=False, warn=lambda m: None)
    assert sorted(p.name for p in mine.iterdir()) == ["thesis.txt"]
    from supermvs_deploy.reconstruct import check_workspace

    kept = tmp_path / "kept"  # a workspace keeps what the user adds to it
    kept.mkdir()
    for name in ("summary.json", "eval.json", ".DS_Store"):
        (kept / name).write_text("{}")
    check_workspace(kept)
    (tmp_path / "file").write_text("x")
    with pytest.raises(SceneError, match="is a file, not a folder"):
        reconstruct(photos, tmp_path / "file", progress=False, warn=lambda m: None)


def test_photos_added_or_removed_run_sfm_again(tmp_path, sfm_workspace, photos):
    """sfm.json names the photos SfM saw (registered or not): another set is not "done before"."""
    from supermvs_deploy.reconstruct import _same_photos

    ws, _, _ = sfm_workspace
    rec = json.loads((ws / "sfm.json").read_text())
    assert _same_photos(rec, photos)
    folder = tmp_path / "photos"
    folder.mkdir()
    for p in sorted(photos.iterdir())[1:]:  # one removed
        (folder / p.name).symlink_to(p)
    assert not _same_photos(rec, folder)
    (folder / sorted(photos.iterdir())[0].name).symlink_to(sorted(photos.iterdir())[0])
    assert _same_photos(rec, folder)
    (folder / "new.jpg").symlink_to(sorted(photos.iterdir())[0])  # one added
    assert not _same_photos(rec, folder)



def test_a_model_changed_in_place_or_a_replaced_image_imports_again(tmp_path, sfm_workspace, photos):
    """import.json keeps the model's files and images as they were: a model mapped or aligned again
    into the same folder, or an image replaced, is not "done before"."""
    import shutil

    from supermvs_deploy.colmap_formats import write_model
    from supermvs_deploy.colmap_import import import_colmap
    from supermvs_deploy.reconstruct import _same_inputs

    ws, _, _ = sfm_workspace
    model, images = tmp_path / "model", tmp_path / "photos"
    shutil.copytree(ws / "sparse" / "0", model)
    shutil.copytree(photos, images)
    import_colmap(model, images, tmp_path / "scene", progress=False, warn=lambda m: None)
    rec = json.loads((tmp_path / "scene" / "import.json").read_text())
    assert _same_inputs(rec, model, images)
    assert _same_inputs({k: v for k, v in rec.items() if k != "inputs"}, model, images)  # a record from before
    aligned = read_model(model)
    for im in aligned.images.values():
        im.tvec = im.tvec * 2
    write_model(model, aligned)
    assert not _same_inputs(rec, model, images)
    import_colmap(model, images, tmp_path / "scene", progress=False, warn=lambda m: None)
    rec = json.loads((tmp_path / "scene" / "import.json").read_text())
    assert _same_inputs(rec, model, images)
    first = sorted(images.iterdir())[0]
    first.write_bytes(sorted(images.iterdir())[1].read_bytes())
    assert not _same_inputs(rec, model, images)
    for bad in ({"images": 3}, [1], {"model": [], "images": [[1, 2]]}):
        assert not _same_inputs({**rec, "inputs": bad}, model, images)
    from supermvs_deploy.colmap_import import ImportOptions
    from supermvs_deploy.scene import read_image

    shutil.copy(photos / first.name, first)
    masks = write_masks(tmp_path / "masks", {p.name: np.ones(read_image(p).shape[:2], bool) for p in images.iterdir()})
    import_colmap(model, images, tmp_path / "scene", ImportOptions(masks=str(masks)), progress=False, warn=lambda m: None)
    rec = json.loads((tmp_path / "scene" / "import.json").read_text())
    assert _same_inputs(rec, model, images, str(masks))
    shape = read_image(first).shape[:2]
    write_masks(masks, {first.name: np.arange(shape[0] * shape[1]).reshape(shape) % 2 == 0})  # a mask redrawn
    assert not _same_inputs(rec, model, images, str(masks))

def test_photo_names_a_dense_export_would_merge_stop_it_before_sfm(tmp_path):
    (tmp_path / "photos").mkdir()
    for name in ("v0.jpg", "v0.png", "v1.jpg"):
        (tmp_path / "photos" / name).write_bytes(b"x")
    with pytest.raises(SceneError, match=r"photos: views 0 and 1 would both be v0.png in COLMAP \(their names 'v0.jpg' and 'v0.png'"):
        reconstruct(tmp_path / "photos", tmp_path / "ws", ReconstructOptions(colmap_dense=True), progress=False,
                    warn=lambda m: None)
    assert not (tmp_path / "ws").exists()

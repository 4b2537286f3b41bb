import json
import shutil

import numpy as np
import pytest

from helpers import HOLOLENS
from supermvs_deploy.demo import depth_errors, format_depth_errors, format_summary, matching_errors, run_demo
from supermvs_deploy.errors import FormatError, OptionsError, SceneError
from supermvs_deploy.formats import read_pfm, write_pfm
from supermvs_deploy.runner import OnnxBackend
from supermvs_deploy.scene import read_cam
from supermvs_deploy.synth import SynthOptions, synthesize


def test_depth_errors_measure_shares_of_the_range(synth_scene, tmp_path):
    run = tmp_path / "run"
    for sub in ("cams",):
        shutil.copytree(synth_scene / sub, run / sub)
    for i in range(6):
        gt = read_pfm(synth_scene / "depth_gt" / f"{i:08d}.pfm")
        cam = read_cam(synth_scene / "cams" / f"{i:08d}_cam.txt")
        write_pfm(run / "depth" / f"{i:08d}.pfm", gt + 0.002 * (cam.depth_max - cam.depth_min))
        write_pfm(run / "confidence" / f"{i:08d}.pfm", np.where(np.arange(gt.shape[1]) < gt.shape[1] // 2, 0.9, 0.1)
                  * np.ones_like(gt))
    e = depth_errors(run, synth_scene)
    assert e["all"]["median"] == pytest.approx(0.002, rel=1e-3) and e["all"]["within_1pct"] == 1.0
    assert 0.3 < e["confident_share"] < 0.7
    assert e["views"] == 6 and e["views_without_map"] == [] and "views scored" not in format_depth_errors(e)
    shutil.move(run / "depth" / "00000002.pfm", tmp_path / "kept.pfm")  # a run cut short: scored without a word before
    short = depth_errors(run, synth_scene)
    assert short["views"] == 5 and short["views_without_map"] == ["00000002"]
    assert "views scored: 5; not scored, with ground truth but no map in the run: 1 (00000002)" in format_depth_errors(short)
    shutil.move(tmp_path / "kept.pfm", run / "depth" / "00000002.pfm")
    scene = tmp_path / "partial"  # a scene whose ground truth lacks a view: that map is passed over and named
    shutil.copytree(synth_scene, scene)
    (scene / "depth_gt" / "00000004.pfm").unlink()
    partial = depth_errors(run, scene)
    assert partial["views"] == 5 and partial["maps_without_ground_truth"] == ["00000004"]
    assert "not scored, maps without ground truth in the scene: 1 (00000004)" in format_depth_errors(partial)
    assert e["maps_without_ground_truth"] == [] and partial["all"]["median"] == pytest.approx(0.002, rel=1e-3)
    for i in range(6):  # another folder of the run's maps (network_depth/ beside the consensus's depth/)
        gt = read_pfm(synth_scene / "depth_gt" / f"{i:08d}.pfm")
        cam = read_cam(synth_scene / "cams" / f"{i:08d}_cam.txt")
        write_pfm(run / "network_depth" / f"{i:08d}.pfm", gt + 0.02 * (cam.depth_max - cam.depth_min))
    other = depth_errors(run, synth_scene, depth_dir="network_depth")
    assert other["all"]["median"] == pytest.approx(0.02, rel=1e-3) and other["all"]["within_1pct"] == 0.0
    for bad in (float("nan"), 1.5):
        with pytest.raises(OptionsError, match="conf: a confidence threshold in"):
            depth_errors(run, synth_scene, conf_thresh=bad)
    with pytest.raises(SceneError, match="nothing: no such folder"):
        depth_errors(tmp_path / "nothing", synth_scene)
    (tmp_path / "nothing").mkdir()
    with pytest.raises(SceneError, match="no depth maps to score"):
        depth_errors(tmp_path / "nothing", synth_scene)
    for kind in ("confidence", "depth"):  # NaN: no confidence, no depth (as fusion reads them); figures stay finite
        path = run / kind / "00000003.pfm"
        write_pfm(path, np.where(np.eye(*gt.shape) > 0, np.nan, read_pfm(path)))
        e = depth_errors(run, synth_scene)
        assert np.isfinite([e["all"]["mean"], e["sparsification"], e["confident"]["mean"]]).all()
    assert e["all"]["within_1pct"] < 1.0  # the diagonal has no depth now
    write_pfm(run / "confidence" / "00000003.pfm", np.ones((4, 4), np.float32))
    with pytest.raises(SceneError, match=r"confidence/00000003.pfm: size \(4, 4\) differs from .*depth/00000003.pfm's \(128, 160\)"):
        depth_errors(run, synth_scene)
    (run / "confidence" / "00000003.pfm").unlink()  # a run with confidence maps lacking one: damaged, refused
    with pytest.raises(FormatError, match="00000003.pfm: cannot read"):
        depth_errors(run, synth_scene)
    shutil.rmtree(run / "confidence")  # depth maps from elsewhere: scored, with no confident row
    bare = depth_errors(run, synth_scene)
    assert bare["all"] == e["all"] and bare["confident"] is bare["sparsification"] is bare["confident_share"] is None
    text = format_depth_errors(bare)
    assert "no confidence maps in the run" in text and "confidence >" not in text
    other = tmp_path / "other"  # another scene with the same view ids and sizes: its poses differ
    synthesize(other, SynthOptions(views=6, height=128, width=160, seed=99, gt_spacing=4.0))
    with pytest.raises(SceneError, match=r"run/cams/00000000_cam.txt: the camera's pose is not that of .*other/cams/"
                                         r"00000000_cam.txt: the run was made from another scene"):
        depth_errors(run, other)


def test_ground_truth_holes_and_sizes(synth_scene, tmp_path):
    scene, run = tmp_path / "scene", tmp_path / "run"
    shutil.copytree(synth_scene / "cams", scene / "cams")
    shutil.copytree(synth_scene / "depth_gt", scene / "depth_gt")
    for sub in ("cams", "depth_gt"):
        shutil.copytree(synth_scene / sub, run / ("depth" if sub == "depth_gt" else sub))
    for i in range(6):
        write_pfm(run / "confidence" / f"{i:08d}.pfm", np.ones((128, 160), np.float32))
    gt_path = scene / "depth_gt" / "00000002.pfm"
    gt = read_pfm(gt_path)
    write_pfm(gt_path, np.where(np.eye(*gt.shape) > 0, np.inf, gt))  # +inf: no ground truth, as NaN
    e = depth_errors(run, scene)
    assert e["all"]["median"] == e["all"]["mean"] == 0.0  # not inf
    assert np.isnan(e["sparsification"])  # every error 0: nothing for the confidence to rank (JSON null)
    assert "sparsification: none (no pixel has any error to rank)" in format_depth_errors(e)
    shutil.copytree(synth_scene / "images", scene / "images")
    write_pfm(gt_path, gt[::2, ::2].copy())  # a sensor's lower resolution: resampled as before
    assert depth_errors(run, scene)["all"]["within_1pct"] > 0.95
    write_pfm(gt_path, gt[::2, ::3].copy())  # not the image's proportions: not stretched to fit
    with pytest.raises(SceneError, match=r"depth_gt/00000002.pfm: size \(64, 54\) is not in the proportions of "
                                         r"its image .*00000002.png \(128, 160\)"):
        depth_errors(run, scene)
    for i in range(6):
        write_pfm(scene / "depth_gt" / f"{i:08d}.pfm", np.zeros((128, 160), np.float32))
    with pytest.raises(SceneError, match="depth_gt: no pixel of the run's maps has ground-truth depth"):
        depth_errors(run, scene)


def test_matching_errors_are_free_of_the_range(synth_scene, tmp_path):
    """Depth 1 % too far reads 1 % relative error whatever the range; its match is off by a share of a
    pixel that doubles with a 2 % error; exact depth is 0 px off; no pair.txt, no figures."""
    def run_with(scale, name):
        run = tmp_path / name
        shutil.copytree(synth_scene / "cams", run / "cams")
        for i in range(6):
            gt = read_pfm(synth_scene / "depth_gt" / f"{i:08d}.pfm")
            write_pfm(run / "depth" / f"{i:08d}.pfm", gt * scale)
            write_pfm(run / "confidence" / f"{i:08d}.pfm", np.ones_like(gt))
        return run

    exact, one, two = (matching_errors(run_with(f, n), synth_scene) for f, n in ((1.0, "a"), (1.01, "b"), (1.02, "c")))
    assert np.median(exact["source_px"]) < 1e-6
    assert np.median(one["relative"]) == pytest.approx(0.01, rel=1e-5)
    assert 0.2 < np.median(one["source_px"]) < 5
    assert np.median(two["source_px"]) == pytest.approx(2 * np.median(one["source_px"]), rel=0.05)
    res = depth_errors(tmp_path / "b", synth_scene)
    assert res["matching"]["median_relative"] == pytest.approx(0.01, rel=1e-5)
    assert "px off in the best source" in format_depth_errors(res)
    bare = tmp_path / "bare"
    shutil.copytree(synth_scene / "depth_gt", bare / "depth_gt")
    shutil.copytree(synth_scene / "cams", bare / "cams")
    assert matching_errors(tmp_path / "b", bare) is None and depth_errors(tmp_path / "b", bare)["matching"] is None


def test_demo_without_model_fuses_ground_truth(tmp_path):
    s = run_demo(tmp_path / "d", None, size=(128, 192), scene_views=5, gt_spacing=2.0, progress=False, log=lambda m: None)
    assert s["cloud"]["fscore"] > 0.5 and "depth_error" not in s
    assert (tmp_path / "d" / "summary.json").is_file() and "F-score" in format_summary(s)
    made = (tmp_path / "d" / "scene" / "scene.json").stat().st_mtime_ns
    logged = []
    run_demo(tmp_path / "d", None, size=(128, 192), scene_views=5, gt_spacing=2.0, progress=False, log=logged.append)
    assert (tmp_path / "d" / "scene" / "scene.json").stat().st_mtime_ns == made  # the same settings: kept
    assert not any("synthesizing" in m for m in logged)
    other = run_demo(tmp_path / "d", None, size=(128, 160), scene_views=5, gt_spacing=2.0, progress=False,
                     log=lambda m: None)  # another size: a new scene, not the old one's figures
    assert json.loads((tmp_path / "d" / "scene" / "scene.json").read_text())["options"]["width"] == 160
    assert other["cloud"]["gt_points"] != s["cloud"]["gt_points"]
    with pytest.raises(OptionsError, match="views"):
        run_demo(tmp_path / "e", None, size=(128, 192), views=1, progress=False, log=lambda m: None)
    assert not (tmp_path / "e").exists()  # refused before any work
    (tmp_path / "mine").mkdir()  # a user's folder: its cloud and page would be replaced
    (tmp_path / "mine" / "fused.ply").write_text("mine")
    with pytest.raises(SceneError, match=r"mine: holds 'fused.ply' and nothing of a demo"):
        run_demo(tmp_path / "mine", None, size=(128, 192), progress=False, log=lambda m: None)
    assert [p.name for p in (tmp_path / "mine").iterdir()] == ["fused.ply"]


def test_demo_with_a_model_runs_the_onnx_path(exported, tmp_path):
    s = run_demo(tmp_path / "d", OnnxBackend(exported), {"name": "random"}, size=(128, 192), scene_views=5,
                 views=3, gt_spacing=2.0, progress=False, log=lambda m: None)
    assert s["depth_error"]["all"]["pixels"] > 0 and s["run_json"]["provider"] == "CPUExecutionProvider"
    assert len(list((tmp_path / "d" / "run" / "depth").glob("*.pfm"))) == 5
    assert "depth error" in format_summary(s)
    # Random weights: the cloud may be empty, and the summary then says so instead of scoring it.
    assert (s["cloud"] is None) == (s["fusion"]["points"] == 0)
    assert ("cloud not scored" in format_summary(s)) == (s["cloud"] is None)


@pytest.mark.skipif(not HOLOLENS.is_dir(), reason=f"real test scene not present at {HOLOLENS}")
def test_depth_errors_resample_ground_truth_of_another_size(tmp_path):
    """Feeding a real scene's ground truth through prepare_view as 'predictions' scores (nearly) zero error."""
    from supermvs_deploy.prepare import network_size, prepare_view
    from supermvs_deploy.scene import write_cam

    run = tmp_path / "run"
    for i in range(12):
        gt = read_pfm(HOLOLENS / "depth_gt" / f"{i:08d}.pfm")
        cam = read_cam(HOLOLENS / "cams" / f"{i:08d}_cam.txt")
        size = network_size(*gt.shape)
        pred, cam2 = prepare_view(gt, cam, size, nearest=True)
        write_pfm(run / "depth" / f"{i:08d}.pfm", pred)
        write_pfm(run / "confidence" / f"{i:08d}.pfm", np.ones_like(pred))
        write_cam(run / "cams" / f"{i:08d}_cam.txt", cam2)
    e = depth_errors(run, HOLOLENS)
    assert e["all"]["pixels"] > 0 and e["all"]["median"] == 0.0
    # the matching figure projects with the run's (processed) cameras: exact depth lands exactly
    assert e["matching"]["pixels"] > 0 and e["matching"]["median_source_px"] < 1e-6

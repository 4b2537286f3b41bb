import json
import os
import shutil
import subprocess
import sys
from dataclasses import replace
from functools import partial
from pathlib import Path

import numpy as np
import pytest

from helpers import HOLOLENS, cli_without_torch, write_masks, write_tiny_scene
from supermvs_deploy.formats import finished_files, read_pfm
from supermvs_deploy.errors import ModelContractError, OptionsError, SceneError
from supermvs_deploy.fusion import NETWORK_DEPTH_DIR as NET
from supermvs_deploy.infer import InferError, InferOptions, check_run_folder, infer_scene, map_is_finished
from supermvs_deploy.runner import OnnxBackend
from supermvs_deploy.scene import read_cam, read_image

EXPECTED = {"depth": ".pfm", NET: ".pfm", "confidence": ".pfm", "images": ".png", "preview": ".png"}


def _cli(*args):
    return subprocess.run([sys.executable, "-m", "supermvs_cli.main", *map(str, args)], capture_output=True, text=True)


def test_run_folder_layout_and_resume(exported, synth_scene, tmp_path):
    from supermvs_deploy.consensus import ConsensusOptions

    backend = OnnxBackend(exported)
    out = tmp_path / "run"
    own = ConsensusOptions(sources=None)  # each map's own 2 sources, 2 rounds: not every view draws on every other
    rep = infer_scene(synth_scene, out, backend, InferOptions(views=3, consensus=own), progress=False)
    assert rep.processed == list(range(6))
    for sub, ext in EXPECTED.items():
        assert sorted(p.name for p in (out / sub).iterdir()) == [f"{i:08d}{ext}" for i in range(6)]
    depth = read_pfm(out / "depth" / "00000002.pfm")
    assert depth.shape == (128, 128)  # 128x160 is processed at 128x128 (multiples of 64)
    assert read_image(out / "images" / "00000002.png").shape[:2] == depth.shape
    cam = read_cam(out / "cams" / "00000002_cam.txt")
    src = read_cam(synth_scene / "cams" / "00000002_cam.txt")
    assert cam.intrinsic[0, 2] == pytest.approx(src.intrinsic[0, 2] - 16)  # centre crop of 16 columns each side
    run = json.loads((out / "run.json").read_text())
    assert run["provider"] == "CPUExecutionProvider" and run["views"]["processed"] == list(range(6))
    assert run["peak_rss_mb"] > 0 and "stage4" in run["median_seconds_per_view"]  # ORT on the CPU: pieces
    assert (out / "pair.txt").read_text() == (synth_scene / "pair.txt").read_text()
    # resume: nothing recomputed; overwrite: everything
    stamps = {v: os.stat(out / "depth" / f"{v:08d}.pfm").st_mtime_ns for v in range(6)}
    rep2 = infer_scene(synth_scene, out, backend, InferOptions(views=3, consensus=own), progress=False)
    assert rep2.processed == [] and rep2.skipped_existing == list(range(6))
    again = json.loads((out / "run.json").read_text())  # the maps' figures are still the run's that made them
    assert again["views"]["processed"] == [] and again["median_seconds_per_view"] == run["median_seconds_per_view"]

    class Other:  # another engine resumes the finished run: the seconds kept were not its own
        provider = "another engine"

        def __getattr__(self, name):
            return getattr(backend, name)

    infer_scene(synth_scene, out, Other(), InferOptions(views=3, consensus=own), progress=False)
    again = json.loads((out / "run.json").read_text())
    assert again["provider"] == run["provider"] and again["peak_rss_mb"] == run["peak_rss_mb"]
    assert os.stat(out / "depth" / "00000000.pfm").st_mtime_ns == stamps[0]
    (out / NET / "00000004.pfm").unlink()  # an interrupted view
    assert infer_scene(synth_scene, out, backend, InferOptions(views=3, consensus=own), progress=False).processed == [4]
    # the consensus maps that draw on its map (through their sources and theirs) are made again, no other
    consensus = json.loads((out / "consensus.json").read_text())
    drawing = {int(v) for v, m in consensus["made_from"].items() if 4 in m["draws_on"]}
    assert consensus["redone"] == len(drawing) and 4 in drawing and len(drawing) < 6
    for v in set(range(6)) - drawing:
        assert os.stat(out / "depth" / f"{v:08d}.pfm").st_mtime_ns == stamps[v]
    assert not (out / "consensus_rounds").exists()  # the first round's maps are gone
    (out / "depth" / "00000005.pfm").unlink()  # killed in the consensus pass: only that pass is redone
    assert infer_scene(synth_scene, out, backend, InferOptions(views=3, consensus=own), progress=False).processed == []
    assert json.loads((out / "consensus.json").read_text())["redone"] == 1 and (out / "depth" / "00000005.pfm").is_file()
    windowless = json.loads((out / "consensus.json").read_text())
    del windowless["options"]["window"]  # a record from before the window: all made again
    (out / "consensus.json").write_text(json.dumps(windowless))
    infer_scene(synth_scene, out, backend, InferOptions(views=3, consensus=own), progress=False)
    assert json.loads((out / "consensus.json").read_text())["redone"] == 6
    other = replace(own, window=3)  # another window: all made again, and the maps differ
    before = read_pfm(out / "depth" / "00000002.pfm")
    infer_scene(synth_scene, out, backend, InferOptions(views=3, consensus=other), progress=False)
    assert json.loads((out / "consensus.json").read_text())["redone"] == 6
    assert not np.array_equal(read_pfm(out / "depth" / "00000002.pfm"), before)
    for damaged in ("[1, 2]", '{"options": 3, "sources": []}', "not json"):  # a damaged record: all made again
        (out / "consensus.json").write_text(damaged)
        infer_scene(synth_scene, out, backend, InferOptions(views=3, consensus=own), progress=False)
        assert json.loads((out / "consensus.json").read_text())["redone"] == 6
    # files a crash left short (renamed before the disk had their data; the cam still parses, one
    # digit short): computed again, said so
    short = {1: out / NET / "00000001.pfm", 2: out / "images" / "00000002.png", 3: out / "confidence" / "00000003.pfm",
             4: out / "cams" / "00000004_cam.txt", 5: out / "preview" / "00000005.png"}
    for path in short.values():
        path.write_bytes(path.read_bytes()[:-2])
    warnings = []
    rep4 = infer_scene(synth_scene, out, backend, InferOptions(views=3, consensus=own), progress=False,
                       warn=warnings.append)
    assert rep4.processed == [1, 2, 3, 4, 5] and read_pfm(out / "confidence" / "00000003.pfm").shape == depth.shape
    assert [w for w in warnings if "not whole" in w] == [
        f"warning: {path} is missing or not whole; computing view {v} again" for v, path in short.items()]
    assert all(map_is_finished(out, v) for v in range(6))
    rep3 = infer_scene(synth_scene, out, backend, InferOptions(views=3, overwrite=True, consensus=own), progress=False)
    assert rep3.processed == list(range(6))
    assert not [p for p in out.rglob(".*")]  # no temporaries


def test_a_killed_consensus_pass_keeps_no_map_of_other_settings(exported, synth_scene, tmp_path, monkeypatch):
    """Killed in the middle of its consensus pass, a run leaves maps of the last pass's settings beside
    its own: the next run must not take them for its own; killed there, an --overwrite run's network
    maps are all new, so a plain run resumes."""
    import supermvs_deploy.infer as infer
    from supermvs_deploy.consensus import ConsensusOptions

    backend = OnnxBackend(exported)
    ref, out = tmp_path / "ref", tmp_path / "run"
    infer_scene(synth_scene, ref, backend, InferOptions(views=3), progress=False)
    infer_scene(synth_scene, out, backend, InferOptions(views=3, consensus=ConsensusOptions(sources=1)),
                progress=False)
    real, calls = infer.depth_to_consensus, []

    def dies(*args, **kwargs):
        calls.append(1)
        if len(calls) > 2:
            raise RuntimeError("killed")
        return real(*args, **kwargs)

    monkeypatch.setattr(infer, "depth_to_consensus", dies)
    with pytest.raises(RuntimeError, match="killed"):
        infer_scene(synth_scene, out, backend, InferOptions(views=3), progress=False)
    monkeypatch.setattr(infer, "depth_to_consensus", real)
    assert infer_scene(synth_scene, out, backend, InferOptions(views=3), progress=False).processed == []
    # the record left by the killed pass held none of its maps (all were of other options): all made again
    assert json.loads((out / "consensus.json").read_text())["redone"] == 6
    for vid in range(6):
        np.testing.assert_array_equal(read_pfm(out / "depth" / f"{vid:08d}.pfm"), read_pfm(ref / "depth" / f"{vid:08d}.pfm"))
    monkeypatch.setattr(infer, "write_consensus", lambda *a, **k: (_ for _ in ()).throw(RuntimeError("killed")))
    with pytest.raises(RuntimeError, match="killed"):
        infer_scene(synth_scene, out, backend, InferOptions(views=3, overwrite=True), progress=False)
    monkeypatch.undo()
    assert infer_scene(synth_scene, out, backend, InferOptions(views=3), progress=False).processed == []


def test_each_consensus_round_works_on_the_maps_of_the_round_before(synth_scene, tmp_path):
    """Two rounds give the consensus of the first round's maps; a pass killed in its last round
    leaves the first round's scratch maps, which the next pass does not trust."""
    import supermvs_deploy.infer as infer
    from supermvs_deploy.consensus import ConsensusOptions, depth_to_consensus
    from supermvs_deploy.formats import write_pfm
    from supermvs_deploy.fusion import ViewMaps
    from supermvs_deploy.scene import read_pair

    out = tmp_path / "run"
    shutil.copytree(synth_scene, out, ignore=shutil.ignore_patterns("gt.ply"))
    (out / "depth_gt").rename(out / NET)
    rng = np.random.default_rng(0)
    pairs = read_pair(out / "pair.txt")
    for v in range(6):
        d = read_pfm(out / NET / f"{v:08d}.pfm")
        d[d > 0] *= rng.uniform(0.97, 1.03, (d > 0).sum()).astype(np.float32)  # maps that disagree
        write_pfm(out / NET / f"{v:08d}.pfm", d)
        write_pfm(out / "confidence" / f"{v:08d}.pfm", np.ones_like(d))

    def maps(folder):
        cams = {v: read_cam(out / "cams" / f"{v:08d}_cam.txt") for v in range(6)}
        return {v: ViewMaps(read_pfm(out / folder / f"{v:08d}.pfm"), cams[v].intrinsic, cams[v].extrinsic)
                for v in range(6)}

    opts = InferOptions(consensus=ConsensusOptions(sources=3, rounds=2))
    infer.write_consensus(out, pairs, opts)
    net = maps(NET)
    first = {v: ViewMaps(depth_to_consensus(net[v], [net[s] for s, _ in pairs[v][:3]]), net[v].intrinsic,
                         net[v].extrinsic) for v in range(6)}
    for v in range(6):
        expected = depth_to_consensus(first[v], [first[s] for s, _ in pairs[v][:3]])
        np.testing.assert_array_equal(read_pfm(out / "depth" / f"{v:08d}.pfm"), expected)
        assert not np.array_equal(expected, first[v].depth)  # the second round moved it
    assert not (out / infer.CONSENSUS_SCRATCH).exists()
    done = read_pfm(out / "depth" / "00000002.pfm")

    def dies_in_the_last_round(*args, write="depth", **kwargs):
        if write == "depth":
            raise RuntimeError("killed")
        return infer.consensus_maps(*args, write=write, **kwargs)

    opts3 = InferOptions(consensus=ConsensusOptions(sources=3, rounds=3))
    with pytest.raises(RuntimeError, match="killed"):
        infer.write_consensus(out, pairs, opts3, make=partial(dies_in_the_last_round, out))
    assert (out / infer.CONSENSUS_SCRATCH / "round2").is_dir()
    assert json.loads((out / "consensus.json").read_text())["made_from"] == {}  # nothing trusted
    (out / infer.CONSENSUS_SCRATCH / "round2" / "00000001.pfm").write_bytes(b"damaged")
    infer.write_consensus(out, pairs, opts3)  # the scratch maps made again, then removed
    assert not (out / infer.CONSENSUS_SCRATCH).exists()
    infer.write_consensus(out, pairs, opts)
    np.testing.assert_array_equal(read_pfm(out / "depth" / "00000002.pfm"), done)


def test_a_view_unreadable_on_a_rerun_keeps_its_maps(exported, synth_scene, tmp_path):
    backend = OnnxBackend(exported)
    scene, out = tmp_path / "scene", tmp_path / "run"
    shutil.copytree(synth_scene, scene)
    infer_scene(scene, out, backend, InferOptions(views=3), progress=False)
    before = read_pfm(out / "depth" / "00000002.pfm")
    (scene / "images" / "00000002.png").write_bytes(b"not a png")
    with pytest.raises(InferError, match="1 view"):
        infer_scene(scene, out, backend, InferOptions(views=3), progress=False)
    np.testing.assert_array_equal(read_pfm(out / "depth" / "00000002.pfm"), before)
    assert (out / NET / "00000002.pfm").is_file()


def test_a_damaged_maps_json_is_redone_by_overwrite(exported, synth_scene, tmp_path):
    backend = OnnxBackend(exported)
    out = tmp_path / "run"
    infer_scene(synth_scene, out, backend, InferOptions(views=3), progress=False)
    (out / "maps.json").write_text("{not json")
    with pytest.raises(SceneError, match="maps.json: unreadable"):
        infer_scene(synth_scene, out, backend, InferOptions(views=3), progress=False)
    assert infer_scene(synth_scene, out, backend, InferOptions(views=3, overwrite=True),
                       progress=False).processed == list(range(6))


def test_a_folder_from_before_the_consensus_is_resumed_after_a_rename(exported, synth_scene, tmp_path):
    """Its network maps sat in depth/: they are moved to network_depth/ and kept, and depth/ gets the consensus."""
    backend = OnnxBackend(exported)
    new, old = tmp_path / "new", tmp_path / "old"
    infer_scene(synth_scene, new, backend, InferOptions(views=3), progress=False)
    shutil.copytree(new, old)
    shutil.rmtree(old / "depth")
    (old / NET).rename(old / "depth")
    (old / "consensus.json").unlink()
    rec = json.loads((old / "maps.json").read_text())
    del rec["made_with"]["network_maps"]
    (old / "maps.json").write_text(json.dumps(rec))
    rep = infer_scene(synth_scene, old, backend, InferOptions(views=3), progress=False)
    assert rep.processed == [] and rep.skipped_existing == list(range(6))
    for vid in range(6):
        for sub in (NET, "depth"):
            np.testing.assert_array_equal(read_pfm(old / sub / f"{vid:08d}.pfm"), read_pfm(new / sub / f"{vid:08d}.pfm"))
        assert not np.array_equal(read_pfm(new / NET / f"{vid:08d}.pfm"), read_pfm(new / "depth" / f"{vid:08d}.pfm"))


def test_a_resume_with_other_settings_stops_before_any_work(exported, synth_scene, tmp_path):
    """Finished maps made with another model or options are not mixed with new ones: the run stops in
    one line naming what changed, before writing anything; --overwrite redoes them, and an interrupted
    --overwrite run must be finished with --overwrite."""
    backend = OnnxBackend(exported)
    out = tmp_path / "run"
    model = {"checkpoint_sha256": "a" * 64, "config": {"planes": [48, 16, 8, 8]}}
    infer_scene(synth_scene, out, backend, InferOptions(views=3), model_info=model, progress=False)
    (out / NET / "00000004.pfm").unlink()  # an interrupted run
    masks = write_masks(tmp_path / "masks", {f"{i:08d}": np.ones((128, 160), bool) for i in range(6)})
    def files():  # run.lock aside: every run takes it
        return {p: p.stat().st_mtime_ns for p in out.rglob("*") if p.is_file() and p.name != "run.lock"}

    before = files()
    for opts, info, fault in ((InferOptions(views=4), model, "views 3 -> 4"),
                              (InferOptions(views=3), {**model, "checkpoint_sha256": "b" * 64},
                               "model checkpoint aaaaaaaaaaaa -> bbbbbbbbbbbb"),
                              (InferOptions(views=3), {**model, "config": {"planes": [32, 16, 8, 8]}},
                               "model configuration"),
                              (InferOptions(views=3, masks=str(masks)), model, "masks None -> ")):
        with pytest.raises(OptionsError, match="pass --overwrite") as err:
            infer_scene(synth_scene, out, backend, opts, model_info=info, progress=False)
        assert fault in str(err.value) and "\n" not in str(err.value)
    assert files() == before  # nothing written
    # the feature cache and the engine's precision do not change a map's settings
    assert infer_scene(synth_scene, out, backend, InferOptions(views=3, feature_cache_mb=0), model_info=model,
                       progress=False).processed == [4]

    class Dies:  # the engine fails in the middle of an --overwrite run, as a killed process would
        def __init__(self, backend, calls):
            self.backend, self.left = backend, calls

        def __getattr__(self, name):
            return getattr(self.backend, name)

        def run(self, name, inputs):
            self.left -= 1
            if self.left < 0:
                raise RuntimeError("killed")
            return self.backend.run(name, inputs)

    # the engine's own exception (ONNX Runtime's are no RuntimeError) is one line naming the model and view
    with pytest.raises(ModelContractError, match=r"model-onnx: CPUExecutionProvider failed on view \d+ "
                                                 r"\(RuntimeError: killed\)$"):
        infer_scene(synth_scene, out, Dies(backend, 20), InferOptions(views=4, overwrite=True), model_info=model,
                    progress=False)
    for views in (3, 4):  # maps of both kinds in the folder now: neither setting may resume it
        with pytest.raises(OptionsError, match="interrupted"):
            infer_scene(synth_scene, out, backend, InferOptions(views=views), model_info=model, progress=False)
    assert infer_scene(synth_scene, out, backend, InferOptions(views=4, overwrite=True), model_info=model,
                       progress=False).processed == list(range(6))
    assert infer_scene(synth_scene, out, backend, InferOptions(views=4), model_info=model,
                       progress=False).skipped_existing == list(range(6))
    # killed, any --overwrite run flags the folder: what made the caller redo the maps may be nothing
    # maps.json records (a scene imported again into the same folder, say)
    with pytest.raises(ModelContractError, match="killed"):
        infer_scene(synth_scene, out, Dies(backend, 20), InferOptions(views=4, overwrite=True), model_info=model,
                    progress=False)
    with pytest.raises(OptionsError, match="interrupted"):
        infer_scene(synth_scene, out, backend, InferOptions(views=4), model_info=model, progress=False)
    # --overwrite redoes every map or removes it: a view it cannot read keeps no map of the last run
    scene = tmp_path / "scene"
    shutil.copytree(synth_scene, scene)
    (scene / "images" / "00000003.png").write_bytes(b"not a png")
    with pytest.raises(InferError, match="1 view"):
        infer_scene(scene, out, backend, InferOptions(views=4, overwrite=True), model_info=model, progress=False)
    for sub in (NET, "depth"):
        assert not (out / sub / "00000003.pfm").exists() and len(finished_files(out / sub, "*.pfm")) == 5
    proc = _cli("infer", "--scene", synth_scene, "--out", out, "--model", exported, "--views", "3")
    assert proc.returncode == 1 and "Traceback" not in proc.stderr
    errors = [ln for ln in proc.stderr.splitlines() if ln.startswith("Error")]
    assert len(errors) == 1 and "views 4 -> 3" in errors[0]


def test_onnx_matches_torch_backend_end_to_end(random_checkpoint, exported, synth_scene, tmp_path):
    for backend in ("onnx", "torch"):
        model = exported if backend == "onnx" else random_checkpoint
        proc = _cli("infer", "--scene", synth_scene, "--out", tmp_path / backend, "--model", model,
                    "--backend", backend, "--views", "5", "--precision", "fp32")
        assert proc.returncode == 0, proc.stderr
    for i in range(6):
        cam = read_cam(synth_scene / "cams" / f"{i:08d}_cam.txt")
        a, b = (read_pfm(tmp_path / k / "depth" / f"{i:08d}.pfm") for k in ("onnx", "torch"))
        ca, cb = (read_pfm(tmp_path / k / "confidence" / f"{i:08d}.pfm") for k in ("onnx", "torch"))
        err = np.abs(a - b) / (cam.depth_max - cam.depth_min)
        assert err.mean() <= 1e-4 and np.percentile(err, 99) <= 1e-3
        assert ((ca > 0.5) == (cb > 0.5)).mean() >= 0.999


def test_unreadable_view_is_skipped_and_the_run_fails(exported, synth_scene, tmp_path):
    scene = tmp_path / "scene"
    shutil.copytree(synth_scene, scene)
    data = (scene / "images" / "00000003.png").read_bytes()
    (scene / "images" / "00000003.png").write_bytes(data[: len(data) // 4])
    warnings = []
    with pytest.raises(InferError, match=r"1 view\(s\) skipped \(3\)"):
        infer_scene(scene, tmp_path / "run", OnnxBackend(exported), InferOptions(views=3), progress=False,
                    warn=warnings.append)
    assert len(warnings) == 1 and "00000003.png" in warnings[0]
    assert len(list((tmp_path / "run" / "depth").iterdir())) == 5
    assert "3" in json.loads((tmp_path / "run" / "run.json").read_text())["views"]["failed"]
    from supermvs_deploy.fusion import FuseOptions, fuse

    # what the run finished fuses as usual (random weights: every pixel kept): its pair.txt lists views 0-2 and 4-5
    report = fuse(tmp_path / "run", tmp_path / "f.ply", FuseOptions(conf=0, min_views=1, workers=1))
    assert sorted(report.per_view) == [0, 1, 2, 4, 5] and report.points > 0


def test_a_view_without_sources_is_named_for_what_it_lacks(synth_scene, tmp_path):
    from supermvs_deploy.infer import plan_scene
    from supermvs_deploy.scene import read_pair, write_pair

    scene = tmp_path / "scene"
    shutil.copytree(synth_scene, scene)
    pairs = read_pair(scene / "pair.txt")
    pairs[0] = []  # none listed; view 1's only source unreadable
    pairs[1] = [(3, 1.0)]
    (scene / "images" / "00000003.png").write_bytes(b"")
    write_pair(scene / "pair.txt", pairs)
    warnings = []
    plan = plan_scene(scene, tmp_path / "run", InferOptions(views=3), warn=warnings.append)
    assert plan.failed[0] == "view 0 has no source view listed in pair.txt"
    assert plan.failed[1] == "view 1 has no readable source view in pair.txt"
    written = read_pair(tmp_path / "run" / "pair.txt")  # what fusion reads: no view without maps, as a reference or a source
    assert sorted(written) == [2, 4, 5] and all(s in written for srcs in written.values() for s, _ in srcs)


def test_a_principal_point_outside_its_image_is_a_warning_naming_the_cam(tmp_path):
    from supermvs_deploy.infer import plan_scene
    from supermvs_deploy.scene import write_cam

    scene = write_tiny_scene(tmp_path / "scene", n_views=3, height=64, width=64)
    cam = read_cam(scene / "cams" / "00000001_cam.txt")
    k = cam.intrinsic.copy()
    k[0, 2] = 130.0  # as for a 64-wide image cut from a 256-wide one: odd, maybe right
    write_cam(scene / "cams" / "00000001_cam.txt", replace(cam, intrinsic=k))
    warnings = []
    plan = plan_scene(scene, tmp_path / "run", InferOptions(views=3), warn=warnings.append)
    assert warnings == [f"warning: {scene / 'cams' / '00000001_cam.txt'}: principal point (130, 37.12) lies outside "
                        "its image (64x64): is the cam for an image of another size?"]
    assert plan.todo and not plan.failed


def test_a_scene_with_no_view_to_process_stops_before_writing(exported, tmp_path):
    scene = write_tiny_scene(tmp_path / "scene", n_views=3, height=64, width=64)
    (scene / "pair.txt").write_text("3\n0\n0\n1\n0\n2\n0\n")  # no view lists a source
    with pytest.raises(InferError, match=r"^no view can be processed: view 0 has no source view listed in "
                                         r"pair.txt \(and 2 more views\)$"):
        infer_scene(scene, tmp_path / "run", OnnxBackend(exported), InferOptions(views=3), progress=False,
                    warn=lambda m: None)
    assert not (tmp_path / "run").exists()  # the folder it made goes again


def _nan_intrinsics(root):
    p = root / "cams" / "00000001_cam.txt"
    lines = p.read_text().splitlines()
    lines[lines.index("intrinsic") + 1] = "nan 0 32"
    p.write_text("\n".join(lines) + "\n")


def _truncate_image(root):
    p = root / "images" / "00000001.png"
    p.write_bytes(p.read_bytes()[:100])


def _link_outside(root, name):
    """Replace ``name`` by a symbolic link to a copy outside the scene."""
    p = root / name
    outside = root.parent / ("outside-" + p.name)
    p.rename(outside)
    p.symlink_to(outside.resolve())


@pytest.mark.parametrize("damage,fault", [
    (lambda r: (r / "cams" / "00000002_cam.txt").unlink(), "00000002_cam.txt: missing cam file"),
    (lambda r: (r / "cams" / "00000002_cam.txt").write_text("garbage\n"), "00000002_cam.txt: not a cam file"),
    (_nan_intrinsics, "00000001_cam.txt: intrinsic row 1: NaN"),
    (_truncate_image, "00000001.png: unreadable image"),
    (lambda r: (r / "pair.txt").write_text("3\n0\n1 7 1.0\n1\n1 0 1\n2\n1 0 1\n"), "pair.txt: source id 7"),
    (lambda r: (r / "cams" / "00000000_cam.txt").write_text(
        (r / "cams" / "00000000_cam.txt").read_text().rsplit("\n", 2)[0] + "\n5 -0.1 64 1\n"), "inverted"),
    (lambda r: [shutil.rmtree(r / d) for d in ("cams", "images")] and (r / "pair.txt").unlink(), "missing folder"),
    (lambda r: _link_outside(r, "images/00000001.png"), "00000001.png: symbolic link to"),
    (lambda r: _link_outside(r, "cams"), "cams: symbolic link to"),
])
def test_malformed_scenes_give_one_line(exported, tmp_path, damage, fault):
    scene = write_tiny_scene(tmp_path / "scene", n_views=3, height=64, width=64)
    damage(scene)
    out = tmp_path / "run"
    proc = _cli("infer", "--scene", scene, "--out", out, "--model", exported, "--views", "3")
    assert proc.returncode != 0
    assert "Traceback" not in proc.stderr
    lines = [ln for ln in proc.stderr.splitlines() if ln.startswith(("Error", "warning"))]
    assert lines and lines[-1].startswith("Error: ") and any(fault in ln for ln in lines), proc.stderr
    for p in out.rglob("*") if out.exists() else []:
        assert p.is_dir() or p.stat().st_size > 0  # no empty or partial files
        assert not p.name.startswith(".")


def test_default_model_is_the_bundled_one_or_a_clear_error(synth_scene, tmp_path):
    from supermvs_cli.models import bundled_model
    from supermvs_deploy.errors import SupermvsError
    from supermvs_deploy.prepare import synthetic_rig
    from supermvs_deploy.runner import run_chain

    try:
        folder = bundled_model()
    except SupermvsError:
        proc = _cli("infer", "--scene", synth_scene, "--out", tmp_path / "run")
        assert proc.returncode == 1 and "no bundled demo model" in proc.stderr and "Traceback" not in proc.stderr
        return
    backend = OnnxBackend(folder)  # checksums and contracts hold
    assert backend.manifest["checkpoint_meta"]["kind"].startswith("trained-")  # trained weights, not an init
    depth, conf = run_chain(backend, *synthetic_rig(3, 128, 192))
    assert np.isfinite(depth).all() and np.isfinite(conf).all()


@pytest.mark.skipif(not HOLOLENS.is_dir(), reason=f"real test scene not present at {HOLOLENS}")
def test_real_scene_without_torch(exported, tmp_path):
    proc = cli_without_torch("infer", "--scene", HOLOLENS, "--out", tmp_path / "run", "--model", exported,
                             "--views", "3", "--max-size", "192x288")
    assert proc.returncode == 0, proc.stderr[-2000:]
    depths = sorted((tmp_path / "run" / "depth").glob("*.pfm"))
    assert len(depths) == 12
    for p in depths:
        d = read_pfm(p)
        assert d.shape == (192, 256)  # 360x540 fits 192x288 at scale 0.533; multiples of 64: 192x256
        cam = read_cam(tmp_path / "run" / "cams" / f"{p.stem}_cam.txt")
        src = read_cam(HOLOLENS / "cams" / f"{p.stem}_cam.txt")
        assert cam.intrinsic[0, 0] < src.intrinsic[0, 0] * 0.6  # rescaled, not copied
        np.testing.assert_allclose(cam.extrinsic, src.extrinsic)


def test_feature_reuse_gives_the_same_depth_maps(exported, synth_scene, tmp_path):
    backend = OnnxBackend(exported)
    backend.prefers_chain = True  # the chain path (ONNX Runtime's on CUDA), where features are reused
    with_cache = infer_scene(synth_scene, tmp_path / "a", backend, InferOptions(views=4), progress=False)
    without = infer_scene(synth_scene, tmp_path / "b", backend, InferOptions(views=4, feature_cache_mb=0),
                          progress=False)
    assert sorted(with_cache.processed) == sorted(without.processed) == list(range(6))
    for vid in range(6):
        for sub in ("depth", "confidence"):
            np.testing.assert_array_equal(read_pfm(tmp_path / "a" / sub / f"{vid:08d}.pfm"),
                                          read_pfm(tmp_path / "b" / sub / f"{vid:08d}.pfm"))
    a = json.loads((tmp_path / "a" / "run.json").read_text())
    b = json.loads((tmp_path / "b" / "run.json").read_text())
    assert a["feature_cache"]["misses"] == 6 and a["feature_cache"]["hits"] == 6 * 4 - 6  # each view once
    assert b["feature_cache"]["hits"] == 0 and b["feature_cache"]["misses"] == 6 * 4
    assert a["estimated_seconds_per_view_without_reuse"] > a["median_seconds_per_view"]["chain"]


def test_masks_zero_depth_and_confidence_outside_the_object(exported, synth_scene, tmp_path):
    """The masked run equals the plain one inside each mask and is 0 outside it, through the crop
    (128x160 is processed at 128x128: 16 columns off each side); a missing or mis-sized mask stops
    the run before anything is written."""
    from supermvs_deploy.errors import SceneError

    rows, cols = np.mgrid[0:128, 0:160]
    # rows from 10 + vid, columns before 100 - vid in the original image
    masks = write_masks(tmp_path / "masks", {f"{vid:08d}": (rows >= 10 + vid) & (cols < 100 - vid) for vid in range(6)})
    backend = OnnxBackend(exported)
    infer_scene(synth_scene, tmp_path / "plain", backend, InferOptions(views=3), progress=False)
    infer_scene(synth_scene, tmp_path / "masked", backend, InferOptions(views=3, masks=str(masks)), progress=False)
    for vid in range(6):
        keep = np.zeros((128, 128), bool)
        keep[10 + vid:, : 100 - vid - 16] = True
        for sub in (NET, "depth", "confidence"):
            plain, masked = (read_pfm(tmp_path / r / sub / f"{vid:08d}.pfm") for r in ("plain", "masked"))
            if sub != "depth":  # the consensus of masked maps has fewer sources' depths to take
                np.testing.assert_array_equal(masked[keep], plain[keep])
            assert (masked[~keep] == 0).all() and (plain[~keep] > 0).any() and (masked[keep] > 0).all()
    assert json.loads((tmp_path / "masked" / "run.json").read_text())["options"]["masks"] == str(masks)
    # eval-depth scores a masked run inside its masks (outside, it has no depth by design)
    from supermvs_deploy.demo import depth_errors

    inside = 0
    for vid in range(6):
        keep = np.zeros((128, 128), bool)
        keep[10 + vid:, : 100 - vid - 16] = True
        inside += (keep & (read_pfm(synth_scene / "depth_gt" / f"{vid:08d}.pfm")[:, 16:144] > 0)).sum()
    scored, plain = depth_errors(tmp_path / "masked", synth_scene), depth_errors(tmp_path / "plain", synth_scene)
    assert scored["masks"] == str(masks.resolve()) and plain["masks"] is None
    assert scored["all"]["pixels"] == inside < plain["all"]["pixels"]
    masks.rename(tmp_path / "moved")
    with pytest.raises(SceneError, match="masks: the object masks .*maps.json says the run was made with are gone"):
        depth_errors(tmp_path / "masked", synth_scene)
    (tmp_path / "moved").rename(masks)
    (masks / "00000004.png").unlink()
    proc = _cli("infer", "--scene", synth_scene, "--out", tmp_path / "missing", "--model", exported, "--masks", masks)
    assert proc.returncode != 0 and "Traceback" not in proc.stderr
    assert proc.stderr.strip().splitlines()[-1].endswith("00000004.png: missing mask")
    write_masks(masks, {"00000004": np.zeros((64, 80), bool)})
    with pytest.raises(SceneError, match="00000004.png: mask is 80 wide by 64 high, its image 160 by 128"):
        infer_scene(synth_scene, tmp_path / "small", backend, InferOptions(views=3, masks=str(masks)), progress=False)
    for run in ("missing", "small"):  # stopped while planning: not even the folder
        assert not (tmp_path / run).exists()
    with pytest.raises(OptionsError, match="masks: not a folder"):
        InferOptions(masks=str(tmp_path / "nowhere")).validate()


def test_masks_without_an_object_pixel_are_named(synth_scene, tmp_path):
    """An all-background mask (an inverted or blank export) empties its view's maps: said, naming
    it, while the scene is planned; masks with object pixels say nothing."""
    from supermvs_deploy.infer import plan_scene

    some = np.zeros((128, 160), bool)
    some[60, 70] = True
    masks = write_masks(tmp_path / "masks", {f"{v:08d}": some if v not in (2, 4) else np.zeros_like(some) for v in range(6)})
    (tmp_path / "run").mkdir()
    notes = []
    plan_scene(synth_scene, tmp_path / "run", InferOptions(masks=str(masks)), warn=notes.append)
    assert [n for n in notes if "mask" in n] == ["warning: 2 mask(s) hold no object pixel, so their views get no "
                                                 f"depth: {masks / '00000002.png'}, {masks / '00000004.png'}"]
    write_masks(masks, {f"{v:08d}": some for v in (2, 4)})
    notes.clear()
    plan_scene(synth_scene, tmp_path / "run", InferOptions(masks=str(masks)), warn=notes.append)
    assert not [n for n in notes if "mask" in n]


def test_options_that_would_do_nothing_are_refused(exported, synth_scene, tmp_path):
    """--engine other than auto with --backend torch, --sampler gather with an export folder (or the
    bundled model, or torch): one line before any work, as the cluster options without --cluster
    (their defaults given explicitly, as scripts do, pass)."""
    for args, fault in ((("--backend", "torch", "--engine", "openvino"), "--engine: only with --backend onnx"),
                        (("--model", exported, "--sampler", "gather"), "--sampler gather: only where a .pt --model"),
                        (("--sampler", "gather"), "--sampler gather: only where a .pt --model"),
                        (("--group-size", "2"), "--group-size: only with --cluster")):
        proc = _cli("infer", "--scene", synth_scene, "--out", tmp_path / "run", *args)
        assert proc.returncode == 2 and fault in proc.stderr and "Traceback" not in proc.stderr, (args, proc.stderr)
    assert not (tmp_path / "run").exists()


def test_each_image_is_read_once_and_the_next_maps_in_the_background(exported, synth_scene, tmp_path, monkeypatch):
    import threading

    import supermvs_deploy.infer as infer

    reads = []

    def counting(path):
        reads.append((Path(path).name, threading.current_thread() is threading.main_thread()))
        return read_image(path)

    monkeypatch.setattr(infer, "read_image", counting)
    infer_scene(synth_scene, tmp_path / "run", OnnxBackend(exported), InferOptions(views=4), progress=False)
    names = [f"{i:08d}.png" for i in range(6)]
    # once each to plan the run (sizes, readability), then once each into the kept views
    assert sorted(n for n, _ in reads) == sorted(names * 2)
    loads = reads[6:]
    # the first map's four views on the main thread, the two the later maps add read ahead by the reader
    assert sum(main for _, main in loads) == 4


def test_openvino_runs_features_and_chain_as_one_graph(exported, synth_scene, tmp_path):
    """OpenVINO's fused graph (features wired into the chain) gives the maps of the reuse path."""
    from supermvs_deploy.runner import FUSED, OpenVinoBackend

    fused = OpenVinoBackend(exported)
    infer_scene(synth_scene, tmp_path / "a", fused, InferOptions(views=4), progress=False)
    assert FUSED in fused.requests and "chain" not in fused.requests
    split = OpenVinoBackend(exported)
    del split.models[FUSED]
    infer_scene(synth_scene, tmp_path / "b", split, InferOptions(views=4), progress=False)
    for vid in range(6):
        for sub in ("depth", "confidence"):
            np.testing.assert_allclose(read_pfm(tmp_path / "a" / sub / f"{vid:08d}.pfm"),
                                       read_pfm(tmp_path / "b" / sub / f"{vid:08d}.pfm"), rtol=0, atol=1e-5)
    run = json.loads((tmp_path / "a" / "run.json").read_text())
    assert run["feature_cache"] is None
    assert run["engine_compile"] == {"cache_dir": None, "graphs": fused.compiled} and FUSED in fused.compiled


def test_map_views_take_the_sources_there_are():
    from supermvs_deploy.infer import map_views

    pairs = {0: [(3, 0.9), (1, 0.5), (2, 0.1)], 1: [(0, 0.7)]}
    assert map_views(0, pairs, 3) == [0, 3, 1]
    assert map_views(0, pairs, 6) == [0, 3, 1, 2]  # never padded with a repeated source
    assert map_views(1, pairs, 4) == [1, 0]
    assert map_views(2, pairs, 4) == [2]  # no sources (such views are skipped)


def test_maps_with_fewer_views_come_after_the_others():
    from supermvs_deploy.infer import map_views, reference_order

    # A ring where every other view has one source fewer: neighbour order alone would alternate.
    pairs = {i: [((i + d) % 12, 1.0) for d in (1, -1, 2, -2)][: 3 if i % 2 else 4] for i in range(12)}
    order = reference_order(list(range(12)), pairs, views=5)
    assert sorted(order) == list(range(12))
    assert [len(map_views(r, pairs, 5)) for r in order] == [5] * 6 + [4] * 6


def test_a_short_source_list_gives_the_map_of_the_views_it_has(exported, synth_scene, tmp_path):
    """A view with fewer sources than --views asks for gets the map of as many views as it has
    (the anchors' padding with a repeated source would give another); the engine compiles once
    for each number of views."""
    from supermvs_deploy.runner import FUSED, OpenVinoBackend
    from supermvs_deploy.scene import read_pair, write_pair

    scene = tmp_path / "scene"
    shutil.copytree(synth_scene, scene)
    pairs = read_pair(scene / "pair.txt")
    write_pair(scene / "pair.txt", {v: s[:2] if v in (1, 4) else s for v, s in pairs.items()})
    backend = OpenVinoBackend(exported)
    infer_scene(scene, tmp_path / "a", backend, InferOptions(views=4), progress=False)
    assert backend.compiled[FUSED]["compiles"] == 2
    infer_scene(scene, tmp_path / "b", OpenVinoBackend(exported), InferOptions(views=3), progress=False)
    for vid in range(6):  # the network's maps (the consensus of the others mixes in those of 1 and 4)
        a, b = (read_pfm(tmp_path / r / NET / f"{vid:08d}.pfm") for r in "ab")
        assert np.array_equal(a, b) == (vid in (1, 4)), vid
    for run, views, short in (("a", 4, True), ("b", 3, False)):  # maps.json as toolkits that padded wrote it
        rec = json.loads((tmp_path / run / "maps.json").read_text())
        del rec["made_with"]["sources"]
        (tmp_path / run / "maps.json").write_text(json.dumps(rec))
        (tmp_path / run / NET / "00000000.pfm").unlink()
        if short:  # views 1 and 4 were made with a repeated source: not kept silently
            with pytest.raises(OptionsError, match=r"other settings \(short source lists padded -> unpadded\)"):
                infer_scene(scene, tmp_path / run, backend, InferOptions(views=views), progress=False)
        else:  # no list was short: nothing was padded, the maps are kept
            assert infer_scene(scene, tmp_path / run, backend, InferOptions(views=views), progress=False).processed == [0]


def test_reference_order_visits_each_view_once_keeping_neighbours_together():
    from supermvs_deploy.infer import reference_order

    # A ring of 12 views, each paired with its neighbours: consecutive maps should share views.
    pairs = {i: [((i + d) % 12, 1.0) for d in (1, -1, 2, -2)] for i in range(12)}
    ids = [5, 0, 3, 11, 7, 1, 9, 2, 10, 4, 8, 6]
    order = reference_order(ids, pairs, views=3)
    assert sorted(order) == sorted(ids) and order[0] == 0
    used = [{r, *[s for s, _ in pairs[r]][:2]} for r in order]
    assert all(len(a & b) >= 1 for a, b in zip(used, used[1:]))
    # views of two sizes: each size's maps together (an engine recompiled at every switch: 6 compiles for 2 shapes)
    sizes = {i: (128, 160) if i % 2 else (192, 256) for i in range(12)}
    order = reference_order(ids, pairs, views=3, sizes=sizes)
    assert sorted(order) == sorted(ids)
    assert sum(sizes[a] != sizes[b] for a, b in zip(order, order[1:])) == 1


def test_a_second_run_into_the_same_folder_is_refused(exported, synth_scene, tmp_path):
    from supermvs_deploy.errors import SceneError
    from supermvs_deploy.formats import folder_lock

    out = tmp_path / "run"
    out.mkdir()  # a folder another run is writing into (one the lock made would go with it)
    with folder_lock(out, "supermvs-infer"):  # another run holds the folder
        with pytest.raises(SceneError, match="run.lock is held"):
            infer_scene(synth_scene, out, OnnxBackend(exported), InferOptions(views=3), progress=False)
        assert not (out / "depth").exists()
        proc = _cli("infer", "--scene", synth_scene, "--out", out, "--model", exported)
        assert proc.returncode == 1 and "run.lock is held" in proc.stderr and "Traceback" not in proc.stderr
    (out / "depth").mkdir()
    (out / "depth" / ".00000001.abc.tmp.pfm").write_bytes(b"half a file")  # what a killed run leaves
    assert infer_scene(synth_scene, out, OnnxBackend(exported), InferOptions(views=3), progress=False).processed
    assert not list(out.rglob(".*"))


def test_the_scene_itself_or_another_scene_is_refused_as_the_output(exported, synth_scene, tmp_path):
    """A run writes images/, cams/ and pair.txt of its own: into a scene, they would replace the scene's."""
    scene = tmp_path / "scene"
    shutil.copytree(synth_scene, scene)
    before = {p: p.read_bytes() for p in scene.rglob("*") if p.is_file()}
    for out, fault in ((scene, "is the scene itself"), (tmp_path / "link", "is the scene itself"),
                       (synth_scene, "holds a scene")):
        if out.name == "link":
            out.symlink_to(scene)
        with pytest.raises(SceneError, match=fault):
            infer_scene(scene, out, OnnxBackend(exported), InferOptions(views=3), progress=False)
    proc = _cli("infer", "--scene", scene, "--out", scene, "--model", tmp_path / "absent.pt")
    assert proc.returncode == 1 and "is the scene itself" in proc.stderr and "Traceback" not in proc.stderr  # before the model
    assert {p: p.read_bytes() for p in scene.rglob("*") if p.is_file()} == before  # not a byte written
    (tmp_path / "run").mkdir()
    (tmp_path / "run" / "depth").write_text("a file")  # found after the network's work, before
    with pytest.raises(SceneError, match="depth: is a file where the run writes a folder"):
        infer_scene(scene, tmp_path / "run", OnnxBackend(exported), InferOptions(views=3), progress=False)
    assert [p.name for p in (tmp_path / "run").iterdir()] == ["depth"]
    old = tmp_path / "old"  # a run from before maps.json, killed in its first view: images/ and cams/ came first
    for d in ("images", "cams", "confidence"):
        (old / d).mkdir(parents=True)
    check_run_folder(scene, old)  # resumable, not a scene
    for out, fault in ((scene / "images", "is among what inference reads"),
                       (scene / "cams" / "run", "is among what inference reads")):  # a run among the scene's files
        with pytest.raises(SceneError, match=fault):
            check_run_folder(scene, out)
    check_run_folder(scene, scene / "run")  # a folder of its own inside the scene: nothing of the scene's is written
    mine = tmp_path / "mine"
    mine.mkdir()
    (mine / "notes.txt").write_text("keep")
    with pytest.raises(SceneError, match="holds 'notes.txt' and nothing of a run"):
        check_run_folder(scene, mine)
    check_run_folder(scene, tmp_path / "empty")  # new, or empty: a run starts there
    (tmp_path / "empty").mkdir()
    (tmp_path / "empty" / ".DS_Store").write_text("x")  # hidden entries count as empty
    check_run_folder(scene, tmp_path / "empty")
    (tmp_path / "empty" / "pair.txt").write_text("1\n0\n0\n")  # a run killed before its first map
    check_run_folder(scene, tmp_path / "empty")


def test_a_full_disk_is_one_line_naming_the_file(exported, synth_scene, tmp_path):
    """A file-size limit stands in for a full disk: the first write that fails stops the run with its path."""
    import resource

    def limit():
        resource.setrlimit(resource.RLIMIT_FSIZE, (30_000, 30_000))  # a depth map of 128x128 is 64 KB

    proc = subprocess.run([sys.executable, "-m", "supermvs_cli.main", "infer", "--scene", str(synth_scene),
                           "--out", str(tmp_path / "run"), "--model", str(exported)],
                          capture_output=True, text=True, preexec_fn=limit)
    assert proc.returncode == 1 and "Traceback" not in proc.stderr, proc.stderr
    last = proc.stderr.strip().splitlines()[-1]
    assert last.startswith(f"Error: {tmp_path / 'run'}") and "cannot write: File too large" in last, last
    for sub in ("depth", "confidence"):
        for p in finished_files(tmp_path / "run" / sub, "*.pfm"):
            assert read_pfm(p).shape == (128, 128)  # whatever got a final name is whole
    (tmp_path / "file").write_text("x")
    out = tmp_path / "file" / "run"  # an output folder that cannot be made
    proc = _cli("infer", "--scene", synth_scene, "--out", out, "--model", exported)
    assert proc.returncode == 1 and "Traceback" not in proc.stderr and str(out) in proc.stderr, proc.stderr
    assert [ln for ln in proc.stderr.splitlines() if ln.startswith("Error")] == \
        [f"Error: {out}: cannot write: {tmp_path / 'file'} is a file, not a folder"]


def test_sources_are_ranked_by_scale_and_an_older_folder_keeps_only_maps_with_the_same_sources(tmp_path):
    """View 3 stands far behind the others: the views of the near group take each other first (the
    run's pair.txt holds the order used); a folder from a toolkit that took pair.txt's order is
    resumed only where a finished map's views stay the same, or with --source-scale 0."""
    from supermvs_deploy.formats import write_pfm
    from supermvs_deploy.infer import made_with, plan_scene, write_made_with
    from supermvs_deploy.scene import read_pair, write_cam, write_image, write_pair

    scene = write_tiny_scene(tmp_path / "scene", n_views=4, height=64, width=64)
    cam = read_cam(scene / "cams" / "00000003_cam.txt")
    e = cam.extrinsic.copy()
    e[2, 3] += 2.0  # 2 units farther back along its axis: 1.4x to 5x smaller over the depth range
    write_cam(scene / "cams" / "00000003_cam.txt", replace(cam, extrinsic=e))
    listed = {0: [(3, 9.0), (1, 8.0), (2, 7.0)], 1: [(0, 9.0), (2, 8.0), (3, 7.0)],
              2: [(3, 9.0), (1, 8.0), (0, 7.0)], 3: [(0, 9.0), (1, 8.0), (2, 7.0)]}
    write_pair(scene / "pair.txt", listed)
    out = tmp_path / "run"
    plan = plan_scene(scene, out, InferOptions(views=3), warn=lambda m: None)
    ranked = {v: [s for s, _ in lst] for v, lst in read_pair(out / "pair.txt").items()}
    assert ranked == {0: [1, 2, 3], 1: [0, 2, 3], 2: [1, 0, 3], 3: [0, 1, 2]}
    assert {v: [s for s, _ in lst] for v, lst in plan.pairs.items()} == ranked
    assert [s for s, _ in plan_scene(scene, tmp_path / "as-listed", InferOptions(views=3, source_scale=0),
                                     warn=lambda m: None).pairs[0]] == [3, 1, 2]

    # an older toolkit's record: no source ranking, the network's maps in depth/
    old = {k: v for k, v in made_with(scene, InferOptions(views=3), None).items() if k not in ("source_scale",
                                                                                             "network_maps")}
    for finished, resumes in ((3, True), (0, False)):
        shutil.rmtree(out)
        write_made_with(out, old, overwriting=False)
        write_pair(out / "pair.txt", listed)  # the older toolkit's run: the listed order
        for kind in ("confidence", "depth"):
            write_pfm(out / kind / f"{finished:08d}.pfm", np.ones((64, 64), np.float32))
        for kind in ("images", "preview"):  # the rest of a finished view's files
            write_image(out / kind / f"{finished:08d}.png", np.zeros((64, 64, 3)))
        write_cam(out / "cams" / f"{finished:08d}_cam.txt", cam)
        if resumes:  # view 3's map used views 0 and 1 either way
            assert plan_scene(scene, out, InferOptions(views=3), warn=lambda m: None).todo
        else:
            with pytest.raises(OptionsError, match="ranks them by scale") as err:
                plan_scene(scene, out, InferOptions(views=3), warn=lambda m: None)
            assert "\n" not in str(err.value)
            assert 0 not in plan_scene(scene, out, InferOptions(views=3, source_scale=0), warn=lambda m: None).todo
    shutil.rmtree(out)  # a folder from before maps.json: the same rule
    write_pfm(out / "depth" / "00000000.pfm", np.ones((64, 64), np.float32))
    with pytest.raises(OptionsError, match="ranks them by scale"):
        plan_scene(scene, out, InferOptions(views=3), warn=lambda m: None)
    shutil.rmtree(out)  # this toolkit's folder, resumed with another factor: other settings
    write_made_with(out, made_with(scene, InferOptions(views=3), None), overwriting=False)
    write_pfm(out / NET / "00000000.pfm", np.ones((64, 64), np.float32))
    with pytest.raises(OptionsError, match=r"other settings \(source_scale 1.25 -> 1.5\)"):
        plan_scene(scene, out, InferOptions(views=3, source_scale=1.5), warn=lambda m: None)
    for bad in (1.0, 0.5, -2.0, float("nan"), float("inf")):
        with pytest.raises(OptionsError, match="source_scale"):
            InferOptions(source_scale=bad).validate()


def test_scale_ranking_sees_the_images_as_the_network_does(tmp_path):
    """Every view of a map is resized to the reference's size: a photo from view 0's camera at twice
    the resolution (focal lengths doubled) images the scene as view 0 does there and keeps its
    place; one at the same resolution with twice the focal length (a zoom) goes last."""
    from supermvs_deploy.infer import plan_scene
    from supermvs_deploy.scene import write_cam, write_image, write_pair

    scene = write_tiny_scene(tmp_path / "scene", n_views=4, height=64, width=64)
    cam = read_cam(scene / "cams" / "00000000_cam.txt")
    write_cam(scene / "cams" / "00000003_cam.txt", cam.scaled(2.0, 2.0))
    write_image(scene / "images" / "00000003.png", np.random.default_rng(1).random((128, 128, 3)))
    k = cam.intrinsic.copy()
    k[0, 0] *= 2
    k[1, 1] *= 2
    write_cam(scene / "cams" / "00000002_cam.txt", replace(cam, intrinsic=k))
    write_pair(scene / "pair.txt", {0: [(2, 9.0), (3, 8.0), (1, 7.0)], 1: [(0, 9.0)], 2: [(0, 9.0)], 3: [(0, 9.0)]})
    for max_size in (None, (64, 64)):
        plan = plan_scene(scene, tmp_path / f"run{max_size}", InferOptions(views=3, max_size=max_size),
                          warn=lambda m: None)
        assert [s for s, _ in plan.pairs[0]] == [3, 1, 2], max_size


def test_an_image_too_small_to_process_is_named_and_leaves_no_folder(tmp_path):
    scene = write_tiny_scene(tmp_path / "scene", n_views=3, height=48, width=64)  # under 64 rows
    with pytest.raises(SceneError, match="00000000.png: size: a 48x64 image .* less than 64 pixels on a side"):
        infer_scene(scene, tmp_path / "out" / "run", None, InferOptions(views=2), progress=False)
    assert not (tmp_path / "out" / "run").exists()  # the lock's new folder is gone again
    (tmp_path / "kept").mkdir()
    with pytest.raises(SceneError):
        infer_scene(scene, tmp_path / "kept", None, InferOptions(views=2), progress=False)
    assert (tmp_path / "kept").is_dir()  # a folder that was there stays


def test_a_bad_scene_is_one_line_before_the_model_loads(tmp_path):
    scene = write_tiny_scene(tmp_path / "scene", n_views=3, height=64, width=64)
    (scene / "cams" / "00000001_cam.txt").write_text("extrinsic\n")
    proc = _cli("infer", "--scene", scene, "--out", tmp_path / "run", "--model", tmp_path / "no-such-model")
    assert proc.returncode == 1 and proc.stderr.strip().count("\n") == 0, proc.stderr
    assert "00000001_cam.txt: not a cam file" in proc.stderr and not (tmp_path / "run").exists()

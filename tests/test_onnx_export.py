import json

import numpy as np
import onnx
import pytest

from helpers import ONE_CHECK_SHAPE
from supermvs_deploy.errors import ModelContractError
from supermvs_deploy.manifest import contracts, graph_names, read_manifest, sha256
from supermvs_deploy.runner import OnnxBackend, run_chain
from supermvs_export import onnx_export
from supermvs_deploy.prepare import synthetic_rig
from supermvs_export.onnx_export import export_model


def test_manifest_records_contracts_checksums_and_parity(exported):
    m = json.loads((exported / "manifest.json").read_text())
    assert m["config"]["planes"] == [48, 16, 8, 8] and m["opset"] == 17
    assert list(m["graphs"]) == graph_names(read_manifest(exported)["config_obj"])
    for name, g in m["graphs"].items():
        assert g["sha256"] == sha256(exported / g["file"])
        assert set(g["parity"]) == {"192x256x4", "128x320x2"}  # shapes other than the traced 128x192x3
        for shape, errs in g["parity"].items():
            assert all(errs[k] <= g["tolerance"][k] for k in errs), (name, shape, errs)
    assert m["graphs"]["chain"]["parity_quantile"] == onnx_export.CHAIN_QUANTILE  # how the chain's parity reads
    # the graphs carry the contract's symbolic axes
    feats = onnx.load(str(exported / "features.onnx"))
    dims = [d.dim_param or d.dim_value for d in feats.graph.input[0].type.tensor_type.shape.dim]
    assert dims == ["N", 3, "H", "W"]
    st = onnx.load(str(exported / "stage2.onnx"))
    assert [d.dim_param or d.dim_value for d in st.graph.input[0].type.tensor_type.shape.dim] == ["N", 32, "H4", "W4"]


def test_one_export_serves_sizes_and_view_counts(exported):
    backend = OnnxBackend(exported)
    for h, w, views in [(128, 192, 3), (256, 320, 5), (192, 128, 2)]:
        depth, conf = run_chain(backend, *synthetic_rig(views, h, w))
        assert depth.shape == (h, w) and conf.shape == (h, w)
        assert np.isfinite(depth).all() and (depth >= 1.0 - 1e-4).all() and (depth <= 10.0 + 1e-4).all()


def test_gather_sampler_matches_native(random_checkpoint, exported, tmp_path, monkeypatch):
    monkeypatch.setattr(onnx_export, "CHECK_SHAPES", ONE_CHECK_SHAPE)  # compared below at another size
    gather = export_model(random_checkpoint, tmp_path / "gather", sampler="gather", log=lambda m: None)
    assert gather["sampler"] == "gather"
    inputs = synthetic_rig(4, 128, 256, seed=5)
    a, ca = run_chain(OnnxBackend(exported), *inputs)
    b, cb = run_chain(OnnxBackend(tmp_path / "gather"), *inputs)
    assert np.abs(a - b).max() / 9.0 < 1e-4 and np.abs(ca - cb).max() < 1e-3


def test_an_unrelated_folder_or_an_opset_out_of_range_is_refused_before_any_work(random_checkpoint, tmp_path):
    from supermvs_deploy.errors import OptionsError, SceneError

    folder = tmp_path / "scene"
    (folder / "images").mkdir(parents=True)
    (folder / "notes.txt").write_text("keep")
    with pytest.raises(SceneError, match="exists and was not written by this step"):
        export_model(random_checkpoint, folder, log=lambda m: None)
    assert sorted(p.name for p in folder.iterdir()) == ["images", "notes.txt"]
    # a manifest.json of something else (a web app's, a browser extension's) does not make it an export folder
    (folder / "manifest.json").write_text('{"name": "my-extension"}')
    with pytest.raises(SceneError, match="no manifest.json of format 'supermvs-onnx'"):
        export_model(random_checkpoint, folder, log=lambda m: None)
    assert (folder / "notes.txt").read_text() == "keep"
    for opset, sampler in ((15, "native"), (12, "gather"), (onnx_export.MAX_OPSET + 1, "native")):
        with pytest.raises(OptionsError, match=f"opset: {opset} is not supported with the {sampler} sampler"):
            export_model(random_checkpoint, tmp_path / "new", opset=opset, sampler=sampler, log=lambda m: None)
    with pytest.raises(OptionsError, match="sampler: expected one of native, gather, got 'nearest'"):
        export_model(random_checkpoint, tmp_path / "new", sampler="nearest", log=lambda m: None)
    with pytest.raises(SceneError, match=f"cannot write: {folder / 'notes.txt'} is a file, not a folder"):
        export_model(random_checkpoint, folder / "notes.txt" / "out", log=lambda m: None)  # before the export's work
    assert sorted(p.name for p in tmp_path.iterdir()) == ["scene"]


def test_failed_check_reports_every_failure_and_writes_nothing(random_checkpoint, tmp_path, monkeypatch):
    monkeypatch.setattr(onnx_export, "TOLERANCE", {k: 0.0 for k in onnx_export.TOLERANCE})
    monkeypatch.setattr(onnx_export, "CHECK_SHAPES", ONE_CHECK_SHAPE)
    with pytest.raises(ModelContractError) as err:
        export_model(random_checkpoint, tmp_path / "out", log=lambda m: None)
    msg = str(err.value)
    assert "features." in msg and "stage4." in msg and "samplenet3." in msg  # all of them, not the first
    assert not (tmp_path / "out").exists() and list(tmp_path.iterdir()) == []


def test_chain_check_catches_a_wiring_fault(random_checkpoint, tmp_path, monkeypatch):
    """The whole-chain graph is checked on a percentile, not its worst pixel: a chain that hands
    the stages their sources' projections in the wrong order must still fail, pieces passing."""
    from supermvs_export import graphs

    forward = graphs.ChainGraph.forward
    monkeypatch.setattr(graphs.ChainGraph, "forward", lambda self, *a: forward(self, *a[:5], a[5].flip(1), *a[6:]))
    monkeypatch.setattr(onnx_export, "CHECK_SHAPES", ((192, 256, 4),))
    with pytest.raises(ModelContractError) as err:
        export_model(random_checkpoint, tmp_path / "out", log=lambda m: None)
    faults = str(err.value).removeprefix("export check failed: ").split("; ")
    assert faults != [""] and all(f.startswith("chain.") for f in faults), faults


def test_contracts_cover_every_piece():
    from supermvs_deploy.config import ModelConfig

    c = contracts(ModelConfig())
    assert list(c) == ["features", "stage1", "samplenet2", "stage2", "samplenet3", "stage3", "samplenet4", "stage4",
                       "chain"]
    assert [n for n, _ in c["chain"]["inputs"]] == ["features1", "features2", "features3", "features4", "image",
                                                    "proj", "kinv", "depth_range"]
    assert c["chain"]["inputs"][5] == ("proj", [4, "V", 4, 4])
    assert c["stage2"]["inputs"][4] == ("previous_confidence", [1, "H8", "W8"])
    assert c["chain"]["outputs"] == [("depth", [1, "H", "W"]), ("confidence", [1, "H", "W"])]
    assert c["samplenet2"]["outputs"] == [("hypotheses", [1, 16, "H4", "W4"])]


def test_all_uniform_model_exports_with_the_same_signatures(tmp_path, monkeypatch):
    """The US ablation's hypothesis pieces never read the sample cost or the image; the exporter
    drops such inputs, and the export must put them back so the contract (and the runner) hold."""
    from supermvs_export.checkpoint import init_model, save_checkpoint

    monkeypatch.setattr(onnx_export, "CHECK_SHAPES", ONE_CHECK_SHAPE)
    ckpt = tmp_path / "us.pt"
    save_checkpoint(ckpt, init_model(seed=2, uniform=True), meta={"kind": "random-init"})
    export_model(ckpt, tmp_path / "us", log=lambda m: None)
    backend = OnnxBackend(tmp_path / "us")  # checks every graph against its contract
    assert [n for n, _ in contracts(backend.config)["samplenet2"]["inputs"]] == ["sample_cost", "depth", "image",
                                                                                "depth_range"]
    depth, conf = run_chain(backend, *synthetic_rig(3, 128, 192, seed=4), whole=True)
    assert depth.shape == (128, 192) and np.isfinite(depth).all()


def test_weightless_options_export_and_are_recorded(tmp_path, monkeypatch):
    """A stage-1 regression window (ArgMax), log-depth stage-1 planes, log-depth later spans, other
    span shares and the variance over the sources that see each sample are graph changes given to trained weights at bundling: the
    export's own parity checks pass against PyTorch, and the manifest carries them for the runner
    and moves the held-out figures measured without them aside."""
    import bundle_demo

    from supermvs_export.checkpoint import init_model, save_checkpoint

    monkeypatch.setattr(onnx_export, "CHECK_SHAPES", ONE_CHECK_SHAPE)  # the trace shape and one more
    ckpt = tmp_path / "plain.pt"
    save_checkpoint(ckpt, init_model(seed=3), meta={"kind": "random-init", "heldout": {"hololens": 0.02}})
    assert bundle_demo.main([str(ckpt), "--regression-window", "2,0,0,0", "--initial-spacing", "log_depth",
                             "--later-spacing", "log_depth", "--ranges", "1,0.3,0.12,0.03", "--min-seen-sources", "1,1,0,0",
                             "--out", str(tmp_path / "windowed")]) == 0
    manifest = read_manifest(tmp_path / "windowed")
    assert manifest["config"]["regression_window"] == [2, 0, 0, 0]
    assert manifest["config"]["initial_spacing"] == manifest["config"]["later_spacing"] == "log_depth"
    assert manifest["config"]["ranges"] == [1.0, 0.3, 0.12, 0.03]
    meta = manifest["checkpoint_meta"]
    assert manifest["config"]["min_seen_sources"] == [1, 1, 0, 0]
    assert meta["set_at_bundling"] == {"regression_window": [2, 0, 0, 0], "initial_spacing": "log_depth",
                                       "later_spacing": "log_depth", "ranges": [1.0, 0.3, 0.12, 0.03],
                                       "min_seen_sources": [1, 1, 0, 0]}
    assert "heldout" not in meta and meta["heldout_before_bundling"] == {"hololens": 0.02}
    ops = {n.op_type for n in onnx.load(str(tmp_path / "windowed" / "stage1.onnx")).graph.node}
    assert {"ArgMax", "Log", "Exp"} <= ops  # the window and the log-depth planes are in the graph
    later = {n.op_type for n in onnx.load(str(tmp_path / "windowed" / "stage3.onnx")).graph.node}
    # the seen count's "inside the image" test is the only LessOrEqual: in stage 2, not in stage 3
    assert "ArgMax" not in later and "LessOrEqual" not in later
    assert "LessOrEqual" in {n.op_type for n in onnx.load(str(tmp_path / "windowed" / "stage2.onnx")).graph.node}
    backend = OnnxBackend(tmp_path / "windowed")
    assert backend.config.regression_window == (2, 0, 0, 0) and backend.config.initial_spacing == "log_depth"
    assert backend.config.min_seen_sources == (1, 1, 0, 0) and backend.config.later_spacing == "log_depth"

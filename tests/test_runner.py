import json
import shutil

import numpy as np
import pytest

from helpers import cli_without_torch
from supermvs_deploy.errors import DependencyError, ModelContractError
from supermvs_deploy.runner import OnnxBackend, run_chain
from supermvs_export.checkpoint import load_model
from supermvs_deploy.prepare import synthetic_rig
from supermvs_export.torch_backend import TorchBackend


def test_graph_by_graph_and_chain_parity_with_torch(exported):
    onnx_b = OnnxBackend(exported)
    torch_b = TorchBackend(load_model(exported / "model.pt")[0])
    inputs = synthetic_rig(4, 192, 320, seed=9)
    span = inputs[3][1] - inputs[3][0]
    results = {}
    for name, backend in (("onnx", onnx_b), ("torch", torch_b)):
        for whole in (True, False):
            t = {}
            results[name, whole] = run_chain(backend, *inputs, timings=t, whole=whole)
            assert set(t) == ({"features", "chain"} if whole else {"features", "stage1", "samplenet2", "stage2", "samplenet3",
                                                        "stage3", "samplenet4", "stage4"})
    # ONNX whole chain and ONNX pieces against the PyTorch pieces
    for key in (("onnx", True), ("onnx", False), ("torch", True)):
        (d1, c1), (d2, c2) = results[key], results["torch", False]
        err = np.abs(d1 - d2) / span
        assert err.mean() <= 1e-4 and np.percentile(err, 99) <= 1e-3, key
        assert ((c1 > 0.5) == (c2 > 0.5)).mean() >= 0.999, key


def test_tampered_graph_is_refused(exported, tmp_path):
    copy = tmp_path / "m"
    shutil.copytree(exported, copy)
    data = bytearray((copy / "stage3.onnx").read_bytes())
    data[len(data) // 2] ^= 0xFF
    (copy / "stage3.onnx").write_bytes(bytes(data))
    with pytest.raises(ModelContractError, match="stage3.onnx does not match its sha256"):
        OnnxBackend(copy)


def test_manifest_contract_mismatch_is_refused(exported, tmp_path):
    copy = tmp_path / "m"
    shutil.copytree(exported, copy)
    m = json.loads((copy / "manifest.json").read_text())
    m["graphs"]["stage2"]["inputs"][0]["shape"] = ["N", 16, "H4", "W4"]
    (copy / "manifest.json").write_text(json.dumps(m))
    with pytest.raises(ModelContractError, match="differ from the contract"):
        OnnxBackend(copy)
    for hostile in (5, "abc", [1, 2]):  # a traceback before
        m["graphs"]["stage2"]["inputs"] = hostile
        (copy / "manifest.json").write_text(json.dumps(m))
        with pytest.raises(ModelContractError, match="stage2: inputs is not a list of tensors"):
            OnnxBackend(copy)
    (copy / "manifest.json").unlink()
    with pytest.raises(ModelContractError, match="missing manifest"):
        OnnxBackend(copy)


def test_swapped_graph_breaks_the_session_contract(exported, tmp_path):
    """A graph replaced by another piece (with a matching checksum) fails the load-time contract check."""
    from supermvs_deploy.manifest import sha256

    copy = tmp_path / "m"
    shutil.copytree(exported, copy)
    shutil.copyfile(copy / "stage3.onnx", copy / "stage2.onnx")
    m = json.loads((copy / "manifest.json").read_text())
    m["graphs"]["stage2"]["sha256"] = sha256(copy / "stage2.onnx")
    (copy / "manifest.json").write_text(json.dumps(m))
    with pytest.raises(ModelContractError, match="graph stage2 breaks its contract"):
        OnnxBackend(copy)


def test_a_graph_with_nan_weights_or_unparsable_is_refused_by_both_engines(exported, tmp_path):
    """Checksums updated, as a hostile folder would: NaN weights ran, and gave wrong maps (OpenVINO)
    or an index error deep inside ONNX Runtime; an unparsable graph's line named no fault."""
    import onnx
    from onnx import numpy_helper

    from supermvs_deploy.manifest import sha256
    from supermvs_deploy.runner import OpenVinoBackend

    copy = tmp_path / "m"
    shutil.copytree(exported, copy)
    graph = onnx.load(copy / "stage1.onnx")
    init = next(i for i in graph.graph.initializer if numpy_helper.to_array(i).dtype == np.float32
                and numpy_helper.to_array(i).size > 100)
    weights = numpy_helper.to_array(init).copy()
    weights.flat[7] = np.nan
    init.CopyFrom(numpy_helper.from_array(weights, init.name))
    onnx.save(graph, copy / "stage1.onnx")
    m = json.loads((copy / "manifest.json").read_text())
    m["graphs"]["stage1"]["sha256"] = sha256(copy / "stage1.onnx")
    (copy / "manifest.json").write_text(json.dumps(m))
    for backend in (OnnxBackend, OpenVinoBackend):
        with pytest.raises(ModelContractError, match=r"stage1.onnx: non-finite weights in "):
            backend(copy)
    (copy / "stage1.onnx").write_bytes((exported / "stage1.onnx").read_bytes()[:5000])
    m["graphs"]["stage1"]["sha256"] = sha256(copy / "stage1.onnx")
    (copy / "manifest.json").write_text(json.dumps(m))
    with pytest.raises(ModelContractError, match=r"stage1.onnx: OpenVINO cannot read it: [^\n]*[a-z]{4}[^:]*$") as err:
        OpenVinoBackend(copy)
    assert "Exception from" not in str(err.value)


def test_graph_paths_out_of_the_folder_are_refused(exported, tmp_path):
    from supermvs_deploy.manifest import sha256

    copy = tmp_path / "m"
    shutil.copytree(exported, copy)
    m = json.loads((copy / "manifest.json").read_text())
    m["graphs"]["stage2"]["file"] = "../../stage2.onnx"
    (copy / "manifest.json").write_text(json.dumps(m))
    with pytest.raises(ModelContractError, match="not a plain file name"):
        OnnxBackend(copy)
    m["graphs"]["stage2"]["file"] = "stage2.onnx"
    (copy / "manifest.json").write_text(json.dumps(m))
    (tmp_path / "elsewhere.onnx").write_bytes((copy / "stage2.onnx").read_bytes())
    (copy / "stage2.onnx").unlink()
    (copy / "stage2.onnx").symlink_to(tmp_path / "elsewhere.onnx")
    with pytest.raises(ModelContractError, match="symbolic link out of the model folder"):
        OnnxBackend(copy)
    (copy / "stage2.onnx").unlink()
    (copy / "stage2.onnx").mkdir()  # was "missing file"
    with pytest.raises(ModelContractError, match="stage2: not a regular file: stage2.onnx"):
        OnnxBackend(copy)
    m["graphs"]["stage2"]["file"] = 3  # was "missing file 3"
    (copy / "manifest.json").write_text(json.dumps(m))
    with pytest.raises(ModelContractError, match="stage2: file 3 is not a plain file name"):
        OnnxBackend(copy)


def test_a_graph_with_external_data_is_refused(exported, tmp_path):
    """A graph whose weights point at a file outside its folder (a crafted ONNX, matching hash) is never loaded."""
    onnx = pytest.importorskip("onnx")
    from onnx import external_data_helper

    from supermvs_deploy.manifest import sha256

    copy = tmp_path / "m"
    shutil.copytree(exported, copy)
    graph = onnx.load(str(copy / "stage2.onnx"))
    tensor = graph.graph.initializer[0]
    external_data_helper.set_external_data(tensor, location="../../../etc/passwd", offset=0, length=16)
    tensor.data_location = onnx.TensorProto.EXTERNAL
    tensor.ClearField("raw_data")
    (copy / "stage2.onnx").write_bytes(graph.SerializeToString())
    m = json.loads((copy / "manifest.json").read_text())
    m["graphs"]["stage2"]["sha256"] = sha256(copy / "stage2.onnx")
    (copy / "manifest.json").write_text(json.dumps(m))
    with pytest.raises(ModelContractError, match=r"stage2.onnx refers to external data \['../../../etc/passwd'\]"):
        OnnxBackend(copy)


def test_cuda_is_refused_without_provider(exported):
    import onnxruntime as ort

    if "CUDAExecutionProvider" in ort.get_available_providers():
        pytest.skip("this onnxruntime has CUDA: the refusal path cannot be shown here")
    with pytest.raises(DependencyError, match="not falling back"):
        OnnxBackend(exported, device="cuda")


def test_runtime_runs_with_torch_unimportable(exported, synth_scene, tmp_path):
    proc = cli_without_torch("infer", "--scene", synth_scene, "--out", tmp_path / "run", "--model", exported,
                             "--views", "3")
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert len(list((tmp_path / "run" / "depth").glob("*.pfm"))) == 6


def test_a_pieces_seconds_leave_its_compile_out():
    """OpenVINO compiles (or loads from its cache) inside the first run of a shape: that time went into
    the map's seconds, so a resumed run of one map recorded 1.8 s for a 0.16 s map."""
    import time

    from supermvs_deploy.runner import _timed

    class Compiling:
        compile_seconds = 0.0

        def run(self, name, inputs):
            time.sleep(0.2)  # a compile
            self.compile_seconds += 0.2
            time.sleep(0.01)  # the inference
            return {}

    timings = {}
    _timed(Compiling(), timings)("chain", {})
    assert 0.005 < timings["chain"] < 0.1

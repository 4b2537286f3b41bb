import numpy as np
import pytest

from supermvs_deploy.errors import DependencyError
from supermvs_deploy.runner import OnnxBackend, OpenVinoBackend, open_engine, run_chain
from supermvs_deploy.prepare import synthetic_rig


def test_openvino_reads_the_same_graphs_with_fp32_parity(exported):
    inputs = synthetic_rig(4, 128, 256, seed=4)
    a, ca = run_chain(OnnxBackend(exported), *inputs)
    ov = OpenVinoBackend(exported)
    b, cb = run_chain(ov, *inputs)
    err = np.abs(a - b) / (inputs[3][1] - inputs[3][0])
    assert err.mean() < 1e-5 and np.percentile(err, 99) < 1e-4
    assert ((ca > 0.5) == (cb > 0.5)).mean() > 0.999
    assert "OpenVINO" in ov.provider


def test_auto_picks_openvino_on_cpu(exported):
    assert isinstance(open_engine(exported), OpenVinoBackend)
    assert isinstance(open_engine(exported, engine="onnxruntime"), OnnxBackend)


def test_unsupported_precision_is_refused(exported):
    with pytest.raises(DependencyError, match="fp32 only"):
        open_engine(exported, engine="onnxruntime", precision="bf16")
    with pytest.raises(DependencyError, match="not offered"):
        open_engine(exported, engine="openvino", precision="fp16")


def test_openvino_bf16_runs(exported):
    d, c = run_chain(OpenVinoBackend(exported, precision="bf16"), *synthetic_rig(3, 128, 192))
    assert d.shape == (128, 192) and np.isfinite(d).all()

import pytest

from supermvs_deploy.synth import SynthOptions, synthesize


@pytest.fixture(scope="session")
def synth_scene(tmp_path_factory):
    """A small synthetic scene with exact ground truth, shared by the whole session."""
    out = tmp_path_factory.mktemp("synth") / "scene"
    return synthesize(out, SynthOptions(views=6, height=128, width=160, seed=3, gt_spacing=1.0))


@pytest.fixture(scope="session")
def random_checkpoint(tmp_path_factory):
    """A randomly initialised checkpoint (what init-checkpoint writes)."""
    from supermvs_export.checkpoint import init_model, save_checkpoint

    path = tmp_path_factory.mktemp("ckpt") / "model.pt"
    save_checkpoint(path, init_model(seed=0), meta={"kind": "random-init"})
    return path


@pytest.fixture(scope="session")
def exported(random_checkpoint, tmp_path_factory):
    """The random checkpoint exported to ONNX (native sampler), shared by the session."""
    from supermvs_export.onnx_export import export_model

    out = tmp_path_factory.mktemp("onnx") / "model-onnx"
    export_model(random_checkpoint, out, log=lambda m: None)
    return out

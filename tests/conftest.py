import pytest

from supermvs_deploy.synth import SynthOptions, synthesize


@pytest.fixture(scope="session")
def synth_scene(tmp_path_factory):
    """A small synthetic scene with exact ground truth, shared by the whole session."""
    out = tmp_path_factory.mktemp("synth") / "scene"
    return synthesize(out, SynthOptions(views=6, height=128, width=160, seed=3, gt_spacing=1.0))

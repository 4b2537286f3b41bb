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


@pytest.fixture(scope="session")
def photo_scene(tmp_path_factory):
    """A rendered scene textured enough for SIFT: 10 views of 240x320 in DTU-like rows (millimetres)."""
    out = tmp_path_factory.mktemp("photos") / "scene"
    return synthesize(out, SynthOptions(views=10, height=240, width=320, seed=7, gt_spacing=4.0))


@pytest.fixture(scope="session")
def photos(photo_scene, tmp_path_factory):
    """The rendered scene's images alone, plus one photo of noise that overlaps nothing."""
    import shutil

    import numpy as np

    from supermvs_deploy.scene import write_image

    folder = tmp_path_factory.mktemp("photos") / "photos"
    shutil.copytree(photo_scene / "images", folder)
    write_image(folder / "zz_noise.png", np.random.default_rng(0).random((240, 320, 3)))
    return folder


@pytest.fixture(scope="session")
def sfm_workspace(photos, tmp_path_factory):
    """``supermvs sfm`` of :func:`photos`, with its report and warnings."""
    pytest.importorskip("pycolmap")
    from supermvs_deploy.sfm import run_sfm

    warnings = []
    ws = tmp_path_factory.mktemp("sfm") / "ws"
    report = run_sfm(photos, ws, progress=False, warn=warnings.append)
    return ws, report, warnings


@pytest.fixture(scope="session", autouse=True)
def engine_cache(tmp_path_factory):
    """The toolkit's cache (exports, compiled graphs) in the session's temporary folder, not the
    user's ~/.cache (Ray workers started by the tests inherit it)."""
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv("SUPERMVS_CACHE", str(tmp_path_factory.mktemp("cache")))
        yield

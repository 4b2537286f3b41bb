import pytest
import torch

from supermvs_deploy.config import ModelConfig
from supermvs_deploy.errors import OptionsError
from supermvs_export.checkpoint import calibration_inputs, init_model
from supermvs_export.network import SuperMVS
from supermvs_export.profile import count_flops


@pytest.fixture(scope="module")
def model():
    return init_model(seed=0)


@pytest.mark.parametrize("size,views", [((128, 192), 3), ((256, 320), 5)])
def test_forward_gives_full_resolution_finite_maps(model, size, views):
    h, w = size
    inputs = calibration_inputs(batch=1, views=views, height=h, width=w)
    with torch.no_grad():
        depths, confs = model(*inputs)
    assert [tuple(d.shape) for d in depths] == [(1, h // s, w // s) for s in (8, 4, 2, 1)]
    assert confs[-1].shape == (1, h, w)
    for d, c in zip(depths, confs):
        assert torch.isfinite(d).all() and torch.isfinite(c).all()
        assert (d >= 1.0 - 1e-4).all() and (d <= 10.0 + 1e-4).all()  # inside [d_min, d_max]
        assert (c >= 0).all() and (c <= 1 + 1e-5).all()


def test_default_config_is_the_papers():
    cfg = ModelConfig()
    assert cfg.planes == (48, 16, 8, 8) and cfg.ranges == (1.0, 0.38, 0.16, 0.04)
    assert cfg.feature_channels == (64, 32, 16, 8) and cfg.sampling[0] == "uniform"
    assert ModelConfig.from_dict(cfg.to_dict()) == cfg
    assert cfg.regression_window == (0, 0, 0, 0)  # the paper regresses over all planes
    assert "regression_window" not in cfg.to_dict()  # so older toolkits still read such artifacts
    windowed = ModelConfig(regression_window=(2, 0, 0, 0))
    assert ModelConfig.from_dict(windowed.to_dict()) == windowed


def test_uniform_ablation_has_no_samplenet():
    m = SuperMVS(ModelConfig.uniform())
    assert all(h.samplenet is None for h in m.hypotheses)
    assert all(h.samplenet is not None for h in SuperMVS().hypotheses)


@pytest.mark.parametrize("kw,field", [({"planes": (48, 16, 8, 6)}, "planes"), ({"ranges": (1, 0.38, 0.16, 2)}, "ranges"),
                                      ({"sampling": ("nonuniform",) * 4}, "sampling"),
                                      ({"regression_window": (2, 0, 0)}, "regression_window"),
                                      ({"regression_window": (-1, 0, 0, 0)}, "regression_window")])
def test_config_validate_names_field(kw, field):
    with pytest.raises(OptionsError, match=field):
        ModelConfig(**kw).validate()


def test_flop_count_per_piece(model):
    report = count_flops(model, 128, 192, 3)
    assert set(report["pieces"]) == {"features", "stage1", "samplenet2", "stage2", "samplenet3", "stage3",
                                     "samplenet4", "stage4"}
    assert report["parameters"] == sum(p.numel() for p in model.parameters())
    assert all(row["gflops"] > 0 for row in report["pieces"].values())
    bigger = count_flops(model, 256, 384, 3)
    assert bigger["gflops"] == pytest.approx(4 * report["gflops"], rel=0.02)  # convs scale with pixels

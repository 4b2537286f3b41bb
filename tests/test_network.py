from dataclasses import replace

import pytest
import torch

from supermvs_deploy.config import ModelConfig
from supermvs_deploy.errors import OptionsError
from supermvs_export.checkpoint import calibration_inputs, init_model
from supermvs_export.network import SuperMVS
from supermvs_export.profile import count_flops, scaled_flops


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



def test_the_first_stages_alone_are_the_whole_cascades_first_stages(model):
    """``stages=N`` (training the first stages alone) runs the same stages as the whole cascade, and no more."""
    inputs = calibration_inputs(batch=1, views=3, height=128, width=192)
    with torch.no_grad():
        whole = model(*inputs, volumes=True)
        first = model(*inputs, volumes=True, stages=2)

    def tensors(depths, confs, vols):
        return [*depths, *confs, *(t for prob_hyp in vols for t in prob_hyp)]

    assert [len(x) for x in first] == [2, 2, 2]
    assert all(torch.equal(a, b) for a, b in zip(tensors(*first), tensors(*(x[:2] for x in whole)), strict=True))

def test_default_config_is_the_papers():
    cfg = ModelConfig()
    assert cfg.planes == (48, 16, 8, 8) and cfg.ranges == (1.0, 0.38, 0.16, 0.04)
    assert cfg.feature_channels == (64, 32, 16, 8) and cfg.sampling[0] == "uniform"
    assert ModelConfig.from_dict(cfg.to_dict()) == cfg
    assert cfg.regression_window == (0, 0, 0, 0)  # the paper regresses over all planes
    assert "regression_window" not in cfg.to_dict()  # so older toolkits still read such artifacts
    assert cfg.initial_spacing == "depth" and "initial_spacing" not in cfg.to_dict()
    assert cfg.later_spacing == "depth" and "later_spacing" not in cfg.to_dict()
    assert cfg.to_dict()["ranges"] == [1.0, 0.38, 0.16, 0.04]  # weightless, but always written
    assert cfg.min_seen_sources == (0, 0, 0, 0) and "min_seen_sources" not in cfg.to_dict()
    changed = ModelConfig(regression_window=(2, 0, 0, 0), initial_spacing="log_depth", later_spacing="log_depth",
                          min_seen_sources=(1, 1, 0, 0))
    assert ModelConfig.from_dict(changed.to_dict()) == changed
    with pytest.raises(OptionsError, match="feature_channels: expected a list, got 'abc'"):  # not 3 characters
        ModelConfig.from_dict({**cfg.to_dict(), "feature_channels": "abc"})


def test_uniform_ablation_has_no_samplenet():
    m = SuperMVS(ModelConfig.uniform())
    assert all(h.samplenet is None for h in m.hypotheses)
    assert all(h.samplenet is not None for h in SuperMVS().hypotheses)


@pytest.mark.parametrize("kw,field", [({"planes": (48, 16, 8, 6)}, "planes"), ({"ranges": (1, 0.38, 0.16, 2)}, "ranges"),
                                      ({"sampling": ("nonuniform",) * 4}, "sampling"),
                                      ({"regression_window": (2, 0, 0)}, "regression_window"),
                                      ({"regression_window": (-1, 0, 0, 0)}, "regression_window"),
                                      ({"initial_spacing": "inverse"}, "initial_spacing"),
                                      ({"later_spacing": "inverse"}, "later_spacing"),
                                      ({"min_seen_sources": (1, 1, 0)}, "min_seen_sources"),
                                      ({"min_seen_sources": (-1, 0, 0, 0)}, "min_seen_sources"),
                                      ({"min_seen_sources": (1.5, 0, 0, 0)}, "min_seen_sources"),
                                      # a file's values: a float or a bool for a count, a width that
                                      # would only allocate without end, a negative channel count
                                      ({"feature_base": 8.5}, "feature_base"), ({"reg_base": True}, "reg_base"),
                                      ({"patch_size": 10**6}, "patch_size"), ({"planes": (48.0, 16, 8, 8)}, "planes"),
                                      # patches that cannot tile a stage: a traceback deep in the network
                                      ({"patch_size": 7}, "patch_size: 7 does not divide 16"),
                                      ({"patch_size": 32}, "patch_size: 32 does not divide 16"),
                                      ({"planes": (48 * 2**20, 16, 8, 8)}, "planes"),
                                      ({"feature_channels": (64, 32, 16, -8)}, "feature_channels"),
                                      ({"feature_channels": ("64", 32, 16, 8)}, "feature_channels"),
                                      ({"ranges": ("1", 0.38, 0.16, 0.04)}, "ranges"),
                                      ({"confidence_planes": 2.5}, "confidence_planes")])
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
    # model-info's count: one pass at 128x128 scaled, exact, so a huge size allocates nothing
    scaled = scaled_flops(model, 256, 384, 3)
    assert scaled["parameters"] == bigger["parameters"] and scaled["gflops"] == pytest.approx(bigger["gflops"], rel=1e-9)
    assert all(scaled["pieces"][p]["gflops"] == pytest.approx(v["gflops"], rel=1e-9) for p, v in bigger["pieces"].items())


@pytest.mark.parametrize("unit", [1.0, 1000.0])
def test_log_depth_planes_step_by_one_ratio_over_the_range(unit):
    """Stage 1 in log depth: increasing planes inside the range whose neighbours keep one depth
    ratio (each plane step is the same share of the depth), the same in metres as in millimetres;
    a range that starts at 0 starts at the floor instead."""
    from supermvs_export.network import initial_hypotheses

    cfg = ModelConfig(initial_spacing="log_depth")
    ref = torch.zeros(2, 8, 3, 5)
    dmin, dmax = torch.tensor([0.5, 0.0]) * unit, torch.tensor([7.0, 4.0]) * unit
    hyp = initial_hypotheses(ref, cfg, dmin, dmax)
    assert hyp.shape == (2, 48, 3, 5) and torch.equal(hyp[..., :1, :1].expand_as(hyp), hyp)
    planes = hyp[0, :, 0, 0].double()
    ratio = planes[1:] / planes[:-1]
    assert torch.allclose(ratio, ratio[0], rtol=1e-5) and ratio[0] > 1
    assert planes[0] > 0.5 * unit and planes[-1] < 7.0 * unit
    assert torch.allclose(planes[0] * planes[-1], torch.tensor(0.5 * 7.0 * unit * unit, dtype=torch.float64),
                          rtol=1e-4)  # symmetric about the range's geometric middle
    floor = 1e-4 * 4.0 * unit
    assert hyp[1].min() > floor and hyp[1].max() < 4.0 * unit
    uniform = initial_hypotheses(ref, ModelConfig(), dmin, dmax)[0, :, 0, 0]
    assert planes[1] - planes[0] < (uniform[1] - uniform[0]) / 4  # finer near the front (0.029 vs 0.135)
    # bf16 features (training's autocast) leave the planes in the range's precision
    assert torch.equal(initial_hypotheses(ref.bfloat16(), cfg, dmin, dmax), hyp)



@pytest.mark.parametrize("sampling", ["nonuniform", "uniform"])
def test_log_depth_spans_follow_the_previous_depth(sampling):
    """Later stages in log depth: each pixel's hypotheses span the same share of its depth, so a pixel
    twice as deep gets a span twice as wide, in any unit; in depth the span is one share of the range
    everywhere. Both centred on the previous depth, with the same weights."""
    from supermvs_export.hypotheses import log_depth_extent
    from supermvs_export.network import HypothesisNet

    torch.manual_seed(0)
    cfg = ModelConfig() if sampling == "nonuniform" else ModelConfig.uniform()
    in_depth = HypothesisNet(cfg, 1).eval()
    in_log = HypothesisNet(replace(cfg, later_spacing="log_depth"), 1).eval()
    in_log.load_state_dict(in_depth.state_dict())
    for unit in (1.0, 1000.0):
        dmin, dmax = torch.tensor([0.5 * unit]), torch.tensor([7.0 * unit])
        depth = torch.full((1, 4, 8), 2.0 * unit)  # stage 1's depth: 2 on the left half, 4 on the right
        depth[:, :, 4:] = 4.0 * unit  # (no plane reaches the floor: the ratio below is of whole spans)
        cost = torch.softmax(torch.randn(1, cfg.planes[0], 4, 8), 1)
        image = torch.rand(1, 3, 32, 64)
        with torch.no_grad():
            spans_log = in_log(cost, depth, image, dmin, dmax)
            spans_depth = in_depth(cost, depth, image, dmin, dmax)
        width_log = (spans_log[0, -1] - spans_log[0, 0])
        width_depth = (spans_depth[0, -1] - spans_depth[0, 0])
        near, far = (slice(None), slice(0, 6)), (slice(None), slice(10, 16))  # away from the step
        share = cfg.ranges[1] * float(log_depth_extent(dmin, dmax)[1])
        if sampling == "uniform":  # planes at the cell centres of the span: D - 1 of D cells apart
            d = cfg.planes[1]
            assert torch.allclose(width_log[near], torch.tensor(2 * share * unit * (d - 1) / d), rtol=1e-4)
            assert torch.allclose(width_log[far], torch.tensor(4 * share * unit * (d - 1) / d), rtol=1e-4)
            assert torch.allclose(width_depth, torch.tensor(cfg.ranges[1] * 6.5 * unit * (d - 1) / d), rtol=1e-4)
        ratio = (width_log / width_depth).double()
        assert torch.allclose(ratio[far], 2 * ratio[near], rtol=1e-4)  # same SampleNet shares, twice the span
        mid = cfg.planes[1] // 2
        centre = 0.5 * (spans_log[0, mid - 1] + spans_log[0, mid])
        assert torch.allclose(centre[near], torch.tensor(2.0 * unit), rtol=1e-4)

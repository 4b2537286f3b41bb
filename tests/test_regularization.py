import torch

from supermvs_export.regularization import CostRegNet, photometric_confidence, regress_depth, sample_cost


def test_sample_cost_is_a_distribution_and_matches_formula():
    prob = torch.tensor([0.1, 0.2, 0.3, 0.4]).view(1, 4, 1, 1)
    hyp = torch.tensor([1.0, 2.0, 3.0, 4.0]).view(1, 4, 1, 1)
    depth = regress_depth(prob, hyp)
    assert float(depth) == 3.0
    spacing = torch.tensor([0.5])
    ds = sample_cost(prob, hyp, depth, spacing)
    torch.testing.assert_close(ds.sum(1), torch.ones(1, 1, 1))
    by_hand = torch.softmax(torch.sqrt(((hyp - 3.0) / 0.5) ** 2 * prob), 1)  # SPEC's dS, spread in planes
    torch.testing.assert_close(ds, by_hand, atol=1e-6, rtol=1e-6)


def test_confidence_is_mass_near_expected_plane():
    prob = torch.zeros(1, 8, 1, 2)
    prob[0, 3, 0, 0] = 1.0  # certain
    prob[0, :, 0, 1] = 1 / 8  # uniform: expected index 3.5 -> planes 2..5
    conf = photometric_confidence(prob, 4)
    torch.testing.assert_close(conf, torch.tensor([[[1.0, 0.5]]]))


def test_costregnet_shape():
    net = CostRegNet(4, base=4).eval()
    out = net(torch.randn(1, 4, 8, 16, 24))
    assert out.shape == (1, 8, 16, 24)


def test_windowed_regression_follows_the_most_probable_surface():
    """Mass split between two distant surfaces: the full expectation lands between them, the
    windowed one on the likelier surface; a window wider than the planes is the full expectation."""
    hyp = torch.arange(1.0, 17.0).view(1, 16, 1, 1)
    prob = torch.zeros(1, 16, 1, 1)
    prob[0, [2, 3, 4], 0, 0] = torch.tensor([0.1, 0.4, 0.1])  # surface near plane 3 (depth 4)
    prob[0, [11, 12], 0, 0] = torch.tensor([0.3, 0.1])       # a weaker one near plane 11
    assert 6.0 < float(regress_depth(prob, hyp)) < 9.0
    torch.testing.assert_close(regress_depth(prob, hyp, 2), torch.tensor([[[4.0]]]))
    torch.testing.assert_close(regress_depth(prob, hyp, 16), regress_depth(prob, hyp))
    prob.requires_grad_(True)
    regress_depth(prob, hyp, 2).sum().backward()
    assert prob.grad[0, 2].abs() > 0 and prob.grad[0, 11].abs() == 0  # only the window is trained

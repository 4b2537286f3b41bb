import torch

from supermvs_export.hypotheses import place_hypotheses, uniform_hypotheses


def _shares(d, seed=0):
    g = torch.Generator().manual_seed(seed)
    return torch.softmax(torch.randn(2, d, 3, 4, generator=g) * 2, 1)


def test_non_uniform_planes_follow_spec():
    d = 16
    prob = _shares(d)
    center = torch.full((2, 3, 4), 50.0)
    span = torch.tensor([38.0, 3.8])
    hyp = place_hypotheses(prob, center, span, torch.zeros(2))
    gaps = hyp[:, 1:] - hyp[:, :-1]
    assert (gaps > 0).all()  # increasing
    torch.testing.assert_close(gaps, prob[:, 1:] * span.view(2, 1, 1, 1))  # interval j is P_j * span
    # intervals add up to the span: first interval + plane extent
    total = prob[:, 0] * span.view(2, 1, 1) + hyp[:, -1] - hyp[:, 0]
    torch.testing.assert_close(total, span.view(2, 1, 1).expand(2, 3, 4))
    # previous depth midway between the two middle planes
    torch.testing.assert_close(0.5 * (hyp[:, d // 2 - 1] + hyp[:, d // 2]), center)


def test_uniform_planes_symmetric_about_center():
    center = torch.tensor([[[10.0, 20.0]]])
    hyp = uniform_hypotheses(center, 8, torch.tensor([4.0]), torch.zeros(1))
    gaps = hyp[:, 1:] - hyp[:, :-1]
    torch.testing.assert_close(gaps, torch.full_like(gaps, 0.5))  # span / D
    torch.testing.assert_close(hyp.mean(1), center)
    torch.testing.assert_close(hyp[:, 0] + hyp[:, -1], 2 * center)


def test_hypotheses_stay_positive():
    hyp = uniform_hypotheses(torch.full((1, 2, 2), 0.1), 8, torch.tensor([4.0]), torch.tensor([0.01]))
    assert (hyp >= 0.01).all()

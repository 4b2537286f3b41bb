import torch

from supermvs_export.cost_volume import cost_volume, planes_per_chunk, variance_volume
from supermvs_export.warping import warp_sources


def test_variance_matches_torch_var():
    g = torch.Generator().manual_seed(0)
    ref = torch.randn(2, 4, 5, 6, generator=g)
    warped = torch.randn(2, 3, 4, 7, 5, 6, generator=g)
    allv = torch.cat([ref[:, None, :, None].expand(2, 1, 4, 7, 5, 6), warped], 1)
    torch.testing.assert_close(variance_volume(ref, warped), allv.var(1, unbiased=False), atol=1e-5, rtol=1e-5)


def test_chunked_volume_equals_all_planes_at_once():
    g = torch.Generator().manual_seed(1)
    b, v, c, d, h, w = 1, 3, 4, 8, 12, 20
    ref = torch.randn(b, c, h, w, generator=g)
    src = torch.randn(b, v, c, h, w, generator=g)
    proj = torch.eye(4).repeat(b, v, 1, 1)
    proj[:, :, 0, 3] = torch.tensor([0.5, -1.0, 2.0])       # sideways baselines, one per source
    kinv = torch.tensor([[0.1, 0, -1.0], [0, 0.12, -0.7], [0, 0, 1.0]])[None]
    hyp = torch.linspace(2.0, 5.0, d).view(1, d, 1, 1).expand(b, d, h, w) + 0.1 * torch.rand(b, d, h, w, generator=g)
    whole = variance_volume(ref, warp_sources(src, proj, kinv, hyp))
    for chunk in (1, 3, 8):  # 3 leaves a ragged last chunk
        for sampler in ("native", "gather"):
            torch.testing.assert_close(cost_volume(ref, src, proj, kinv, hyp, chunk, sampler), whole,
                                       atol=1e-5, rtol=1e-5)


def test_chunk_sizes_follow_the_stage_resolution():
    # the default network: 64/32/16/8 channels at H/8, H/4, H/2, H
    assert [planes_per_chunk(c, s) for c, s in ((64, 8), (32, 4), (16, 2), (8, 1))] == [8, 4, 2, 1]

import torch

from supermvs_export.cost_volume import cost_volume, planes_per_chunk, seen_by_sources, variance_volume
from supermvs_export.warping import source_grid, warp_sources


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


def test_variance_over_the_sources_that_see_each_sample():
    g = torch.Generator().manual_seed(2)
    ref = torch.randn(1, 3, 4, 5, generator=g)
    seen = torch.rand(1, 4, 6, 4, 5, generator=g) > 0.4               # (B, V, D, h, w)
    warped = torch.randn(1, 4, 3, 6, 4, 5, generator=g) * seen.unsqueeze(2)  # unseen samples are zero
    for k in (1, 2):
        got = variance_volume(ref, warped, seen, k)
        for d in range(6):
            for y in range(4):
                for x in range(5):
                    used = [v for v in range(4) if seen[0, v, d, y, x]]
                    views = [ref[0, :, y, x]] + [warped[0, v, :, d, y, x] for v in (used if len(used) >= k else range(4))]
                    want = torch.stack(views).var(0, unbiased=False)
                    torch.testing.assert_close(got[0, :, d, y, x], want, atol=1e-5, rtol=1e-5)
    torch.testing.assert_close(variance_volume(ref, warped, seen, 0), variance_volume(ref, warped))


def test_a_source_that_sees_nothing_leaves_the_seen_variance_unchanged():
    g = torch.Generator().manual_seed(3)
    b, c, d, h, w = 1, 4, 8, 12, 20
    ref = torch.randn(b, c, h, w, generator=g)
    src = torch.randn(b, 2, c, h, w, generator=g)
    kinv = torch.tensor([[0.1, 0, -1.0], [0, 0.12, -0.7], [0, 0, 1.0]])[None]
    proj = torch.eye(4).repeat(b, 3, 1, 1)
    proj[:, :, 0, 3] = torch.tensor([0.3, -0.4, 0.0])
    proj[:, 2, 2, 3] = -50.0                                # the third source: everything lies behind it
    hyp = torch.linspace(2.0, 5.0, d).view(1, d, 1, 1).expand(b, d, h, w).contiguous()
    assert not seen_by_sources(source_grid(proj[:, 2:], kinv, hyp, h, w)).any()
    three = torch.cat([src, torch.randn(b, 1, c, h, w, generator=g)], 1)
    # wherever another source sees the sample (elsewhere all views count, as in the paper)
    some = seen_by_sources(source_grid(proj[:, :2], kinv, hyp, h, w)).any(1).unsqueeze(1).expand(b, c, d, h, w)
    assert 0.2 < some.float().mean() < 1
    torch.testing.assert_close(cost_volume(ref, three, proj, kinv, hyp, 3, min_seen=1)[some],
                               cost_volume(ref, src, proj[:, :2], kinv, hyp, 3, min_seen=1)[some], atol=1e-5, rtol=1e-5)
    # the paper's variance counts it as a zero
    assert not torch.allclose(cost_volume(ref, three, proj, kinv, hyp, 3), cost_volume(ref, src, proj[:, :2], kinv, hyp, 3))


def test_seen_means_inside_the_source_image():
    # grid units: -1 and 1 are the centres of the first and last pixels; -2 marks points behind the camera
    grid = torch.tensor([[0.0, 0.0], [1.0, -1.0], [1.01, 0.0], [0.0, -1.2], [-2.0, -2.0]]).view(1, 1, 1, 1, 5, 2)
    assert seen_by_sources(grid).flatten().tolist() == [True, True, False, False, False]

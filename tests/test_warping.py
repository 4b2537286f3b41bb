import numpy as np
import torch

from supermvs_deploy.formats import read_pfm
from supermvs_deploy.prepare import stage_projections
from supermvs_deploy.scene import read_image, read_scene
from supermvs_export.warping import warp_sources


def _inputs(scene_dir, stage):
    scene = read_scene(scene_dir)
    ids = [0] + scene.sources(0, 3)
    cams = [scene.views[i].camera for i in ids]
    proj, kinv = stage_projections(cams[0], cams[1:])
    imgs = torch.from_numpy(np.stack([read_image(scene.views[i].image_path) for i in ids])).permute(0, 3, 1, 2)
    depth = torch.from_numpy(read_pfm(scene_dir / "depth_gt" / "00000000.pfm"))[None, None]
    return imgs, torch.from_numpy(proj[None, stage]), torch.from_numpy(kinv[None, stage]), depth


def test_warping_with_true_depth_reproduces_the_reference(synth_scene):
    imgs, proj, kinv, depth = _inputs(synth_scene, stage=3)  # full resolution
    hyp = torch.cat([depth, depth * 1.04, depth * 0.96], 1)  # the truth and two wrong depths
    warped = warp_sources(imgs[None, 1:], proj, kinv, hyp)[0]  # (V, 3, D, h, w)
    err = (warped - imgs[0][None, :, None]).abs().mean(1)     # (V, D, h, w)
    seen = (depth[0, 0] > 0) & (warped[:, :, 0].abs().sum(1) > 0)  # inside each source
    for v in range(warped.shape[0]):
        right = err[v, 0][seen[v]].median()
        for wrong in (err[v, 1][seen[v]].median(), err[v, 2][seen[v]].median()):
            assert right < 0.045 and right < 0.75 * wrong, (v, float(right), float(wrong))


def test_samplers_agree():
    g = torch.Generator().manual_seed(0)
    src = torch.rand(2, 3, 5, 12, 20, generator=g)
    proj = torch.eye(4).repeat(2, 3, 1, 1)
    proj[:, :, 0, 3] = torch.linspace(-30, 30, 6).view(2, 3)  # sideways shifts: some samples fall outside
    proj[:, :, 1, 3] = 4.0
    kinv = torch.eye(3).repeat(2, 1, 1)
    hyp = torch.rand(2, 4, 12, 20, generator=g) * 8 + 1
    a = warp_sources(src, proj, kinv, hyp, "native")
    b = warp_sources(src, proj, kinv, hyp, "gather")
    assert a.shape == (2, 3, 5, 4, 12, 20)
    assert (a == 0).any() and (a != 0).any()
    torch.testing.assert_close(a, b, atol=1e-5, rtol=0)


def test_points_behind_the_source_sample_zero():
    src = torch.ones(1, 1, 2, 8, 8)
    proj = torch.eye(4).view(1, 1, 4, 4).clone()
    proj[0, 0, 2, 2] = -1.0  # the source looks the other way
    for sampler in ("native", "gather"):
        out = warp_sources(src, proj, torch.eye(3)[None], torch.full((1, 2, 8, 8), 3.0), sampler)
        assert (out == 0).all(), sampler


def test_exported_warp_makes_no_per_hypothesis_constants(tmp_path):
    """The grid of each plane chunk exports without ConstantOfShape: an engine that fixes the input
    shapes folds each one into a dense constant (the warp once held 660 MB of them at 1152x1600)."""
    import onnx

    from supermvs_export.warping import rays_to_grid, source_rays

    class Grid(torch.nn.Module):
        def forward(self, xy, z, t_xy, t_z, hyp):
            return rays_to_grid((xy, z, t_xy, t_z), hyp)

    g = torch.Generator().manual_seed(0)
    hyp = torch.rand(1, 3, 12, 20, generator=g) + 1
    args = (*source_rays(torch.eye(4).repeat(1, 2, 1, 1), torch.eye(3)[None], 12, 20, 12, 20), hyp)
    path = tmp_path / "grid.onnx"
    torch.onnx.export(Grid(), args, str(path), input_names=["xy", "z", "t_xy", "t_z", "hyp"], opset_version=17,
                      dynamic_axes={"xy": {3: "n"}, "z": {3: "n"}, "hyp": {1: "d", 2: "h", 3: "w"}}, dynamo=False)
    ops = {n.op_type for n in onnx.load(str(path)).graph.node}
    assert "Where" in ops and "ConstantOfShape" not in ops

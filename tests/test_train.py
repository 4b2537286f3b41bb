"""tools/train.py: real-data loaders, crops that follow the reference, the loss terms, a few training steps."""

import argparse
import json
import shutil
from pathlib import Path

import cv2
import numpy as np
import pytest
import torch

import train
from supermvs_deploy.errors import SceneError
from supermvs_deploy.formats import read_pfm, write_pfm
from supermvs_deploy.geometry import project_points
from supermvs_deploy.scene import read_mask
from supermvs_deploy.synth import SynthOptions, synthesize


@pytest.fixture(scope="module")
def real_like_scene(tmp_path_factory):
    """A scene stored like the real training data: JPEG images, 16-bit PNG depth in millimetres
    (the scene in metres), object masks."""
    src = synthesize(tmp_path_factory.mktemp("s") / "m", SynthOptions(views=5, height=192, width=256, seed=8,
                                                                       scale=0.001, gt_spacing=4.0))
    root = tmp_path_factory.mktemp("real") / "scene"
    shutil.copytree(src / "cams", root / "cams")
    shutil.copy(src / "pair.txt", root / "pair.txt")
    for sub in ("images", "depth_gt", "masks"):
        (root / sub).mkdir(parents=True)
    for p in sorted((src / "images").glob("*.png")):
        cv2.imwrite(str(root / "images" / f"{p.stem}.jpg"), cv2.imread(str(p)), [cv2.IMWRITE_JPEG_QUALITY, 95])
        depth = read_pfm(src / "depth_gt" / f"{p.stem}.pfm")
        cv2.imwrite(str(root / "depth_gt" / f"{p.stem}.png"), np.round(depth * 1000).astype(np.uint16))
        cv2.imwrite(str(root / "masks" / f"{p.stem}.png"), ((depth > 0) * 255).astype(np.uint8))
    return src, root


def test_png_depth_reads_in_metres_and_pfm_nan_is_unknown(real_like_scene, tmp_path):
    src, root = real_like_scene
    exact = read_pfm(src / "depth_gt" / "00000001.pfm")
    got = train.read_depth_map(root / "depth_gt" / "00000001.png")
    assert got.dtype == np.float32 and got.shape == exact.shape
    np.testing.assert_array_equal(got > 0, exact > 0)
    assert np.abs(got - exact)[exact > 0].max() <= 0.0005 + 1e-6  # half a millimetre: the PNG's rounding
    bad = exact.copy()
    bad[0, :5] = np.nan
    write_pfm(tmp_path / "d.pfm", bad)
    assert (train.read_depth_map(tmp_path / "d.pfm")[0, :5] == 0).all()
    with pytest.raises(SceneError, match="00000001.png: unreadable .missing, truncated. or not a one-channel 16-bit"):
        train.read_depth_map(root / "masks" / "00000001.png")  # 8-bit: not a depth map


def test_real_source_samples_match_their_cameras(real_like_scene):
    src, root = real_like_scene
    source = train.RealSource([(root, root / "depth_gt", ".png")], scales=(0.6, 1.0))
    inputs, gt, no_surface = source.sample(0, np.random.default_rng(3), (64, 128), 4)
    images, proj, kinv, dmin, dmax = inputs
    assert images.shape == (1, 4, 3, 64, 128) and proj.shape == (1, 4, 3, 4, 4) and gt.shape == (1, 64, 128)
    assert 0 <= float(images.min()) and float(images.max()) <= 1
    valid = gt > 0
    assert valid.float().mean() > 0.3 and not no_surface.any()  # real data: no pixel is known to be empty
    assert float(dmin) < float(gt[valid].min()) and float(gt.max()) < float(dmax)


def test_sequence_sources_step_by_the_stride_within_the_split(real_like_scene):
    """Along a sequence: nearest multiples of the stride first, alternating sides, padded by the
    nearest; a sample draws its sources from its own split's frames, never from the others."""
    ids = [10, 11, 12, 13, 14, 15, 16]
    assert train.sequence_views(ids, 13, 5, 1) == [13, 12, 14, 11, 15]
    assert train.sequence_views(ids, 13, 5, 3) == [13, 10, 16, 10, 10]
    assert train.sequence_views(ids, 10, 4, 2) == [10, 12, 14, 16]
    with pytest.raises(ValueError, match="no other frame"):
        train.sequence_views([10], 10, 3, 1)
    src, root = real_like_scene
    allowed = {0, 2, 4}  # the split: strides count its frames, so 1 steps from view 2 to 0 and 4
    source = train.RealSource([(root, root / "depth_gt", ".png")], [allowed], strides=(1,))
    v = source.views(source.entries[0], 2, 3, size=(128, 192), stride=1)
    seen = [source.entries[0][0].views[i].camera for i in (2, 0, 4)]
    for cam, want in zip(v.cams, seen):  # the cameras of views 2, 0 and 4 (prepared to the same size)
        np.testing.assert_allclose(cam.extrinsic, want.extrinsic)
    inputs, gt, _ = source.sample(0, np.random.default_rng(1), (64, 128), 3)
    assert inputs[0].shape[1] == 3 and (gt > 0).any()


def test_masked_scenes_mark_the_backdrop_away_from_the_object(real_like_scene):
    """With object masks, pixels well outside the mask are no_surface; the margin around the object
    is not, and no labelled pixel is ever backdrop."""
    src, root = real_like_scene
    mask = read_mask(root / "masks" / "00000001.png")
    back = train.mask_to_backdrop(mask, margin=0.03)
    r = int(round(0.03 * mask.shape[1]))
    near = cv2.dilate(mask.astype(np.uint8), np.ones((2 * r + 1, 2 * r + 1), np.uint8)) > 0
    assert not (back & mask).any() and back.any() and back.mean() < (~mask).mean()
    assert (back | near).all()  # everything beyond a square dilation of the margin is backdrop
    source = train.RealSource([(root, root / "depth_gt", ".png", root / "masks")], scales=(0.6, 1.0))
    for seed in range(4):
        _, gt, no_surface = source.sample(0, np.random.default_rng(seed), (64, 128), 4)
        assert not (no_surface & (gt > 0)).any()
    v = source.views(source.entries[0], 1, 4, size=(128, 192))
    assert v.no_surface.shape == v.gt.shape == (128, 192) and not (v.no_surface & (v.gt > 0)).any()
    narrow = train.RealSource([(root, root / "depth_gt", ".png", root / "masks")], margin=0.005)
    w = narrow.views(narrow.entries[0], 1, 4, size=(128, 192))
    assert (w.no_surface >= v.no_surface).all() and w.no_surface.sum() > v.no_surface.sum()  # nearer the object


def test_crops_keep_the_geometry():
    """Every view cropped to one window: ground truth back-projected from the reference crop lands,
    in each source crop, where the source's own depth says the surface is."""
    from supermvs_deploy.geometry import depth_to_points, sample_bilinear

    scene = train.render(SynthOptions(views=5, height=256, width=320, seed=21))
    v = train.synth_views(scene, 0, 5)
    c = train.crop_views(v, (128, 192), np.random.default_rng(3))
    assert c.images.shape == (5, 128, 192, 3) and c.gt.shape == (128, 192) and c.no_surface.shape == (128, 192)
    ids = train.pick_views(scene.pairs, 0, 5)
    pts = depth_to_points(c.gt, c.cams[0].intrinsic, c.cams[0].extrinsic)[c.gt > 0]
    for j, cam in enumerate(c.cams[1:], 1):
        uv, z = project_points(pts, cam.intrinsic, cam.extrinsic)
        full = scene.depths[ids[j]]  # the source's uncropped depth, looked up through the crop offset
        left, top = v.cams[j].intrinsic[0, 2] - cam.intrinsic[0, 2], v.cams[j].intrinsic[1, 2] - cam.intrinsic[1, 2]
        ok = (uv[:, 0] + left >= 0) & (uv[:, 0] + left <= 319) & (uv[:, 1] + top >= 0) & (uv[:, 1] + top <= 255)
        seen = sample_bilinear(full, uv[ok, 0] + left, uv[ok, 1] + top)
        agree = np.abs(seen - z[ok]) < 0.01 * z[ok]
        assert agree.mean() > 0.8


def test_synthetic_scenes_hold_the_training_crop():
    """Render sizes come from those a crop fits in; a crop larger than all of them is refused."""
    sizes = {(o.height, o.width) for o in (train.scene_options(seed, holds=(192, 256)) for seed in range(40))}
    assert sizes == {s for s in train.RENDER_SIZES if s[0] >= 192 and s[1] >= 256}
    assert len({(o.height, o.width) for o in (train.scene_options(seed) for seed in range(40))}) == len(train.RENDER_SIZES)
    with pytest.raises(ValueError, match="no render size holds"):
        train.scene_options(0, holds=(1024, 1024))


def test_plane_cross_entropy_prefers_the_right_planes():
    hyp = torch.linspace(1.0, 2.0, 8).view(1, 8, 1, 1).expand(1, 8, 2, 2).contiguous()
    gt = torch.full((1, 2, 2), 1.3)
    gt[0, 1, 1] = 3.0  # beyond the last plane: not scored
    mask = torch.ones(1, 2, 2, dtype=torch.bool)
    right = torch.zeros(1, 8, 2, 2)
    right[:, 2], right[:, 1] = 0.9, 0.1  # gt 1.3 lies between planes 2 (1.286) and 3 (1.429)
    wrong = torch.zeros(1, 8, 2, 2)
    wrong[:, 6] = 1.0
    ce_right, n = train.plane_cross_entropy(right, hyp, gt, mask)
    ce_wrong, _ = train.plane_cross_entropy(wrong, hyp, gt, mask)
    assert n == 3 and float(ce_right) < float(ce_wrong)



def test_a_step_with_an_overflowing_gradient_is_skipped():
    layer = torch.nn.Linear(2, 1)
    torch.nn.init.constant_(layer.weight, 1e-3)
    opt = torch.optim.Adam(layer.parameters(), lr=0.1)
    before = [p.detach().clone() for p in layer.parameters()]
    x = torch.tensor([[3e38, 1.0]])
    loss = layer(x).sum()
    assert torch.isfinite(loss) and not train.optimizer_step(layer, opt, loss)  # its gradient's norm overflows
    assert all(torch.equal(a, b) for a, b in zip(before, layer.parameters())) and not opt.state
    assert not train.optimizer_step(layer, opt, layer(x).sum() * float("nan"))
    assert train.optimizer_step(layer, opt, layer(torch.ones(1, 2)).sum())
    assert all(torch.isfinite(p).all() and not torch.equal(a, p) for a, p in zip(before, layer.parameters()))


def test_few_training_steps_then_resume_from_the_snapshot(tmp_path):
    from supermvs_export.checkpoint import init_model, save_checkpoint

    out, snap, init = tmp_path / "run", tmp_path / "snap.pt", tmp_path / "init.pt"
    # from --init: a fresh start's BatchNorm calibration (a whole scene, half this test's time) has a test below
    save_checkpoint(init, init_model(seed=3, calibrate=False), meta={"kind": "random"})
    common = ["--out", str(out), "--init", str(init), "--mix", "synth=1", "--synth-style", "varied", "--heldout", "synth",
              "--calibration-samples", "1", "--snapshot", str(snap), "--threads", "2",
              "--heldout-size", "128x192"]
    assert train.main(common + ["--steps", "6", "--stop-at", "2", "--eval-every", "2",
                                "--regression-window", "2,0,0,0", "--initial-spacing", "log_depth",
                                "--later-spacing", "log_depth", "--ranges", "1,0.3,0.12,0.03",
                                "--min-seen-sources", "1,0,0,0"]) == 0
    from supermvs_export.checkpoint import load_model

    model, meta = load_model(out / "model.pt")
    assert meta["step"] == 2 and len(meta["heldout"]["synth_median"]) == 4 and meta["heldout_size"] == "128x192"
    assert meta["precision"] == ("bf16" if train.trains_bf16() else "fp32")  # --precision auto, as resolved here
    assert meta["backdrop_margin"] == train.BACKDROP_MARGIN and meta["flat_weight"] == 0.1
    assert all(np.isfinite(meta["heldout"]["synth_median"]))
    assert model.cfg.regression_window == (2, 0, 0, 0)  # the options reach the checkpoint's configuration
    assert model.cfg.initial_spacing == model.cfg.later_spacing == "log_depth"
    assert model.cfg.min_seen_sources == (1, 0, 0, 0) and model.cfg.ranges == (1, 0.3, 0.12, 0.03)
    state = torch.load(snap, weights_only=True)
    assert state["step"] == 2 and all(v.dtype == torch.float16 for v in state["model"].values() if v.is_floating_point())
    with pytest.raises(SystemExit, match="last.pt: trained with --regression-window 2,0,0,0"):
        train.main(common + ["--steps", "6", "--stop-at", "3", "--regression-window", "0,0,0,0"])
    (out / "last.pt").unlink()  # a new session: only the committed snapshot is left
    with pytest.raises(SystemExit, match="snap.pt: trained with --regression-window 2,0,0,0"):
        train.main(common + ["--steps", "6", "--stop-at", "3", "--regression-window", "0,0,0,0"])
    with pytest.raises(SystemExit, match="snap.pt: trained with --initial-spacing log_depth, not depth"):
        train.main(common + ["--steps", "6", "--stop-at", "3", "--initial-spacing", "depth"])
    with pytest.raises(SystemExit, match=r"snap.pt: trained with --ranges 1.0,0.3,0.12,0.03, not 1.0,0.38,0.16,0.04"):
        train.main(common + ["--steps", "6", "--stop-at", "3", "--ranges", "1,0.38,0.16,0.04"])
    with pytest.raises(SystemExit):  # argparse: "--ranges 1,0.3,0.12,2: ranges: stage 4 has 2.0; must be in (0, 1]"
        train.main(common + ["--ranges", "1,0.3,0.12,2"])
    for margin in ("0", "nan", "1.5"):
        with pytest.raises(SystemExit):  # argparse: invalid parse_share value
            train.main(common + ["--backdrop-margin", margin])
    assert train.main(common + ["--steps", "6", "--stop-at", "3", "--eval-every", "100", "--heldout", "none"]) == 0
    log = [json.loads(line) for line in (out / "log.jsonl").read_text().splitlines()]
    assert log[-1]["step"] == 3 and torch.load(out / "last.pt", weights_only=True)["step"] == 3
    resumed = load_model(out / "model.pt")[0].cfg  # resumed with its own options
    assert resumed.regression_window == (2, 0, 0, 0) and resumed.initial_spacing == "log_depth"


def test_a_run_from_init_keeps_its_batchnorm_statistics_unless_told(tmp_path):
    from supermvs_export.checkpoint import init_model, load_model, save_checkpoint

    init = tmp_path / "init.pt"
    save_checkpoint(init, init_model(seed=3), meta={"kind": "random"})

    def stats(path):
        model = load_model(path)[0]
        return torch.cat([b.flatten().float() for n, b in model.named_buffers() if n.endswith(("running_mean", "running_var"))])

    before = stats(init)
    for flag, kept in (([], True), (["--calibrate-batchnorm"], False)):
        out = tmp_path / ("kept" if kept else "calibrated")
        assert train.main(["--out", str(out), "--init", str(init), "--mix", "synth=1", "--heldout", "none",
                           "--calibration-samples", "1", "--threads", "2", "--steps", "1", "--eval-every", "1",
                           "--heldout-size", "128x192"]
                          + flag) == 0
        after = stats(out / "model.pt")  # one step taken: frozen statistics do not follow the crops
        assert torch.allclose(after, before, rtol=1e-3, atol=1e-5) == kept


def test_a_cell_is_backdrop_only_where_all_its_pixels_are():
    """The flat term's cells: one object pixel in an 8x8 cell (a stage-1 cell on a silhouette) keeps it out."""
    no_surface = torch.ones(1, 16, 24, dtype=torch.bool)
    no_surface[0, 9, 3] = False
    cells = train.cells_all(no_surface, 8)
    assert cells.shape == (1, 2, 3) and not cells[0, 1, 0] and int(cells.sum()) == 5
    assert torch.equal(train.cells_all(no_surface, 1), no_surface)


def test_the_halo_ring_lies_outside_the_mask_within_its_width():
    mask = np.zeros((40, 40), bool)
    mask[10:20, 10:20] = True
    ring = train.mask_to_ring(mask, 3)
    assert not (ring & mask).any() and ring[9, 9] and ring[7, 15] and not ring[6, 15] and ring.sum() == 16 * 16 - 100


def test_training_the_first_stage_leaves_the_rest_as_it_was(tmp_path):
    from supermvs_export.checkpoint import init_model, load_model, save_checkpoint

    init, out = tmp_path / "init.pt", tmp_path / "run"
    save_checkpoint(init, init_model(seed=3, calibrate=False), meta={"kind": "random"})
    assert train.main(["--out", str(out), "--init", str(init), "--mix", "synth=1", "--heldout", "none",
                       "--calibration-samples", "1", "--threads", "2", "--steps", "2", "--eval-every", "2",
                       "--heldout-size", "128x192", "--train-stages", "1", "--lr", "1e-2"]) == 0
    before, (model, meta) = load_model(init)[0].state_dict(), load_model(out / "model.pt")
    after = model.state_dict()
    changed = {k for k in before if before[k].is_floating_point() and not torch.equal(before[k], after[k])}
    assert changed and all(k.startswith("stages.0.") for k in changed) and meta["train_stages"] == 1


def test_a_first_stages_run_resumes_only_as_it_was_trained(tmp_path):
    from supermvs_export.checkpoint import init_model, save_checkpoint

    init, out = tmp_path / "init.pt", tmp_path / "run"
    save_checkpoint(init, init_model(seed=3, calibrate=False), meta={"kind": "random"})
    common = ["--out", str(out), "--init", str(init), "--mix", "synth=1", "--heldout", "none", "--threads", "2",
              "--calibration-samples", "1", "--heldout-size", "128x192", "--steps", "4", "--eval-every", "100"]
    with pytest.raises(SystemExit, match="--train-stages 2: needs --init and BatchNorm kept"):
        train.main(common + ["--train-stages", "2", "--batchnorm", "batch"])
    assert train.main(common + ["--train-stages", "1", "--stop-at", "1"]) == 0
    with pytest.raises(SystemExit, match="last.pt: trained with --train-stages 1, not 4"):
        train.main(common + ["--train-stages", "4", "--stop-at", "2"])
    assert train.main(common + ["--stop-at", "2"]) == 0  # the option left out: the run's own
    assert torch.load(out / "last.pt", weights_only=True)["train_stages"] == 1
    # the data and optimisation are the run's too: another --lr, --size or --mix was taken without a word
    for option, value, was in (("--lr", "0.5", "0.001"), ("--size", "64x64", "128x192"),
                               ("--mix", "hololens=1", "synth=1")):
        with pytest.raises(SystemExit, match=f"last.pt: trained with {option} {was}, not "):
            train.main(common + [option, value, "--stop-at", "3"])


def test_heldout_sets_are_named_or_none():
    assert train.parse_heldout("synth,dtu") == ("synth", "dtu") and train.parse_heldout("none") == ("none",)
    with pytest.raises(argparse.ArgumentTypeError, match="unknown sets holo, syn"):
        train.parse_heldout("syn,holo")


def test_a_run_killed_while_publishing_publishes_that_step_again(tmp_path, monkeypatch):
    """The checkpoint of a step that is also an evaluation was saved before the evaluation: killed in
    it, the resumed run went on from that step, and its model_stepN.pt and log line were never made."""
    from supermvs_export.checkpoint import init_model, save_checkpoint

    init, out = tmp_path / "init.pt", tmp_path / "run"
    save_checkpoint(init, init_model(seed=3, calibrate=False), meta={"kind": "random"})
    common = ["--out", str(out), "--init", str(init), "--mix", "hololens=1", "--heldout", "none", "--threads", "2",
              "--calibration-samples", "1", "--size", "64x64", "--views", "3", "--steps", "200",
              "--eval-every", "100", "--train-stages", "1", "--stop-at", "101"]
    real = train.evaluate

    def killed(model, sets):
        raise KeyboardInterrupt  # as a kill stops it, in the middle of the evaluation

    monkeypatch.setattr(train, "evaluate", killed)
    with pytest.raises(KeyboardInterrupt):
        train.main(common)
    monkeypatch.setattr(train, "evaluate", real)
    assert train.main(common) == 0
    assert (out / "model_step100.pt").is_file() and (out / "model_step101.pt").is_file()
    assert torch.load(out / "last.pt", weights_only=True)["step"] == 101


def test_the_synthetic_pool_draws_the_same_scenes_after_a_resume(monkeypatch):
    """A fresh process's pool held only the scenes it had rendered: for ~240 steps a resumed run drew
    from a few scenes where an unbroken one draws from the last POOL."""
    from types import SimpleNamespace

    monkeypatch.setattr(train, "synth_views", lambda scene, ref, views: scene)
    monkeypatch.setattr(train, "training_sample", lambda scene, crop, rng, jpeg: scene.index)

    class Named(train.SynthSource):
        def scene(self, index, crop):
            return SimpleNamespace(index=index, pairs={0: [(1, 1.0)]})

    def drawn(source, steps):
        return [source.sample(step, np.random.default_rng([1, step]), (64, 64), 3) for step in steps]

    unbroken = drawn(Named(1, "varied", ()), range(400))[300:]
    resumed = drawn(Named(1, "varied", ()), range(300, 400))
    assert resumed == unbroken and len(set(unbroken)) > 12  # drawn across the pool, not from one scene


def test_textures_never_come_from_held_out_frames_or_scans():
    files = train.texture_files()
    _, held_out = train.holo_split()
    assert files and not any(train.DTU_VAL_SCAN in f for f in files)
    assert not any("hololens-000-train" in f and int(Path(f).stem) in held_out for f in files)


def test_sizes_and_mixes_are_checked_by_argparse():
    for text, fault in (("96x100", "both sides must be positive multiples of 64"), ("abc", "expected HxW"),
                        ("0x64", "positive multiples")):
        with pytest.raises(argparse.ArgumentTypeError, match=fault):
            train.parse_hw(text)
    for text in ("synth=-1,hololens=2", "synth=0", "synth=nan"):
        with pytest.raises(argparse.ArgumentTypeError):
            train.parse_mix(text)
    with pytest.raises(SystemExit):  # a usage line, not a traceback in the forward pass
        train.main(["--out", "x", "--size", "96x160"])

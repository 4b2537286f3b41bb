"""Train the demo model on a stream of synthetic scenes (never on real data).

    python tools/train_demo.py --out train/nus [--uniform] [--steps 6000] [--minutes 150]

The default SuperMVS configuration (or, with --uniform, the paper's all-uniform ablation)
learns from scenes rendered by ``supermvs_deploy.synth`` with varied geometry, textures,
lighting, baselines, focal lengths and units (millimetres, centimetres, metres). Loss: smooth
L1 of each stage's depth against ground truth at that stage's resolution, weights 0.25,
0.5, 1, 2 (the paper's), with depth errors measured in 1/512 of the depth range so the loss
means the same in every unit (for DTU's 510 mm range that is about a millimetre, the
paper's setting). Adam, cosine-decayed learning rate, bf16 autocast on the CPU.

Reproducible and resumable: the data at step t depends only on (seed, t), and
``OUT/last.pt`` holds model, optimizer and step. Held-out scenes (seeds from
HELDOUT_SEED_BASE, never used for training) are evaluated every --eval-every steps;
``OUT/log.jsonl`` gets the loss and the held-out median depth error per stage, and
``OUT/model.pt`` the latest weights in the toolkit's checkpoint format (``OUT/best.pt`` those with the
lowest held-out final-stage error). The saved weights carry BatchNorm statistics recalibrated on
whole training-stream scenes (see ``recalibrate``); ``--recalibrate-only`` redoes that for
``OUT/last.pt`` without training.

Training samples are ``--size`` crops (128x192 by default) of scenes rendered at 128x192 up
to 512x640, so the network meets the pixel scales of full-size images without paying for
full-size steps, and without the bf16 crash seen at larger sizes on this CPU (torch 2.13.0+cpu:
a 256x320 step segfaults in the backward pass inside oneDNN's AMX code; the last primitive
ONEDNN_VERBOSE logs is the backward-data pass of the 3D U-Net's one-channel probability
convolution; 128x192 steps run).
"""

from __future__ import annotations

import argparse
import copy
import json
import math
import sys
import time
from pathlib import Path

import numpy as np
import torch
import torch.nn.functional as F

from supermvs_deploy.config import STAGE_SCALES, ModelConfig
from supermvs_deploy.prepare import stage_projections
from supermvs_deploy.synth import SynthOptions, render
from supermvs_export.checkpoint import calibrate_batchnorm, save_checkpoint
from supermvs_export.network import SuperMVS

STAGE_WEIGHTS = (0.25, 0.5, 1.0, 2.0)
ERROR_UNITS = 512.0           # loss measures depth error in 1/512 of the depth range
TRAIN_SEED_STRIDE = 1_000_000  # scene seeds for training: seed * stride + index
HELDOUT_SEED_BASE = 900_000_000  # held-out scenes; the demo uses DEMO_SEED_BASE and above
POOL = 24
NEW_SCENE_EVERY = 4
CALIBRATION_OFFSET = 500_000  # training-stream scene indices past any run's reach, for BatchNorm statistics


RENDER_SIZES = ((128, 192), (256, 320), (384, 512), (512, 640))  # training crops come from all of these


def scene_options(seed: int, height: int | None = None, width: int | None = None) -> SynthOptions:
    """Options of scene ``seed``; without a size, one of RENDER_SIZES (so pixel scales vary)."""
    r = np.random.default_rng([seed, 17])
    if height is None:
        height, width = RENDER_SIZES[int(r.integers(len(RENDER_SIZES)))]
    return SynthOptions(views=int(r.integers(6, 10)), height=height, width=width, seed=seed,
                        scale=float(r.choice([1.0, 0.01, 0.001])), objects=int(r.integers(3, 9)),
                        azimuth_step=float(r.uniform(5.0, 11.0)))


def make_sample(scene, ref: int, views: int, rng=None, crop: tuple[int, int] | None = None):
    """Network inputs for one reference view: tensors with a batch dimension of 1.

    With ``crop``, every view is cropped to the same random window (intrinsics shifted to match).
    """
    srcs = [s for s, _ in scene.pairs[ref]][: views - 1]
    srcs += [srcs[0]] * (views - 1 - len(srcs))
    ids = [ref] + srcs
    imgs = np.stack([scene.images[i] for i in ids]).astype(np.float32)
    cams = [scene.cameras[i] for i in ids]
    gt = scene.depths[ref]
    if crop is not None and crop != imgs.shape[1:3]:
        top = int(rng.integers(imgs.shape[1] - crop[0] + 1))
        left = int(rng.integers(imgs.shape[2] - crop[1] + 1))
        imgs = imgs[:, top: top + crop[0], left: left + crop[1]]
        gt = gt[top: top + crop[0], left: left + crop[1]]
        cams = [c.cropped(left, top) for c in cams]
    cam = cams[0]
    dmin, dmax = cam.depth_min, cam.depth_max
    if rng is not None:
        # Photometric jitter per view, and depth ranges as loose as users give them.
        imgs = imgs * rng.uniform(0.8, 1.2, size=(len(ids), 1, 1, 1)) + rng.normal(0, 0.01, size=imgs.shape)
        imgs = np.clip(imgs, 0, 1).astype(np.float32)
        span = dmax - dmin
        dmin = max(dmin - rng.uniform(0, 0.3) * span, 0.3 * dmin)
        dmax = dmax + rng.uniform(0, 0.3) * span
    proj, kinv = stage_projections(cam, cams[1:])
    return (torch.from_numpy(np.ascontiguousarray(imgs)).permute(0, 3, 1, 2)[None], torch.from_numpy(proj)[None],
            torch.from_numpy(kinv)[None], torch.tensor([dmin], dtype=torch.float32),
            torch.tensor([dmax], dtype=torch.float32)), torch.from_numpy(np.ascontiguousarray(gt))[None]


def stage_residuals(depths, gt, dmin, dmax):
    """Per stage: ``(error, mask)``, the depth error as a share of the range ``(B, h, w)`` and the
    pixels whose ground truth lies inside the range, at that stage's resolution."""
    rng = (dmax - dmin).view(-1, 1, 1)
    for depth, scale in zip(depths, STAGE_SCALES):
        g = gt[:, ::scale, ::scale]
        yield (depth.float() - g) / rng, (g > dmin.view(-1, 1, 1)) & (g < dmax.view(-1, 1, 1))


def stage_errors(depths, gt, dmin, dmax):
    """Per stage: (loss term, median |error| as a share of the range) over valid pixels."""
    out = []
    for depth, (err, mask) in zip(depths, stage_residuals(depths, gt, dmin, dmax)):
        if mask.sum() == 0:
            out.append((depth.sum() * 0.0, float("nan")))
            continue
        loss = F.smooth_l1_loss(err[mask] * ERROR_UNITS, torch.zeros_like(err[mask]), beta=1.0)
        out.append((loss, float(err[mask].detach().abs().median())))
    return out


def evaluate(model, scenes, views):
    """Median |depth error| / range per stage over the held-out references, in fp32."""
    model.eval()
    per_stage = [[] for _ in STAGE_SCALES]
    with torch.no_grad():
        for scene in scenes:
            for ref in list(scene.pairs)[:2]:
                inputs, gt = make_sample(scene, ref, views)
                depths, _ = model(*inputs)
                for k, (_, med) in enumerate(stage_errors(depths, gt, inputs[3], inputs[4])):
                    per_stage[k].append(med)
    model.train()
    return [float(np.nanmedian(x)) for x in per_stage]


def recalibrate(model, seed: int, scenes: int, views: int):
    """A copy of ``model`` whose BatchNorm statistics are the plain average over ``scenes`` whole
    training-stream scenes (fp32, tight depth ranges, no jitter), in eval mode.

    Training runs on batches of one crop, so BatchNorm normalises with each crop's own statistics,
    while the running averages it keeps for inference follow the last few bf16 crops with
    loosened ranges. Those averages doubled the held-out stage-4 error of the 5,000-step model
    (0.34-0.40 % on held-out scenes, against 0.17 % once recalibrated); deployment uses the recalibrated ones.
    """
    def batches():
        for i in range(scenes):
            scene = render(scene_options(seed * TRAIN_SEED_STRIDE + CALIBRATION_OFFSET + i))
            refs = [r for r in scene.pairs if scene.pairs[r]]
            yield make_sample(scene, refs[i % len(refs)], views)[0]

    model = copy.deepcopy(model)
    calibrate_batchnorm(model, batches())
    return model


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", required=True, type=Path)
    ap.add_argument("--uniform", action="store_true", help="train the all-uniform ablation (US)")
    ap.add_argument("--steps", type=int, default=6000)
    ap.add_argument("--minutes", type=float, default=None, help="stop (resumably) after this much wall time")
    ap.add_argument("--stop-at", type=int, default=None,
                    help="stop (resumably) at this step; the schedule still runs to --steps")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--size", default="128x192", help="training size HxW (multiples of 64)")
    ap.add_argument("--views", type=int, default=5)
    ap.add_argument("--lr", type=float, default=1e-3)
    ap.add_argument("--eval-every", type=int, default=250)
    ap.add_argument("--precision", choices=["bf16", "fp32"], default="bf16")
    ap.add_argument("--threads", type=int, default=None)
    ap.add_argument("--calibration-scenes", type=int, default=24,
                    help="whole scenes averaged for the final BatchNorm statistics (4 at interim evaluations)")
    ap.add_argument("--recalibrate-only", action="store_true",
                    help="recalibrate OUT/last.pt, evaluate and save model.pt without training")
    args = ap.parse_args(argv)
    if args.threads:
        torch.set_num_threads(args.threads)
    h, w = (int(x) for x in args.size.split("x"))
    args.out.mkdir(parents=True, exist_ok=True)

    torch.manual_seed(args.seed)
    cfg = ModelConfig.uniform() if args.uniform else ModelConfig()
    model = SuperMVS(cfg)
    for hyp in model.hypotheses:
        if hyp.samplenet is not None:
            hyp.samplenet.zero_heads()  # start from uniform shares
    opt = torch.optim.Adam(model.parameters(), lr=args.lr)
    step = 0
    last = args.out / "last.pt"
    if last.exists():
        state = torch.load(last, map_location="cpu", weights_only=True)
        model.load_state_dict(state["model"])
        opt.load_state_dict(state["optim"])
        step = int(state["step"])
        print(f"resumed from {last} at step {step}", flush=True)
    model.train()

    heldout = [render(scene_options(HELDOUT_SEED_BASE + i, 512, 640)) for i in range(2)]

    def scene_for(index):
        return render(scene_options(args.seed * TRAIN_SEED_STRIDE + index))

    def publish(model, step, scenes):
        """Recalibrate BatchNorm on ``scenes`` scenes, log held-out errors, save model.pt (best.pt)."""
        final = recalibrate(model, args.seed, scenes, args.views)
        errs = evaluate(final, heldout, args.views)
        rec = {"step": step, "heldout_median_err": [round(e, 5) for e in errs], "calibration_scenes": scenes}
        print(json.dumps(rec), flush=True)
        log.write(json.dumps(rec) + "\n")
        log.flush()
        meta = {"kind": "trained-synthetic", "step": step, "seed": args.seed, "heldout_median_err": errs,
                "size": args.size, "views": args.views, "uniform": args.uniform, "calibration_scenes": scenes}
        save_checkpoint(args.out / "model.pt", final, meta=meta)
        # Keep the checkpoint with the lowest held-out final-stage error as best.pt.
        best_file = args.out / "best.json"
        best = json.loads(best_file.read_text())["err"] if best_file.exists() else float("inf")
        if errs[-1] < best:
            save_checkpoint(args.out / "best.pt", final, meta=meta)
            best_file.write_text(json.dumps({"err": errs[-1], "step": step}) + "\n")

    log = open(args.out / "log.jsonl", "a")
    if args.recalibrate_only:
        if not last.exists():
            sys.exit(f"{last}: no checkpoint to recalibrate")
        publish(model, step, args.calibration_scenes)
        return 0

    first = step // NEW_SCENE_EVERY
    pool = {i: scene_for(i) for i in range(max(0, first - POOL + 1), first + 1)}
    t_start = time.time()
    t_last = time.time()
    if args.stop_at is not None and step >= args.stop_at:
        print(f"already at step {step} (--stop-at {args.stop_at})", flush=True)
        return 0
    while step < args.steps:
        index = step // NEW_SCENE_EVERY
        if index not in pool:
            pool[index] = scene_for(index)
            for old in [i for i in pool if i <= index - POOL]:
                del pool[old]
        rng = np.random.default_rng([args.seed, step])
        keys = sorted(pool)
        scene = pool[keys[int(rng.integers(len(keys)))]]
        refs = [r for r in scene.pairs if scene.pairs[r]]
        inputs, gt = make_sample(scene, refs[int(rng.integers(len(refs)))], args.views, rng, crop=(h, w))
        lr = args.lr * (0.1 + 0.9 * 0.5 * (1 + math.cos(math.pi * step / args.steps)))
        for g in opt.param_groups:
            g["lr"] = lr
        with torch.autocast("cpu", dtype=torch.bfloat16, enabled=args.precision == "bf16"):
            depths, _ = model(*inputs)
        terms = stage_errors(depths, gt, inputs[3], inputs[4])
        loss = sum(wt * t[0] for wt, t in zip(STAGE_WEIGHTS, terms))
        opt.zero_grad(set_to_none=True)
        if torch.isfinite(loss):
            loss.backward()
            torch.nn.utils.clip_grad_norm_(model.parameters(), 5.0)
            opt.step()
        step += 1
        if step % 20 == 0:
            rec = {"step": step, "loss": round(float(loss), 4), "lr": lr,
                   "train_median_err": [round(t[1], 5) for t in terms],
                   "s_per_step": round((time.time() - t_last) / 20, 3)}
            t_last = time.time()
            print(json.dumps(rec), flush=True)
            log.write(json.dumps(rec) + "\n")
            log.flush()
        done = (step >= args.steps or (args.stop_at is not None and step >= args.stop_at)
                or (args.minutes and time.time() - t_start > 60 * args.minutes))
        if step % 100 == 0 or done:
            torch.save({"model": model.state_dict(), "optim": opt.state_dict(), "step": step}, str(last) + ".tmp")
            Path(str(last) + ".tmp").replace(last)
        if step % args.eval_every == 0 or done:
            publish(model, step, args.calibration_scenes if done else 4)
        if done:
            break
    return 0


if __name__ == "__main__":
    sys.exit(main())

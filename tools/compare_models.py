"""Per-stage depth error of checkpoints on the same held-out synthetic scenes (the US/NUS ablation).

    python tools/compare_models.py train/nus/model.pt train/us/model.pt --scenes 4

Scenes are rendered from held-out seeds (``HELDOUT_SEED_BASE + 100`` on, never used in training)
at 512x640 in millimetres; every view is a reference with its 4 best sources. Prints, per
checkpoint and stage, the median and mean absolute depth error as a share of the depth range over
all pixels with ground truth (PyTorch, fp32).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np
import torch

sys.path.insert(0, str(Path(__file__).resolve().parent))
from train import HELDOUT_SEED_BASE, make_sample, stage_residuals  # noqa: E402

from supermvs_deploy.config import STAGE_SCALES  # noqa: E402
from supermvs_deploy.errors import SupermvsError  # noqa: E402
from supermvs_deploy.synth import SynthOptions, render  # noqa: E402
from supermvs_export.checkpoint import load_model  # noqa: E402


def pooled_errors(model, scenes, views=5):
    """Per stage: all pixels' |depth error| / range, concatenated over scenes and references."""
    errs = [[] for _ in STAGE_SCALES]
    with torch.no_grad():
        for scene in scenes:
            for ref in [r for r in scene.pairs if scene.pairs[r]]:
                inputs, gt = make_sample(scene, ref, views)
                depths, _ = model(*inputs)
                for k, (err, mask) in enumerate(stage_residuals(depths, gt, inputs[3], inputs[4])):
                    errs[k].append(err[mask].abs().numpy())
    return [np.concatenate(e) for e in errs]


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("checkpoints", nargs="+", type=Path)
    ap.add_argument("--scenes", type=int, default=4)
    args = ap.parse_args(argv)
    scenes = [render(SynthOptions(views=7, height=512, width=640, seed=HELDOUT_SEED_BASE + 100 + i, scale=1.0))
              for i in range(args.scenes)]
    print("| checkpoint | stage | median % | mean % | within 1 % |")
    print("|---|---|---|---|---|")
    for path in args.checkpoints:
        try:
            model, meta = load_model(path)
        except SupermvsError as exc:
            print(exc, file=sys.stderr)
            return 1
        for k, e in enumerate(pooled_errors(model, scenes)):
            print(f"| {path} ({meta.get('step', '?')} steps) | {k + 1} | {100 * np.median(e):.3f} | "
                  f"{100 * e.mean():.3f} | {100 * (e < 0.01).mean():.1f} |", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())

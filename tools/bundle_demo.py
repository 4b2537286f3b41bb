"""Bundle a trained checkpoint as the package's demo model.

    python tools/bundle_demo.py train/nus/model.pt [--regression-window 2,0,0,0] [--initial-spacing log_depth]
        [--later-spacing log_depth] [--ranges 1,0.3,0.12,0.03] [--min-seen-sources 1,1,0,0]

Rounds the weights to float16 (the checkpoint is stored in float16, half the size; the graphs are
exported from the rounded weights, so checkpoint and graphs agree), exports the ONNX graphs with
their self-check into ``supermvs_deploy/models/demo/``, and keeps the float16 checkpoint there as
``model.pt`` for ``--backend torch``. ``--regression-window``, ``--initial-spacing``,
``--later-spacing``, ``--ranges`` and ``--min-seen-sources`` give the trained weights other values
of those ``ModelConfig`` fields (graph changes with no weights; recorded in the meta).
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

import torch

from supermvs_deploy.config import WEIGHTLESS
from supermvs_deploy.errors import SupermvsError
from supermvs_export.checkpoint import load_model, save_checkpoint, with_graph_options
from supermvs_export.onnx_export import export_model

sys.path.insert(0, str(Path(__file__).resolve().parent))
from train import add_graph_options  # noqa: E402

DEST = Path(__file__).resolve().parents[1] / "supermvs_deploy" / "models" / "demo"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("checkpoint", type=Path)
    ap.add_argument("--out", type=Path, default=DEST)
    add_graph_options(ap, "the checkpoint's")
    args = ap.parse_args(argv)
    try:
        return bundle(args)
    except SupermvsError as exc:  # a missing checkpoint, a failed parity check: one line, the folder untouched
        sys.exit(str(exc))


def bundle(args) -> int:
    trained, meta = load_model(args.checkpoint)
    model = with_graph_options(trained, **{name: getattr(args, name) for name in WEIGHTLESS})
    if model is not trained:  # the held-out figures training logged were measured without these
        changed = {**meta.get("set_at_bundling", {}), **trained.cfg.weightless_changes(model.cfg)}
        held = {"heldout_before_bundling": meta["heldout"]} if "heldout" in meta else {}
        meta = {**{k: v for k, v in meta.items() if k != "heldout"}, **held, "set_at_bundling": changed}
    with torch.no_grad():
        for t in list(model.parameters()) + list(model.buffers()):
            if t.is_floating_point():
                t.copy_(t.half().float())
    with tempfile.TemporaryDirectory() as tmp:
        half = Path(tmp) / "model.pt"
        save_checkpoint(half, model, meta={**meta, "stored_as": "float16"})
        # store the tensors as float16 on disk; loading casts them back to float32
        obj = torch.load(half, weights_only=True)
        obj["state_dict"] = {k: v.half() if v.is_floating_point() else v for k, v in obj["state_dict"].items()}
        torch.save(obj, half)
        export_model(half, args.out, log=print)
    print(f"bundled {args.checkpoint} into {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

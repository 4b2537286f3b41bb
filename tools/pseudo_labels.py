"""Pseudo-labels for real scenes without ground-truth depth, from a teacher network (training only).

    python tools/pseudo_labels.py SCENE --out train/pseudo/NAME [--teacher ../shared/models/patchmatchnet-dtu/module.pt]

Two steps, both resumable (a view whose output exists is not redone):

1. **Teacher.** For every view of the MVSNet-layout scene, the teacher (a TorchScript MVS network
   called as ``depth, confidence, _ = model(images, K, E, dmin, dmax)``, e.g. the DTU-trained
   PatchmatchNet) predicts depth and confidence from the view and its ``--views - 1`` best
   sources: ``OUT/teacher/NNNNNNNN.pfm`` and ``OUT/teacher_conf/NNNNNNNN.pfm``.
2. **Filter** (:func:`filter_pseudo_depth`). A teacher depth is kept where its confidence exceeds
   ``--conf``, it lies inside the object mask (``SCENE/masks/NNNNNNNN.png``, object > 0, when the scene
   has masks) and at least ``--min-consistent`` source views agree with it geometrically
   (re-projection error < ``--pixel-thresh`` px and relative depth difference < ``--depth-thresh``,
   the fusion module's check), and not at either end of the view's depth range (a surface beyond
   the range is pinned there, consistently wrong): ``OUT/depth/NNNNNNNN.pfm``, 0 where no label. ``OUT/summary.json``
   gives each view's labelled share of the mask.

The teacher is never a runtime dependency and never shipped: only its filtered depth maps are
used, by ``tools/train.py``. Images are fed at their own size (multiples of 8).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

from supermvs_deploy.errors import SupermvsError
from supermvs_deploy.formats import read_pfm, write_pfm, write_text_atomic
from supermvs_deploy.fusion import ViewMaps, consistency, mask_to_pixels
from supermvs_deploy.scene import read_image, read_mask, read_scene

TEACHER = Path(__file__).resolve().parents[1].parent / "shared" / "models" / "patchmatchnet-dtu" / "module.pt"


RANGE_MARGIN = 0.01  # share of the depth range at either end where the teacher's depth is not trusted


def filter_pseudo_depth(ref: ViewMaps, conf: np.ndarray, sources: list[ViewMaps], mask: np.ndarray | None = None,
                        conf_thresh: float = 0.5, min_consistent: int = 3, pixel_thresh: float = 1.0,
                        depth_thresh: float = 0.01, depth_range: tuple[float, float] | None = None) -> np.ndarray:
    """The teacher's depth ``(H, W)`` where it is confident, inside ``mask`` and confirmed by at
    least ``min_consistent`` of ``sources``; 0 elsewhere.

    With ``depth_range`` (the range the teacher searched), depth at its ends is dropped too: a surface
    beyond the range comes out pinned to the end, and neighbouring views agree on that wrong depth
    (DTU scan 97's last camera row: labels at 880-952 mm for a range ending at 935).
    """
    valid = (ref.depth > 0) & (conf > conf_thresh)
    if depth_range is not None:
        lo, hi = depth_range
        margin = RANGE_MARGIN * (hi - lo)
        valid &= (ref.depth > lo + margin) & (ref.depth < hi - margin)
    if mask is not None:
        valid &= mask
    out = np.zeros_like(ref.depth)
    if not valid.any():
        return out
    pixels = mask_to_pixels(ref, valid)
    count = np.zeros(len(pixels.d), np.int32)
    for src in sources:
        err, diff, _ = consistency(ref, src, pixels)
        count += (err < pixel_thresh) & (diff < depth_thresh)
    out[valid] = np.where(count >= min_consistent, pixels.d, 0)
    return out


def run_teacher(scene, out: Path, teacher_path: Path, views: int, progress: bool = True):
    import torch
    from tqdm import tqdm

    model = torch.jit.load(str(teacher_path), map_location="cpu").eval()
    for vid in tqdm(scene.ids, desc="teacher", unit="view", disable=not progress):
        dst = out / "teacher" / f"{vid:08d}.pfm"
        if dst.is_file():
            continue
        ids = [vid] + scene.sources(vid, views - 1)
        cams = [scene.views[i].camera for i in ids]
        imgs = [torch.from_numpy(read_image(scene.views[i].image_path)).permute(2, 0, 1)[None] for i in ids]
        k = torch.from_numpy(np.stack([c.intrinsic for c in cams]).astype(np.float32))[None]
        e = torch.from_numpy(np.stack([c.extrinsic for c in cams]).astype(np.float32))[None]
        dmin = torch.tensor([[cams[0].depth_min]], dtype=torch.float32)
        dmax = torch.tensor([[cams[0].depth_max]], dtype=torch.float32)
        with torch.no_grad():
            depth, conf, _ = model(imgs, k, e, dmin, dmax)
        write_pfm(out / "teacher_conf" / f"{vid:08d}.pfm", conf[0].numpy().astype(np.float32))
        write_pfm(dst, depth[0, 0].numpy().astype(np.float32))  # last: marks the view done


def run_filter(scene, out: Path, args, progress: bool = True) -> dict:
    from tqdm import tqdm

    def maps(vid):
        cam = scene.views[vid].camera
        return ViewMaps(depth=read_pfm(out / "teacher" / f"{vid:08d}.pfm"), intrinsic=cam.intrinsic,
                        extrinsic=cam.extrinsic)

    summary = {}
    for vid in tqdm(scene.ids, desc="filter", unit="view", disable=not progress):
        ref = maps(vid)
        mask_path = scene.root / "masks" / f"{vid:08d}.png"
        mask = read_mask(mask_path) if mask_path.is_file() else None
        srcs = [maps(s) for s in scene.sources(vid)]
        conf = read_pfm(out / "teacher_conf" / f"{vid:08d}.pfm")
        cam = scene.views[vid].camera
        depth = filter_pseudo_depth(ref, conf, srcs, mask, args.conf, args.min_consistent, args.pixel_thresh,
                                    args.depth_thresh, (cam.depth_min, cam.depth_max))
        write_pfm(out / "depth" / f"{vid:08d}.pfm", depth)
        area = int(mask.sum()) if mask is not None else depth.size
        summary[vid] = round(float((depth > 0).sum()) / max(area, 1), 4)
    write_text_atomic(out / "summary.json", json.dumps({"labelled_share_of_mask": summary,
                                                        "options": {k: v for k, v in vars(args).items()
                                                                    if k in ("conf", "min_consistent", "pixel_thresh",
                                                                             "depth_thresh", "views")}},
                                                       indent=1) + "\n")
    return summary


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("scene", type=Path)
    ap.add_argument("--out", required=True, type=Path)
    ap.add_argument("--teacher", type=Path, default=TEACHER)
    ap.add_argument("--views", type=int, default=5, help="views per teacher call, the reference included")
    ap.add_argument("--conf", type=float, default=0.5)
    ap.add_argument("--min-consistent", type=int, default=3, help="source views that must agree")
    ap.add_argument("--pixel-thresh", type=float, default=1.0)
    ap.add_argument("--depth-thresh", type=float, default=0.01)
    ap.add_argument("--threads", type=int, default=None)
    ap.add_argument("--filter-only", action="store_true", help="refilter existing teacher outputs")
    args = ap.parse_args(argv)
    if args.threads:
        import torch
        torch.set_num_threads(args.threads)
    try:  # a missing or malformed file (a scene, a teacher output that is not there): one line, no traceback
        scene = read_scene(args.scene)
        if not args.filter_only:
            run_teacher(scene, args.out, args.teacher, args.views)
        summary = run_filter(scene, args.out, args)
    except SupermvsError as exc:
        sys.exit(str(exc))
    shares = np.array(list(summary.values()))
    print(f"{args.scene.name}: {len(shares)} views, labelled share of the mask median {np.median(shares):.3f} "
          f"(min {shares.min():.3f})")
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""Held-out scenes built as ``hololens-000`` is, from the HoloLens training sequence's validation frames.

    python tools/holo_eval_scenes.py --out holo_val_a                  # ids 280, 283, ..., 313
    python tools/holo_eval_scenes.py --out holo_val_b --start 281      # ids 281, 284, ..., 314

``../shared/data/hololens-000`` (the evaluation scene of issue 13) is 12 frames of a HoloLens
sequence every third frame, with the loose 0.5-7 m range a user of the sensor gives and sources
ranked by the share of the reference's pixels they see. Tuning an inference option on it alone
tunes to one scene; these scenes are the same kind, from the frames ``tools/train.py`` holds out
of training (the last ``HOLO_VAL_FRAMES`` of ``data/train/hololens-000-train``, ids 280-315): 12
frames every ``--stride`` from ``--start``, the cams' depth line ``0.5 ... 192 7.0``, ground truth
as float32 PFM in metres (the training data's 16-bit PNGs are millimetres), and pair.txt ranked by
the share of each reference's ground-truth pixels that project inside the other view (score x1000).

Conventions as in :mod:`supermvs_deploy.scene`: world-to-camera extrinsics, pixel centres at integer
coordinates, depth as camera z. Evaluation data only: never in the training mix. Reads the data as
``tools/train.py`` does (its reader, split and loose range), so it needs the ``export`` extra as that does.
"""

from __future__ import annotations

import argparse
import shutil
import sys
from dataclasses import replace
from pathlib import Path

import numpy as np

from supermvs_deploy.errors import SupermvsError
from supermvs_deploy.formats import atomic_dir, write_pfm
from supermvs_deploy.geometry import depth_to_points, project_points
from supermvs_deploy.scene import read_scene, write_cam, write_pair
from train import HOLO_LOOSE_RANGE, TRAIN_DATA, holo_split, read_depth_map  # tools/, beside this file

TRAIN = TRAIN_DATA / "hololens-000-train"


def seen_share(depth: np.ndarray, ref, src, size: tuple[int, int]) -> float:
    """The share of ``depth``'s ``(H, W)`` pixels with depth (camera ``ref``) that land inside a
    ``size`` ``(h, w)`` image of camera ``src``, in front of it."""
    valid = depth > 0
    if not valid.any():
        return 0.0
    uv, _ = project_points(depth_to_points(depth, ref.intrinsic, ref.extrinsic)[valid], src.intrinsic, src.extrinsic)
    with np.errstate(invalid="ignore"):  # NaN: behind the camera, outside
        inside = (uv[:, 0] > -0.5) & (uv[:, 1] > -0.5) & (uv[:, 0] < size[1] - 0.5) & (uv[:, 1] < size[0] - 0.5)
    return float(inside.mean())


def build(out, start: int, stride: int = 3, views: int = 12, src=TRAIN) -> list[int]:
    """Write the scene of ``views`` frames of ``src`` from ids ``start`` every ``stride``; returns their ids."""
    scene = read_scene(src, warn=lambda m: None)
    ids = [i for i in scene.ids if i >= start and (i - start) % stride == 0][:views]
    if len(ids) < 2:
        raise ValueError(f"{src}: fewer than 2 frames from id {start} every {stride}")
    depths = [read_depth_map(Path(src) / "depth_gt" / f"{i:08d}.png") for i in ids]
    cams = [replace(scene.views[i].camera, depth_min=HOLO_LOOSE_RANGE[0], depth_max=HOLO_LOOSE_RANGE[1], depth_num=192)
            for i in ids]
    pairs = {}
    for k, (depth, cam) in enumerate(zip(depths, cams)):
        scores = [(j, 1000 * seen_share(depth, cam, cams[j], depths[j].shape)) for j in range(len(ids)) if j != k]
        pairs[k] = sorted(((j, s) for j, s in scores if s > 0), key=lambda t: -t[1])  # a view it does not see is no source
    with atomic_dir(out, "pair.txt") as tmp:
        for k, i in enumerate(ids):
            image = scene.views[i].image_path
            (tmp / "images").mkdir(exist_ok=True)
            shutil.copy(image, tmp / "images" / f"{k:08d}{image.suffix}")
            write_cam(tmp / "cams" / f"{k:08d}_cam.txt", cams[k])
            write_pfm(tmp / "depth_gt" / f"{k:08d}.pfm", depths[k])
        write_pair(tmp / "pair.txt", pairs)  # last: the marker of a finished scene
    return ids


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", required=True, type=Path)
    ap.add_argument("--start", type=int, default=None,
                    help="first training-sequence id (default: the first validation frame, 280)")
    ap.add_argument("--stride", type=int, default=3)
    ap.add_argument("--views", type=int, default=12)
    ap.add_argument("--src", type=Path, default=TRAIN)
    args = ap.parse_args(argv)
    try:
        start = min(holo_split(args.src)[1]) if args.start is None else args.start
        ids = build(args.out, start, args.stride, args.views, args.src)
    except (SupermvsError, ValueError, OSError) as exc:
        sys.exit(f"error: {exc}")
    print(f"wrote {args.out}: frames {ids}")


if __name__ == "__main__":
    main()

"""Fusion speed at DTU size: 49 views at 1152x1600, 10 sources each; and ``supermvs-infer``'s
multi-view consensus pass on the same maps.

    .venv/bin/python benchmarks/bench_fusion.py [--cache /tmp/fusion-bench] [--views 49] [--size 1152x1600]
    .venv/bin/python benchmarks/bench_fusion.py --normals                  # fusion with a normal per point
    .venv/bin/python benchmarks/bench_fusion.py --consensus-sources 4      # the consensus instead (0: fusion)
    .venv/bin/python benchmarks/bench_fusion.py --consensus-sources 4 --ray local --worker-cpus 1   # as Ray tasks

Builds (once, cached) a run folder from a synthetic scene: ground-truth depth with 0.2 %
noise as the depth maps, random confidence, the rendered images, cams and pair.txt; then
times ``supermvs_deploy.fusion.fuse`` with default options (or
``supermvs_deploy.infer.write_consensus`` over every view, the maps as the network's; with ``--ray``
as ``supermvs-infer --cluster`` makes it, Ray tasks of ``--group-size`` views on the cluster at that
address, ``local`` for one started here) and reports wall time, points and the process's peak RSS.
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

import numpy as np

from supermvs_deploy.formats import write_pfm
from supermvs_deploy.fusion import FuseOptions, fuse
from supermvs_deploy.memory import peak_rss_mb
from supermvs_deploy.scene import write_cam, write_image, write_pair
from supermvs_deploy.synth import SynthOptions, render


def build(root: Path, views: int, h: int, w: int):
    if (root / "pair.txt").is_file():
        return
    scene = render(SynthOptions(views=views, height=h, width=w, seed=49), progress=True)
    rng = np.random.default_rng(0)
    for i, (img, cam, depth) in enumerate(zip(scene.images, scene.cameras, scene.depths)):
        write_image(root / "images" / f"{i:08d}.png", img)
        write_cam(root / "cams" / f"{i:08d}_cam.txt", cam)
        noisy = np.where(depth > 0, depth * (1 + rng.normal(0, 0.002, depth.shape)), 0)
        write_pfm(root / "depth" / f"{i:08d}.pfm", noisy.astype(np.float32))
        write_pfm(root / "confidence" / f"{i:08d}.pfm", rng.uniform(0.3, 1.0, depth.shape).astype(np.float32))
    write_pair(root / "pair.txt", scene.pairs)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--cache", type=Path, default=Path("/tmp/supermvs-fusion-bench"))
    ap.add_argument("--views", type=int, default=49)
    ap.add_argument("--size", default="1152x1600")
    ap.add_argument("--json", type=Path, default=None)
    ap.add_argument("--consensus-sources", type=int, default=0)
    ap.add_argument("--ray", default=None, help="the consensus as Ray tasks: a cluster's address, or local")
    ap.add_argument("--worker-cpus", type=int, default=2)
    ap.add_argument("--group-size", type=int, default=8)
    ap.add_argument("--normals", action="store_true", help="fusion with a normal per point (supermvs-fuse --normals)")
    args = ap.parse_args()
    h, w = (int(x) for x in args.size.split("x"))
    root = args.cache / f"{args.views}x{h}x{w}"
    build(root, args.views, h, w)
    out = {"views": args.views, "size": f"{h}x{w}"}
    if args.consensus_sources:
        make = None
        if args.ray:
            from supermvs_deploy.cluster import ClusterOptions, RayConsensus, connect

            copts = ClusterOptions(address=args.ray, worker_cpus=args.worker_cpus,
                                   group_size=args.group_size).validate()
            make = RayConsensus(connect(args.ray), root, copts, True)
            out.update(ray=args.ray, worker_cpus=args.worker_cpus, group_size=args.group_size)
        wall = consensus(root, args.consensus_sources, make)
        out.update(consensus_sources=args.consensus_sources, wall_s=round(wall, 2),
                   s_per_view=round(wall / args.views, 3))
    else:
        t = time.perf_counter()
        rep = fuse(root, root / "fused.ply", FuseOptions(normals=args.normals), progress=True)
        out.update(sources=10, normals=args.normals, wall_s=round(time.perf_counter() - t, 2), points=rep.points,
                   seconds=rep.seconds)
    out["peak_rss_mb"] = round(peak_rss_mb())
    print(json.dumps(out, indent=2))
    if args.json:
        args.json.write_text(json.dumps(out, indent=2) + "\n")


def consensus(root: Path, sources: int, make=None) -> float:
    """Seconds of ``write_consensus`` over every view of ``root``, its maps taken as the network's
    (``make``: see there)."""
    import shutil

    from supermvs_deploy.consensus import ConsensusOptions
    from supermvs_deploy.fusion import NETWORK_DEPTH_DIR
    from supermvs_deploy.infer import InferOptions, write_consensus
    from supermvs_deploy.scene import read_pair

    if not (root / NETWORK_DEPTH_DIR).is_dir():
        shutil.copytree(root / "depth", root / NETWORK_DEPTH_DIR)
    (root / "consensus.json").unlink(missing_ok=True)  # every view's pass, not a resumed one
    opts = InferOptions(consensus=ConsensusOptions(sources=sources))
    return write_consensus(root, read_pair(root / "pair.txt"), opts, progress=True, make=make)


if __name__ == "__main__":
    main()

"""Fusion: depth maps of a run folder to one coloured point cloud.

Reads what ``supermvs-infer`` writes: the network's depth maps (``network_depth/``, or ``depth/`` in a
run without them: :func:`maps_to_fuse`), each pixel refined by its consensus map in ``depth/`` where
that moved it by at most ``consensus_refine`` of its depth, ``confidence/`` (optional: without it the
photometric filter is off), ``cams/``, ``images/`` and ``pair.txt``; writes a binary PLY.

Conventions: world-to-camera extrinsics, integer pixel coordinates at pixel centres,
depth as camera z, 0 meaning no depth; all lengths in the scene's units.

Methods. ``filter`` (MVSNet's): a reference pixel passes the photometric mask when its
confidence exceeds ``conf``; for each source it is projected into the source, the source
depth is sampled bilinearly there, back-projected and re-projected into the reference;
the source is consistent when the re-projection error is below ``pixel_thresh`` and the
relative depth difference below ``depth_thresh``. ``min_views`` counts the views that agree,
the reference included (``min_views=3`` is MVSNet's "at least 2 consistent sources").
``dynamic`` (D2HC-RMVSNet / TransMVSNet): at level i = 2..10 a source is consistent when the
error is below i/4 px and the difference below i/1300; a pixel passes when at least i sources
are consistent at some level i. The fused depth is the mean of the reference depth and the
consistent sources' re-projected depths (the loosest level's, for ``dynamic``), placed on the
reference pixel's ray; every view emits its own points, coloured from its image, where asked
with a normal from the view's fused depth turned to face its camera (what Poisson meshing needs),
and with the reference pixel's confidence as the PLY's per-vertex ``quality`` (MeshLab's scalar
field; 1 when the run has no confidence maps).

Each reference view needs only its own maps and its sources' depth maps (kept in a small
cache), and points stream to disk view by view, so memory stays bounded by a few views per
worker. Views are checked in parallel by ``workers`` processes (default: one per core), each with
its own cache; the points are written in view order, so the file does not depend on the count.
"""

from __future__ import annotations

import contextlib
import math
import os
import time
from collections import OrderedDict, deque
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field, replace
from functools import cached_property
from pathlib import Path

import numpy as np

from .errors import OptionsError, SceneError
from .formats import (atomic_dir, atomic_path, check_not_an_input, check_output_file, check_replaceable, has_confidence,
                      ply_header, read_confidence_pfm, read_depth_pfm, read_pfm_like, remove_stale_siblings,
                      write_json_atomic)
from .geometry import depth_to_half_size, depth_to_normals, points_to_voxel_ids
from .scene import find_image, read_cam, read_image_u8, read_pair, write_image
from .support_plane import PlaneOptions, cloud_to_support_plane, fit_sample, points_above_plane, ring_refusal

METHODS = ("filter", "dynamic")
NETWORK_DEPTH_DIR = "network_depth"  # supermvs-infer's folder of the network's own depth maps
# Fusing the network's maps, a pixel takes its consensus map's depth where the consensus moved it by at most
# this share: small moves are the views' noise averaged out, large ones a surface swapped (README, supermvs-fuse)
CONSENSUS_REFINE = 0.0025
MASKS_MARKER = "fuse_masks.json"  # written last into a --masks folder: which run and cloud its masks are of
PLY_RECORD = np.dtype([("x", "<f4"), ("y", "<f4"), ("z", "<f4"), ("red", "u1"), ("green", "u1"), ("blue", "u1"),
                       ("quality", "<f4")])
NORMAL_FIELDS = ("nx", "ny", "nz")
PLY_RECORD_NORMALS = np.dtype(PLY_RECORD.descr[:3] + [(n, "<f4") for n in NORMAL_FIELDS] + PLY_RECORD.descr[3:])
# Normals from the fused depth at half size, its differences summed over this many pixels square
# (14 of the full map's): per-pixel ones are mostly the depth's noise (README, supermvs-fuse), and
# half size costs a quarter
NORMAL_WINDOW = 7
DYNAMIC_LEVELS = tuple(range(2, 11))


COORDINATES = ("auto", "float32", "float64")


def point_record(opts: "FuseOptions") -> np.dtype:
    """The PLY record of a fused point: with ``opts.normals`` its normal, with ``opts.coordinates``
    float64 its x, y, z as doubles."""
    record = PLY_RECORD_NORMALS if opts.normals else PLY_RECORD
    if opts.coordinates == "float64":
        record = np.dtype([(n, "<f8" if n in ("x", "y", "z") else t) for n, t in record.descr])
    return record


def cams_to_coordinates(cams: list) -> str:
    """``"float64"`` where the views' cameras lie so far from the origin, against their depth, that
    float32 would round their points by more than 1e-5 of the depth (a georeferenced model in UTM
    or ECEF metres: steps of 0.25-0.5 m), else ``"float32"``."""
    reach = max(np.abs(c.center).max() + c.depth_max for c in cams)
    depth = float(np.median([c.depth_max for c in cams]))
    return "float64" if reach * 2.0**-24 > 1e-5 * depth else "float32"


@dataclass
class FuseOptions:
    """Options of :func:`fuse`; ``validate()`` names the first bad field."""

    conf: float = 0.5
    min_views: int = 3
    pixel_thresh: float = 1.0
    depth_thresh: float = 0.01
    method: str = "filter"
    voxel: float | None = None
    outlier_std: float | None = None   # statistical outlier removal (std ratio, 20 neighbours)
    num_sources: int = 10
    depth_dir: str | None = None       # None: the network's maps (NETWORK_DEPTH_DIR) where the run has them, else depth
    # fusing the network's maps: a pixel takes its consensus map's depth (depth/) where that lies within
    # this share of the network's (0: the network's maps alone; see maps_to_fuse)
    consensus_refine: float = CONSENSUS_REFINE
    mask_dir: Path | None = None       # write per-view masks as PNG here
    # a normal per point (Poisson meshing needs them): 12 bytes more a point, fusion about 20 % slower
    normals: bool = False
    depth_line: str = "interval"
    workers: int | None = None         # processes checking views in parallel (None: one per core)
    # the plane an object stands on, dropped (support_plane: by default where the cameras ring an object); None: kept
    support_plane: PlaneOptions | None = field(default_factory=PlaneOptions)
    # the cloud's x, y, z: float32, float64, or auto (float64 where float32 would round them: cams_to_coordinates)
    coordinates: str = "auto"

    def validate(self) -> "FuseOptions":
        if not 0 <= self.conf < 1:  # confidence is at most 1, and the mask keeps what lies above conf
            raise OptionsError(f"conf: must be in [0, 1) (1 keeps nothing), got {self.conf}")
        if self.min_views < 1:
            raise OptionsError(f"min_views: must be at least 1, got {self.min_views}")
        if not 0 < self.pixel_thresh < math.inf:
            raise OptionsError(f"pixel_thresh: must be positive and finite, got {self.pixel_thresh}")
        if not 0 < self.depth_thresh < math.inf:
            raise OptionsError(f"depth_thresh: must be positive and finite, got {self.depth_thresh}")
        if self.method not in METHODS:
            raise OptionsError(f"method: expected one of {METHODS}, got {self.method!r}")
        if self.coordinates not in COORDINATES:
            raise OptionsError(f"coordinates: expected one of {COORDINATES}, got {self.coordinates!r}")
        if self.voxel is not None and not 0 < self.voxel < math.inf:
            raise OptionsError(f"voxel: must be positive and finite, got {self.voxel}")
        if self.outlier_std is not None and not 0 < self.outlier_std < math.inf:  # inf would keep every point, slowly
            raise OptionsError(f"outlier_std: must be positive and finite, got {self.outlier_std}")
        if not 0 <= self.consensus_refine < 1:  # NaN too
            raise OptionsError(f"consensus_refine: a share in [0, 1), got {self.consensus_refine}")
        if self.num_sources < 1:
            raise OptionsError(f"num_sources: must be at least 1, got {self.num_sources}")
        if self.workers is not None and self.workers < 1:
            raise OptionsError(f"workers: must be at least 1, got {self.workers}")
        if self.support_plane is not None:
            self.support_plane.validate()
        if self.min_views > self.num_sources + 1:
            raise OptionsError(f"min_views: {self.min_views} views cannot agree where {self.num_sources} sources "
                               "are checked (--num-sources)")
        return self


def maps_to_fuse(run_dir: Path) -> str:
    """The depth folder fusion reads by default: the network's own maps where the run kept them
    (``supermvs-infer`` writes them to ``NETWORK_DEPTH_DIR`` and its consensus maps to ``depth``, whose
    errors it has made alike across views: fused whole, they gave clouds of lower F-score on scenes with
    occlusions and more points off DTU's objects; ``consensus_refine`` takes only their small moves), else ``depth``."""
    return NETWORK_DEPTH_DIR if (Path(run_dir) / NETWORK_DEPTH_DIR).is_dir() else "depth"


@dataclass
class FuseReport:
    points: int = 0
    per_view: dict = field(default_factory=dict)
    seconds: dict = field(default_factory=dict)
    support_plane: dict | None = None  # with FuseOptions.support_plane: the plane and the points it took, or why none


@dataclass
class ViewMaps:
    """One view's depth map ``(H, W)`` (0 = none) with its intrinsic (3, 3) and world-to-camera extrinsic (4, 4)."""

    depth: np.ndarray
    intrinsic: np.ndarray
    extrinsic: np.ndarray

    @cached_property
    def depth_and_valid(self) -> np.ndarray:
        """``(H, W, 2)``: depth and 1 where it is set, sampled together in one remap."""
        return np.dstack([self.depth, (self.depth > 0).astype(np.float32)])


@dataclass
class RefPixels:
    """The reference pixels a view's checks run on: columns ``u``, rows ``v`` and depths ``d``,
    ``(M,)`` float32 each, in ``np.nonzero`` order of the mask they were taken from."""

    u: np.ndarray
    v: np.ndarray
    d: np.ndarray


def mask_to_pixels(ref: ViewMaps, valid: np.ndarray) -> RefPixels:
    """The ``valid`` ``(H, W)`` pixels of ``ref``, gathered once for all of its sources (gathered
    per source, this cost a third of each source's check)."""
    vv, uu = np.nonzero(valid)
    return RefPixels(uu.astype(np.float32), vv.astype(np.float32), ref.depth[vv, uu])


CHECK_BLOCK = 1 << 15  # pixels per pass of consistency(): its temporaries stay in the core's cache
_REMAP_ROW = 1024      # cv2.remap takes maps of at most 32767 columns: points go in rows of this many


def consistency(ref: ViewMaps, src: ViewMaps, pixels: RefPixels, error: bool = True):
    """Re-projection error (px) and relative depth difference of the reference ``pixels`` (see
    :func:`mask_to_pixels`) against one source, plus their re-projected depths: three ``(M,)``
    float32 arrays (error and difference ``inf`` where the source has no depth there, the depth then
    meaningless; without ``error`` the first is None, which takes about 40 % less time where only the
    depths are wanted).

    Every pixel is checked on its own, so the pixels go through in blocks of ``CHECK_BLOCK``: a
    dozen element-wise passes over all of them at once went to memory and back each time, and
    with every core fusing, memory bandwidth, not arithmetic, set the pace.
    """
    rel = src.extrinsic @ np.linalg.inv(ref.extrinsic)
    r, t = rel[:3, :3], rel[:3, 3]
    # Reference pixel -> source pixel: p_s ~ d (K_s R K_r^-1) p + K_s t; and back from the source:
    # p_r ~ ds (K_r R^T K_s^-1) p_s + K_r (-R^T t). Python floats keep the arithmetic in float32
    # (NumPy 2 promotes float32 arrays with float64 scalars).
    fwd = ((src.intrinsic @ r @ np.linalg.inv(ref.intrinsic)).tolist(), (src.intrinsic @ t).tolist())
    back = ((ref.intrinsic @ r.T @ np.linalg.inv(src.intrinsic)).tolist(), (ref.intrinsic @ (-r.T @ t)).tolist())
    n = len(pixels.d)
    out = np.empty((3 if error else 2, n), np.float32)
    for a in range(0, n, CHECK_BLOCK):
        b = min(a + CHECK_BLOCK, n)
        out[:, a:b] = _check_block(src.depth_and_valid, fwd, back, pixels.u[a:b], pixels.v[a:b], pixels.d[a:b],
                                   error)
    return (out[0], out[1], out[2]) if error else (None, out[0], out[1])


# A depth near float32's limit (a damaged map) overflows to inf or NaN here, which fails every
# comparison below: the pixel is inconsistent, as it should be, without NumPy's warnings.
@np.errstate(over="ignore", invalid="ignore", divide="ignore")
def _check_block(src_depth_and_valid, fwd, back, u, v, d, error: bool):
    """:func:`consistency` of the pixels ``u``, ``v`` with depths ``d`` ``(m,)``: ``(err, diff, zr)``, or
    ``(diff, zr)`` without ``error``."""
    import cv2

    (m, kt), (mb, kb) = fwd, back
    zs = d * (m[2][0] * u + m[2][1] * v + m[2][2]) + kt[2]
    front = zs > 0
    zs[~front] = 1.0
    us = (d * (m[0][0] * u + m[0][1] * v + m[0][2]) + kt[0]) / zs
    vs = (d * (m[1][0] * u + m[1][1] * v + m[1][2]) + kt[1]) / zs
    us[~front] = -1e6  # behind the source: sample nothing
    n = len(u)
    pad = (-n) % _REMAP_ROW
    mapx = np.concatenate([us, np.full(pad, -1e6, np.float32)]).reshape(-1, _REMAP_ROW)
    mapy = np.concatenate([vs, np.full(pad, -1e6, np.float32)]).reshape(-1, _REMAP_ROW)
    both = cv2.remap(src_depth_and_valid, mapx, mapy, cv2.INTER_LINEAR, borderMode=cv2.BORDER_CONSTANT,
                     borderValue=0).reshape(-1, 2)[:n]
    ds, nz = both[:, 0], both[:, 1]  # bilinear depth, and the share of its weight on pixels with depth
    zr = ds * (mb[2][0] * us + mb[2][1] * vs + mb[2][2]) + kb[2]
    good = (nz > 0.999) & (zr > 0)
    diff = np.abs(zr - d) / d
    diff[~good] = np.inf
    if not error:
        return diff, zr
    zr[~good] = 1.0
    du = (ds * (mb[0][0] * us + mb[0][1] * vs + mb[0][2]) + kb[0]) / zr - u
    dv = (ds * (mb[1][0] * us + mb[1][1] * vs + mb[1][2]) + kb[1]) / zr - v
    err = np.sqrt(du * du + dv * dv)
    err[~good] = np.inf
    return err, diff, zr


def fuse_view(ref: ViewMaps, conf: np.ndarray | None, sources: list[ViewMaps], opts: FuseOptions,
              threads: int = 2):
    """The fused depth of one reference view: ``(H, W)`` float32, 0 where the pixel fails."""
    valid = ref.depth > 0
    if conf is not None:
        valid &= conf > opts.conf
    out = np.zeros_like(ref.depth)
    if not valid.any():
        return out
    pixels = mask_to_pixels(ref, valid)
    return _combine(out, valid, pixels.d, source_checks(ref, sources, pixels, threads), opts)


def source_checks(ref: ViewMaps, sources: list[ViewMaps], pixels: RefPixels, threads: int, error: bool = True) -> list:
    """:func:`consistency` of ``pixels`` against each of ``sources``, ``threads`` sources at a time
    (NumPy and OpenCV release the GIL on large arrays, so they use that many cores)."""
    with ThreadPoolExecutor(max_workers=threads) as pool:
        return list(pool.map(lambda src: consistency(ref, src, pixels, error), sources))


def _combine(out, valid, d_ref, checks, opts: FuseOptions):
    """``out`` ``(H, W)`` with the fused depth of the ``valid`` pixels (0 where they fail), from the
    reference depths ``d_ref`` ``(M,)`` and each source's ``(err, diff, z)``; block by block, as
    :func:`consistency` (every source's figures of a block are combined while they are in cache)."""
    fused = np.zeros(len(d_ref), np.float32)
    for a in range(0, len(d_ref), CHECK_BLOCK):
        part = slice(a, a + CHECK_BLOCK)
        fused[part] = _combine_block(d_ref[part], [(e[part], f[part], z[part]) for e, f, z in checks], opts)
    out[valid] = fused
    return out


def _combine_block(d_ref, checks, opts: FuseOptions):
    n = len(d_ref)
    if opts.method == "filter":
        count = np.ones(n, np.int32)
        total = d_ref.astype(np.float64)
        for err, diff, z in checks:
            ok = (err < opts.pixel_thresh) & (diff < opts.depth_thresh)
            count += ok
            np.add(total, z, out=total, where=ok)  # one pass; total[ok] += z[ok] gathers and scatters
        keep = count >= opts.min_views
    else:
        counts = np.zeros((len(DYNAMIC_LEVELS), n), np.int32)
        count = np.ones(n, np.int32)
        total = d_ref.astype(np.float64)
        for err, diff, z in checks:
            for li, lvl in enumerate(DYNAMIC_LEVELS):
                counts[li] += (err < lvl / 4.0) & (diff < lvl / 1300.0)
            loose = (err < DYNAMIC_LEVELS[-1] / 4.0) & (diff < DYNAMIC_LEVELS[-1] / 1300.0)
            count += loose
            np.add(total, z, out=total, where=loose)
        keep = (counts >= np.array(DYNAMIC_LEVELS)[:, None]).any(0)
    fused = np.zeros(n, np.float32)
    fused[keep] = (total[keep] / count[keep]).astype(np.float32)
    return fused


class RunMaps:
    """Lazy, cached access to a run folder's maps (a bounded number of depth maps in memory): those in
    ``opts.depth_dir`` with the cameras in ``cams``, those of the views ``refined`` refined by their
    consensus maps (``opts.consensus_refine``)."""

    def __init__(self, root: Path, opts: FuseOptions, cache_size: int, refined: frozenset = frozenset(),
                 cams: dict | None = None):
        self.root, self.opts, self.refined = root, opts, refined
        self.cams = cams or {}  # view -> Camera where the caller read them already (else read with each map)
        self.cache: OrderedDict[int, ViewMaps] = OrderedDict()
        self.cache_size = cache_size

    def depth_path(self, vid):
        return self.root / self.opts.depth_dir / f"{vid:08d}.pfm"

    def maps(self, vid) -> ViewMaps:
        if vid in self.cache:
            self.cache.move_to_end(vid)
            return self.cache[vid]
        depth = read_depth_pfm(self.depth_path(vid))
        if vid in self.refined:
            cons = read_pfm_like(self.root / "depth" / f"{vid:08d}.pfm", depth.shape, self.depth_path(vid))
            depth = np.where(np.abs(cons - depth) <= self.opts.consensus_refine * depth, cons, depth)
        cam = self.cams.get(vid) or read_cam(self.root / "cams" / f"{vid:08d}_cam.txt", depth_line=self.opts.depth_line)
        maps = ViewMaps(depth=depth, intrinsic=cam.intrinsic, extrinsic=cam.extrinsic)
        self.cache[vid] = maps
        while len(self.cache) > self.cache_size:
            self.cache.popitem(last=False)
        return maps


def check_min_views(pairs: dict, opts: FuseOptions, pair_path) -> None:
    """Refuse (:class:`OptionsError`) ``opts.min_views`` more than any view of ``pairs`` (view ->
    sources, or (source, score) pairs) has with its first ``opts.num_sources`` sources."""
    most = max((min(len(srcs), opts.num_sources) for srcs in pairs.values()), default=0)
    if 1 + most < opts.min_views:
        raise OptionsError(f"min_views: {opts.min_views} views cannot agree: no view of {pair_path} "
                           f"has more than {most} sources")


def fuse(run_dir, out_ply, opts: FuseOptions | None = None, progress: bool = False, log=None) -> FuseReport:
    """Fuse the depth maps of ``run_dir`` into ``out_ply`` (binary PLY: float32 xyz, float64 where
    ``opts.coordinates`` says so, with ``opts.normals`` float32 nx ny nz, uchar rgb, float32 quality)."""
    opts = (opts or FuseOptions()).validate()
    run_dir = Path(run_dir)
    if opts.depth_dir is None:
        opts = replace(opts, depth_dir=maps_to_fuse(run_dir))
    from tqdm import tqdm

    t0 = time.perf_counter()
    pairs = read_pair(run_dir / "pair.txt", warn=log or print)
    if not (run_dir / opts.depth_dir).is_dir():
        raise SceneError(run_dir / opts.depth_dir, "missing depth folder")
    refined = frozenset()
    if opts.consensus_refine > 0 and Path(opts.depth_dir) == Path(NETWORK_DEPTH_DIR):
        from .infer import current_consensus

        refined = frozenset(current_consensus(run_dir)) & set(pairs)
        if len(refined) < len(pairs) and log:
            log(f"{run_dir / 'depth'}: {len(pairs) - len(refined)} of {len(pairs)} views have no consensus map "
                "made from the present network maps; those are fused unrefined (supermvs-infer makes them)")
    # read once (a bad one stops here), for the coordinates' type, the maps and the support plane
    cams = {v: read_cam(run_dir / "cams" / f"{v:08d}_cam.txt", opts.depth_line) for v in sorted(pairs)}
    if opts.coordinates == "auto":
        opts = replace(opts, coordinates=cams_to_coordinates(list(cams.values())))
    run = RunMaps(run_dir, opts, cache_size=opts.num_sources + 2, refined=refined, cams=cams)
    images = {}
    for vid in pairs:  # fail before any work on a missing file
        if not run.depth_path(vid).is_file():
            raise SceneError(run.depth_path(vid), "missing file")
        images[vid] = find_image(run_dir / "images", vid)
        if images[vid] is None:
            raise SceneError(run_dir / "images" / f"{vid:08d}.png", "missing image")
    _check_outputs(run_dir, opts, out_ply)
    has_conf = has_confidence(run_dir)
    if not has_conf and log:
        log(f"{run_dir / 'confidence'}: not found, photometric filter off")
    report = FuseReport()
    t_check = t_io = 0.0
    post = opts.voxel is not None or opts.outlier_std is not None or opts.support_plane is not None
    workers = min(opts.workers or len(os.sched_getaffinity(0)), len(pairs)) or 1
    jobs = [(vid, [s for s, _ in pairs[vid][: opts.num_sources]], images[vid]) for vid in sorted(pairs)]
    check_min_views({vid: srcs for vid, srcs, _ in jobs}, opts, run_dir / "pair.txt")
    # The masks folder takes its name after the cloud does, and neither is left by a fault or a kill
    # (a killed fusion's temporary cloud, as large as the cloud, goes now).
    remove_stale_siblings(out_ply)
    with contextlib.ExitStack() as outputs:
        masks = None if opts.mask_dir is None else outputs.enter_context(atomic_dir(opts.mask_dir, MASKS_MARKER))
        tmp = outputs.enter_context(atomic_path(out_ply))  # post-processed before it takes its name: no uncut cloud
        with open(tmp, "wb") as f:
            f.write(_ply_header(point_record(opts)))
            # closed on a fault too, so that the error's line comes after the bar's, not inside it
            with tqdm(total=len(jobs), desc="fuse", unit="view", disable=not progress) as bar:
                for vid, points, seconds in _fused_views(run, jobs, has_conf, workers, masks):
                    f.write(points.tobytes())
                    report.per_view[vid] = len(points)
                    report.points += len(points)
                    t_io += seconds[0]
                    t_check += seconds[1]
                    bar.update()
            _finish_ply(f, report.points)
        report.seconds = {"read_and_write": round(t_io, 3), "consistency": round(t_check, 3)}
        if post:
            t1 = time.perf_counter()
            report.points, report.support_plane = _postprocess(tmp, opts, list(cams.values()), report.points)
            report.seconds["open3d_postprocess"] = round(time.perf_counter() - t1, 3)
        if masks is not None:
            write_json_atomic(masks / MASKS_MARKER, {"run": str(run_dir.resolve()),
                                                     "cloud": str(Path(out_ply).resolve()), "views": len(jobs)})
    report.seconds["total"] = round(time.perf_counter() - t0, 3)
    return report


def _check_outputs(run_dir: Path, opts: FuseOptions, out_ply):
    """Refuse (:class:`SceneError`) a cloud or masks folder among the files fusion reads (a cloud
    written over a cam file, masks over the run's images), before any work."""
    reads = [run_dir / "pair.txt", *(run_dir / d for d in ("cams", "images", "confidence", NETWORK_DEPTH_DIR,
                                                          "depth", opts.depth_dir))]
    check_output_file(out_ply, reads=reads, reader="fusion")
    if opts.mask_dir is not None:
        check_not_an_input(opts.mask_dir, reads, "fusion")
        check_replaceable(opts.mask_dir, MASKS_MARKER)  # a folder of the user's is never replaced
        masks, cloud = Path(opts.mask_dir).resolve(), Path(out_ply).resolve()
        if cloud == masks or masks in cloud.parents:  # the folder is replaced whole after the cloud is written
            raise SceneError(out_ply, f"lies in the --masks folder {opts.mask_dir}, which fusion replaces whole: "
                                      "choose another output")


def _fused_points(run: RunMaps, vid: int, sources: list[int], image: Path, has_conf: bool, threads: int,
                  mask_dir: Path | None):
    """One view's fused points as PLY records, and the seconds spent (reading and writing, checking);
    its mask written as a PNG into ``mask_dir`` where given."""
    ta = time.perf_counter()
    ref = run.maps(vid)
    conf_path = run.root / "confidence" / f"{vid:08d}.pfm"
    conf = read_confidence_pfm(conf_path, ref.depth.shape, run.depth_path(vid)) if has_conf else None
    srcs = [run.maps(s) for s in sources]
    tb = time.perf_counter()
    fused = fuse_view(ref, conf, srcs, run.opts, threads)
    tc = time.perf_counter()
    mask = fused > 0
    if mask_dir is not None:
        write_image(mask_dir / f"{vid:08d}.png", np.repeat(mask[..., None], 3, 2).astype(np.uint8) * 255)
    colors = read_image_u8(image)
    if colors.shape[:2] != ref.depth.shape:
        raise SceneError(image, f"size {colors.shape[:2]} differs from {run.depth_path(vid)}'s {ref.depth.shape}")
    points = view_points(fused, mask, ref, colors, conf, run.opts)
    return points, ((tb - ta) + (time.perf_counter() - tc), tc - tb)


_WORKER_RUN: RunMaps | None = None  # each worker process's own maps cache
WORKER_GROUP = 3        # consecutive views a worker takes at a time
WORKER_SPARE_MAPS = 6   # a worker's maps cache: its view's sources and this many more
DRIVER_POLL_S = 1.0     # how often a worker looks whether the fusion that started it lives


def _exit_without(driver: int):
    """End this worker once ``driver`` is gone: a fusion killed outright (the OOM killer, kill -9)
    left its workers, each with its maps cache, waiting for work for ever."""
    import threading

    def watch():
        while True:
            time.sleep(DRIVER_POLL_S)
            try:
                os.kill(driver, 0)
            except ProcessLookupError:
                os._exit(1)
            except PermissionError:  # alive, another user's (a reused pid): nothing to say
                pass

    threading.Thread(target=watch, daemon=True).start()


def _worker_init(root: Path, opts: FuseOptions, refined: frozenset, cams: dict, driver: int):
    import cv2

    global _WORKER_RUN
    cv2.setNumThreads(1)  # the processes are the parallelism
    _exit_without(driver)
    _WORKER_RUN = RunMaps(root, opts, cache_size=opts.num_sources + WORKER_SPARE_MAPS, refined=refined, cams=cams)


def _worker_views(group, has_conf, mask_dir):
    return [(vid, *_fused_points(_WORKER_RUN, vid, sources, image, has_conf, threads=1, mask_dir=mask_dir))
            for vid, sources, image in group]


def _group_size(views: int, workers: int) -> int:
    """Views a worker takes at a time: up to ``WORKER_GROUP``, fewer in small scenes so that they still spread out."""
    return max(1, min(WORKER_GROUP, views // (4 * workers)))


def _fused_views(run: RunMaps, jobs: list, has_conf: bool, workers: int, mask_dir: Path | None):
    """``(vid, points, seconds)`` for each job ``(vid, sources, image)``, in job order (masks into ``mask_dir``).

    With several workers, each process takes the next few consecutive views (up to
    ``WORKER_GROUP``) as it becomes free, so its maps cache serves the sources they share (49 DTU
    views, 2 workers: 243 depth maps read instead of 364 one view a task); at most two groups a
    worker are in flight, so finished points wait for the writer only briefly.
    """
    if workers == 1:
        for vid, sources, image in jobs:
            yield (vid, *_fused_points(run, vid, sources, image, has_conf, threads=2, mask_dir=mask_dir))
        return
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor

    # forkserver: workers start clean, not forked from a process whose engines' thread pools
    # (OpenVINO, OpenCV: reconstruct runs inference first) a fork would copy mid-state.
    ctx = multiprocessing.get_context("forkserver")
    with ProcessPoolExecutor(workers, mp_context=ctx, initializer=_worker_init,
                             initargs=(run.root, run.opts, run.refined, run.cams, os.getpid())) as pool:
        size = _group_size(len(jobs), workers)
        pending = deque()
        for i in range(0, len(jobs), size):
            pending.append(pool.submit(_worker_views, jobs[i: i + size], has_conf, mask_dir))
            if len(pending) >= 2 * workers:
                yield from pending.popleft().result()
        while pending:
            yield from pending.popleft().result()


def view_points(fused: np.ndarray, mask: np.ndarray, ref: ViewMaps, colors: np.ndarray,
                conf: np.ndarray | None = None, opts: FuseOptions | None = None) -> np.ndarray:
    """The world points of the masked pixels of one view, as :func:`point_record`s of ``opts``
    (float32 xyz, float64 with ``opts.coordinates`` float64; with ``opts.normals``, a unit normal facing the camera, from ``fused`` at half size over ``NORMAL_WINDOW``
    pixels there, and where that has none (a pixel without kept neighbours) the direction back to
    the camera; uchar rgb; quality).

    ``fused`` and ``mask`` are ``(H, W)``, ``colors`` ``(H, W, 3)`` uint8, ``conf`` ``(H, W)`` or None (quality 1).
    """
    opts = opts or FuseOptions()
    ftype = np.float64 if opts.coordinates == "float64" else np.float32  # the camera's centre far from the origin
    vv, uu = np.nonzero(mask)
    flat = vv * mask.shape[1] + uu  # np.take on flat indices: a third of the time of [vv, uu]
    d = np.take(fused, flat)
    kinv = np.linalg.inv(ref.intrinsic)
    # camera -> world: x_w = R^T (x_c - t); fold K^-1 and R^T into one affine map of (u d, v d, d).
    r, t = ref.extrinsic[:3, :3], ref.extrinsic[:3, 3]
    a = (r.T @ kinv).astype(ftype)
    b = (-r.T @ t).astype(ftype)
    d = d.astype(ftype, copy=False)
    ud = uu.astype(ftype) * d
    vd = vv.astype(ftype) * d
    rec = np.empty(len(d), point_record(opts))
    for i, axis in enumerate("xyz"):
        rec[axis] = a[i, 0] * ud + a[i, 1] * vd + a[i, 2] * d + b[i]
    if opts.normals:
        half, k_half = depth_to_half_size(fused, ref.intrinsic)
        n = depth_to_normals(half, k_half, NORMAL_WINDOW) @ r.astype(np.float32)  # rows: (R^T n)^T = n^T R
        n = np.take(n.reshape(-1, 3), (vv // 2) * half.shape[1] + uu // 2, axis=0)
        none = np.flatnonzero(~n.any(axis=1))  # meshers count a zero normal as bad data
        if len(none):
            back = b - np.stack([rec[axis][none] for axis in "xyz"], axis=1)  # b: the camera's centre
            n[none] = back / np.maximum(np.linalg.norm(back, axis=1, keepdims=True), 1e-30)
        for i, axis in enumerate(NORMAL_FIELDS):
            rec[axis] = n[:, i]
    rgb = np.take(colors.reshape(-1, 3), flat, axis=0)
    rec["red"], rec["green"], rec["blue"] = rgb[:, 0], rgb[:, 1], rgb[:, 2]
    rec["quality"] = np.take(conf, flat) if conf is not None else 1.0
    finite = np.isfinite(rec["x"]) & np.isfinite(rec["y"]) & np.isfinite(rec["z"])
    # a damaged map's huge depth overflows (no consistency check runs at --min-views 1): no such point
    return rec if finite.all() else rec[finite]


# The vertex count is unknown until the end: a fixed-width (zero-padded) count is written first and
# patched afterwards, so points stream straight into the file.
_COUNT_AT = ply_header(PLY_RECORD, "#").index(b"#")  # where a header's count starts, whatever the record
CUT_CHUNK = 1 << 20  # records filtered at a time by the support plane's cut


def _ply_header(record: np.dtype) -> bytes:
    """The header of a cloud of ``record``s, its count zeros (patched by :func:`_finish_ply`)."""
    return ply_header(record, "0" * 12)


def _finish_ply(f, count: int):
    f.seek(_COUNT_AT)
    f.write(f"{count:012d}".encode("ascii"))


def _fused_records(ply_path, record: np.dtype) -> np.ndarray:
    """The ``record``s of a PLY :func:`fuse` wrote, mapped from the file ``(N,)``."""
    size = len(_ply_header(record))
    with open(ply_path, "rb") as f:
        count = int(f.read(size)[_COUNT_AT: _COUNT_AT + 12])
    return np.memmap(ply_path, record, "r", offset=size, shape=(count,)) if count else np.zeros(0, record)


def _rewrite_records(ply_path, parts, record: np.dtype) -> int:
    """``ply_path`` written anew, atomically, from the ``record`` arrays ``parts`` (an iterable, so
    that they can stream from the file being replaced); returns their count."""
    count = 0
    with atomic_path(ply_path) as tmp, open(tmp, "wb") as f:
        f.write(_ply_header(record))
        for part in parts:
            f.write(part.tobytes())
            count += len(part)
        _finish_ply(f, count)
    return count


def _xyz(records: np.ndarray) -> np.ndarray:
    return np.stack([records["x"], records["y"], records["z"]], 1)


def _cut_support_plane(ply_path, record: np.dtype, plane_opts: PlaneOptions, cams: list) -> dict:
    """The cloud of ``ply_path`` (``record``s) without its support plane
    (:mod:`~supermvs_deploy.support_plane`, seen from the views' ``cams``), in place: fitted on a
    sample of the file, which is then filtered ``CUT_CHUNK`` records at a time (memory bounded
    whatever the cloud's size). Returns the plane's record."""
    centres = np.array([c.center for c in cams])
    if plane_opts.when == "auto":
        why = ring_refusal(centres, np.array([c.axis for c in cams]), plane_opts)
        if why is not None:
            return {"found": False, "why": why}
    records = _fused_records(ply_path, record)
    n = len(records)
    plane = cloud_to_support_plane(_xyz(records[fit_sample(n)]), centres, plane_opts)  # the sample only read
    if plane is None:
        return {"found": False, "why": f"{n} points, too few to fit a plane" if n < 3 else
                f"no plane holding {plane_opts.min_share:.0%} of the points with every camera on one side "
                "and most of the rest of the cloud on theirs"}
    chunks = (records[a: a + CUT_CHUNK] for a in range(0, n, CUT_CHUNK))
    kept = _rewrite_records(ply_path, (c[points_above_plane(_xyz(c), plane)] for c in chunks), record)
    return {"found": True, "normal": [round(float(x), 6) for x in plane[0]], "offset": float(plane[1]),
            "thickness": float(plane[2]), "removed": int(n - kept)}


def records_to_voxel_means(records: np.ndarray, size: float) -> np.ndarray:
    """One record per cubic voxel of side ``size`` (from the cloud's minimum corner): the mean of its
    points' positions, colours and quality, and their normals' mean direction where they have
    normals. ``(N,) -> (M,)`` records of the same dtype, voxels in key order."""
    if len(records) == 0:
        return records[:0].copy()
    ids = points_to_voxel_ids(_xyz(records).astype(np.float64), size)
    _, inv, count = np.unique(ids, return_inverse=True, return_counts=True)
    out = np.empty(len(count), records.dtype)
    for name in records.dtype.names:
        mean = np.bincount(inv, weights=records[name].astype(np.float64), minlength=len(count)) / count
        out[name] = np.round(mean) if records.dtype[name].kind == "u" else mean
    if NORMAL_FIELDS[0] not in records.dtype.names:
        return out
    normals = np.stack([out[n] for n in NORMAL_FIELDS], 1)
    length = np.linalg.norm(normals, axis=1)
    normals = np.divide(normals, length[:, None], out=np.zeros_like(normals), where=length[:, None] > 0)
    for i, name in enumerate(NORMAL_FIELDS):
        out[name] = normals[:, i]
    return out


def _postprocess(ply_path, opts: FuseOptions, cams: list, points: int) -> tuple[int, dict | None]:
    """The support plane cut away (:func:`_cut_support_plane`, the views' ``cams``), then voxel
    means (:func:`records_to_voxel_means`) and Open3D's statistical outlier removal (whole cloud in
    memory), every field kept. ``points``: the cloud's count. Returns the points left and the plane's
    record."""
    record = point_record(opts)
    plane_record = None
    if opts.support_plane is not None:
        plane_record = _cut_support_plane(ply_path, record, opts.support_plane, cams)
        points -= plane_record.get("removed", 0)
    if opts.voxel is None and opts.outlier_std is None:
        return points, plane_record
    records = np.array(_fused_records(ply_path, record))  # in memory: the file is written anew below
    if opts.voxel is not None:
        records = records_to_voxel_means(records, opts.voxel)
    if opts.outlier_std is not None and len(records) > 20:
        from ._open3d import require_open3d

        o3d = require_open3d()
        pc = o3d.geometry.PointCloud()
        pc.points = o3d.utility.Vector3dVector(_xyz(records).astype(np.float64))
        _, kept = pc.remove_statistical_outlier(nb_neighbors=20, std_ratio=opts.outlier_std)
        records = records[np.sort(np.asarray(kept, dtype=np.int64))]
    return _rewrite_records(ply_path, [records], record), plane_record

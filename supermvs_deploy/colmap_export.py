"""COLMAP export: a run folder's depth maps to an undistorted COLMAP dense workspace.

Writes what COLMAP's own fusion (``colmap stereo_fusion``) and meshers read after its
PatchMatch: ``images/NAME`` (the images the network saw), ``sparse/`` (one ``PINHOLE`` camera per
view, the poses, and 3D points sampled from the depth maps: about ``points_per_view`` per view,
each observed by its view and by the sources whose depth agrees; COLMAP's fusion ranks
overlapping images by shared points, its PatchMatch takes depth ranges from them),
``stereo/depth_maps/NAME.geometric.bin`` and
``stereo/normal_maps/NAME.geometric.bin`` (``input_type`` picks the ``photometric`` suffix
instead), ``stereo/fusion.cfg`` (the views to fuse) and ``stereo/patch-match.cfg`` (each view's
sources from pair.txt), then ``export.json``. Pixels whose confidence is below
``min_confidence`` get depth 0 (COLMAP's "none"; its fusion has no photometric filter of its
own), as do pixels without a normal. Normals come from the depth map (see
:func:`supermvs_deploy.geometry.depth_to_normals`). NAME is the view's COLMAP image name (from
the scene's ``import.json``) with a ``.png`` suffix, else ``NNNNNNNN.png``. The workspace appears
whole or not at all.

Conventions: depth maps hold camera z (COLMAP's too), normals are unit vectors in camera
coordinates facing the camera, as COLMAP's PatchMatch writes them. A dense workspace is read by
COLMAP's MVS code (PatchMatch, fusion), which puts pixel ``(col, row)`` at ``(col, row)`` of the
model's cameras, where its SfM puts it at ``(col + 0.5, row + 0.5)``. So the cameras and sparse
keypoints here carry our principal point and pixel coordinates unshifted: COLMAP's fusion then
puts our depths where we measured them (exact depths of a synthetic scene: median 0.47 mm from
the surface, as our own fusion's 0.48; with the half-pixel shift 1.17 mm). Units are the run's.
"""

from __future__ import annotations

import math
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path, PurePosixPath

import numpy as np

from .colmap_formats import ColmapImage, ColmapModel, ColmapPoints, pinhole_camera, rotation_to_quaternion
from .colmap_formats import check_image_name, write_dense_map, write_model
from .colmap_import import EXPORT_MARKER as MARKER
from .colmap_import import MARKER as IMPORT_MARKER
from .errors import OptionsError, SceneError
from .formats import (atomic_dir, has_confidence, read_confidence_pfm, read_depth_pfm, read_json_object,
                      write_bytes_atomic, write_json_atomic, write_text_atomic)
from .geometry import camera_to_world, depth_to_normals, project_points
from .scene import check_same_pose, find_image, read_cam, read_image_u8, read_pair

INPUT_TYPES = ("geometric", "photometric")
DECIMATE = 4      # the sparse points look depths up in every 4th pixel of each map
REL_DEPTH = 0.01  # relative depth agreement for a source to observe a sparse point
MVS_OFFSET = 0.0  # COLMAP's MVS code puts pixel centres at integer coordinates, as we do (see above)


@dataclass
class ExportOptions:
    """Options of :func:`export_colmap`; ``validate()`` names the first bad field."""

    min_confidence: float = 0.5    # as supermvs-fuse's photometric filter; 0 keeps every depth
    input_type: str = "geometric"  # the suffix COLMAP's fusion is told to read (--input_type)
    binary: bool = True            # sparse model as .bin (else .txt)
    points_per_view: int = 1000    # sparse points sampled from each depth map

    def validate(self) -> "ExportOptions":
        if self.points_per_view < 1:
            raise OptionsError(f"points_per_view: must be at least 1, got {self.points_per_view}")
        if not 0 <= self.min_confidence <= 1:
            raise OptionsError(f"min_confidence: must be in [0, 1], got {self.min_confidence}")
        if self.input_type not in INPUT_TYPES:
            raise OptionsError(f"input_type: expected one of {INPUT_TYPES}, got {self.input_type!r}")
        return self


@dataclass
class ExportReport:
    out: Path
    views: int = 0
    pixels: int = 0       # depth pixels written, over all views
    points: int = 0       # sparse points in sparse/
    seconds: float = 0.0
    # views whose intrinsics have skew, which COLMAP's PINHOLE lacks: (cam file, pixels it moves at most)
    skewed: list = field(default_factory=list)


def scene_names(scene_dir, run_dir=None) -> dict[int, str]:
    """View id -> COLMAP image name, from an imported scene's ``import.json`` ({} for other scenes).
    With ``run_dir``, a run whose cameras are not the scene's poses is refused (another scene's
    views would get these names)."""
    if not Path(scene_dir).is_dir():  # a mistyped --scene must not lose the names silently
        raise SceneError(scene_dir, "no such folder")
    if run_dir is not None:
        for cam in sorted((Path(run_dir) / "cams").glob("*_cam.txt")):
            theirs = Path(scene_dir) / "cams" / cam.name
            if not theirs.is_file():
                raise SceneError(theirs, "missing camera of a view the run has: the run was made from another scene")
            check_same_pose(cam, theirs)
    path = Path(scene_dir) / IMPORT_MARKER
    if not path.is_file():
        return {}
    try:
        names = {int(k): v["name"] for k, v in read_json_object(path)["views"].items()}
    except (ValueError, KeyError, TypeError, AttributeError) as exc:
        raise SceneError(path, f"not an import record: {exc!r}") from None
    for vid, name in names.items():  # the exporter writes files by these names
        if not isinstance(name, str):
            raise SceneError(path, f"view {vid}: name {name!r} is not a string")
        check_image_name(path, name, f"view {vid}")
    return names


def _export_name(vid: int, names: dict[int, str]) -> str:
    name = names.get(vid)
    return str(PurePosixPath(name).with_suffix(".png")) if name else f"{vid:08d}.png"


def check_export_names(where, vids, names: dict[int, str], text: bool = False) -> None:
    """Refuse (:class:`SceneError` naming ``where``) two of the views ``vids`` whose export names
    (:func:`_export_name`) would be one: COLMAP names that differ only in the suffix; with ``text`` (a
    .txt model), a name with white space, where COLMAP's text reader cuts it."""
    seen = {}
    for vid in sorted(vids):
        name = _export_name(vid, names)
        if text and any(c.isspace() for c in name):
            raise SceneError(where, f"view {vid}'s name {name!r} holds white space, at which COLMAP's text model "
                                    "reader cuts it: export without --text (a binary model)")
        if name in seen:
            first = seen[name]
            raise SceneError(where, f"views {first} and {vid} would both be {name} in COLMAP (their names "
                                    f"{names.get(first, name)!r} and {names.get(vid, name)!r} differ only in the suffix)")
        seen[name] = vid


def depth_maps_to_points(maps: dict, pairs: dict, per_view: int) -> tuple[ColmapPoints, dict]:
    """Sparse 3D points sampled from depth maps, for a COLMAP model.

    ``maps``: view id -> (depth map decimated by ``DECIMATE`` (h, w), intrinsic (3, 3) and
    extrinsic (4, 4) of the full map, full size (H, W)). Each view's depths on a grid of about
    ``per_view`` pixels become points, observed by that view and by each of its ``pairs`` sources
    where the point lands in front, inside, on a depth within ``REL_DEPTH``; points no source
    confirms are dropped. Returns the points (ids from 1, images ``view id + 1``) and per view its
    keypoints: ``(N, 2)`` in COLMAP's MVS pixel convention (ours) and their point ids ``(N,)``.
    """
    triples, keypoints, counts = [], {vid: [] for vid in maps}, dict.fromkeys(maps, 0)
    xyz_all, next_id = [], 1
    for ref in sorted(maps):
        small, k, e, _ = maps[ref]
        stride = max(1, round(math.sqrt(small.size / per_view)))
        vv, uu = np.nonzero(small[::stride, ::stride] > 0)
        d = small[vv * stride, uu * stride].astype(np.float64)
        uv_ref = np.stack([uu, vv], 1).astype(np.float64) * stride * DECIMATE
        xyz = camera_to_world((np.c_[uv_ref, np.ones(len(d))] * d[:, None]) @ np.linalg.inv(k).T, e)
        seen = [(ref, uv_ref, np.ones(len(d), bool))]
        for src, _ in pairs.get(ref, []):
            if src not in maps:
                continue
            s_small, s_k, s_e, (s_h, s_w) = maps[src]
            uv, z = project_points(xyz, s_k, s_e)
            cell = np.rint(np.nan_to_num(uv, nan=-1.0) / DECIMATE).astype(np.int64)
            ok = (np.isfinite(uv).all(1) & (uv[:, 0] > -0.5) & (uv[:, 1] > -0.5) & (uv[:, 0] < s_w - 0.5)
                  & (uv[:, 1] < s_h - 0.5) & (cell[:, 0] < s_small.shape[1]) & (cell[:, 1] < s_small.shape[0]))
            ds = np.zeros(len(z))
            ds[ok] = s_small[cell[ok, 1], cell[ok, 0]]
            seen.append((src, uv, ok & (ds > 0) & (np.abs(z - ds) < REL_DEPTH * z)))
        keep = np.flatnonzero(np.any([ok for _, _, ok in seen[1:]], axis=0)) if len(seen) > 1 else np.zeros(0, int)
        ids = next_id + np.arange(len(keep))
        next_id += len(keep)
        xyz_all.append(xyz[keep])
        for vid, uv, ok in seen:
            sel = ok[keep]
            n = int(sel.sum())
            keypoints[vid].append((uv[keep][sel] + MVS_OFFSET, ids[sel]))
            triples.append(np.stack([ids[sel], np.full(n, vid + 1), counts[vid] + np.arange(n)], 1))
            counts[vid] += n
    track = np.concatenate(triples) if triples else np.zeros((0, 3), np.int64)
    track = track[np.argsort(track[:, 0], kind="stable")]
    n_points = next_id - 1
    xyz = np.concatenate(xyz_all) if xyz_all else np.zeros((0, 3))
    points = ColmapPoints(ids=np.arange(1, n_points + 1), xyz=xyz, rgb=np.full((n_points, 3), 128, np.uint8),
                          error=np.zeros(n_points),
                          track_start=np.r_[0, np.cumsum(np.bincount(track[:, 0], minlength=n_points + 1)[1:])],
                          track_image=track[:, 1], track_point2d=track[:, 2])
    per_view = {vid: (np.concatenate([a for a, _ in kp]) if kp else np.zeros((0, 2)),
                      np.concatenate([b for _, b in kp]) if kp else np.zeros(0, np.int64))
                for vid, kp in keypoints.items()}
    return points, per_view


def export_colmap(run_dir, out_dir, opts: ExportOptions | None = None, names: dict[int, str] | None = None,
                  progress: bool = True) -> ExportReport:
    """Write the COLMAP dense workspace ``out_dir`` from the run folder ``run_dir``."""
    from tqdm import tqdm

    opts = (opts or ExportOptions()).validate()
    t0 = time.perf_counter()
    run, out = Path(run_dir), Path(out_dir)
    pairs = read_pair(run / "pair.txt")
    names = names or {}
    views = {}
    for vid in sorted(pairs):  # every input is checked before anything is written
        depth = run / "depth" / f"{vid:08d}.pfm"
        image = find_image(run / "images", vid)
        if not depth.is_file():
            raise SceneError(depth, "missing depth map (run supermvs-infer to finish the run)")
        if image is None:
            raise SceneError(run / "images" / f"{vid:08d}.png", "missing image")
        views[vid] = (depth, image, read_cam(run / "cams" / f"{vid:08d}_cam.txt"), _export_name(vid, names))
    check_export_names(run, views, names, text=not opts.binary)
    has_conf = has_confidence(run)
    report = ExportReport(out=out)
    with atomic_dir(out, MARKER) as tmp:
        maps = {}
        for vid, (depth_path, image_path, cam, name) in tqdm(views.items(), desc="export", unit="view",
                                                              disable=not progress):
            depth = read_depth_pfm(depth_path)
            size = read_image_u8(image_path).shape[:2]  # decoded: the workspace gets images COLMAP can read
            if size != depth.shape:
                raise SceneError(image_path, f"size {size} differs from {depth_path}'s {depth.shape}")
            if opts.min_confidence > 0 and has_conf:  # as fusion: a run with confidence has it for every view
                conf = read_confidence_pfm(run / "confidence" / f"{vid:08d}.pfm", depth.shape, depth_path)
                depth[conf < opts.min_confidence] = 0
            normals = depth_to_normals(depth, cam.intrinsic).astype(np.float32)
            depth[~normals.any(axis=2)] = 0  # COLMAP's fusion needs a normal at every depth it fuses
            write_bytes_atomic(tmp / "images" / name, image_path.read_bytes())
            write_dense_map(tmp / "stereo" / "depth_maps" / f"{name}.{opts.input_type}.bin", depth)
            write_dense_map(tmp / "stereo" / "normal_maps" / f"{name}.{opts.input_type}.bin", normals)
            maps[vid] = (depth[::DECIMATE, ::DECIMATE].copy(), cam.intrinsic, cam.extrinsic, depth.shape)
            report.pixels += int((depth > 0).sum())
        points, keypoints = depth_maps_to_points(maps, pairs, opts.points_per_view)
        cameras, images = {}, {}
        for vid, (_, _, cam, name) in views.items():
            h, w = maps[vid][3]
            k = cam.intrinsic
            if abs(k[0, 1]) > 1e-9 * abs(k[0, 0]):  # dropped, x moves by skew * (v - cy) / fy
                report.skewed.append((str(run / "cams" / f"{vid:08d}_cam.txt"),
                                      abs(k[0, 1]) * max(abs(k[1, 2]), abs(h - 1 - k[1, 2])) / abs(k[1, 1])))
            cameras[vid + 1] = pinhole_camera(vid + 1, k, w, h, offset=MVS_OFFSET)
            images[vid + 1] = ColmapImage(vid + 1, rotation_to_quaternion(cam.extrinsic[:3, :3]),
                                          cam.extrinsic[:3, 3].copy(), vid + 1, name, *keypoints[vid])
        write_model(tmp / "sparse", ColmapModel(cameras, images, points), binary=opts.binary)
        order = [views[vid][3] for vid in sorted(views)]
        write_text_atomic(tmp / "stereo" / "fusion.cfg", "\n".join(order) + "\n")
        write_text_atomic(tmp / "stereo" / "patch-match.cfg", "".join(
            f"{views[vid][3]}\n{', '.join(views[s][3] for s, _ in pairs[vid] if s in views) or '__auto__, 20'}\n"
            for vid in sorted(views)))
        report.views = len(views)
        report.points = len(points)
        report.seconds = round(time.perf_counter() - t0, 3)
        record = {"run": str(run), "options": asdict(opts), "views": {f"{vid:08d}": views[vid][3] for vid in views},
                  "pixels": report.pixels, "points": report.points}
        write_json_atomic(tmp / MARKER, record)
    return report

"""COLMAP import: a sparse model and its images to an MVSNet-layout scene.

Reads the model with our own reader (:mod:`supermvs_deploy.colmap_formats`; binary or text).
Cameras with lens distortion are undistorted first by COLMAP's undistorter (pycolmap, the
'colmap' extra), so the network sees pinhole images; pinhole models need no pycolmap. Per view:
the depth range comes from the 3D points the image observes (``depth_percentiles`` of their
depths, widened by ``depth_margin`` of that span on both sides); a view observing fewer than
``min_points`` points has no usable range and is left out, by name. Sources are ranked by
MVSNet's view-selection score over shared 3D points (``colmap2mvsnet.py``: each shared point adds
``exp(-(theta - 5)^2 / (2 sigma^2))`` for the baseline angle theta in degrees, sigma 1 below 5
degrees and 10 above). Views are numbered in the order of their COLMAP names, so a video keeps
its order. ``import.json``, written last, maps each view to its COLMAP name and image id and
records each view's point count, reprojection error and the share of its points inside its range.
With ``masks`` (COLMAP's ``mask_path`` layout: ``NAME.png`` for image ``NAME``, object where a
channel is above 0) each view's mask is written as ``masks/NNNNNNNN.png`` (0 or 255), resampled
onto the undistorted image where the camera had lens distortion, for ``supermvs-infer --masks``.

Conventions as in :mod:`supermvs_deploy.scene` (world-to-camera extrinsics, pixel centres at
integer coordinates, depth as z); COLMAP's half-pixel shift is applied by the format module.
COLMAP's scale is arbitrary: the depth ranges follow the points, nothing assumes a unit.
"""

from __future__ import annotations

import math
import os
import shutil
import tempfile
import time
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path

import numpy as np

from .colmap_formats import ColmapModel, image_count, model_files, read_model, write_model
from .errors import OptionsError, SceneError
from .formats import (atomic_dir, check_replaceable, file_stamps, read_json_object, write_bytes_atomic,
                      write_json_atomic)
from .geometry import project_points
from .scene import Camera, read_image_u8, read_mask, read_mask_sized, write_cam, write_image, write_pair

MARKER = "import.json"
EXPORT_MARKER = "export.json"  # colmap_export's marker (that module imports this one)
# MVSNet's view-selection score (colmap2mvsnet.py): preferred baseline angle and spreads, in degrees.
THETA0, SIGMA1, SIGMA2 = 5.0, 1.0, 10.0
_COPY_AS = {".jpg": ".jpg", ".jpeg": ".jpg", ".png": ".png"}  # image types read_scene takes as they are


@dataclass
class ImportOptions:
    """Options of :func:`import_colmap`; ``validate()`` names the first bad field."""

    min_points: int = 10                                   # observed 3D points a view needs for a depth range
    depth_percentiles: tuple[float, float] = (1.0, 99.0)   # of the observed points' depths
    depth_margin: float = 0.1                              # share of that span added below and above
    depth_num: int = 192
    max_sources: int = 10
    masks: str | None = None                               # COLMAP-layout object masks (NAME.png per image)

    def validate(self) -> "ImportOptions":
        if self.min_points < 1:
            raise OptionsError(f"min_points: must be at least 1, got {self.min_points}")
        lo, hi = self.depth_percentiles
        if not 0 <= lo < hi <= 100:
            raise OptionsError(f"depth_percentiles: need 0 <= low < high <= 100, got {lo}, {hi}")
        if not 0 <= self.depth_margin < math.inf:  # inf gave cams of an infinite depth range
            raise OptionsError(f"depth_margin: must be 0 or more and finite, got {self.depth_margin}")
        if self.depth_num < 2:
            raise OptionsError(f"depth_num: must be at least 2, got {self.depth_num}")
        if self.max_sources < 1:
            raise OptionsError(f"max_sources: must be at least 1, got {self.max_sources}")
        if self.masks is not None and not Path(self.masks).is_dir():
            raise OptionsError(f"masks: not a folder: {self.masks}")
        return self


@dataclass
class ImportReport:
    out: Path
    views: int = 0
    skipped: dict = field(default_factory=dict)       # COLMAP name -> why it was left out
    undistorted: bool = False
    points: int = 0
    median_reprojection_px: float = float("nan")      # over all observations of the kept views
    min_share_in_range: float = float("nan")          # the worst view's share of its points inside its range
    seconds: float = 0.0


# ---------------------------------------------------------------- array functions

def depths_to_range(z: np.ndarray, percentiles=(1.0, 99.0), margin: float = 0.1) -> tuple[float, float]:
    """A depth range ``(depth_min, depth_max)`` from the depths ``(N,)`` (all > 0) of a view's points.

    The percentiles' span widened by ``margin`` of itself on each side, and by at least 1 % of the
    far depth (a flat scene facing the camera has almost no span); ``depth_min`` stays above half
    the near percentile, so it is positive.
    """
    lo, hi = (float(v) for v in np.percentile(z, percentiles))
    pad = max(margin * (hi - lo), 0.01 * hi)
    return max(lo - pad, 0.5 * lo), hi + pad


def tracks_to_view_scores(centers: np.ndarray, xyz: np.ndarray, track_point: np.ndarray,
                          track_view: np.ndarray, chunk: int = 1 << 22) -> np.ndarray:
    """MVSNet's view-selection scores ``(V, V)`` (symmetric, zero diagonal).

    ``centers`` (V, 3) camera centres, ``xyz`` (P, 3) points, and the observations as two (T,)
    arrays: point index and view index. Points are grouped by track length so each group is one
    ``(n, L, L)`` array of baseline angles.
    """
    v = len(centers)
    obs = np.unique(np.stack([track_point, track_view], 1), axis=0)  # a view counts once per point
    tp, tv = obs[:, 0], obs[:, 1]
    starts = np.flatnonzero(np.r_[True, tp[1:] != tp[:-1]])
    lengths = np.diff(np.r_[starts, len(tp)])
    scores = np.zeros(v * v)
    for length in np.unique(lengths[lengths >= 2]):
        group = starts[lengths == length]
        step = max(1, chunk // (length * length))
        for a in range(0, len(group), step):
            first = group[a:a + step]
            idx = first[:, None] + np.arange(length)               # (n, L)
            views = tv[idx]
            rays = centers[views] - xyz[tp[first]][:, None, :]     # (n, L, 3) point to camera
            rays /= np.linalg.norm(rays, axis=2, keepdims=True)
            cos = np.clip(np.einsum("nld,nmd->nlm", rays, rays), -1.0, 1.0)
            theta = np.degrees(np.arccos(cos))
            sigma = np.where(theta <= THETA0, SIGMA1, SIGMA2)
            w = np.exp(-((theta - THETA0) ** 2) / (2 * sigma**2))
            pair = views[:, :, None] * v + views[:, None, :]
            off = ~np.eye(length, dtype=bool)[None].repeat(len(first), 0)
            keys, slot = np.unique(pair[off], return_inverse=True)  # not a (V, V) bincount per chunk
            scores[keys] += np.bincount(slot, weights=w[off])
    return scores.reshape(v, v)


def mask_to_undistorted(mask: np.ndarray, distorted, pinhole, rows: int = 256) -> np.ndarray:
    """The object mask ``(h, w)`` bool of a camera with lens distortion, resampled (nearest) onto
    the pixels ``(H, W)`` of the pinhole camera the undistorter made of it; both are
    :class:`~supermvs_deploy.colmap_formats.ColmapCamera`. Pixels seeing outside the original image
    are background. Needs pycolmap (its camera models' distortion)."""
    from ._pycolmap import require_pycolmap

    pycolmap = require_pycolmap("Undistorting masks")
    cam = pycolmap.Camera(model=distorted.model, width=distorted.width, height=distorted.height,
                          params=list(distorted.params))
    kinv = np.linalg.inv(pinhole.intrinsic())
    out = np.zeros((pinhole.height, pinhole.width), bool)
    for top in range(0, pinhole.height, rows):  # in bands: a 12 MP image's rays at once would take 1 GB
        v, u = np.mgrid[top: min(top + rows, pinhole.height), 0: pinhole.width]
        xy = np.rint(cam.img_from_cam(np.stack([u.ravel(), v.ravel(), np.ones(u.size)], 1) @ kinv.T) - 0.5)
        inside = (xy[:, 0] >= 0) & (xy[:, 1] >= 0) & (xy[:, 0] < mask.shape[1]) & (xy[:, 1] < mask.shape[0])
        band = np.zeros(u.size, bool)  # COLMAP's pixel centres sit at +0.5, hence the shift above
        band[inside] = mask[xy[inside, 1].astype(int), xy[inside, 0].astype(int)]
        out[top: top + len(v)] = band.reshape(v.shape)
    return out


def scores_to_pairs(scores: np.ndarray, max_sources: int) -> dict[int, list[tuple[int, float]]]:
    """Per view, its best ``max_sources`` sources with a positive score, best first."""
    pairs = {}
    for ref, row in enumerate(scores):
        order = np.argsort(-row, kind="stable")
        order = order[(order != ref) & (row[order] > 0)][:max_sources]
        pairs[ref] = [(int(j), float(row[j])) for j in order]
    return pairs


# ---------------------------------------------------------------- finding the input

def find_model(path: Path) -> Path | None:
    """The model folder of a model folder or a COLMAP workspace (``path`` itself, else of the numbered
    models in ``path/sparse/`` or ``path`` the one with the most images, else ``path/sparse``), or
    ``None``; a model with some of its files missing stops here (:class:`SceneError`)."""
    if model_files(path) is not None:
        return path

    def numbered(folder):
        return sorted((p for p in folder.glob("*") if p.is_dir() and p.name.isdigit() and model_files(p) is not None),
                      key=lambda p: int(p.name))

    models = numbered(path / "sparse") or numbered(path)  # a workspace, or its sparse/ (COLMAP's mapper writes 0, 1, ...)
    if len(models) > 1:
        return max(models, key=image_count)
    if models:
        return models[0]
    return path / "sparse" if model_files(path / "sparse") is not None else None


def locate_model(path, images=None) -> tuple[Path, Path]:
    """``(model folder, images folder)`` for a model folder or a COLMAP workspace (:func:`find_model`).

    The images are ``images`` when given, else the workspace's ``images/`` (beside ``sparse/``), else
    the photo folder an ``sfm`` workspace records.
    """
    path = Path(path)
    if not path.is_dir():
        raise SceneError(path, "no such folder")
    model = find_model(path)
    if model is None:
        raise SceneError(path, "no COLMAP model here, in sparse/N/ or sparse/ (cameras, images and points3D "
                               "as .bin or .txt)")
    if images is not None:
        return model, Path(images)
    # as spelled (a record compares it), then above the current folder: a model given as '.' finds ../../images
    roots = [model, *model.parents, *Path(os.path.abspath(model)).parents[len(model.parents):]][:4]
    for root in roots:
        if (root / "images").is_dir():
            return model, root / "images"
        if (root / "sfm.json").is_file():
            photos = read_json_object(root / "sfm.json").get("photos")
            if not isinstance(photos, str):
                raise SceneError(root / "sfm.json", "names no photos folder (not written by supermvs sfm?)")
            return model, Path(photos)
    raise SceneError(model, "found the model but no images/ folder beside it; pass the images folder (--images)")


# ---------------------------------------------------------------- the step

# COLMAP's undistorter picks its image writer by a name's extension and has none for others (a
# phone's .HEIC, which sfm converts under its own name) nor reads every format OpenCV does (.webp):
# those images go through it as PNGs
UNDISTORT_WRITES = (".jpg", ".jpeg", ".png", ".tif", ".tiff", ".bmp")


def _undistort(model: ColmapModel, images_dir: Path, work: Path, progress: bool) -> tuple[ColmapModel, Path]:
    """COLMAP's undistorter into ``work``: the pinhole model and its images, under their names.

    COLMAP is handed a binary copy of the model (its text reader cuts an image name at a space) and
    links to the images, or a PNG under a name of its own for one with another extension."""
    from ._pycolmap import quiet, require_pycolmap, run_with_progress

    pycolmap = require_pycolmap("Undistorting a COLMAP model with lens distortion")
    renamed, images = {}, {}  # the name the undistorter sees -> the image's own; its images under those names
    taken = {im.name for im in model.images.values()}
    for iid, im in model.images.items():
        seen_as = im.name
        if Path(im.name).suffix.lower() not in UNDISTORT_WRITES:
            seen_as = next(c for k in range(len(taken) + 1)
                           for c in [f"{im.name}{f'.{k}' if k else ''}.png"] if c not in taken)
            taken.add(seen_as)
            renamed[seen_as] = im.name
        copy = work / "photos" / seen_as
        copy.parent.mkdir(parents=True, exist_ok=True)
        if seen_as in renamed:
            write_image(copy, read_image_u8(images_dir / im.name))
        else:
            copy.symlink_to((images_dir / im.name).resolve())
        images[iid] = replace(im, name=seen_as)
    write_model(work / "model", ColmapModel(model.cameras, images, model.points), binary=True)

    def count():
        return sum(1 for p in (work / "images").rglob("*") if p.is_file()) if (work / "images").is_dir() else 0

    with quiet(pycolmap):
        run_with_progress(lambda: pycolmap.undistort_images(str(work), str(work / "model"), str(work / "photos")),
                          count, len(images), "undistort", "image", progress)
    for im in sorted(images.values(), key=lambda im: im.name):  # COLMAP skips, with a log line, what it cannot read
        if not (work / "images" / im.name).is_file():
            raise SceneError(images_dir / renamed.get(im.name, im.name),
                             "COLMAP's undistorter could not read it; save it as PNG or JPEG")
    undistorted = read_model(work / "sparse")
    for im in undistorted.images.values():
        if im.name in renamed:
            os.replace(work / "images" / im.name, work / "images" / renamed[im.name])  # read by content: a PNG
            im.name = renamed[im.name]
    return undistorted, work / "images"


def input_stamps(model_dir: Path, images_dir: Path, names, masks=None) -> dict:
    """What an import depends on besides its options (:func:`~supermvs_deploy.formats.file_stamps`):
    the model's files, its images ``names`` and their masks in ``masks``, so that a model mapped or
    aligned again in place, or an image or mask replaced, is imported again."""
    files = model_files(model_dir) or {}
    stamps = {"model": file_stamps(model_dir, sorted(p.name for p in files.values())),
              "images": file_stamps(images_dir, sorted(names))}
    if masks is not None:
        stamps["masks"] = file_stamps(masks, [f"{name}.png" for name in sorted(names)])
    return stamps


def _distorted_cameras(model) -> list:
    """The cameras of ``model``'s images that are no pinhole camera, by id (a model may keep unregistered
    images' cameras, which decide nothing)."""
    used = {im.camera_id for im in model.images.values()}
    return sorted((model.cameras[c] for c in used if model.cameras[c].intrinsic() is None), key=lambda c: c.id)


def import_colmap(model_dir, images_dir, out_dir, opts: ImportOptions | None = None, progress: bool = True,
                  warn=print) -> ImportReport:
    """Write the MVSNet-layout scene ``out_dir`` for the COLMAP model ``model_dir`` and its images."""
    opts = (opts or ImportOptions()).validate()
    t0 = time.perf_counter()
    model_dir, images_dir, out = Path(model_dir), Path(images_dir), Path(out_dir)
    check_replaceable(out, MARKER)
    model = read_model(model_dir)
    missing = [im for im in sorted(model.images.values(), key=lambda im: im.name)
               if not (images_dir / im.name).is_file()]
    if missing:
        more = f" ({len(missing)} of {len(model.images)} model images are missing)" if len(missing) > 1 else ""
        raise SceneError(images_dir / missing[0].name, f"missing image of model image {missing[0].id}{more}")
    if opts.masks is not None:
        for im in sorted(model.images.values(), key=lambda im: im.name):
            cam = model.cameras[im.camera_id]  # before any work: a missing, unreadable or mis-sized mask stops here
            read_mask_sized(Path(opts.masks) / f"{im.name}.png", cam.height, cam.width)
    # each image's camera before any undistortion: where its mask is resampled from
    distorted = {im.name: model.cameras[im.camera_id] for im in model.images.values()} if opts.masks else None
    report = ImportReport(out=out)
    # a dense workspace of our export carries our pixel centres (as COLMAP's MVS reads them), not SfM's
    offset = 0.0 if (model_dir.resolve().parent / EXPORT_MARKER).is_file() else 0.5  # resolved: "." has no parent
    record = {"model": str(model_dir), "images": str(images_dir), "options": asdict(opts), "pixel_offset": offset,
              "inputs": input_stamps(model_dir, images_dir, [im.name for im in model.images.values()], opts.masks)}
    out.parent.mkdir(parents=True, exist_ok=True)
    work = Path(tempfile.mkdtemp(prefix=f".{out.name}.", suffix=".undistort", dir=out.parent))
    try:
        if _distorted_cameras(model):
            # COLMAP's undistorter crashes on an image of another size than its camera and fills a
            # truncated one with grey: check the originals, as the pinhole path checks its images
            for im in sorted(model.images.values(), key=lambda im: im.name):
                _read_sized(images_dir / im.name, model.cameras[im.camera_id])
            model, images_dir = _undistort(model, images_dir, work, progress)
            left = _distorted_cameras(model)
            if left:  # COLMAP leaves fisheye cameras without distortion terms as they are
                raise SceneError(model_files(model_dir)["cameras"],
                                 f"camera {left[0].id} ({left[0].model}) is not a pinhole camera even undistorted; "
                                 "give it as PINHOLE (or with distortion terms COLMAP can undo)")
            report.undistorted = True
        with atomic_dir(out, MARKER) as tmp:
            _write_scene(model, images_dir, tmp, opts, report, record, progress, warn,
                         distorted if report.undistorted else None)
    finally:
        shutil.rmtree(work, ignore_errors=True)
    report.seconds = round(time.perf_counter() - t0, 3)
    return report


def _read_sized(path: Path, cam) -> np.ndarray:
    """The image ``path`` (uint8 RGB), refused in one line where unreadable or not of its camera's size."""
    image = read_image_u8(path)
    if image.shape[:2] != (cam.height, cam.width):
        raise SceneError(path, f"is {image.shape[1]}x{image.shape[0]} but its camera {cam.id} says "
                               f"{cam.width}x{cam.height}")
    return image


def _write_scene(model: ColmapModel, images_dir: Path, out: Path, opts: ImportOptions, report: ImportReport,
                 record: dict, progress: bool, warn, distorted: dict | None = None):
    """``distorted``: each image's camera before undistortion (by name), where it was undistorted."""
    from tqdm import tqdm

    pts = model.points
    track_point = pts.track_point
    images = sorted(model.images.values(), key=lambda im: im.name)
    # each image's observations as one slice of the observations sorted by image (a scan of all of
    # them per image grew with the square of the image count)
    by_image = np.argsort(pts.track_image, kind="stable")
    sorted_images = pts.track_image[by_image]
    kept, rows = [], []
    for im in images:
        cam = model.cameras[im.camera_id]
        k, e = cam.intrinsic(record["pixel_offset"]), im.extrinsic
        sel = by_image[np.searchsorted(sorted_images, im.id): np.searchsorted(sorted_images, im.id, side="right")]
        xyz = pts.xyz[track_point[sel]]
        uv, z = project_points(xyz, k, e)
        front = z > 0
        if front.sum() < opts.min_points:
            report.skipped[im.name] = f"observes {int(front.sum())} 3D points in front of it (needs {opts.min_points})"
            continue
        dmin, dmax = depths_to_range(z[front], opts.depth_percentiles, opts.depth_margin)
        observed = im.xys[pts.track_point2d[sel]] - record["pixel_offset"]  # SfM's pixel centres sit at +0.5
        err = np.linalg.norm(uv[front] - observed[front], axis=1)
        inside = float(np.mean((z[front] >= dmin) & (z[front] <= dmax)))
        kept.append((im, Camera(extrinsic=e, intrinsic=k, depth_min=dmin, depth_max=dmax, depth_num=opts.depth_num)))
        rows.append({"name": im.name, "image_id": im.id, "camera_id": im.camera_id, "points": int(front.sum()),
                     "depth_min": dmin, "depth_max": dmax, "median_reprojection_px": round(float(np.median(err)), 4),
                     "share_in_range": round(inside, 4), "_err": err})
    if report.skipped:
        names = ", ".join(list(report.skipped)[:10]) + (" ..." if len(report.skipped) > 10 else "")
        warn(f"warning: left out {len(report.skipped)} view(s) with too few 3D points for a depth range: {names}")
    if len(kept) < 2:
        raise SceneError(record["model"], f"only {len(kept)} view(s) observe {opts.min_points} or more 3D points; "
                                 "a scene needs at least 2")

    kept_ids = np.array([im.id for im, _ in kept])
    order = np.argsort(kept_ids)
    where = np.minimum(np.searchsorted(kept_ids[order], pts.track_image), len(kept_ids) - 1)
    obs = kept_ids[order][where] == pts.track_image
    views = order[where[obs]]
    centers = np.array([cam.center for _, cam in kept])
    scores = tracks_to_view_scores(centers, pts.xyz, track_point[obs], views)
    linked = np.flatnonzero(scores.max(axis=1) > 0)
    if len(linked) < len(kept):  # a view without sources cannot get a depth map
        lonely = [kept[v][0].name for v in sorted(set(range(len(kept))) - set(linked.tolist()))]
        for name in lonely:
            report.skipped[name] = "shares no 3D point with another view"
        warn(f"warning: left out {len(lonely)} view(s) that share no 3D point with another: " + ", ".join(lonely[:10]))
        kept, rows, scores = [kept[v] for v in linked], [rows[v] for v in linked], scores[np.ix_(linked, linked)]
        if len(kept) < 2:
            raise SceneError(record["model"], "no two views share a 3D point")
    pairs = scores_to_pairs(scores, opts.max_sources)

    for vid, (im, cam) in enumerate(tqdm(kept, desc="import", unit="view", disable=not progress)):
        src = images_dir / im.name
        copy_as = _COPY_AS.get(src.suffix.lower())
        image = _read_sized(src, model.cameras[im.camera_id])  # a truncated image stops the import here
        if copy_as:
            write_bytes_atomic(out / "images" / f"{vid:08d}{copy_as}", src.read_bytes())
        else:
            write_image(out / "images" / f"{vid:08d}.png", image)
        write_cam(out / "cams" / f"{vid:08d}_cam.txt", cam)
        if opts.masks is not None:
            mask = read_mask(Path(opts.masks) / f"{im.name}.png")
            if distorted is not None:
                mask = mask_to_undistorted(mask, distorted[im.name], model.cameras[im.camera_id])
            write_image(out / "masks" / f"{vid:08d}.png", mask.astype(np.uint8) * 255)
    write_pair(out / "pair.txt", pairs)

    all_err = np.concatenate([r.pop("_err") for r in rows])
    report.views = len(kept)
    report.points = len(pts)
    report.median_reprojection_px = round(float(np.median(all_err)), 4)
    report.min_share_in_range = min(r["share_in_range"] for r in rows)
    record.update({"undistorted": report.undistorted, "points": report.points,
              "median_reprojection_px": report.median_reprojection_px, "min_share_in_range": report.min_share_in_range,
              "views": {f"{vid:08d}": row for vid, row in enumerate(rows)}, "skipped": report.skipped})
    write_json_atomic(out / MARKER, record)  # last: marks the scene complete

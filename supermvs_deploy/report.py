"""The run report: one self-contained HTML page per run, opened offline in any browser.

The page holds the run's summary (model and hashes, engine, precision, seconds per map and per
piece, peak memory), a gallery of every view (image | depth | confidence, with colour bars in the
scene's units), the depth error figures when the scene has ground truth (table, histogram,
sparsification curve) or cloud figures from ``supermvs-eval --json``, and a 3D viewer of the fused
cloud: three.js (vendored, see ``report_assets/``) with orbit controls, point size, colour by RGB
or by confidence (the PLY's ``quality``) and the cameras drawn as frusta. Everything is inlined:
images as JPEG data URIs, the cloud as base64 typed arrays, the viewer's script, so the page
fetches nothing and works from ``file://``.

The cloud must be the run's (most of its points on some view's depth map, within 2 %) and
finite. Points far outside the rest (beyond the 0.5-99.5 percentile box by that box's size) are
left out of the viewer; the rest is subsampled to ``max_points`` (a fixed-seed random subset) and
its coordinates are quantised to 16 bits per axis of its bounding box (1/65535 of the extent, far
below a point's on-screen size) to keep the page small.

Conventions: world-to-camera extrinsics, integer pixel coordinates at pixel centres, depth as
camera z; lengths in the scene's units (``scene.json``'s ``units`` when the scene records them).
"""

from __future__ import annotations

import base64
import html
import io
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .errors import OptionsError, SceneError
from .formats import (check_finite_points, check_output_file, file_ends_with, finished_files, has_confidence, json_text,
                      read_confidence_pfm, read_depth_pfm, read_json_object, read_ply, text_bytes, write_bytes_atomic)
from .geometry import project_points
from .colmap_export import scene_names
from .fusion import NETWORK_DEPTH_DIR
from .infer import read_made_with
from .scene import find_image, read_cam, read_image_u8
from .support_plane import evenly_sampled

ASSETS = Path(__file__).parent / "report_assets"
SHARES = tuple(np.round(np.linspace(1.0, 0.05, 20), 4))


@dataclass
class ReportOptions:
    max_points: int = 300_000  # points the viewer gets (a random subset beyond that)
    thumb_width: int = 320  # gallery thumbnails' width in pixels
    frustum: float = 0.06  # frustum depth as a share of the cloud's (or cameras') extent, at most
                           # the median distance between neighbouring cameras
    jpeg_quality: int = 85
    max_views: int = 200  # gallery cards (about 60 kB each), evenly spread over the views; frusta: every view

    def validate(self) -> "ReportOptions":
        if self.max_points < 1:
            raise OptionsError(f"max_points: must be >= 1, got {self.max_points}")
        if not 16 <= self.thumb_width <= 4096:
            raise OptionsError(f"thumb_width must be in [16, 4096], got {self.thumb_width}")
        if not 0 < self.frustum <= 1:
            raise OptionsError(f"frustum must be in (0, 1], got {self.frustum}")
        if not 10 <= self.jpeg_quality <= 100:
            raise OptionsError(f"jpeg_quality must be in [10, 100], got {self.jpeg_quality}")
        if self.max_views < 1:
            raise OptionsError(f"max_views: must be >= 1, got {self.max_views}")
        return self


@dataclass
class ReportInfo:
    path: Path
    views: int
    points_total: int
    points_shown: int
    bytes: int


def depth_to_rgb(depth: np.ndarray, d_min: float, d_max: float) -> np.ndarray:
    """``(H, W)`` depth to ``(H, W, 3)`` uint8 RGB (turbo, near = blue), pixels without depth grey."""
    import cv2

    t = np.clip(np.nan_to_num((depth - d_min) / max(d_max - d_min, 1e-12)), 0, 1)  # NaN: grey below
    rgb = cv2.applyColorMap(np.round(t * 255).astype(np.uint8), cv2.COLORMAP_TURBO)[..., ::-1].copy()
    rgb[~(depth > 0)] = 64
    return rgb


def confidence_to_rgb(conf: np.ndarray) -> np.ndarray:
    """``(H, W)`` confidence in [0, 1] to ``(H, W, 3)`` uint8 RGB (viridis, confident = yellow)."""
    import cv2

    t = np.clip(np.nan_to_num(conf), 0, 1)
    return cv2.applyColorMap(np.round(t * 255).astype(np.uint8), cv2.COLORMAP_VIRIDIS)[..., ::-1].copy()


def colorbar_rgb(colormap: str, width: int = 256, height: int = 12) -> np.ndarray:
    """A horizontal colour bar, ``(height, width, 3)`` uint8, of ``"depth"`` or ``"confidence"``."""
    ramp = np.tile(np.linspace(0, 1, width, dtype=np.float32), (height, 1))
    return depth_to_rgb(ramp + 1, 1.0, 2.0) if colormap == "depth" else confidence_to_rgb(ramp)


def camera_frusta(cams: list, sizes: list[tuple[int, int]], length: float) -> np.ndarray:
    """Line segments drawing each camera as a pyramid ``length`` deep: ``(V * 16, 3)`` world points (float64).

    ``cams`` are :class:`~supermvs_deploy.scene.Camera`, ``sizes`` their images' ``(H, W)``.
    """
    segs = []
    for cam, (h, w) in zip(cams, sizes):
        r, t = cam.extrinsic[:3, :3], cam.extrinsic[:3, 3]
        pix = np.array([[-0.5, -0.5, 1], [w - 0.5, -0.5, 1], [w - 0.5, h - 0.5, 1], [-0.5, h - 0.5, 1]]).T
        corners = (r.T @ (np.linalg.inv(cam.intrinsic) @ pix * length - t[:, None])).T
        c = cam.center
        for i in range(4):
            segs += [c, corners[i], corners[i], corners[(i + 1) % 4]]
    return np.asarray(segs, dtype=np.float64).reshape(-1, 3)


def subsample_cloud(cloud: dict, max_points: int, seed: int = 0) -> dict:
    """At most ``max_points`` of a :func:`~supermvs_deploy.formats.read_ply` cloud (fixed-seed random subset)."""
    n = len(cloud["points"])
    if n <= max_points:
        return cloud
    keep = np.sort(np.random.default_rng(seed).choice(n, max_points, replace=False))
    return {k: v[keep] for k, v in cloud.items()}


def _b64(a: np.ndarray) -> str:
    return base64.b64encode(np.ascontiguousarray(a).tobytes()).decode("ascii")


def _jpeg(rgb: np.ndarray, width: int, quality: int) -> str:
    import cv2

    h, w = rgb.shape[:2]
    if w > width:
        rgb = cv2.resize(rgb, (width, max(1, round(h * width / w))), interpolation=cv2.INTER_AREA)
    ok, buf = cv2.imencode(".jpg", rgb[..., ::-1], [cv2.IMWRITE_JPEG_QUALITY, quality])
    if not ok:
        raise SceneError("<report>", "JPEG encoding failed")
    return "data:image/jpeg;base64," + base64.b64encode(buf.tobytes()).decode("ascii")


def _png_figure(fig) -> str:
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=100, bbox_inches="tight")
    return "data:image/png;base64," + base64.b64encode(buf.getvalue()).decode("ascii")


def error_figures(per_view: dict) -> dict:
    """Figures of :func:`supermvs_deploy.demo.pixel_errors`' output: numbers, histogram and sparsification PNGs."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from .evaluate import sparsification, sparsification_ratio

    err = np.concatenate([e for e, _ in per_view.values()])
    has_conf = all(c is not None for _, c in per_view.values())  # a run without confidence maps ranks nothing
    conf = np.concatenate([c for _, c in per_view.values()]) if has_conf else None
    stats = {"pixels": int(len(err)), "median": float(np.median(err)), "mean": float(err.mean()),
             "within_1pct": float((err < 0.01).mean()),
             "sparsification": sparsification_ratio(err, conf) if has_conf else None}
    fig, ax = plt.subplots(figsize=(5, 3))
    ax.hist(np.clip(100 * err, 0, 5), bins=100, color="#4477aa")
    ax.set_xlabel("depth error, % of the depth range (clipped at 5 %)")
    ax.set_ylabel("pixels")
    hist = _png_figure(fig)
    plt.close(fig)
    fig, ax = plt.subplots(figsize=(5, 3))
    if has_conf:
        ax.plot(100 * np.array(SHARES), 100 * np.array(sparsification(err, conf, SHARES)), label="by confidence")
    ax.plot(100 * np.array(SHARES), 100 * np.array(sparsification(err, -err, SHARES)), "--", label="oracle (by error)")
    ax.axhline(100 * err.mean(), color="grey", lw=0.8, label="all pixels")
    ax.invert_xaxis()
    ax.set_xlabel("most confident pixels kept, %")
    ax.set_ylabel("mean error, % of range")
    ax.legend()
    curve = _png_figure(fig)
    plt.close(fig)
    medians = {k: float(np.median(e)) if len(e) else None for k, (e, _) in per_view.items()}
    return {"stats": stats, "histogram": hist, "sparsification": curve, "per_view_median": medians}


def _recorded_scene(run_dir: Path) -> Path | None:
    """The scene the run's ``maps.json`` says it was made from, None where it has no readable one."""
    try:
        record = read_made_with(run_dir)
    except SceneError:
        return None
    scene = record and record["made_with"].get("scene")
    return Path(scene) if isinstance(scene, str) else None


def _photo_names(scene_dir: Path | None) -> dict[int, str]:
    """View id -> the photo's name in an imported scene (``reconstruct``'s views are numbered anew);
    {} for other scenes, or where the record cannot be read (the names only label the gallery)."""
    if scene_dir is None or not scene_dir.is_dir():
        return {}
    try:
        return scene_names(scene_dir)
    except SceneError:
        return {}


def _units(scene_dir: Path | None) -> str:
    meta = scene_dir / "scene.json" if scene_dir else None
    if meta is not None and meta.is_file():
        try:
            return str(read_json_object(meta).get("units", "scene units"))
        except SceneError:
            pass
    return "scene units"


def _table(rows) -> str:
    return "<table>" + "".join(f"<tr><th>{html.escape(str(k))}</th><td>{html.escape(str(v))}</td></tr>"
                               for k, v in rows) + "</table>"


def _fixed(value) -> str:
    """A figure with three decimals; "-" for none (JSON null, NaN); any other value as it is."""
    if value is None or (isinstance(value, float) and not np.isfinite(value)):
        return "-"
    return f"{value:.3f}" if isinstance(value, (int, float)) and not isinstance(value, bool) else str(value)


FAILED_SHOWN = 20  # failed views the summary names, each with its fault


def _summary_rows(run: dict) -> list:
    """The summary table from ``run.json``; a field of another type than ours shows as it is."""
    def obj(value) -> dict:
        return value if isinstance(value, dict) else {}

    def count(value):
        return len(value) if isinstance(value, (list, dict)) else "?"

    model = obj(run.get("model"))
    rows = [("model", model.get("name", "?")), ("checkpoint sha256", model.get("checkpoint_sha256", "?")),
            ("manifest sha256", model.get("manifest_sha256", "?")), ("engine", run.get("provider", "?")),
            ("precision", model.get("precision", "?"))]
    if "median_total_seconds_per_view" in run:
        rows.append(("seconds per depth map (median)", _fixed(run["median_total_seconds_per_view"])))
    for piece, sec in obj(run.get("median_seconds_per_view")).items():
        rows.append((f"  seconds per map: {piece}", _fixed(sec)))
    for key, label in (("wall_seconds", "wall seconds"), ("peak_rss_mb", "peak memory, MB")):
        if key in run:
            rows.append((label, _fixed(run[key])))
    fc = obj(run.get("feature_cache"))
    if fc:
        rows.append(("feature cache", ", ".join(f"{k} {v}" for k, v in fc.items())))
    views = obj(run.get("views"))
    rows.append(("views processed / skipped / failed", f"{count(views.get('processed', []))} / "
                 f"{count(views.get('skipped_existing', []))} / {count(views.get('failed', {}))}"))
    failed = obj(views.get("failed"))  # which, and why: the gallery has only the views with maps
    for vid, why in list(failed.items())[:FAILED_SHOWN]:
        rows.append((f"  failed: view {vid}", why))
    if len(failed) > FAILED_SHOWN:
        rows.append(("  failed: more", f"{len(failed) - FAILED_SHOWN} more views (run.json names them)"))
    return rows


_PAGE_END = b"</html>\n"  # the last bytes of _page's


def report_is_whole(path) -> bool:
    """Whether ``path`` is a page :func:`build_report` wrote, to its last byte: a write cut short by
    a crash (nothing is synced) leaves less, which a resumed ``reconstruct`` must not keep."""
    return file_ends_with(path, _PAGE_END)


def build_report(run_dir, out_path, scene_dir=None, cloud_path=None, cloud_eval: dict | None = None,
                 options: ReportOptions | None = None, progress: bool = False, warn=print) -> ReportInfo:
    """Write the report page of ``run_dir`` to ``out_path`` (atomically) and say what it holds.

    ``scene_dir`` adds ground-truth depth figures (when it has ``depth_gt/``) and the scene's
    units; ``cloud_path`` is the fused PLY (default: ``fused.ply`` in the run folder or beside it,
    left out with a ``warn`` line where it is not the run's; a given one is refused then);
    ``cloud_eval`` is :func:`~supermvs_deploy.evaluate.cloud_metrics`' output.
    """
    from tqdm import tqdm

    opts = (options or ReportOptions()).validate()
    run_dir = Path(run_dir)
    scene_dir = Path(scene_dir) if scene_dir is not None else None
    run_json = run_dir / "run.json"
    if not run_json.is_file():
        raise SceneError(run_json, "missing file (not a supermvs-infer run folder?)")
    found = cloud_path is None  # a cloud found, not given: one that is not the run's is left out, not refused
    if found:
        cloud_path = next((c for c in (run_dir / "fused.ply", run_dir.parent / "fused.ply") if c.is_file()), None)
    scene_reads = [scene_dir / d for d in ("cams", "images", "depth_gt", "gt.ply")] if scene_dir is not None else []
    check_output_file(out_path, reader="the report", reads=[
        run_json, run_dir / "pair.txt", cloud_path, *scene_reads,
        *(run_dir / d for d in ("cams", "images", "confidence", "depth", NETWORK_DEPTH_DIR, "preview"))])
    run = read_json_object(run_json)
    stems = [p.stem for p in finished_files(run_dir / "depth", "*.pfm")]
    if not stems:
        raise SceneError(run_dir / "depth", "no depth maps")
    if scene_dir is not None and not scene_dir.is_dir():  # a mistyped scene read as one without ground truth
        raise SceneError(scene_dir, "no such folder (the run's scene)")
    scene = scene_dir if scene_dir is not None else _recorded_scene(run_dir)
    units, names = _units(scene), _photo_names(scene)

    no_cloud, left_out = {"points": np.zeros((0, 3), np.float32)}, None
    cloud = no_cloud
    if cloud_path is not None:
        try:
            cloud = read_ply(cloud_path)
            check_finite_points(cloud_path, cloud["points"])
        except SceneError as exc:  # a cloud found beside the run that cannot be shown is left out, as a foreign one
            if not found:
                raise
            left_out, cloud, cloud_path = f"{exc}; not shown", no_cloud, None
            warn(left_out)
    rng = np.random.default_rng(0)
    sample = cloud["points"][rng.choice(len(cloud["points"]), min(len(cloud["points"]), 20000),
                                        replace=False)].astype(np.float64)
    agree = np.zeros(len(sample), bool)
    cams, sizes, cards = [], [], []
    has_conf = has_confidence(run_dir)
    # thousands of views would make a page of hundreds of MB: a gallery of some, evenly spread
    carded = set(evenly_sampled(np.arange(len(stems)), opts.max_views).tolist())
    for i, stem in enumerate(tqdm(stems, desc="report", unit="view", disable=not progress)):
        depth_path = run_dir / "depth" / f"{stem}.pfm"
        depth = read_depth_pfm(depth_path)
        cam = read_cam(run_dir / "cams" / f"{stem}_cam.txt")
        cams.append(cam)
        sizes.append(depth.shape)
        if len(sample) and agree.mean() < AGREE_SHARE:  # once enough agree, no more maps to look at
            agree |= _on_the_map(sample, depth, cam)
            network = run_dir / NETWORK_DEPTH_DIR / f"{stem}.pfm"  # fusion's default input: the network's maps
            if network.is_file():
                agree |= _on_the_map(sample, read_depth_pfm(network), cam)
        if i not in carded:
            continue
        conf_path = run_dir / "confidence" / f"{stem}.pfm"
        conf = read_confidence_pfm(conf_path, depth.shape, depth_path) if has_conf and conf_path.is_file() else None
        image = find_image(run_dir / "images", int(stem)) if stem.isdigit() else None
        cards.append({"stem": stem, "name": names.get(int(stem)) if stem.isdigit() else None,
                      "range": (cam.depth_min, cam.depth_max),
                      "image": _jpeg(read_image_u8(image), opts.thumb_width, opts.jpeg_quality) if image else None,
                      "depth": _jpeg(depth_to_rgb(depth, cam.depth_min, cam.depth_max), opts.thumb_width,
                                     opts.jpeg_quality),
                      "conf": _jpeg(confidence_to_rgb(conf), opts.thumb_width, opts.jpeg_quality)
                      if conf is not None else None,
                      "coverage": float((depth > 0).mean())})

    errors = None
    if scene_dir is not None and (scene_dir / "depth_gt").is_dir():
        from .demo import pixel_errors

        errors = error_figures(pixel_errors(run_dir, scene_dir))

    if len(sample) and agree.mean() < AGREE_SHARE:
        fault = (f"{100 * (1 - agree.mean()):.0f} % of its points lie on no depth map of the run (within 2 %): "
                 "not this run's cloud (another run's, or in other units)")
        if not found:
            raise SceneError(cloud_path, fault + "; pass the run's own with --cloud")
        left_out, cloud = f"{cloud_path}: {fault}; not shown", no_cloud
        warn(left_out)
        cloud_path = None
    viewer = _viewer_data(cloud, cams, sizes, opts)

    page = text_bytes(_page(run, run_dir, units, cards, len(stems), errors, cloud_eval, viewer,
                            cloud_path or left_out))
    write_bytes_atomic(out_path, page)
    return ReportInfo(Path(out_path), len(stems), viewer["total"], viewer["shown"], len(page))


# A cloud fewer of whose points lie on some depth map of the run is not the run's: another scene's
# agrees on a few % at most; the run's own, fused from a weak model with --min-views 1 --conf 0, on 58 %
# of the consensus maps alone (all of the network's, which are checked too).
AGREE_SHARE = 0.2


def _on_the_map(points: np.ndarray, depth: np.ndarray, cam) -> np.ndarray:
    """Which world points ``(N, 3)`` lie on ``depth`` ``(H, W)`` (the nearest pixel's depth within 2 %)
    as ``cam`` sees them."""
    uv, z = project_points(points, cam.intrinsic, cam.extrinsic)
    with np.errstate(invalid="ignore"):  # NaN: behind the camera
        u, v = np.round(uv[:, 0]), np.round(uv[:, 1])
        inside = (u >= 0) & (u < depth.shape[1]) & (v >= 0) & (v < depth.shape[0])
    d = np.zeros(len(points))
    d[inside] = depth[v[inside].astype(np.int64), u[inside].astype(np.int64)]
    return inside & (d > 0) & (np.abs(z - d) <= 0.02 * d)


def _viewer_data(cloud: dict, cams, sizes, opts: ReportOptions) -> dict:
    """The viewer's payload: quantised points, colours, confidence, frusta, initial pose."""
    centres = np.array([c.center for c in cams])
    total = len(cloud["points"])
    if total > 100:
        # a few far points (a cloud brought with --cloud) would stretch the quantisation box and the
        # framing until the cloud collapsed into a few positions: the viewer leaves out those farther
        # than the 0.5-99.5 percentile box's own size beyond it
        q_lo, q_hi = np.percentile(cloud["points"], [0.5, 99.5], axis=0)
        near = np.all((cloud["points"] >= 2 * q_lo - q_hi) & (cloud["points"] <= 2 * q_hi - q_lo), axis=1)
        cloud = {k: v[near] for k, v in cloud.items()}
    far = total - len(cloud["points"])
    cloud = subsample_cloud(cloud, opts.max_points)
    pts = cloud["points"].astype(np.float64)
    bounds = pts if len(pts) else centres
    lo, hi = bounds.min(axis=0), bounds.max(axis=0)
    span = np.maximum(hi - lo, 1e-9)
    q = np.round((pts - lo) / span * 65535).astype(np.uint16) if len(pts) else np.zeros((0, 3), np.uint16)
    colors = cloud.get("colors", np.full((len(pts), 3), 200, np.uint8))
    quality = cloud.get("quality")
    conf = np.round(np.clip(np.nan_to_num(quality), 0, 1) * 255).astype(np.uint8) if quality is not None else None
    extent = float(np.linalg.norm(np.ptp(np.concatenate([bounds, centres]), axis=0)))
    length = opts.frustum * extent
    if len(centres) > 1:  # no deeper than neighbouring cameras are apart (a walk through a room crowded them)
        from scipy.spatial import cKDTree

        spacing = float(np.median(cKDTree(centres).query(centres, k=2)[0][:, 1]))  # a tree: thousands of cameras
        length = min(length, spacing) if spacing > 0 else length
    # the viewer's coordinates start at lo: WebGL's float32 would round a georeferenced cloud's (1e6 and more)
    frusta = (camera_frusta(cams, sizes, length) - lo).astype(np.float32)
    target = np.median(pts, axis=0) if len(pts) else centres.mean(axis=0)
    first = cams[0]
    up = -first.extrinsic[:3, :3].T @ np.array([0.0, 1.0, 0.0])  # image rows grow downwards
    return {"total": total, "shown": len(pts), "far": far, "lo": lo.tolist(), "span": span.tolist(), "points": _b64(q),
            "colors": _b64(colors.astype(np.uint8)), "confidence": _b64(conf) if conf is not None else None,
            "frusta": _b64(frusta), "target": (target - lo).tolist(), "eye": (first.center - lo).tolist(),
            "up": up.tolist(), "extent": extent}


def _page(run, run_dir, units, cards, views, errors, cloud_eval, viewer, cloud_path) -> str:
    esc = html.escape
    parts = [f"<h1>SuperMVS run: {esc(str(run_dir))}</h1>", "<h2>Summary</h2>", _table(_summary_rows(run))]
    if errors is not None:
        s = errors["stats"]
        parts += ["<h2>Depth against ground truth</h2>", _table([
            ("pixels with ground truth", f"{s['pixels']:,}"), ("median error, % of range", f"{100 * s['median']:.3f}"),
            ("mean error, % of range", f"{100 * s['mean']:.3f}"), ("within 1 % of range", f"{100 * s['within_1pct']:.1f} %"),
            ("sparsification (mean of the 50 % most confident / mean of all)",
             "- (no confidence maps)" if s["sparsification"] is None
             else "- (no error to rank)" if not np.isfinite(s["sparsification"]) else f"{s['sparsification']:.3f}")]),
            f'<div class="figs"><img alt="error histogram" src="{errors["histogram"]}">'
            f'<img alt="sparsification curve" src="{errors["sparsification"]}"></div>']
    if cloud_eval:
        lengths = {"accuracy", "completeness", "overall", "tau", "max_dist"}  # the rest: shares and counts
        rows = [(f"{k} ({units})" if k in lengths else k,
                 f"{v:.4g}" if isinstance(v, float) else "-" if v is None  # None: no figure (JSON null)
                 else f"{v:,}" if isinstance(v, int) and not isinstance(v, bool) else v)
                for k, v in cloud_eval.items()]
        parts += ["<h2>Cloud against ground truth</h2>", _table(rows)]
    n_shown, n_total = viewer["shown"], viewer["total"]
    parts += [f"<h2>Fused cloud</h2><p>{esc(str(cloud_path)) if cloud_path else 'no fused cloud found'}: "
              f"{n_total:,} points, {n_shown:,} shown"
              + (f" ({viewer['far']:,} far from the rest left out)" if viewer["far"] else "")
              + "; cameras as frusta. Drag to orbit, scroll to zoom, "
              "right-drag to pan.</p>",
              '<div class="controls"><label>point size <input id="size" type="range" min="0.5" max="8" step="0.5" '
              'value="2"></label> <label>colour <select id="mode"><option value="rgb">RGB</option>'
              '<option value="confidence">confidence</option></select></label> '
              '<label><input id="frusta" type="checkbox" checked> cameras</label> '
              '<button id="reset">reset view</button></div>',
              '<div id="viewer"></div>']
    # the colour bars once, in the style sheet: in each card they were a fifth of a 400-view page
    bars = (f".bar.depth {{ background-image: url({_jpeg(colorbar_rgb('depth'), 256, 95)}); }}\n"
            f".bar.confidence {{ background-image: url({_jpeg(colorbar_rgb('confidence'), 256, 95)}); }}\n")
    parts.append(f"<h2>Views ({len(cards)})</h2><div class='gallery'>" if len(cards) == views else
                 f"<h2>Views ({len(cards)} of {views}, evenly spread: --max-views)</h2><div class='gallery'>")
    medians = errors["per_view_median"] if errors else {}
    for c in cards:
        lo, hi = c["range"]
        note = f", median error {100 * medians[c['stem']]:.2f} % of range" if medians.get(c["stem"]) is not None else ""
        img = f'<img class="view" alt="image {c["stem"]}" src="{c["image"]}">' if c["image"] else "<span>no image</span>"
        conf = (f'<img class="view" alt="confidence {c["stem"]}" src="{c["conf"]}">' if c["conf"]
                else "<span>no confidence</span>")
        label = f'{esc(c["stem"])} ({esc(c["name"])})' if c["name"] else esc(c["stem"])
        parts.append(
            f'<figure><figcaption>view {label}: depth {lo:.4g} to {hi:.4g} {esc(units)}, '
            f'{100 * c["coverage"]:.0f} % with depth{note}</figcaption><div class="row">{img}'
            f'<img class="view" alt="depth {c["stem"]}" src="{c["depth"]}">{conf}</div>'
            f'<div class="bars"><span>depth {lo:.4g}</span><span class="bar depth" role="img" aria-label="depth colour '
            f'bar"></span><span>{hi:.4g} {esc(units)}</span> <span>confidence 0</span><span class="bar confidence" '
            f'role="img" aria-label="confidence colour bar"></span><span>1</span></div></figure>')
    parts.append("</div>")
    css = (ASSETS / "report.css").read_text() + bars
    lib = (ASSETS / "viewer.js").read_text()
    app = (ASSETS / "report.js").read_text()
    data = json_text(viewer, indent=None).replace("</", "<\\/")
    return ("<!DOCTYPE html>\n<html lang='en'><head><meta charset='utf-8'>"
            f"<title>SuperMVS report: {esc(str(run_dir))}</title><style>{css}</style></head><body>{''.join(parts)}"
            f"<script id='cloud-data' type='application/json'>{data}</script>"
            f"<script>{lib}</script><script>{app}</script></body></html>\n")

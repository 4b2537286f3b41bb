"""The demo: a held-out synthetic scene, reconstructed end to end, scored against its ground truth.

``run_demo`` synthesizes a scene from seeds never used in training (DEMO_SEED_BASE and up),
runs inference (the ONNX path), fuses the depth maps and evaluates the cloud against the
scene's ``gt.ply``; it also scores every depth map against the exact ground-truth depth.
Without a model (a build with no bundled weights) it fuses the ground-truth depth instead,
so the fusion and evaluation half of the pipeline still runs, and says so.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .errors import OptionsError, SceneError
from .evaluate import EvalOptions, evaluate_clouds, format_cloud_metrics, sparsification_ratio
from .formats import (check_made_here, finished_files, has_confidence, read_confidence_pfm, read_depth_pfm,
                      read_json_object, write_json_atomic)
from .fusion import FuseOptions, fuse
from .geometry import depth_to_points, project_points
from .infer import MADE_WITH, InferOptions, infer_scene, read_made_with
from .prepare import prepare_view
from .scene import check_same_pose, find_image, read_cam, read_image_u8, read_mask, read_pair
from .synth import SynthOptions, synthesize

DEMO_SEED_BASE = 950_000_000  # training uses seeds below 900,000,000, its held-out set 900,000,000 and up


def run_masks(run_dir: Path) -> Path | None:
    """The object masks a run was made with (``infer --masks``, recorded in its ``maps.json``), None
    for a run without; a recorded folder that is gone is a :class:`SceneError` naming it."""
    record = read_made_with(run_dir)
    masks = record and record["made_with"].get("masks")
    if not masks:
        return None
    if not Path(masks).is_dir():
        raise SceneError(masks, f"the object masks {run_dir / MADE_WITH} says the run was made with are gone: "
                                "its maps are scored inside them")
    return Path(masks)


def _with_ground_truth(run_dir: Path, scene_dir: Path, depth_dir: str = "depth", without: list | None = None):
    """Per finished view: its stem, predicted depth (``run_dir/depth_dir``), ground truth at the
    prediction's size and the run's camera. Ground truth of another size (a scene processed to
    multiples of 64) is resized and cropped as the images were, without mixing depths. In a run
    made with object masks, ground truth outside a view's mask (resampled as inference resampled
    it) is left out: the run has no depth there by design. A map whose view has no ground-truth
    file is passed over (its stem appended to ``without``)."""
    if not run_dir.is_dir():
        raise SceneError(run_dir, "no such folder")
    maps = finished_files(run_dir / depth_dir, "*.pfm")
    if not maps:
        raise SceneError(run_dir / depth_dir, "no depth maps to score (not a run folder?)")
    masks = run_masks(run_dir)
    for p in maps:
        gt_path = scene_dir / "depth_gt" / p.name
        if not gt_path.exists():
            if without is not None:
                without.append(p.stem)
            continue
        pred, gt = read_depth_pfm(p), read_depth_pfm(gt_path)
        cam, scene_cam = check_same_pose(run_dir / "cams" / f"{p.stem}_cam.txt",
                                         scene_dir / "cams" / f"{p.stem}_cam.txt")
        if gt.shape != pred.shape:
            image = find_image(scene_dir / "images", int(p.stem)) if p.stem.isdigit() else None
            if image is not None:  # resized as the image was, it must have the image's proportions
                (ih, iw), (gh, gw) = read_image_u8(image).shape[:2], gt.shape
                if abs(gh * iw - gw * ih) > max(ih, iw):  # more than one ground-truth pixel off
                    raise SceneError(gt_path, f"size {gt.shape} is not in the proportions of its image "
                                              f"{image} ({ih}, {iw}): not stretched to fit")
            gt, _ = prepare_view(gt, scene_cam, pred.shape, nearest=True)
        if masks is not None:
            mask, _ = prepare_view(read_mask(masks / f"{p.stem}.png").view(np.uint8), scene_cam, pred.shape,
                                   nearest=True)
            gt = np.where(mask > 0, gt, np.float32(0))
        yield p.stem, pred, gt, cam


def _range_errors(run_dir: Path, stem: str, pred, gt, cam,
                  depth_dir: str = "depth") -> tuple[np.ndarray, np.ndarray | None]:
    """One view's absolute depth error where there is ground truth, as shares of its depth range,
    and the confidence there: ``(err (N,), conf (N,))``; conf None in a run without ``confidence/``
    (as for fusion: depth maps from elsewhere; a run that has the folder has every view's)."""
    valid = gt > 0
    err = np.abs(pred - gt)[valid] / (cam.depth_max - cam.depth_min)
    if not has_confidence(run_dir):
        return err, None
    path = run_dir / "confidence" / f"{stem}.pfm"
    conf = read_confidence_pfm(path, pred.shape, run_dir / depth_dir / f"{stem}.pfm")
    return err, conf[valid]


def pixel_errors(run_dir, scene_dir) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """Per view, the absolute depth error of the pixels with ground truth, as shares of the view's
    depth range, and their confidence: ``{stem: (err (N,), conf (N,) or None)}`` (:func:`_range_errors`)."""
    run_dir, scene_dir = Path(run_dir), Path(scene_dir)
    return {stem: _range_errors(run_dir, stem, pred, gt, cam)
            for stem, pred, gt, cam in _with_ground_truth(run_dir, scene_dir)}


def _best_sources(run_dir: Path, scene_dir: Path) -> dict | None:
    """pair.txt's sources (the run's, else the scene's), None where neither has one."""
    path = next((p for p in (run_dir / "pair.txt", scene_dir / "pair.txt") if p.is_file()), None)
    return None if path is None else read_pair(path, warn=lambda m: None)


def _match_errors(run_dir: Path, pairs: dict, stem: str, pred, gt, cam) -> tuple[np.ndarray, np.ndarray] | None:
    """One view's :func:`matching_errors` ``(source_px, relative)``; None without a best source in the run."""
    srcs = pairs.get(int(stem), [])
    src_cam = run_dir / "cams" / f"{srcs[0][0]:08d}_cam.txt" if srcs else None
    if src_cam is None or not src_cam.is_file():
        return None
    src = read_cam(src_cam)
    valid = (gt > 0) & (pred > 0)
    uv_true, _ = project_points(depth_to_points(gt, cam.intrinsic, cam.extrinsic)[valid], src.intrinsic, src.extrinsic)
    uv_pred, _ = project_points(depth_to_points(pred, cam.intrinsic, cam.extrinsic)[valid], src.intrinsic, src.extrinsic)
    # a true point behind the source has no match to miss; a predicted one there missed it
    seen = np.isfinite(uv_true).all(1)
    dist = np.linalg.norm(uv_pred[seen] - uv_true[seen], axis=1)
    return np.where(np.isfinite(dist), dist, np.inf), np.abs(pred - gt)[valid] / gt[valid]


def _joined(parts: list) -> dict[str, np.ndarray] | None:
    """The views' :func:`_match_errors` (None for a view without one) as :func:`matching_errors` gives them."""
    parts = [p for p in parts if p is not None]
    px = np.concatenate([p[0] for p in parts]) if parts else np.zeros(0)
    return {"source_px": px, "relative": np.concatenate([p[1] for p in parts])} if len(px) else None


def matching_errors(run_dir, scene_dir) -> dict[str, np.ndarray] | None:
    """Figures free of the depth range, over pixels with ground truth and depth: ``source_px``
    ``(N,)``, how far apart the predicted and the true surface point land in the view's best
    source (pair.txt's first, the run's or else the scene's), in that source's pixels: the match's
    error (pixels whose true point is behind the source are left out; a predicted point behind it
    counts as infinitely far); ``relative`` ``(M,)``, ``|d - d_true| / d_true``. None where there
    is no pair.txt or no such pixel.

    A share of the range says as much about how loose the range is as about the depth: the same
    matching error reads as a larger share in a scene whose range hugs its surfaces.
    """
    run_dir, scene_dir = Path(run_dir), Path(scene_dir)
    pairs = _best_sources(run_dir, scene_dir)
    if pairs is None:
        return None
    return _joined([_match_errors(run_dir, pairs, *view) for view in _with_ground_truth(run_dir, scene_dir)])


def depth_errors(run_dir, scene_dir, conf_thresh: float = 0.5, depth_dir: str = "depth") -> dict:
    """Absolute depth error against ground truth (:func:`pixel_errors`), as shares of each view's depth range,
    of the maps in ``run_dir/depth_dir`` (``network_depth``: the network's, before the consensus).

    Over all pixels with ground truth, and over those whose confidence exceeds ``conf_thresh``;
    ``sparsification`` is the mean error of the 50 % most confident pixels over the mean of all;
    ``matching``: medians of :func:`matching_errors` (None where it gives none). A run without
    confidence maps has no confident row, share or sparsification (None).
    """
    if not 0 <= conf_thresh <= 1:  # NaN too
        raise OptionsError(f"conf: a confidence threshold in [0, 1], got {conf_thresh}")
    run_dir, scene_dir = Path(run_dir), Path(scene_dir)
    pairs = _best_sources(run_dir, scene_dir)
    per_view, matched, scored, no_truth = [], [], set(), []
    # each view read once for both kinds of figure
    for view in _with_ground_truth(run_dir, scene_dir, depth_dir, no_truth):
        scored.add(view[0])
        per_view.append(_range_errors(run_dir, *view, depth_dir=depth_dir))
        if pairs is not None:
            matched.append(_match_errors(run_dir, pairs, *view))
    m = _joined(matched)
    e = np.concatenate([e for e, _ in per_view]) if per_view else np.zeros(0)
    if not len(e):
        raise SceneError(scene_dir / "depth_gt", "no pixel of the run's maps has ground-truth depth")
    has_conf = all(c is not None for _, c in per_view)  # as the report decides it (a run has them or not)

    def stats(x):
        if not len(x):
            return {"pixels": 0}
        return {"pixels": int(len(x)), "median": float(np.median(x)), "mean": float(x.mean()),
                "p90": float(np.percentile(x, 90)), "within_1pct": float((x < 0.01).mean())}

    c = np.concatenate([c for _, c in per_view]) if has_conf else None
    ec = e[c > conf_thresh] if has_conf else None
    # views with ground truth the run has no finished map of (a run cut short) count in no figure: say so
    unscored = sorted({p.stem for p in finished_files(scene_dir / "depth_gt", "*.pfm")} - scored)
    masks = run_masks(run_dir)
    return {"views": len(per_view), "views_without_map": unscored, "maps_without_ground_truth": no_truth,
            "masks": masks and str(masks),
            "all": stats(e), "confident": stats(ec) if has_conf else None,
            "confident_share": float(len(ec) / len(e)) if has_conf else None,
            "sparsification": sparsification_ratio(e, c) if has_conf else None,
            "matching": None if m is None else {"pixels": int(len(m["source_px"])),
                                                "median_source_px": float(np.median(m["source_px"])),
                                                "median_relative": float(np.median(m["relative"]))}}


def _same_scene(scene: Path, opts: SynthOptions) -> bool:
    """Whether ``scene`` is a whole scene :func:`synthesize` made with ``opts``' views, size, seed and
    ground-truth spacing (an earlier demo's of other settings is made anew)."""
    if not (scene / "gt.ply").is_file():
        return False
    try:
        made = read_json_object(scene / "scene.json").get("options")
    except SceneError:
        return False
    return isinstance(made, dict) and all(made.get(k) == getattr(opts, k)
                                          for k in ("views", "height", "width", "seed", "gt_spacing"))


def run_demo(out_dir, backend=None, model_info: dict | None = None, size=(512, 640), scene_views: int = 7,
             views: int = 5, seed: int = 0, gt_spacing: float = SynthOptions.gt_spacing, progress: bool = True,
             log=print) -> dict:
    """Run the demo into ``out_dir``; returns (and writes as ``summary.json``) its figures."""
    out = Path(out_dir)
    scene = out / "scene"
    # its cloud, page and summary replace what is there: only in a demo's own folder (its scene is made first)
    check_made_here(out, ("scene/scene.json",), "a demo")
    infer_opts = InferOptions(views=views, overwrite=True).validate()  # before minutes of rendering
    synth_opts = SynthOptions(views=scene_views, height=size[0], width=size[1], seed=DEMO_SEED_BASE + seed,
                              gt_spacing=gt_spacing).validate()
    if not _same_scene(scene, synth_opts):
        log(f"synthesizing a held-out scene (seed {synth_opts.seed}) in {scene}")
        synthesize(scene, synth_opts, progress=progress)
    summary = {"scene": str(scene), "size": list(size), "views": views, "units": "mm"}
    if backend is not None:
        run = out / "run"
        infer_scene(scene, run, backend, infer_opts, model_info=model_info,
                    progress=progress, warn=log)
        summary["depth_error"] = depth_errors(run, scene)
        summary["model"] = model_info or {}
        summary["run_json"] = read_json_object(run / "run.json")
        source, fuse_opts = run, FuseOptions()
    else:
        log("no model: fusing the scene's ground-truth depth (fusion and evaluation only)")
        source, fuse_opts = scene, FuseOptions(depth_dir="depth_gt")
    ply = out / "fused.ply"
    rep = fuse(source, ply, fuse_opts, progress=progress, log=log)
    summary["fusion"] = {"points": rep.points, "seconds": rep.seconds, "ply": str(ply)}
    # A weak model can leave nothing that passes fusion's filters: say so instead of failing the demo.
    summary["cloud"] = (evaluate_clouds(ply, scene / "gt.ply", EvalOptions(tau=1.0, max_dist=20.0), progress=progress)
                        if rep.points else None)
    summary["previews"] = str(source / "preview") if backend is not None else None
    summary["report"] = None
    if backend is not None:  # the report is of a run: without a model there is none
        from .report import build_report

        summary["report"] = str(build_report(source, out / "report.html", scene_dir=scene, cloud_path=ply,
                                             cloud_eval=summary["cloud"]).path)
    write_json_atomic(out / "summary.json", summary)
    return summary


def format_depth_errors(res: dict, conf_thresh: float = 0.5) -> str:
    """A readable table of :func:`depth_errors`' figures (shares of the depth range, in %)."""
    lines = []
    for key, label in (("all", "all pixels with ground truth"), ("confident", f"confidence > {conf_thresh:g}")):
        d = res[key]
        if d and d.get("pixels"):
            lines.append(f"depth error, {label:<30} median {100 * d['median']:.3f} %  mean {100 * d['mean']:.3f} %"
                         f"  p90 {100 * d['p90']:.3f} %  within 1 %: {100 * d['within_1pct']:.1f} %"
                         f"  ({d['pixels']:,} pixels)")
    lines.append(f"confident pixels: {100 * res['confident_share']:.1f} %  (errors are shares of the depth range)"
                 if res["confident_share"] is not None else
                 "no confidence maps in the run: no confident row, no sparsification "
                 "(errors are shares of the depth range)")
    no_truth = res.get("maps_without_ground_truth") or []
    if no_truth:
        lines.append(f"not scored, maps without ground truth in the scene: {len(no_truth)} "
                     f"({', '.join(no_truth[:5])}{' ...' if len(no_truth) > 5 else ''})")
    if res.get("masks"):
        lines.append(f"scored inside the object masks the run was made with ({res['masks']})")
    missing = res.get("views_without_map") or []
    if missing:
        lines.append(f"views scored: {res['views']}; not scored, with ground truth but no map in the run: "
                     f"{len(missing)} ({', '.join(missing[:5])}{' ...' if len(missing) > 5 else ''})")
    if res.get("sparsification") is not None and not np.isfinite(res["sparsification"]):
        lines.append("sparsification: none (no pixel has any error to rank)")
    elif res.get("sparsification") is not None:
        lines.append(f"sparsification: the 50 % most confident pixels' mean error is {res['sparsification']:.2f}x "
                     "the mean over all (lower: confidence ranks error)")
    if res.get("matching"):
        m = res["matching"]
        lines.append(f"matching: median {m['median_source_px']:.3f} px off in the best source, relative depth "
                     f"error median {100 * m['median_relative']:.3f} %  (free of the depth range)")
    return "\n".join(lines)


def format_summary(s: dict) -> str:
    lines = []
    if "depth_error" in s:
        lines.append(format_depth_errors(s["depth_error"]))
        rj = s["run_json"]
        lines.append(f"inference: {rj['median_total_seconds_per_view']:.2f} s per view on {rj['provider']}, "
                     f"peak RSS {rj['peak_rss_mb']:.0f} MB")
    lines.append(f"fused cloud: {s['fusion']['points']:,} points, {s['fusion']['seconds']['total']:.1f} s "
                 f"(scene units: {s['units']})")
    lines.append(format_cloud_metrics(s["cloud"]) if s["cloud"] else
                 "cloud not scored: no point passed fusion's confidence and consistency filters")
    lines.append(f"point cloud: {s['fusion']['ply']}")
    if s.get("previews"):
        lines.append(f"previews:    {s['previews']}/")
    if s.get("report"):
        lines.append(f"report:      {s['report']}  (open it in a browser)")
    return "\n".join(lines)

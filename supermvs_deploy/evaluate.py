"""Evaluation: a predicted point cloud against a ground-truth one.

Accuracy is the mean distance from predicted points to the ground truth, completeness the
mean distance from ground-truth points to the prediction, each over distances below
``max_dist`` (farther points count as outliers and are left out of the mean, as DTU's
protocol does); overall is their mean. Precision and recall are the shares of predicted and
ground-truth points within ``tau`` of the other cloud, F-score their harmonic mean (Tanks
and Temples' definitions, without its alignment and cropping). Distances are in the
clouds' own units; when ``tau`` is not given it is 0.1 % of the ground truth's bounding-box
diagonal and ``max_dist`` defaults to 20 tau. Nearest neighbours come from SciPy's KD-tree,
searched no farther than the larger of ``max_dist`` and ``tau`` (nothing beyond counts).

The DTU protocol (``dtu_masks``): the prediction is thinned to 0.2 mm, accuracy counts only
predicted points inside the observability mask (``ObsMask/ObsMask{scan}_10.mat``),
completeness only ground-truth points above the table plane (``ObsMask/Plane{scan}.mat``),
both with a 20 mm cut-off.

Depth maps against ground-truth depth: ``sparsification`` orders pixels by confidence and gives
the mean error of the most confident share; a confidence that ranks error makes that curve fall
as the share shrinks (its value at 50 % over the mean of all is the sparsification ratio).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .errors import OptionsError, SceneError
from .formats import check_finite_points, read_ply
from .geometry import points_to_voxel_ids


@dataclass
class EvalOptions:
    tau: float | None = None
    max_dist: float | None = None
    down_sample: float | None = None

    def validate(self) -> "EvalOptions":
        for name in ("tau", "max_dist", "down_sample"):
            value = getattr(self, name)
            if value is not None and not (value > 0 and math.isfinite(value)):
                raise OptionsError(f"{name}: must be a positive number, got {value}")
        return self


def voxel_thin(points: np.ndarray, size: float) -> np.ndarray:
    """Keep one point per cubic voxel of side ``size`` (the first met): ``(N, 3) -> (M, 3)``."""
    if len(points) == 0:
        return points
    _, first = np.unique(points_to_voxel_ids(points, size, "down_sample"), return_index=True)
    return points[np.sort(first)]


QUERY_BLOCK = 1 << 20  # points a KD-tree query takes at once (the progress bar's step)


def nearest_distances(source: np.ndarray, target: np.ndarray, bound: float = np.inf, bar=None) -> np.ndarray:
    """Distance from each of ``source`` ``(N, 3)`` to its nearest point of ``target`` ``(M, 3)``; inf
    where none lies within ``bound``. ``bar``: a tqdm bar advanced by the points done."""
    from scipy.spatial import cKDTree

    if len(target) == 0:
        if bar is not None:
            bar.update(len(source))
        return np.full(len(source), np.inf)
    tree = cKDTree(target)
    out = np.empty(len(source))
    for a in range(0, len(source), QUERY_BLOCK):
        block = source[a:a + QUERY_BLOCK]
        # The bound prunes the search: a point far from the other cloud otherwise visits much of the
        # tree (the demo's 1.5 M predicted points took 36 s unbounded, 8 s bounded).
        out[a:a + len(block)] = tree.query(block, k=1, workers=-1, distance_upper_bound=bound)[0]
        if bar is not None:
            bar.update(len(block))
    return out


def cloud_metrics(pred: np.ndarray, gt: np.ndarray, tau: float, max_dist: float,
                  pred_mask: np.ndarray | None = None, gt_mask: np.ndarray | None = None,
                  progress: bool = False) -> dict:
    """Accuracy, completeness, overall, precision, recall, F-score and counts (see the module docstring)."""
    from tqdm import tqdm

    bound = max(max_dist, tau)  # beyond both a distance only counts as an outlier and as not within tau
    with tqdm(total=len(pred) + len(gt), desc="evaluate", unit="pt", unit_scale=True, disable=not progress) as bar:
        d_pred = nearest_distances(pred, gt, bound, bar)
        d_gt = nearest_distances(gt, pred, bound, bar)
    if pred_mask is not None:
        d_pred = d_pred[pred_mask]
    if gt_mask is not None:
        d_gt = d_gt[gt_mask]

    def mean_below(d):
        inl = d[d < max_dist]
        return float(inl.mean()) if len(inl) else float("nan")

    acc, comp = mean_below(d_pred), mean_below(d_gt)
    precision = float((d_pred < tau).mean()) if len(d_pred) else 0.0
    recall = float((d_gt < tau).mean()) if len(d_gt) else 0.0
    f = 2 * precision * recall / (precision + recall) if precision + recall > 0 else 0.0
    return {"accuracy": acc, "completeness": comp, "overall": 0.5 * (acc + comp), "precision": precision,
            "recall": recall, "fscore": f, "tau": tau, "max_dist": max_dist,
            "pred_points": int(len(d_pred)), "gt_points": int(len(d_gt)),
            "pred_outliers": int((d_pred >= max_dist).sum()), "gt_outliers": int((d_gt >= max_dist).sum())}


def _points(path) -> np.ndarray:
    pts = read_ply(path)["points"].astype(np.float64)
    if len(pts) == 0:
        raise SceneError(path, "point cloud is empty")
    check_finite_points(path, pts)
    return pts


def evaluate_clouds(pred_path, gt_path, opts: EvalOptions | None = None, progress: bool = False) -> dict:
    """Evaluate the PLY ``pred_path`` against ``gt_path``."""
    opts = (opts or EvalOptions()).validate()
    pred, gt = _points(pred_path), _points(gt_path)
    tau = opts.tau or 1e-3 * float(np.linalg.norm(gt.max(0) - gt.min(0)))
    if not tau > 0:
        raise SceneError(gt_path, "all its points coincide, so it gives no default tau: pass --tau")
    if opts.down_sample:
        pred, gt = voxel_thin(pred, opts.down_sample), voxel_thin(gt, opts.down_sample)
    return cloud_metrics(pred, gt, tau, opts.max_dist or 20 * tau, progress=progress)


def _mat_fields(path: Path, fields: tuple[str, ...]) -> list[np.ndarray]:
    """``fields`` of the MATLAB file ``path`` as float64 arrays (:class:`SceneError` naming it)."""
    from scipy.io import loadmat
    from scipy.io.matlab import MatReadError

    try:
        mat = loadmat(path)
    except FileNotFoundError:
        raise SceneError(path, "missing DTU mask file") from None
    except (MatReadError, ValueError, TypeError, OSError, NotImplementedError) as exc:
        raise SceneError(path, f"unreadable DTU mask file: {exc}") from None
    missing = [f for f in fields if f not in mat]
    if missing:
        raise SceneError(path, f"DTU mask file lacks {', '.join(missing)}")
    try:
        return [np.asarray(mat[f], dtype=np.float64) for f in fields]
    except (TypeError, ValueError):
        raise SceneError(path, f"DTU mask file's {', '.join(fields)} are not numeric arrays") from None


def dtu_masks(dtu_root, scan: int):
    """Read DTU's observability mask and table plane for ``scan``: ``(mask (X, Y, Z) bool, bb (2, 3),
    res, plane (4,))``, each file's shapes checked."""
    root = Path(dtu_root)
    obs_path = root / "ObsMask" / f"ObsMask{scan}_10.mat"
    plane_path = root / "ObsMask" / f"Plane{scan}.mat"
    mask, bb, res = _mat_fields(obs_path, ("ObsMask", "BB", "Res"))
    (plane,) = _mat_fields(plane_path, ("P",))
    res = res.ravel()
    if mask.ndim != 3 or bb.shape != (2, 3) or res.size != 1 or not (np.isfinite(bb).all() and res[0] > 0):
        raise SceneError(obs_path, f"not a DTU mask: ObsMask {mask.shape} (3-D), BB {bb.shape} (2x3), "
                                   f"Res {res.tolist()[:3]} (one positive number)")
    plane = plane.ravel()
    if plane.size != 4 or not np.isfinite(plane).all():
        raise SceneError(plane_path, f"not a DTU plane: P has {plane.size} numbers (4 finite ones)")
    return mask.astype(bool), bb, float(res[0]), plane


def evaluate_dtu(pred_path, dtu_root, scan: int, down_sample: float = 0.2, max_dist: float = 20.0,
                 tau: float = 1.0, progress: bool = False) -> dict:
    """DTU's protocol for ``scan`` (millimetres): ground truth ``Points/stl/stl{scan:03d}_total.ply``."""
    root = Path(dtu_root)
    pred = voxel_thin(_points(pred_path), down_sample)
    gt = _points(root / "Points" / "stl" / f"stl{scan:03d}_total.ply")
    mask, bb, res, plane = dtu_masks(root, scan)
    idx = np.floor((pred - bb[0]) / res + 0.5).astype(np.int64)  # MATLAB's round: halves away from zero
    inside = np.all((idx >= 0) & (idx < np.array(mask.shape)), axis=1)
    pred_mask = np.zeros(len(pred), bool)
    pred_mask[inside] = mask[idx[inside, 0], idx[inside, 1], idx[inside, 2]]
    gt_mask = np.concatenate([gt, np.ones((len(gt), 1))], 1) @ plane > 0
    out = cloud_metrics(pred, gt, tau, max_dist, pred_mask=pred_mask, gt_mask=gt_mask, progress=progress)
    out["protocol"] = f"DTU scan {scan}"
    return out


def sparsification(err: np.ndarray, conf: np.ndarray, shares=(0.5,)) -> list[float]:
    """Mean error of the ``share`` most confident pixels, for each share; ``err``, ``conf`` are ``(N,)``.

    Pixels tied in confidence at a share's cut count at their group's mean error (what any order among
    them gives on average): a masked run's zeros, or a confidence that ranks nothing, gives no order."""
    if not len(err):
        return [float("nan")] * len(shares)
    order = np.argsort(-conf, kind="stable")
    ranked_conf = -conf[order]  # ascending
    cum = np.concatenate([[0.0], np.cumsum(err[order], dtype=np.float64)])
    out = []
    for s in shares:
        n = max(int(round(len(err) * s)), 1)
        lo, hi = (int(np.searchsorted(ranked_conf, ranked_conf[n - 1], side)) for side in ("left", "right"))
        tied_mean = (cum[hi] - cum[lo]) / (hi - lo)
        out.append(float((cum[lo] + (n - lo) * tied_mean) / n))
    return out


def sparsification_ratio(err: np.ndarray, conf: np.ndarray) -> float:
    """Mean error of the 50 % most confident pixels over the mean error of all of them (lower is
    better); NaN where there is no error to rank (all of it 0)."""
    mean = float(err.mean()) if len(err) else 0.0
    return sparsification(err, conf, (0.5,))[0] / mean if mean > 0 else float("nan")


def format_cloud_metrics(res: dict) -> str:
    """A readable table of :func:`cloud_metrics`' figures (units: the clouds')."""
    rows = [("accuracy", res["accuracy"]), ("completeness", res["completeness"]), ("overall", res["overall"]),
            (f"precision @ {res['tau']:.4g}", res["precision"]), (f"recall @ {res['tau']:.4g}", res["recall"]),
            (f"F-score @ {res['tau']:.4g}", res["fscore"])]
    lines = [f"{name:<22} {value:10.4f}" for name, value in rows]
    lines.append(f"{'points (pred / gt)':<22} {res['pred_points']:,} / {res['gt_points']:,}"
                 f" (beyond {res['max_dist']:.4g}: {res['pred_outliers']:,} / {res['gt_outliers']:,})")
    return "\n".join(lines)

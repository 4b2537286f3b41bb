import json
import subprocess
import sys

import numpy as np
import pytest
from scipy.io import savemat

from supermvs_deploy.errors import SceneError
from supermvs_deploy.evaluate import (EvalOptions, cloud_metrics, dtu_masks, evaluate_clouds, evaluate_dtu,
                                      sparsification, sparsification_ratio, voxel_thin)
from supermvs_deploy.formats import write_ply


def _plane(n=60, step=0.1):
    x, y = np.meshgrid(np.arange(n) * step, np.arange(n) * step)
    return np.stack([x.ravel(), y.ravel(), np.zeros(x.size)], 1)


def test_known_offset_gives_known_numbers():
    gt = _plane()
    pred = gt + [0, 0, 0.03]
    m = cloud_metrics(pred, gt, tau=0.05, max_dist=1.0)
    assert m["accuracy"] == pytest.approx(0.03) and m["completeness"] == pytest.approx(0.03)
    assert m["overall"] == pytest.approx(0.03)
    assert m["precision"] == 1.0 and m["recall"] == 1.0 and m["fscore"] == 1.0
    tight = cloud_metrics(pred, gt, tau=0.02, max_dist=1.0)
    assert tight["precision"] == 0.0 and tight["fscore"] == 0.0


def test_partial_prediction_and_outliers():
    gt = _plane()
    half = gt[gt[:, 0] < 2.95]  # the left half: columns 0..29 of 60
    outliers = np.array([[100.0, 0, 0], [0, 100.0, 0]])
    m = cloud_metrics(np.concatenate([half, outliers]), gt, tau=0.01, max_dist=10.0)
    assert m["accuracy"] == pytest.approx(0.0)  # the outliers are beyond max_dist, left out of the mean
    assert m["pred_outliers"] == 2
    assert m["precision"] == pytest.approx(len(half) / (len(half) + 2))
    assert m["recall"] == pytest.approx(0.5)
    cols = np.arange(30, 60) * 0.1 - 2.9  # distance of each missing column to the nearest kept one
    assert m["completeness"] == pytest.approx(cols.sum() / 60)
    p, r = m["precision"], m["recall"]
    assert m["fscore"] == pytest.approx(2 * p * r / (p + r))


def test_metrics_equal_brute_force_nearest_distances(monkeypatch, capsys):
    """The KD-tree's search stops at max_dist: every figure must still equal the brute-force one,
    with points on both sides of that distance; queried in blocks, with the bar, the same."""
    from supermvs_deploy import evaluate

    rng = np.random.default_rng(4)
    gt = rng.random((400, 3)) * [4.0, 3.0, 0.2]
    near = gt[gt[:, 0] < 1.5]  # the prediction covers a third of the ground truth, plus far points
    pred = np.concatenate([near + rng.normal(0, 0.03, near.shape), rng.random((60, 3)) * 3 + [0, 0, 0.6]])
    d = np.linalg.norm(pred[:, None] - gt[None], axis=2)
    d_pred, d_gt = d.min(1), d.min(0)
    max_dist, tau = 1.0, 0.04
    for dist in (d_pred, d_gt):  # distances below, just below and beyond the bound
        assert (dist < tau).any() and ((dist > max_dist / 2) & (dist < max_dist)).any() and (dist > max_dist).any()
    m = cloud_metrics(pred, gt, tau=tau, max_dist=max_dist)
    assert m["pred_outliers"] == (d_pred >= max_dist).sum()
    assert m["gt_outliers"] == (d_gt >= max_dist).sum()
    assert m["accuracy"] == pytest.approx(d_pred[d_pred < max_dist].mean())
    assert m["completeness"] == pytest.approx(d_gt[d_gt < max_dist].mean())
    assert m["precision"] == pytest.approx((d_pred < tau).mean()) and m["recall"] == pytest.approx((d_gt < tau).mean())
    at = cloud_metrics(np.array([[1.0, 0, 0], [0.25, 0, 0]]), np.zeros((1, 3)), tau=1.0, max_dist=1.0)
    assert at["pred_outliers"] == 1 and at["accuracy"] == 0.25 and at["precision"] == 0.5  # exactly max_dist: out
    wide = cloud_metrics(pred, gt, tau=max_dist, max_dist=tau)  # a tau beyond max_dist (the CLI allows it)
    assert wide["precision"] == pytest.approx((d_pred < max_dist).mean()) and wide["pred_outliers"] == (d_pred >= tau).sum()
    monkeypatch.setattr(evaluate, "QUERY_BLOCK", 7)
    assert cloud_metrics(pred, gt, tau=tau, max_dist=max_dist, progress=True) == m
    bar = capsys.readouterr().err.replace("\r", "\n").strip().splitlines()[-1]
    assert bar.startswith("evaluate: 100%") and f"{len(pred) + len(gt)}/{len(pred) + len(gt)}" in bar, bar


def test_voxel_thin():
    pts = np.array([[0.01, 0.01, 0.01], [0.02, 0.02, 0.02], [0.5, 0.5, 0.5], [1.2, 0, 0]])
    assert len(voxel_thin(pts, 0.1)) == 3


def test_evaluate_files_and_cli_json(tmp_path):
    gt = _plane()
    write_ply(tmp_path / "gt.ply", gt)
    write_ply(tmp_path / "pred.ply", gt + [0, 0, 0.03], colors=np.zeros((len(gt), 3), np.uint8))
    res = evaluate_clouds(tmp_path / "pred.ply", tmp_path / "gt.ply", EvalOptions(tau=0.05))
    assert res["accuracy"] == pytest.approx(0.03, abs=1e-6) and res["fscore"] == 1.0
    assert res["max_dist"] == pytest.approx(1.0)  # 20 tau by default
    proc = subprocess.run([sys.executable, "-m", "supermvs_cli.main", "eval", str(tmp_path / "pred.ply"),
                           str(tmp_path / "gt.ply"), "--tau", "0.05", "--json", str(tmp_path / "m.json")],
                          capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    assert "F-score" in proc.stdout
    data = json.loads((tmp_path / "m.json").read_text())
    assert {"accuracy", "completeness", "overall", "precision", "recall", "fscore"} <= set(data)
    proc = subprocess.run([sys.executable, "-m", "supermvs_cli.main", "eval", str(tmp_path / "pred.ply"),
                           str(tmp_path / "gt.ply"), "--scan", "1"], capture_output=True, text=True)
    assert proc.returncode == 2 and "--scan: only with --dtu-root" in proc.stderr  # not silently the plain protocol
    (tmp_path / "f").write_text("x")
    proc = subprocess.run([sys.executable, "-m", "supermvs_cli.main", "eval", str(tmp_path / "pred.ply"),
                           str(tmp_path / "gt.ply"), "--tau", "0.05", "--json", str(tmp_path / "f" / "m.json")],
                          capture_output=True, text=True)
    assert proc.returncode == 1 and proc.stdout == ""  # the figures were printed, then the JSON failed
    assert proc.stderr.strip() == f"Error: {tmp_path / 'f' / 'm.json'}: cannot write: {tmp_path / 'f'} is a file, not a folder"


def test_cli_json_is_strict_where_a_figure_is_undefined(tmp_path):
    write_ply(tmp_path / "gt.ply", _plane())
    write_ply(tmp_path / "pred.ply", _plane() + [0, 0, 5.0])  # every point beyond --max-dist: no accuracy
    proc = subprocess.run([sys.executable, "-m", "supermvs_cli.main", "eval", str(tmp_path / "pred.ply"),
                           str(tmp_path / "gt.ply"), "--tau", "0.05", "--json", str(tmp_path / "m.json")],
                          capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    assert "accuracy" in proc.stdout and "nan" in proc.stdout  # the table says it as it is
    data = json.loads((tmp_path / "m.json").read_text(), parse_constant=lambda c: pytest.fail(f"not JSON: {c}"))
    assert data["accuracy"] is None and data["completeness"] is None and data["fscore"] == 0.0


def test_bad_cloud_is_one_line(tmp_path):
    (tmp_path / "bad.ply").write_text("not a ply")
    write_ply(tmp_path / "gt.ply", _plane())
    with pytest.raises(SceneError, match="bad.ply"):
        evaluate_clouds(tmp_path / "bad.ply", tmp_path / "gt.ply")
    proc = subprocess.run([sys.executable, "-m", "supermvs_cli.main", "eval", str(tmp_path / "bad.ply"),
                           str(tmp_path / "gt.ply")], capture_output=True, text=True)
    assert proc.returncode == 1 and proc.stderr.count("\n") == 1 and "Traceback" not in proc.stderr


def test_ground_truth_without_extent_needs_a_tau(tmp_path):
    write_ply(tmp_path / "gt.ply", np.ones((5, 3), np.float32))  # one point, five times: a default tau of 0
    write_ply(tmp_path / "pred.ply", _plane())
    with pytest.raises(SceneError, match="gt.ply: all its points coincide, so it gives no default tau: pass --tau"):
        evaluate_clouds(tmp_path / "pred.ply", tmp_path / "gt.ply")
    assert evaluate_clouds(tmp_path / "pred.ply", tmp_path / "gt.ply", EvalOptions(tau=1.5))["recall"] == 1.0


def test_dtu_protocol_on_a_tiny_fixture(tmp_path):
    """DTU's layout: Points/stl/stlNNN_total.ply, ObsMask/ObsMaskN_10.mat (ObsMask, BB, Res), ObsMask/PlaneN.mat (P)."""
    scan = 7
    (tmp_path / "Points" / "stl").mkdir(parents=True)
    (tmp_path / "ObsMask").mkdir()
    table = _plane(n=40, step=0.5)                          # z = 0, the table
    obj = _plane(n=20, step=0.5) + [5.0, 5.0, 3.0]           # z = 3, the object
    write_ply(tmp_path / "Points" / "stl" / f"stl{scan:03d}_total.ply", np.concatenate([table, obj]))
    mask = np.zeros((40, 40, 10), bool)
    mask[8:32, 8:32, :] = True                               # observed: x, y in [4, 16)
    savemat(tmp_path / "ObsMask" / f"ObsMask{scan}_10.mat",
            {"ObsMask": mask, "BB": np.array([[0.0, 0.0, 0.0], [20.0, 20.0, 5.0]]), "Res": np.array([[0.5]])})
    savemat(tmp_path / "ObsMask" / f"Plane{scan}.mat", {"P": np.array([[0.0], [0.0], [1.0], [-1.0]])})  # z > 1
    pred = np.concatenate([obj + [0, 0, 0.1], [[18.0, 18.0, 3.0]]])  # the object, 0.1 off, and one point outside
    write_ply(tmp_path / "pred.ply", pred)
    res = evaluate_dtu(tmp_path / "pred.ply", tmp_path, scan, down_sample=0.2, max_dist=20.0)
    assert res["pred_points"] == len(obj)      # the point outside ObsMask is not counted
    assert res["gt_points"] == len(obj)        # the table (below the plane) is not counted
    assert res["accuracy"] == pytest.approx(0.1) and res["completeness"] == pytest.approx(0.1)
    with pytest.raises(SceneError, match="stl099_total.ply"):
        evaluate_dtu(tmp_path / "pred.ply", tmp_path, 99)


def test_dtu_mask_cells_are_found_as_matlab_rounds(tmp_path):
    """DTU's MATLAB code indexes the mask with round((p - BB(1, :)) / Res + 1), halves away from zero."""
    (tmp_path / "Points" / "stl").mkdir(parents=True)
    (tmp_path / "ObsMask").mkdir()
    write_ply(tmp_path / "Points" / "stl" / "stl001_total.ply", np.array([[1.0, 1.0, 1.0]]))
    mask = np.zeros((4, 4, 4), bool)
    mask[1] = True                                          # only x's second cell observed
    savemat(tmp_path / "ObsMask" / "ObsMask1_10.mat",
            {"ObsMask": mask, "BB": np.zeros((2, 3)), "Res": np.array([[2.0]])})
    savemat(tmp_path / "ObsMask" / "Plane1.mat", {"P": np.array([0.0, 0.0, 1.0, 0.0])})
    counted = []
    for x in (1.0, 3.0, 2.0):                               # x / Res 0.5 -> 1, 1.5 -> 2 (to even: 0, 2), 1 -> 1
        write_ply(tmp_path / "one.ply", np.array([[x, 1.0, 1.0]]))
        counted.append(evaluate_dtu(tmp_path / "one.ply", tmp_path, 1)["pred_points"])
    assert counted == [1, 0, 1]


@pytest.mark.parametrize("fields, file, fault", [
    ("junk", "ObsMask", "unreadable DTU mask file"),
    ({"ObsMask": np.ones((3, 3)), "BB": np.zeros((2, 3)), "Res": np.ones((1, 1))}, "ObsMask",
     r"ObsMask \(3, 3\) \(3-D\)"),
    ({"ObsMask": np.ones((3, 3, 3)), "BB": np.zeros((3, 3)), "Res": np.ones((1, 1))}, "ObsMask", "BB"),
    ({"ObsMask": np.ones((3, 3, 3)), "BB": np.zeros((2, 3)), "Res": np.zeros((1, 1))}, "ObsMask", "Res"),
    ({"ObsMask": np.ones((3, 3, 3)), "BB": np.zeros((2, 3))}, "ObsMask", "lacks Res"),
    ({"P": np.ones(3)}, "Plane", "P has 3 numbers"),
    ({"Q": np.ones(4)}, "Plane", "lacks P"),
])
def test_dtu_mask_files_that_are_not_name_the_file(tmp_path, fields, file, fault):
    (tmp_path / "ObsMask").mkdir()
    good = {"ObsMask": {"ObsMask": np.ones((3, 3, 3)), "BB": np.zeros((2, 3)), "Res": np.ones((1, 1))},
            "Plane": {"P": np.ones(4)}}
    for name, content in good.items():
        path = tmp_path / "ObsMask" / (f"ObsMask1_10.mat" if name == "ObsMask" else "Plane1.mat")
        if name != file:
            savemat(path, content)
        elif isinstance(fields, str):
            path.write_text(fields)
        else:
            savemat(path, fields)
    bad = "ObsMask1_10.mat" if file == "ObsMask" else "Plane1.mat"
    with pytest.raises(SceneError, match=f"{bad}: .*{fault}"):
        dtu_masks(tmp_path, 1)


def test_sparsification_ranks_error():
    rng = np.random.default_rng(0)
    err = rng.exponential(size=10000)
    assert sparsification_ratio(err, -err) < 0.35  # knows the error (0.31 is the oracle here)
    assert 0.9 < sparsification_ratio(err, rng.random(10000)) < 1.1  # one that does not
    curve = sparsification(err, -err, (1.0, 0.75, 0.5, 0.25))
    assert curve == sorted(curve, reverse=True) and abs(curve[0] - err.mean()) < 1e-9


def test_sparsification_counts_ties_at_their_mean():
    # a confidence that ranks nothing gives 1 whatever the pixels' order (a stable sort took the first)
    for err in (np.array([1.0, 1, 0, 0]), np.array([0.0, 0, 1, 1])):
        assert sparsification_ratio(err, np.ones(4)) == 1.0
    # a masked run's zeros straddling the cut: the ones above it, then the tied group at its mean
    err, conf = np.array([0.1, 0.2, 1.0, 3.0, 5.0, 7.0]), np.array([0.9, 0.8, 0, 0, 0, 0])
    assert abs(sparsification(err, conf, (0.5,))[0] - (0.1 + 0.2 + 4.0) / 3) < 1e-12
    assert np.isnan(sparsification_ratio(np.zeros(5), np.ones(5)))  # nothing to rank

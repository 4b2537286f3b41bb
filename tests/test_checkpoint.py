import pickle
import subprocess
import sys
from pathlib import Path

import pytest
import torch

from supermvs_deploy.errors import CheckpointError
from supermvs_export.checkpoint import init_model, load_model, read_checkpoint, save_checkpoint, with_graph_options


class _Hostile:
    """Pickles into a call that creates a marker file when unpickled."""

    def __init__(self, marker):
        self.marker = marker

    def __reduce__(self):
        return (Path.touch, (Path(self.marker),))


@pytest.fixture(scope="module")
def ckpt(tmp_path_factory):
    path = tmp_path_factory.mktemp("ckpt") / "model.pt"
    save_checkpoint(path, init_model(seed=3, calibrate=False), meta={"kind": "test"})
    return path


def test_round_trip(ckpt):
    model, meta = load_model(ckpt)
    ref = init_model(seed=3, calibrate=False)
    assert meta["kind"] == "test"
    for (k, a), (_, b) in zip(model.state_dict().items(), ref.state_dict().items()):
        assert torch.equal(a, b), k


def test_weightless_options_keep_the_weights_and_are_saved(ckpt, tmp_path):
    model, _ = load_model(ckpt)
    assert with_graph_options(model) is model
    assert with_graph_options(model, regression_window=None, initial_spacing="depth") is model
    changed = with_graph_options(model, regression_window=(2, 0, 0, 0), initial_spacing="log_depth",
                                 ranges=[1, 0.3, 0.12, 0.03])
    assert changed.cfg.regression_window == (2, 0, 0, 0) and changed.cfg.initial_spacing == "log_depth"
    assert changed.cfg.ranges == (1, 0.3, 0.12, 0.03)
    assert not changed.training
    assert all(torch.equal(a, b) for a, b in zip(changed.state_dict().values(), model.state_dict().values()))
    save_checkpoint(tmp_path / "w.pt", changed)
    assert load_model(tmp_path / "w.pt")[0].cfg == changed.cfg
    with pytest.raises(ValueError, match="planes"):
        with_graph_options(model, planes=(8, 8, 8, 8))  # that one has weights


def test_bare_and_prefixed_state_dicts(ckpt, tmp_path):
    _, state, _ = read_checkpoint(ckpt)
    torch.save(state, tmp_path / "bare.pt")
    torch.save({"model": {f"module.{k}": v for k, v in state.items()}}, tmp_path / "dp.pt")
    for name in ("bare.pt", "dp.pt"):
        model, meta = load_model(tmp_path / name)
        assert torch.equal(model.state_dict()["features.heads.0.weight"], state["features.heads.0.weight"])
        assert meta == {"config_assumed": True}  # the exporter and model-info say the defaults were taken
    assert "config_assumed" not in load_model(ckpt)[1]


def test_training_files_keep_their_configuration(ckpt, tmp_path):
    # tools/train.py's last.pt and float16 snapshots: {"model", "step", "config"}, not this format
    model, _ = load_model(ckpt)
    logged = with_graph_options(model, initial_spacing="log_depth", regression_window=(2, 0, 0, 0))
    half = {k: v.half() if v.is_floating_point() else v for k, v in logged.state_dict().items()}
    torch.save({"model": half, "step": 7, "config": logged.cfg.to_dict(), "meta": {"step": 7}}, tmp_path / "snap.pt")
    loaded, meta = load_model(tmp_path / "snap.pt")
    assert loaded.cfg == logged.cfg and meta == {"step": 7}
    assert torch.equal(loaded.state_dict()["features.heads.0.weight"], half["features.heads.0.weight"].float())
    torch.save({"model": half, "step": 7, "config": {**logged.cfg.to_dict(), "initial_spacing": "cubic"}},
               tmp_path / "odd.pt")
    with pytest.raises(CheckpointError, match=r"odd\.pt.*initial_spacing"):
        read_checkpoint(tmp_path / "odd.pt")


def test_mismatched_keys_are_named(ckpt, tmp_path):
    _, state, _ = read_checkpoint(ckpt)
    state = dict(state)
    del state["stages.0.reg.prob.bias"]
    state["extra.weight"] = torch.zeros(1)
    state["features.heads.0.weight"] = torch.zeros(3, 3)
    torch.save(state, tmp_path / "bad.pt")
    with pytest.raises(CheckpointError) as err:
        load_model(tmp_path / "bad.pt")
    msg = str(err.value)
    assert "stages.0.reg.prob.bias" in msg and "extra.weight" in msg and "features.heads.0.weight" in msg


@pytest.mark.parametrize("bad", [float("nan"), float("inf")])
def test_non_finite_weights_are_named(ckpt, tmp_path, bad):
    # they load and run, and fail deep inside the network (an index from a NaN depth) or give NaN maps
    _, state, _ = read_checkpoint(ckpt)
    state = dict(state)
    state["features.heads.0.weight"] = state["features.heads.0.weight"].clone()
    state["features.heads.0.weight"].view(-1)[5] = bad
    torch.save(state, tmp_path / "nan.pt")
    with pytest.raises(CheckpointError, match=r"nan.pt: non-finite weights or negative BatchNorm variances "
                                              r"in 1 tensor\(s\): features.heads.0.weight$"):
        load_model(tmp_path / "nan.pt")
    proc = subprocess.run([sys.executable, "-m", "supermvs_cli.main", "model-info", str(tmp_path / "nan.pt")],
                          capture_output=True, text=True)
    assert proc.returncode == 1 and proc.stderr.strip().count("\n") == 0 and "non-finite" in proc.stderr


def test_a_negative_variance_and_integer_weights_are_named(ckpt, tmp_path):
    # both are finite, load, and give garbage: the square root of a negative variance, weights cast to float
    _, state, _ = read_checkpoint(ckpt)
    var = next(k for k in state if k.endswith("running_var"))
    torch.save(dict(state, **{var: -state[var]}), tmp_path / "var.pt")
    with pytest.raises(CheckpointError, match=rf"var.pt: non-finite weights or negative BatchNorm variances in 1 tensor\(s\): {var}$"):
        read_checkpoint(tmp_path / "var.pt")
    torch.save(dict(state, **{"features.heads.0.weight": state["features.heads.0.weight"].to(torch.int32)}),
               tmp_path / "int.pt")
    with pytest.raises(CheckpointError, match=r"int.pt: weights that are not floating point in 1 tensor\(s\): "
                                              r"features.heads.0.weight \(torch.int32\)$"):
        read_checkpoint(tmp_path / "int.pt")
    torch.save(dict(state, **{"features.heads.0.weight": state["features.heads.0.weight"].to_sparse()}),
               tmp_path / "sparse.pt")  # the checks below ran on it in a 134-line traceback
    with pytest.raises(CheckpointError, match=r"sparse.pt: sparse or other non-dense tensors in 1 tensor\(s\): "
                                              r"features.heads.0.weight$"):
        read_checkpoint(tmp_path / "sparse.pt")


def test_hostile_checkpoint_is_refused_without_running_code(tmp_path):
    marker = tmp_path / "pwned"
    torch.save({"state_dict": _Hostile(marker)}, tmp_path / "evil.pt")
    with pytest.raises(CheckpointError, match="refused"):
        read_checkpoint(tmp_path / "evil.pt")
    (tmp_path / "raw.pt").write_bytes(pickle.dumps(_Hostile(marker)))
    with pytest.raises(CheckpointError):
        read_checkpoint(tmp_path / "raw.pt")
    assert not marker.exists()


def test_garbage_and_missing(tmp_path):
    (tmp_path / "junk.pt").write_bytes(b"not a checkpoint at all")  # read as pickle opcodes, it was "refused"
    with pytest.raises(CheckpointError, match="junk.pt: not a PyTorch checkpoint"):
        read_checkpoint(tmp_path / "junk.pt")
    (tmp_path / "empty.pt").write_bytes(b"")
    with pytest.raises(CheckpointError, match="empty.pt: empty file"):
        read_checkpoint(tmp_path / "empty.pt")
    torch.save({"state_dict": {}}, tmp_path / "cut.pt")
    (tmp_path / "cut.pt").write_bytes((tmp_path / "cut.pt").read_bytes()[:200])
    with pytest.raises(CheckpointError, match="cut.pt: unreadable checkpoint \\(truncated or damaged: "):
        read_checkpoint(tmp_path / "cut.pt")
    with pytest.raises(CheckpointError, match="not found"):
        read_checkpoint(tmp_path / "none.pt")


def test_init_checkpoint_command(tmp_path):
    out = tmp_path / "m.pt"
    proc = subprocess.run([sys.executable, "-m", "supermvs_cli.main", "init-checkpoint", "--out", str(out),
                           "--seed", "2"], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    obj = torch.load(out, weights_only=True)
    assert obj["config"]["planes"] == [48, 16, 8, 8] and obj["config"]["ranges"] == [1.0, 0.38, 0.16, 0.04]
    bn = obj["state_dict"]["features.enc0.0.1.running_var"]
    assert not torch.allclose(bn, torch.ones_like(bn))  # BatchNorm statistics were calibrated


def test_hostile_checkpoint_cli_one_line(tmp_path):
    marker = tmp_path / "pwned"
    torch.save({"state_dict": _Hostile(marker)}, tmp_path / "evil.pt")
    proc = subprocess.run([sys.executable, "-m", "supermvs_cli.main", "model-info", str(tmp_path / "evil.pt")],
                          capture_output=True, text=True)
    assert proc.returncode == 1
    assert proc.stderr.strip().count("\n") == 0 and "evil.pt" in proc.stderr and "Traceback" not in proc.stderr
    assert "(unsupported GLOBAL " in proc.stderr and "Re-running" not in proc.stderr  # names it, not torch's advice
    assert not marker.exists()


def test_model_info_checks_its_options_before_printing(tmp_path):
    model = tmp_path / "m.pt"
    save_checkpoint(model, init_model(seed=0), meta={})
    proc = subprocess.run([sys.executable, "-m", "supermvs_cli.main", "model-info", str(model), "--size", "0x0"],
                          capture_output=True, text=True)
    assert proc.returncode == 1 and proc.stdout == ""  # the configuration was printed before the error
    assert proc.stderr.strip() == "Error: --size: 0x0: both sides must be positive multiples of 64"
    proc = subprocess.run([sys.executable, "-m", "supermvs_cli.main", "model-info", str(model), "--views", "100000"],
                          capture_output=True, text=True)  # was an out-of-memory kill
    assert proc.returncode == 2 and proc.stdout == "" and "--views: from 2" in proc.stderr


def test_huge_finite_weights_fail_in_one_line(ckpt, tmp_path):
    """Finite, so the load's check passes, and the forward pass overflows: an index made from NaN
    was PyTorch's traceback in model-info, the export and --backend torch."""
    from supermvs_export.onnx_export import export_model

    _, state, _ = read_checkpoint(ckpt)
    state = dict(state)
    state["features.heads.0.weight"] = torch.full_like(state["features.heads.0.weight"], 1e38)
    torch.save(state, tmp_path / "huge.pt")
    proc = subprocess.run([sys.executable, "-m", "supermvs_cli.main", "model-info", str(tmp_path / "huge.pt")],
                          capture_output=True, text=True)
    assert proc.returncode == 1 and proc.stdout == "" and "Traceback" not in proc.stderr, proc.stderr
    assert proc.stderr.strip().count("\n") == 1  # the bare state dict's warning, then the error
    assert "huge.pt: the network's forward pass failed (" in proc.stderr and "damaged weights?" in proc.stderr
    with pytest.raises(CheckpointError, match="huge.pt: the network's forward pass failed"):
        export_model(tmp_path / "huge.pt", tmp_path / "out", log=lambda m: None)
    assert not (tmp_path / "out").exists()

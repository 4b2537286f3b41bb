import os
import subprocess
import sys

import numpy as np
import pytest
from click.testing import CliRunner

from helpers import ONE_CHECK_SHAPE, cli_without, pycolmap_model, surface_points
from supermvs_cli.main import cli
from supermvs_deploy.errors import COLMAP_EXTRA
from supermvs_deploy.scene import read_scene, write_image


def test_synth_command(tmp_path):
    res = CliRunner().invoke(cli, ["synth", "--out", str(tmp_path / "s"), "--views", "3", "--size", "32x48",
                                   "--seed", "2", "--gt-spacing", "4"])
    assert res.exit_code == 0, res.output
    assert (tmp_path / "s" / "pair.txt").is_file() and len(list((tmp_path / "s" / "depth_gt").iterdir())) == 3


def test_a_path_that_is_not_utf8_prints_on_a_strict_utf8_terminal(tmp_path):
    out = tmp_path / os.fsdecode(b"s\xe9")
    proc = subprocess.run([sys.executable, "-m", "supermvs_cli.main", "synth", "--out", str(out), "--views", "2",
                           "--size", "32x48", "--gt-spacing", "4"], capture_output=True,
                          env={**os.environ, "PYTHONIOENCODING": "utf-8"})  # strict, as a UTF-8 locale's
    assert proc.returncode == 0 and b"Traceback" not in proc.stderr, proc.stderr
    assert proc.stdout.startswith(b"wrote " + os.fsencode(tmp_path) + b"/s\\udce9 ") and (out / "pair.txt").is_file()


def test_bad_option_is_one_line(tmp_path):
    proc = subprocess.run([sys.executable, "-m", "supermvs_cli.main", "synth", "--out", str(tmp_path / "s"),
                           "--views", "1"], capture_output=True, text=True)
    assert proc.returncode != 0
    assert proc.stderr.strip().count("\n") == 0 and "views" in proc.stderr and "Traceback" not in proc.stderr
    assert not (tmp_path / "s").exists()


@pytest.mark.parametrize("entry", ["export", "infer", "fuse", "eval", "bench"])
def test_each_program_takes_h_for_help(entry):
    proc = subprocess.run([sys.executable, "-c", f"from supermvs_cli.main import {entry}_main; {entry}_main()", "-h"],
                          capture_output=True, text=True)
    assert proc.returncode == 0 and proc.stdout.startswith(f"Usage: supermvs-{entry} ") and proc.stderr == ""


@pytest.mark.parametrize("args, fault", [
    (["infer", "--nope"], "supermvs infer: No such option '--nope'"),
    (["nosuch"], "supermvs: No such command 'nosuch'"),
    (["--nope"], "supermvs: No such option '--nope'"),
    (["eval-depth"], "supermvs eval-depth: Missing argument"),
    (["synth", "--out", "unused", "--size", "3"], "Invalid value for --size"),
    (["synth", "--out", "unused", "--seed", "-1"], "Invalid value for '--seed': -1 is not in the range x>=0"),
    (["init-checkpoint", "--out", "m.pt", "--seed", "-1"], "Invalid value for '--seed'"),
    (["demo", "--out", "d", "--seed", "-2"], "Invalid value for '--seed'"),
])
def test_usage_errors_are_one_line_naming_the_command(args, fault, tmp_path):
    # click's own format is the usage line, a hint, a blank line and then the error
    proc = subprocess.run([sys.executable, "-m", "supermvs_cli.main", *args], capture_output=True, text=True,
                          cwd=tmp_path)
    assert proc.returncode == 2 and proc.stdout == ""
    assert proc.stderr.count("\n") == 1 and fault in proc.stderr and "Usage:" not in proc.stderr
    assert list(tmp_path.iterdir()) == []


def test_checkpoints_export_once_into_a_cache_keyed_by_the_exporter(random_checkpoint, tmp_path, monkeypatch):
    import supermvs_cli.models as models
    from supermvs_export import onnx_export

    monkeypatch.setenv("SUPERMVS_CACHE", str(tmp_path))
    monkeypatch.setattr(onnx_export, "CHECK_SHAPES", ONE_CHECK_SHAPE)
    logs = []
    first = models.export_cached(random_checkpoint, "native", log=logs.append)
    assert (first / "manifest.json").is_file()
    assert models.export_cached(random_checkpoint, "native", log=logs.append) == first
    assert len([m for m in logs if m.startswith("exporting")]) == 1
    monkeypatch.setattr(models, "exporter_digest", lambda: "changed0")  # a new exporter: exported again
    second = models.export_cached(random_checkpoint, "native", log=logs.append)
    assert second != first and (second / "manifest.json").is_file()
    assert len([m for m in logs if m.startswith("exporting")]) == 2
    (second / "manifest.json").write_text('{"format": "supermvs-')  # a damaged entry: exported anew, not refused
    assert models.export_cached(random_checkpoint, "native", log=logs.append) == second
    assert any("cached export unusable" in m for m in logs) and (second / "manifest.json").is_file()
    assert len([m for m in logs if m.startswith("exporting")]) == 3


def _one_line_error(res, fault):
    assert res.exit_code == 1, res.output
    lines = [ln for ln in res.output.splitlines() if ln.startswith("Error:")]
    assert len(lines) == 1 and fault in lines[0] and "Traceback" not in res.output


def test_colmap_commands_fail_in_one_line(tmp_path):
    (tmp_path / "empty").mkdir()
    _one_line_error(CliRunner().invoke(cli, ["reconstruct", str(tmp_path / "empty"), "--out", str(tmp_path / "ws")]),
                    "empty: not a folder of photos")
    _one_line_error(CliRunner().invoke(cli, ["import-colmap", str(tmp_path / "empty"), "--out", str(tmp_path / "s")]),
                    "no COLMAP model here")
    _one_line_error(CliRunner().invoke(cli, ["export-colmap", str(tmp_path / "empty"), "--out", str(tmp_path / "d")]),
                    "missing pair.txt")
    for args in (["export-colmap", str(tmp_path / "nope"), "--out", str(tmp_path / "d")],
                 ["fuse", "--input", str(tmp_path / "nope"), "--out", str(tmp_path / "f.ply")]):
        _one_line_error(CliRunner().invoke(cli, args), f"{tmp_path / 'nope'}: no such folder")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["empty"]  # nothing half-written


def test_reconstruct_refuses_its_model_settings_before_sfm(tmp_path, photos):
    """The model opens only when inference starts: what would refuse it there stops the run before
    minutes of SfM and import, leaving no workspace."""
    for args, fault in ((["--model", str(tmp_path / "nope")], "nope: model not found"),
                        (["--engine", "onnxruntime", "--precision", "bf16"], "ONNX Runtime runs these graphs in fp32"),
                        (["--engine", "openvino", "--device", "cuda"], "OpenVINO runs on the CPU here, not cuda"),
                        (["--precision", "fp8"], "Invalid value for '--precision'")):
        res = CliRunner().invoke(cli, ["reconstruct", str(photos), "--out", str(tmp_path / "ws"), *args])
        if fault.startswith("Invalid"):
            assert res.exit_code == 2 and fault in res.output
        else:
            _one_line_error(res, fault)
    assert not (tmp_path / "ws").exists()


def test_without_pycolmap_sfm_says_which_extra_and_pinhole_import_needs_none(tmp_path, synth_scene):
    pytest.importorskip("pycolmap")
    rng = np.random.default_rng(0)
    for name in "ab":
        write_image(tmp_path / "photos" / f"{name}.png", rng.random((32, 32, 3)))
    proc = cli_without("pycolmap", "sfm", tmp_path / "photos", "--out", tmp_path / "ws")
    assert proc.returncode == 1 and proc.stderr.strip().count("\n") == 0
    assert f"needs pycolmap, which is in the 'colmap' extra: {COLMAP_EXTRA}" in proc.stderr
    assert not (tmp_path / "ws").exists()
    scene = read_scene(synth_scene)
    cams = [scene.views[v].camera for v in scene.ids]
    model = pycolmap_model(cams, [scene.views[v].image_path.name for v in scene.ids], surface_points(scene, 12),
                           [(128, 160)] * len(cams))
    (tmp_path / "model").mkdir()
    model.write(str(tmp_path / "model"))
    proc = cli_without("pycolmap", "import-colmap", tmp_path / "model", "--images", synth_scene / "images",
                       "--out", tmp_path / "scene")
    assert proc.returncode == 0, proc.stderr
    assert len(read_scene(tmp_path / "scene").ids) == len(cams)


def test_reconstruct_takes_the_source_ranking_factor(tmp_path, monkeypatch):
    import supermvs_deploy.reconstruct as rec
    from supermvs_deploy.view_selection import DEFAULT_SCALE_LIMIT

    seen = []
    monkeypatch.setattr(rec, "reconstruct", lambda path, out, opts, **kw: seen.append(opts.infer.source_scale))
    monkeypatch.setattr(rec, "format_summary", lambda summary: "")
    for flags, factor in (([], DEFAULT_SCALE_LIMIT), (["--source-scale", "0"], 0), (["--source-scale", "1.5"], 1.5)):
        res = CliRunner().invoke(cli, ["reconstruct", str(tmp_path), "--out", str(tmp_path / "ws")] + flags)
        assert res.exit_code == 0, res.output
    assert seen == [DEFAULT_SCALE_LIMIT, 0, 1.5]
    _one_line_error(CliRunner().invoke(cli, ["reconstruct", str(tmp_path), "--out", str(tmp_path / "ws"),
                                             "--source-scale", "0.8"]), "--source-scale: 0 (the pair list's order)")
    assert f"Default: {DEFAULT_SCALE_LIMIT}." in " ".join(CliRunner().invoke(cli, ["infer", "--help"]).output.split())


def test_consensus_options_reach_infer_and_reconstruct(tmp_path, synth_scene, monkeypatch):
    import supermvs_deploy.infer as inf
    import supermvs_deploy.reconstruct as rec
    from supermvs_deploy.consensus import ConsensusOptions

    seen = []
    monkeypatch.setattr(rec, "reconstruct", lambda path, out, opts, **kw: seen.append(opts.infer.consensus))
    monkeypatch.setattr(rec, "format_summary", lambda summary: "")
    flags = ["--consensus-sources", "3", "--consensus-rounds", "1", "--consensus-window", "1"]
    for more in ([], flags):
        res = CliRunner().invoke(cli, ["reconstruct", str(tmp_path), "--out", str(tmp_path / "ws")] + more)
        assert res.exit_code == 0, res.output
    assert seen == [ConsensusOptions(), ConsensusOptions(sources=3, rounds=1, window=1)]
    monkeypatch.setattr(inf, "infer_scene", lambda scene, out, backend, opts, **kw: seen.append(opts.consensus))
    res = CliRunner().invoke(cli, ["infer", "--scene", str(synth_scene), "--out", str(tmp_path / "run")] + flags)
    assert seen[-1] == ConsensusOptions(sources=3, rounds=1, window=1), res.output
    for command in (["infer", "--scene", str(synth_scene), "--out", str(tmp_path / "run")],
                    ["reconstruct", str(tmp_path), "--out", str(tmp_path / "ws")]):
        _one_line_error(CliRunner().invoke(cli, command + ["--consensus-window", "4"]),
                        "consensus window (--consensus-window): one of 1, 3, 5, 7, 9, 11, 13, 15, got 4")


def test_threads_below_one_are_one_line(tmp_path, synth_scene):
    for threads in ("0", "-1"):
        _one_line_error(CliRunner().invoke(cli, ["infer", "--scene", str(synth_scene), "--out", str(tmp_path / "run"),
                                                 "--threads", threads]), f"Error: --threads: at least 1, got {threads}")
    assert not (tmp_path / "run").exists()
    (tmp_path / "photos").mkdir()
    for command in (["reconstruct", str(tmp_path / "photos"), "--out", str(tmp_path / "ws")],
                    ["sfm", str(tmp_path / "photos"), "--out", str(tmp_path / "ws")]):
        for threads in ("0", "-1"):  # sfm took 0 for all cores; reconstruct refused it only after SfM
            _one_line_error(CliRunner().invoke(cli, command + ["--threads", threads]), f"threads: at least 1, got {threads}")
    assert not (tmp_path / "ws").exists()


def test_cluster_options_without_cluster_are_refused(tmp_path, synth_scene):
    for option in ("--cluster-workers", "--worker-cpus", "--group-size"):
        res = CliRunner().invoke(cli, ["infer", "--scene", str(synth_scene), "--out", str(tmp_path / "run"),
                                       option, "2"])
        assert res.exit_code == 2 and f"{option}: only with --cluster" in res.output
    # an empty address (an unset shell variable) ran locally without a word; --threads was ignored
    for extra, fault in (([], "--cluster: an empty address"), (["--threads", "1"], "--threads: not with --cluster")):
        res = CliRunner().invoke(cli, ["infer", "--scene", str(synth_scene), "--out", str(tmp_path / "run"),
                                       "--cluster", "" if not extra else "auto", *extra])
        assert res.exit_code == 2 and fault in res.output
    assert not (tmp_path / "run").exists()


def test_fuse_drops_the_support_plane_of_an_object_capture_or_when_asked(tmp_path, synth_scene):
    import shutil

    run = tmp_path / "run"
    shutil.copytree(synth_scene, run, ignore=shutil.ignore_patterns("gt.ply"))
    (run / "depth_gt").rename(run / "depth")
    res = CliRunner().invoke(cli, ["fuse", "--input", str(run), "--out", str(tmp_path / "a.ply"),
                                   "--support-plane", "keep", "--plane-distance", "0.01"])
    assert res.exit_code == 2 and "--plane-distance: not with --support-plane keep" in res.output
    # dynamic's levels set their own views and limits: these were ignored without a word
    res = CliRunner().invoke(cli, ["fuse", "--input", str(run), "--out", str(tmp_path / "a.ply"),
                                   "--method", "dynamic", "--min-views", "4", "--depth-thresh", "0.01"])
    assert res.exit_code == 2 and "--min-views, --depth-thresh: only with --method filter" in res.output
    assert not (tmp_path / "a.ply").exists()
    res = CliRunner().invoke(cli, ["fuse", "--input", str(run), "--out", str(tmp_path / "a.ply")])
    assert res.exit_code == 0, res.output  # the generator's ring is too narrow: no object capture
    assert "support plane: none (the cameras span " in res.output and "the cloud is whole" in res.output
    assert "warning: no point" not in res.output
    res = CliRunner().invoke(cli, ["fuse", "--input", str(run), "--out", str(tmp_path / "none.ply"),
                                   "--pixel-thresh", "1e-9", "--depth-thresh", "1e-9", "--support-plane", "keep"])
    assert res.exit_code == 0 and ": 0 points" in res.output, res.output
    assert "warning: no point passed fusion's filters (--conf 0.5, --min-views 3 within --pixel-thresh 1e-09" in res.output
    res = CliRunner().invoke(cli, ["fuse", "--input", str(run), "--out", str(tmp_path / "a.ply"),
                                   "--support-plane", "drop", "--plane-distance", "0.01"])
    assert res.exit_code == 0, res.output
    assert "support plane:" in res.output and "points on or beyond it removed (thickness" in res.output
    res = CliRunner().invoke(cli, ["fuse", "--input", str(run), "--out", str(tmp_path / "b.ply"),
                                   "--support-plane", "drop", "--plane-distance", "2"])
    assert res.exit_code == 1 and "--plane-distance" in res.output and not (tmp_path / "b.ply").exists()


def test_fuse_normals_are_read_by_open3d(tmp_path, synth_scene):
    import shutil

    import open3d as o3d

    run = tmp_path / "run"
    shutil.copytree(synth_scene, run, ignore=shutil.ignore_patterns("gt.ply"))
    (run / "depth_gt").rename(run / "depth")
    for flags, has in (([], False), (["--normals"], True)):
        res = CliRunner().invoke(cli, ["fuse", "--input", str(run), "--out", str(tmp_path / "a.ply"), *flags])
        assert res.exit_code == 0, res.output
        cloud = o3d.io.read_point_cloud(str(tmp_path / "a.ply"))
        assert len(cloud.points) > 10000 and cloud.has_colors() and cloud.has_normals() == has
    normals = np.asarray(cloud.normals)
    assert np.median(np.linalg.norm(normals, axis=1)) == pytest.approx(1, abs=1e-5)


def test_a_fusion_fault_is_its_own_line_after_the_progress_bar(tmp_path, synth_scene):
    """The bar is closed before the error is printed (it was redrawn after it, the error inside its line)."""
    import shutil

    run = tmp_path / "run"
    shutil.copytree(synth_scene, run, ignore=shutil.ignore_patterns("gt.ply"))
    (run / "depth_gt").rename(run / "depth")
    depth = run / "depth" / "00000001.pfm"
    depth.write_bytes(b"PX" + depth.read_bytes()[2:])
    for workers in ("1", "2"):
        proc = subprocess.run([sys.executable, "-m", "supermvs_cli.main", "fuse", "--input", str(run), "--out",
                               str(tmp_path / "a.ply"), "--workers", workers], capture_output=True, text=True)
        lines = proc.stderr.replace("\r", "\n").splitlines()
        assert proc.returncode == 1 and lines[-1] == f"Error: {depth}: not a PFM file (bad header)", proc.stderr
        assert "Traceback" not in proc.stderr and not (tmp_path / "a.ply").exists()


def test_opencv_adds_no_lines_of_its_own_about_a_damaged_image(tmp_path):
    """Our readers say what is wrong with a truncated image in one line; OpenCV logged two more before it."""
    write_image(tmp_path / "a.png", np.random.default_rng(0).random((16, 16, 3)))
    (tmp_path / "a.png").write_bytes((tmp_path / "a.png").read_bytes()[:30])
    code = ("import sys, supermvs_cli.main; from supermvs_deploy.scene import read_image\n"
            "try: read_image(sys.argv[1])\nexcept Exception as exc: print(exc, file=sys.stderr)")
    proc = subprocess.run([sys.executable, "-c", code, str(tmp_path / "a.png")], capture_output=True, text=True,
                          env={k: v for k, v in os.environ.items() if k != "OPENCV_LOG_LEVEL"})
    assert proc.stderr.strip().count("\n") == 0 and "a.png" in proc.stderr, proc.stderr


def test_a_figure_file_over_an_input_is_refused_before_the_work(tmp_path):
    """report --out the run's cloud, eval --json the cloud it scores, eval-depth --json a depth map:
    each wrote over its input (the cloud became HTML)."""
    run, scene = tmp_path / "run", tmp_path / "scene"
    (run / "depth").mkdir(parents=True)
    (scene / "depth_gt").mkdir(parents=True)
    (run / "run.json").write_text("{}")
    for name in ("fused.ply", "depth/00000000.pfm"):
        (run / name).write_text("keep")
    (scene / "gt.ply").write_text("keep")
    for args in (["report", str(run), "--out", str(run / "fused.ply")],
                 ["eval", str(run / "fused.ply"), str(scene / "gt.ply"), "--json", str(run / "fused.ply")],
                 ["eval-depth", str(run), str(scene), "--json", str(run / "depth" / "00000000.pfm")]):
        _one_line_error(CliRunner().invoke(cli, args), "is among what")
    assert (run / "fused.ply").read_text() == (run / "depth" / "00000000.pfm").read_text() == "keep"


def test_backend_torch_runs_only_the_checkpoint_the_folders_graphs_came_from(exported, tmp_path):
    """A folder's model.pt replaced by another checkpoint ran that one under --backend torch while the
    ONNX engines ran the graphs: two models behind one name."""
    import shutil

    from supermvs_cli.models import open_backend
    from supermvs_deploy.errors import ModelContractError
    from supermvs_export.checkpoint import init_model, save_checkpoint

    copy = tmp_path / "m"
    shutil.copytree(exported, copy)
    runner, info = open_backend(str(copy), backend="torch")
    assert info["backend"] == "torch"
    save_checkpoint(copy / "model.pt", init_model(seed=5, calibrate=False), meta={})
    with pytest.raises(ModelContractError, match=r"m/model.pt: not the checkpoint .*m's graphs were exported from"):
        open_backend(str(copy), backend="torch")
    bare = tmp_path / "trained"  # training's layout: model.pt alone, nothing to agree with
    bare.mkdir()
    shutil.copyfile(copy / "model.pt", bare / "model.pt")
    assert open_backend(str(bare), backend="torch")[1]["backend"] == "torch"


def test_ctrl_c_says_the_same_command_resumes(tmp_path, synth_scene, monkeypatch):
    import supermvs_deploy.infer

    def interrupted(*args, **kwargs):
        raise KeyboardInterrupt

    monkeypatch.setattr(supermvs_deploy.infer, "infer_scene", interrupted)
    res = CliRunner().invoke(cli, ["infer", "--scene", str(synth_scene), "--out", str(tmp_path / "run")])
    assert res.exit_code == 1 and "interrupted: its finished depth maps are kept; the same command again" in res.output
    assert "Aborted!" in res.output

"""Runs that survive SIGKILL: infer and fuse killed at random moments, rerun, equal an uninterrupted run.

Every file is written under a temporary name and renamed, and a view counts as done when its
depth map exists, so a killed run leaves only whole files under final names and a rerun
finishes the rest. ``SUPERMVS_KILLS`` sets the kills per command (default 3; the README's
figure is from 10).
"""

import os
import random
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

from supermvs_deploy.formats import finished_files, read_pfm, read_ply
from supermvs_deploy.fusion import NETWORK_DEPTH_DIR as NET
from supermvs_deploy.synth import SynthOptions, synthesize

KILLS = int(os.environ.get("SUPERMVS_KILLS", "3"))


def _start(*args) -> subprocess.Popen:
    return subprocess.Popen([sys.executable, "-m", "supermvs_cli.main", *map(str, args)],
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, start_new_session=True)


def _run(*args) -> float:
    t = time.perf_counter()
    proc = _start(*args)
    _, err = proc.communicate()
    assert proc.returncode == 0, err.decode()
    return time.perf_counter() - t


def _kill_at_random(args, seconds: float, rng: random.Random):
    """Start ``args``, SIGKILL its whole process group after a random share of ``seconds``."""
    proc = _start(*args)
    time.sleep(rng.uniform(0.2, 1.0) * seconds)
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()


def _whole_files_only(run):
    """Every depth and confidence map under a final name is complete (reads back at full size)."""
    for sub in (NET, "depth", "confidence"):
        for p in finished_files(run / sub, "*.pfm"):  # a killed writer's temporary may be partial
            assert read_pfm(p).shape == (128, 192), p


@pytest.fixture(scope="module")
def scene12(tmp_path_factory):
    return synthesize(tmp_path_factory.mktemp("kill") / "scene", SynthOptions(views=12, height=128, width=192, seed=5,
                                                                                 gt_spacing=4.0),  # gt.ply unused
                      progress=False)


def test_infer_and_fuse_survive_sigkill(scene12, tmp_path):
    rng = random.Random(0)
    ref = tmp_path / "ref"
    infer_s = _run("infer", "--scene", scene12, "--out", ref, "--threads", "1")
    fuse_s = _run("fuse", "--input", ref, "--out", ref / "fused.ply")

    run = tmp_path / "run"
    for _ in range(KILLS):
        _kill_at_random(["infer", "--scene", scene12, "--out", run, "--threads", "1"], infer_s, rng)
        _whole_files_only(run)
    _run("infer", "--scene", scene12, "--out", run, "--threads", "1")
    for name in sorted(p.name for p in (ref / "depth").iterdir()):
        for sub in (NET, "depth", "confidence"):
            np.testing.assert_array_equal(read_pfm(run / sub / name), read_pfm(ref / sub / name), err_msg=name)
    assert not list(run.rglob(".*")), "the rerun clears the killed runs' temporaries"

    ply = run / "fused.ply"
    for _ in range(KILLS):
        _kill_at_random(["fuse", "--input", run, "--out", ply], fuse_s, rng)
        assert not ply.exists() or len(read_ply(ply)["points"]) == len(read_ply(ref / "fused.ply")["points"])
    _run("fuse", "--input", run, "--out", ply)
    assert ply.read_bytes() == (ref / "fused.ply").read_bytes()
    assert not list(run.glob(".*fused.*")), "the rerun clears the killed fusions' temporary clouds"


def test_sfm_killed_in_matching_keeps_its_features_for_the_next_run(photos, sfm_workspace, tmp_path):
    """SIGKILL once matching has done a chunk of pairs (seen from the pair list it hands COLMAP:
    nothing else may open the database while COLMAP writes it): no workspace, the database
    beside it; the rerun takes up the features and the verified pairs and registers what an
    uninterrupted run does."""
    pytest.importorskip("pycolmap")
    from supermvs_deploy.sfm import run_sfm

    ws, pairs = tmp_path / "ws", tmp_path / ".ws.sfm-work" / "pairs.txt"
    proc = _start("sfm", photos, "--out", ws)
    seen = []  # the pair lists, in turn: the second change means a whole chunk was matched (a read may catch
    deadline = time.monotonic() + 120  # a list half written, which then changes once more)
    while len(seen) < 3:
        assert proc.poll() is None, f"sfm ended before matching could be interrupted: {proc.stderr.read().decode()}"
        if time.monotonic() > deadline:
            os.killpg(proc.pid, signal.SIGKILL)
            pytest.fail(f"sfm made no progress in matching within 120 s (pair lists seen: {len(seen)})")
        try:
            text = pairs.read_text()
        except FileNotFoundError:  # not yet written, or matching's end removed it
            text = ""
        if text and text != (seen or [None])[-1]:
            seen.append(text)
        time.sleep(0.005)
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    assert not ws.exists()
    report = run_sfm(photos, ws, progress=False, warn=lambda m: None)
    assert report.resumed["photos with features"] == 11 and report.resumed["pairs matched"] > 0
    assert report.registered == sfm_workspace[1].registered and not pairs.parent.exists()

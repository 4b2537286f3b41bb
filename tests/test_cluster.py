"""supermvs-infer --cluster on a real local Ray cluster: a head and one more node on 127.0.0.1,
started and stopped by the tests. Same depth maps as a single-process run; a worker killed mid-run
leaves a complete, correct output."""

import os
import signal
import socket
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import pytest

from helpers import write_masks
from supermvs_deploy.cluster import ClusterOptions, groups_of
from supermvs_deploy.consensus import ConsensusOptions
from supermvs_deploy.errors import OptionsError
from supermvs_deploy.formats import finished_files, read_pfm
from supermvs_deploy.fusion import NETWORK_DEPTH_DIR as NET
from supermvs_deploy.infer import InferOptions, infer_scene
from supermvs_deploy.synth import SynthOptions, synthesize

ray = pytest.importorskip("ray", reason="the 'ray' extra is not installed")
RAY = Path(sys.executable).parent / "ray"


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture(scope="module")
def cluster():
    """A two-node Ray cluster on this machine, one CPU each."""
    import secrets

    port = _free_port()
    temp = tempfile.mkdtemp(prefix="ray", dir="/tmp")  # Ray's socket paths must stay short
    # Ray authenticates every node and driver with one shared token (on by default since 2.5x).
    saved = os.environ.get("RAY_AUTH_TOKEN")
    os.environ["RAY_AUTH_TOKEN"] = secrets.token_hex(16)
    env = {**os.environ, "RAY_USAGE_STATS_ENABLED": "0"}
    common = ["--num-cpus", "1", "--node-ip-address", "127.0.0.1", "--disable-usage-stats"]
    subprocess.run([str(RAY), "start", "--head", "--port", str(port), "--include-dashboard=false",
                    "--temp-dir", temp, *common], check=True, capture_output=True, env=env)
    try:
        subprocess.run([str(RAY), "start", "--address", f"127.0.0.1:{port}", *common], check=True,
                       capture_output=True, env=env)
        yield f"127.0.0.1:{port}"
    finally:
        if ray.is_initialized():
            ray.shutdown()
        subprocess.run([str(RAY), "stop", "--force"], capture_output=True, env=env)
        if saved is None:
            os.environ.pop("RAY_AUTH_TOKEN")
        else:
            os.environ["RAY_AUTH_TOKEN"] = saved


# each map's own 3 sources in the consensus' 2 rounds: a view's map draws on some views, not all 8
OPTS = InferOptions(views=4, consensus=ConsensusOptions(sources=None))


@pytest.fixture(scope="module")
def scene(tmp_path_factory):
    return synthesize(tmp_path_factory.mktemp("c") / "scene", SynthOptions(views=8, height=128, width=192, seed=6,
                                                                           gt_spacing=4.0))


@pytest.fixture(scope="module")
def single(exported, scene, tmp_path_factory):
    """The single-process run the cluster must reproduce (same engine, precision and threads)."""
    from supermvs_deploy.runner import OpenVinoBackend

    out = tmp_path_factory.mktemp("single") / "run"
    infer_scene(scene, out, OpenVinoBackend(exported, precision="fp32", threads=1), OPTS,
                progress=False)
    return out


def _same_maps(a, b, n):
    for vid in range(n):
        for sub in (NET, "depth", "confidence"):
            np.testing.assert_array_equal(read_pfm(a / sub / f"{vid:08d}.pfm"), read_pfm(b / sub / f"{vid:08d}.pfm"))


def test_cluster_run_matches_a_single_process_run(cluster, exported, scene, single, tmp_path):
    from supermvs_deploy.cluster import infer_on_ray

    rep = infer_on_ray(scene, tmp_path / "run", exported, OPTS,
                       ClusterOptions(address=cluster, worker_cpus=1, workers=2, group_size=3), precision="fp32",
                       progress=False)
    assert sorted(rep.processed) == list(range(8))
    _same_maps(single, tmp_path / "run", 8)
    import json

    run = json.loads((tmp_path / "run" / "run.json").read_text())
    assert run["cluster"]["workers"] == 2 and run["cluster"]["groups"] == 3
    assert run["cluster"]["consensus_tasks"] == 2 * 3  # the consensus too: 2 rounds of 3 views a Ray task
    assert run["feature_cache"] is None  # OpenVINO workers run the feature net inside their one graph
    short = tmp_path / "run" / NET / "00000005.pfm"  # left short by a crash: the workers redo it
    short.write_bytes(short.read_bytes()[:-8])
    again = infer_on_ray(scene, tmp_path / "run", exported, OPTS,
                         ClusterOptions(address=cluster, worker_cpus=1, workers=2, group_size=3), precision="fp32",
                         progress=False, warn=lambda m: None)
    assert again.processed == [5]
    _same_maps(single, tmp_path / "run", 8)
    record = json.loads((tmp_path / "run" / "consensus.json").read_text())
    redone = {int(v) for v, m in record["made_from"].items() if 5 in m["draws_on"]}
    assert record["redone"] == len(redone) < 8  # view 5 and the views that draw on it
    first = redone | {s for v in redone for s in record["made_from"][str(v)]["sources"]}
    run = json.loads((tmp_path / "run" / "run.json").read_text())
    assert run["cluster"]["consensus_tasks"] == -(-len(first) // 3) + -(-len(redone) // 3)  # round 1, then 2


def test_a_failing_consensus_task_stops_the_run_in_one_line(cluster, exported, scene, single, tmp_path):
    import shutil

    from supermvs_deploy.cluster import infer_on_ray
    from supermvs_deploy.errors import SceneError
    from supermvs_deploy.formats import write_pfm

    out = tmp_path / "run"
    shutil.copytree(single, out)
    bad = out / NET / "00000002.pfm"
    write_pfm(bad, np.repeat(read_pfm(bad)[..., None], 3, 2))  # whole, but three channels: the task's reader fails
    with pytest.raises(SceneError) as err:
        infer_on_ray(scene, out, exported, OPTS,
                     ClusterOptions(address=cluster, worker_cpus=1, workers=2, group_size=3), precision="fp32",
                     progress=False, warn=lambda m: None)
    assert str(err.value).startswith(str(bad)) and "\n" not in str(err.value)  # the task's own error, not Ray's


def test_cluster_workers_apply_the_masks(cluster, exported, scene, tmp_path, monkeypatch):
    """Masks given relative to the driver's folder: the workers start in the head's."""
    from supermvs_deploy.cluster import infer_on_ray
    from supermvs_deploy.runner import OpenVinoBackend

    write_masks(tmp_path / "masks", {f"{vid:08d}": np.tile(np.arange(192) < 100 + vid, (128, 1)) for vid in range(8)})
    monkeypatch.chdir(tmp_path)
    opts = InferOptions(views=4, masks="masks")
    infer_scene(scene, tmp_path / "single", OpenVinoBackend(exported, precision="fp32", threads=1), opts,
                progress=False)
    copts = ClusterOptions(address=cluster, worker_cpus=1, workers=5, group_size=3)  # more than the nodes hold
    notes = []
    infer_on_ray(scene, tmp_path / "run", exported, opts, copts, precision="fp32", progress=False, warn=notes.append)
    assert "--cluster-workers 5: the cluster's nodes have room for 2 workers of 1 CPUs; running 2" in notes
    _same_maps(tmp_path / "single", tmp_path / "run", 8)
    assert (read_pfm(tmp_path / "run" / "depth" / "00000000.pfm")[:, 100:] == 0).all()  # 128x192 is not cropped


def test_workers_no_node_can_hold_are_refused_before_any_work(cluster, exported, scene, tmp_path):
    """Two nodes of one CPU each: a worker of 2 CPUs can never be placed (an actor's CPUs are one
    node's), and the run waited for ever where it counted the cluster's 2 CPUs."""
    from supermvs_deploy.cluster import infer_on_ray

    with pytest.raises(OptionsError, match=r"--worker-cpus 2: no node of the cluster has that many CPUs "
                                           r"\(the most on one node: 1\)"):
        infer_on_ray(scene, tmp_path / "run", exported, OPTS, ClusterOptions(address=cluster, worker_cpus=2),
                     progress=False)
    assert not (tmp_path / "run").exists()


def test_a_model_the_workers_cannot_open_is_one_line(cluster, scene, tmp_path):
    """The engine opens in the worker's constructor, whose error Ray reports as the actor's death
    (its traceback, our line cut off inside it): the first task raises it instead."""
    from supermvs_deploy.cluster import infer_on_ray
    from supermvs_deploy.errors import SupermvsError

    (tmp_path / "model").mkdir()
    with pytest.raises(SupermvsError) as err:
        infer_on_ray(scene, tmp_path / "run", tmp_path / "model", OPTS,
                     ClusterOptions(address=cluster, worker_cpus=1, workers=1), progress=False, warn=lambda m: None)
    assert str(err.value).startswith(str(tmp_path / "model" / "manifest.json")) and "\n" not in str(err.value)


def test_a_worker_killed_mid_run_leaves_a_complete_correct_output(cluster, exported, scene, single, tmp_path):
    out = tmp_path / "run"
    driver = subprocess.Popen([sys.executable, "-m", "supermvs_cli.main", "infer", "--scene", str(scene), "--out",
                               str(out), "--model", str(exported), "--views", "4", "--precision", "fp32",
                               "--cluster", cluster, "--worker-cpus", "1", "--group-size", "1",
                               "--consensus-sources", "3"],  # OPTS' consensus: each map's own 3 sources
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    killed = None
    deadline = time.time() + 300
    while killed is None and time.time() < deadline and driver.poll() is None:
        if len(finished_files(out / NET, "*.pfm")) >= 2:
            pids = subprocess.run(["pgrep", "-f", "DepthWorker"], capture_output=True, text=True).stdout.split()
            if pids:
                killed = int(pids[0])
                os.kill(killed, signal.SIGKILL)
        time.sleep(0.05)
    _, err = driver.communicate(timeout=600)
    assert killed is not None, "the run ended before a worker could be killed"
    assert driver.returncode == 0, err[-2000:]
    _same_maps(single, out, 8)
    assert not [p for p in out.rglob(".*") if p.is_file()]  # no temporaries under final names or left over


def test_a_group_that_kills_every_worker_stops_the_run_in_one_line(cluster, exported, scene, tmp_path):
    """Every worker killed as soon as it shows (as the kernel's OOM killer would, a group too large for
    the node's memory): the group is retried MAP_RETRIES times, then the run stops, one line, exit 1."""
    from supermvs_deploy.cluster import MAP_RETRIES

    driver = subprocess.Popen([sys.executable, "-m", "supermvs_cli.main", "infer", "--scene", str(scene), "--out",
                               str(tmp_path / "run"), "--model", str(exported), "--views", "4", "--precision", "fp32",
                               "--cluster", cluster, "--worker-cpus", "1", "--cluster-workers", "1"],
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    killed, deadline = set(), time.time() + 300
    while time.time() < deadline and driver.poll() is None:
        for pid in subprocess.run(["pgrep", "-f", "DepthWorker"], capture_output=True, text=True).stdout.split():
            if int(pid) not in killed:
                killed.add(int(pid))
                os.kill(int(pid), signal.SIGKILL)
        time.sleep(0.2)
    if driver.poll() is None:
        driver.kill()
    _, err = driver.communicate(timeout=60)
    assert driver.returncode == 1, err[-2000:]
    assert len(killed) == MAP_RETRIES + 1  # the first try and each retry: then no more workers
    lines = [ln for ln in err.splitlines() if ln.strip() and "%|" not in ln and "\r" not in ln]
    assert lines[-1].startswith("Error: a group of depth maps failed on the cluster"), err[-2000:]
    assert "Traceback" not in err


def test_a_cluster_not_reached_is_one_line_and_writes_nothing(synth_scene, tmp_path):
    """Connected before the run folder is made (the lock and pair.txt were left behind), Ray's first line whole."""
    out = tmp_path / "run"
    # without the test cluster's token Ray refuses at once (with one it waits out its retries)
    env = {k: v for k, v in os.environ.items() if not k.startswith("RAY_")}
    proc = subprocess.run([sys.executable, "-m", "supermvs_cli.main", "infer", "--scene", str(synth_scene),
                           "--out", str(out), "--cluster", f"127.0.0.1:{_free_port()}"],
                          capture_output=True, text=True, env=env)
    lines = proc.stderr.strip().splitlines()
    assert proc.returncode == 1 and len(lines) == 1 and "cannot connect to a Ray cluster" in lines[0], proc.stderr
    assert lines[0].endswith(")") and not out.exists()
    proc = subprocess.run([sys.executable, "-m", "supermvs_cli.main", "infer", "--scene", str(synth_scene),
                           "--out", str(out), "--cluster", "auto", "--cluster-workers", "0"], capture_output=True, text=True)
    assert proc.returncode == 2 and "--cluster-workers" in proc.stderr and not out.exists()


def test_groups_and_options():
    assert groups_of([5, 1, 2, 9, 4], 2) == [[5, 1], [2, 9], [4]]
    with pytest.raises(OptionsError, match="worker_cpus"):
        ClusterOptions(worker_cpus=0).validate()
    with pytest.raises(OptionsError, match="group_size"):
        ClusterOptions(group_size=0).validate()

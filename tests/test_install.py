"""The base install is the torch-free runtime: the project's wheel in a fresh virtual environment,
no extras, runs the runtime commands; those that need PyTorch say which extra, in one line.

This is the guard against a stray ``import torch`` in the runtime: it builds the wheel, installs it
with pip (from the machine's package index or wheel cache), and runs the installed commands.
"""

import importlib.metadata
import os
import shutil
import subprocess
import sys
import venv
from pathlib import Path

import pytest


ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def runtime_env(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("install")
    subprocess.run([sys.executable, "-m", "pip", "wheel", str(ROOT), "--no-deps", "--no-build-isolation", "-q",
                    "-w", str(tmp / "dist")], check=True, capture_output=True)
    wheel = next((tmp / "dist").glob("supermvs_deploy-*.whl"))
    bin_dir = tmp / "venv" / "bin"
    # From pip 22.3 this suite's pip installs into a bare environment (no ensurepip); either way
    # without byte-compiling its 2 GB (the commands compile what they import): 70 -> 44 s here.
    if tuple(int(x) for x in importlib.metadata.version("pip").split(".")[:2]) >= (22, 3):
        venv.create(tmp / "venv")
        pip = [sys.executable, "-m", "pip", "--python", str(bin_dir / "python")]
    else:
        venv.create(tmp / "venv", with_pip=True)
        pip = [str(bin_dir / "python"), "-m", "pip"]
    proc = subprocess.run([*pip, "install", "-q", "--no-compile", str(wheel)], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr[-2000:]
    env = {**os.environ, "SUPERMVS_CACHE": str(tmp / "cache")}
    env.pop("PYTHONPATH", None)
    yield bin_dir, env, tmp
    # About 2 GB (OpenVINO, Open3D, ONNX Runtime): pytest keeps its last three runs' folders.
    shutil.rmtree(tmp / "venv", ignore_errors=True)


def run(bin_dir, env, *args, cwd=None):
    return subprocess.run([str(bin_dir / args[0]), *map(str, args[1:])], capture_output=True, text=True, env=env,
                          cwd=cwd)


def test_the_runtime_install_has_no_torch(runtime_env):
    bin_dir, env, tmp = runtime_env
    proc = run(bin_dir, env, "python", "-c", "import torch", cwd=tmp)
    assert proc.returncode != 0 and "No module named 'torch'" in proc.stderr
    proc = run(bin_dir, env, "supermvs", "doctor", cwd=tmp)
    assert proc.returncode == 0, proc.stderr
    assert "torch: not installed" in proc.stdout and "supermvs-infer would run: engine" in proc.stdout


def test_demo_and_infer_run_without_torch(runtime_env):
    # the demo runs synth, infer, fuse and eval; a real scene without torch: test_infer's
    # test_real_scene_without_torch
    bin_dir, env, tmp = runtime_env
    proc = run(bin_dir, env, "supermvs", "demo", "--out", tmp / "demo", "--size", "192x256", "--gt-spacing", "2",
               cwd=tmp)
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert "F-score" in proc.stdout and (tmp / "demo" / "fused.ply").is_file()


@pytest.mark.parametrize("args", [
    ("supermvs-export", "{model}"),
    ("supermvs", "init-checkpoint", "--out", "{tmp}/x.pt"),
    ("supermvs", "model-info", "{model}"),
    ("supermvs-infer", "--scene", "{scene}", "--out", "{tmp}/t", "--backend", "torch"),
    ("supermvs-infer", "--scene", "{scene}", "--out", "{tmp}/t", "--model", "{model}"),  # nothing cached
    ("supermvs-bench", "--backends", "torch"),
])
def test_commands_that_need_torch_name_the_extra(runtime_env, args, synth_scene):
    bin_dir, env, tmp = runtime_env
    model = ROOT / "supermvs_deploy" / "models" / "demo" / "model.pt"
    filled = [a.format(model=model, tmp=tmp, scene=synth_scene) for a in args]
    proc = run(bin_dir, env, *filled, cwd=tmp)
    lines = proc.stderr.strip().splitlines()
    assert proc.returncode == 1 and len(lines) == 1, proc.stderr
    assert "pip install 'supermvs-deploy[export]'" in lines[0] and "Traceback" not in proc.stderr


def test_a_cached_export_of_a_checkpoint_runs_without_torch(runtime_env, synth_scene, tmp_path):
    """Exported once where PyTorch is (this suite's own environment), then run where it is not."""
    bin_dir, env, tmp = runtime_env
    ckpt = tmp_path / "model.pt"
    ckpt.write_bytes((ROOT / "supermvs_deploy" / "models" / "demo" / "model.pt").read_bytes())
    env = {**env, "SUPERMVS_CACHE": str(tmp_path / "cache")}
    here = subprocess.run([sys.executable, "-m", "supermvs_cli.main", "infer", "--scene", str(synth_scene), "--out",
                           str(tmp_path / "a"), "--model", str(ckpt)], capture_output=True, text=True, env=env)
    assert here.returncode == 0, here.stderr[-2000:]
    proc = run(bin_dir, env, "supermvs-infer", "--scene", synth_scene, "--out", tmp_path / "b", "--model", ckpt,
               cwd=tmp)
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert len(list((tmp_path / "b" / "depth").glob("*.pfm"))) == len(list((tmp_path / "a" / "depth").glob("*.pfm")))

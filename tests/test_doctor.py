"""supermvs doctor: what is installed and what infer would pick, without importing PyTorch."""

import json
import subprocess
import sys

from click.testing import CliRunner

from supermvs_cli.main import cli
from supermvs_deploy.doctor import cpu_flags, format_report, report
from supermvs_deploy.runner import choose_engine, resolve_precision


def test_cpu_flags_read_the_flags_line(tmp_path):
    info = tmp_path / "cpuinfo"
    info.write_text("processor\t: 0\nflags\t\t: fpu sse avx2 avx512f amx_tile\nbugs\t\t: spectre\n")
    assert cpu_flags(info) == {"avx2": True, "avx512f": True, "avx512_bf16": False, "amx_tile": True,
                               "amx_bf16": False}
    assert not any(cpu_flags(tmp_path / "missing").values())


def test_report_states_the_default_engine_and_precision():
    rep = report()
    d = rep["infer_default"]
    assert d["engine"] == choose_engine("auto", "cpu")
    assert d["precision"] == resolve_precision("auto", d["engine"], "cpu") and d["why"]
    text = format_report(rep)
    assert f"supermvs-deploy {rep['supermvs-deploy']}" in text
    assert f"supermvs-infer would run: engine {d['engine']}, precision {d['precision']}" in text
    assert rep["onnxruntime"]["installed"] and "CPUExecutionProvider" in rep["onnxruntime"]["providers"]
    assert rep["problems"] == [] and "problem:" not in text  # a whole install
    from importlib.metadata import PackageNotFoundError, version

    for extra, package in (("colmap", "pycolmap"), ("ray", "ray")):  # the extras' versions, or how to get them
        try:
            assert f"{package}: {version(package)}" in text
        except PackageNotFoundError:
            assert f"supermvs-deploy[{extra}]" in rep[package]


def test_doctor_command_does_not_import_torch():
    code = ("import sys, json\nfrom supermvs_cli.main import cli\n"
            "try:\n    cli(['doctor', '--json'])\nexcept SystemExit:\n    pass\n"
            "print('TORCH_LOADED' if 'torch' in sys.modules else 'NO_TORCH')\n")
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.strip().endswith("NO_TORCH")
    rep = json.loads(proc.stdout.strip().rsplit("\n", 1)[0])
    assert rep["cpu_flags"] and "engine" in rep["infer_default"]


def test_version_option():
    res = CliRunner().invoke(cli, ["--version"])
    assert res.exit_code == 0 and "version" in res.output


def test_a_broken_engine_is_one_line_and_fails_doctor(tmp_path, monkeypatch, synth_scene):
    """An engine installed but broken (a shared library missing, the empty package that uninstalling
    onnxruntime leaves beside onnxruntime-gpu) was a traceback in doctor and infer."""
    import pytest

    from supermvs_deploy.errors import DependencyError
    from supermvs_deploy.runner import ENGINE_MODULES, load_engine_module

    shadow = tmp_path / "shadow"
    (shadow / "openvino").mkdir(parents=True)
    (shadow / "openvino" / "__init__.py").write_text('raise ImportError("libopenvino.so: cannot open shared object file")')
    env = {**__import__("os").environ, "PYTHONPATH": str(shadow)}
    for args in (["doctor"], ["infer", "--scene", str(synth_scene), "--out", str(tmp_path / "run")]):
        proc = subprocess.run([sys.executable, "-m", "supermvs_cli.main", *args], capture_output=True, text=True, env=env)
        out = proc.stdout + proc.stderr
        assert proc.returncode == 1 and "Traceback" not in out, out
        assert "openvino is installed but cannot be loaded (ImportError: libopenvino.so" in out
        if args == ["doctor"]:
            assert "supermvs-infer would run: engine None, precision None (auto picks OpenVINO" in out
    assert not (tmp_path / "run").exists()
    monkeypatch.setitem(ENGINE_MODULES, "onnxruntime", ("json", "InferenceSession"))  # importable, no sessions
    with pytest.raises(DependencyError, match="json is installed but incomplete .no json.InferenceSession.: "
                                              "pip install --force-reinstall --no-deps onnxruntime"):
        load_engine_module("onnxruntime")
    monkeypatch.setitem(ENGINE_MODULES, "onnxruntime", ("no_such_engine_module", "InferenceSession"))
    with pytest.raises(DependencyError, match="no_such_engine_module is not installed"):
        load_engine_module("onnxruntime")


def test_doctor_names_two_onnxruntime_wheels_and_a_broken_open3d(monkeypatch):
    import supermvs_deploy.doctor as doctor
    from supermvs_deploy.errors import DependencyError

    real = doctor.package_version
    monkeypatch.setattr(doctor, "package_version", lambda name: "1.32.0" if name == "onnxruntime-gpu" else real(name))

    def broken():
        raise DependencyError("Open3D could not be loaded: libusb-1.0.so.0: cannot open shared object file")

    monkeypatch.setattr(doctor, "require_open3d", broken)
    rep = doctor.report()
    assert set(rep["onnxruntime"]["wheels"]) == {"onnxruntime", "onnxruntime-gpu"}
    assert any(p.startswith("both onnxruntime and onnxruntime-gpu are installed") for p in rep["problems"])
    assert any(p.startswith("Open3D could not be loaded") for p in rep["problems"])
    text = doctor.format_report(rep)
    assert "wheels: onnxruntime " in text and "problem: Open3D could not be loaded" in text

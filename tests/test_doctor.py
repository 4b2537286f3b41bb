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

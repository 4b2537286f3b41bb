"""Doctor: what this installation has and what ``supermvs-infer`` would run here, for bug reports.

Reads versions from package metadata, loads the engines and Open3D (an install can be there and
broken: a shared library missing, an emptied package) and asks the engines what they offer; never
imports PyTorch (whether it is installed is read from the metadata too), never runs a model.
"""

from __future__ import annotations

import importlib.util
import os
import platform
import shutil
import sys
from importlib.metadata import PackageNotFoundError, version

from ._open3d import require_open3d
from .errors import EXPORT_EXTRA, DependencyError
from .runner import ORT_REINSTALL, check_engine, load_engine_module

CPU_FLAGS = ("avx2", "avx512f", "avx512_bf16", "amx_tile", "amx_bf16")


def package_version(name: str) -> str | None:
    try:
        return version(name)
    except PackageNotFoundError:
        return None


def cpu_flags(cpuinfo: str = "/proc/cpuinfo") -> dict[str, bool]:
    """Which of CPU_FLAGS the CPU reports (Linux; all False where /proc/cpuinfo is unreadable)."""
    try:
        with open(cpuinfo) as f:
            flags = next((ln.split(":", 1)[1].split() for ln in f if ln.startswith("flags")), [])
    except OSError:
        flags = []
    return {flag: flag in flags for flag in CPU_FLAGS}


def _loaded(engine: str):
    """``(module, None)``, or ``(None, fault)`` for an engine installed but broken."""
    try:
        return load_engine_module(engine), None
    except DependencyError as exc:
        return None, str(exc)


def onnxruntime_info() -> dict:
    if importlib.util.find_spec("onnxruntime") is None:
        return {"installed": False}
    # both wheels install one package, the one installed last owning it: say so where both are listed
    wheels = {name: package_version(name) for name in ("onnxruntime", "onnxruntime-gpu") if package_version(name)}
    ort, fault = _loaded("onnxruntime")
    if fault:
        return {"installed": True, "wheels": wheels, "error": fault}
    return {"installed": True, "wheels": wheels, "version": ort.__version__,
            "providers": ort.get_available_providers()}


def openvino_info() -> dict:
    if importlib.util.find_spec("openvino") is None:
        return {"installed": False}
    ov, fault = _loaded("openvino")
    if fault:
        return {"installed": True, "error": fault}
    try:
        core = ov.Core()
    except Exception as exc:  # noqa: BLE001 - a broken plugin: a problem to report, not a traceback
        return {"installed": True, "error": f"openvino is installed but its Core cannot start: {exc}"}
    devices = {}
    for dev in core.available_devices:
        try:
            caps = core.get_property(dev, "OPTIMIZATION_CAPABILITIES")
        except RuntimeError:
            caps = []
        devices[dev] = list(caps)
    return {"installed": True, "version": ov.__version__, "devices": devices}


def cuda_info(ort: dict) -> dict:
    return {"CUDA_VISIBLE_DEVICES": os.environ.get("CUDA_VISIBLE_DEVICES"),
            "nvidia_smi": shutil.which("nvidia-smi"),
            "onnxruntime_cuda_provider": "CUDAExecutionProvider" in ort.get("providers", [])}


def report() -> dict:
    """Everything ``supermvs doctor`` prints, as a dict."""
    ort, ov = onnxruntime_info(), openvino_info()
    problems = [info["error"] for info in (ort, ov) if "error" in info]
    if len(ort.get("wheels", ())) > 1:
        problems.append(f"both onnxruntime and onnxruntime-gpu are installed, which share one package (the "
                        f"one installed last wins); keep one: {ORT_REINSTALL}")
    try:
        engine, precision = check_engine("auto", "cpu")
    except DependencyError as exc:
        engine = precision = None
        if not problems:
            problems.append(str(exc))
    try:
        require_open3d()  # its wheel links system libraries that pip does not install
    except DependencyError as exc:
        problems.append(f"{exc} (synth, fusion, evaluation and the report need it)")
    if engine == "openvino":
        why = ("OpenVINO is installed (the fastest CPU engine for these graphs); "
               + ("its CPU plugin runs bf16 natively (AVX512-BF16 or AMX), so the feature net and 3D U-Nets run "
                  "in bf16" if precision == "bf16" else "its CPU plugin has no native bf16 here, so fp32"))
    elif engine == "onnxruntime":
        why = "OpenVINO is not installed, so ONNX Runtime, in fp32"
    elif "error" in ov and ort.get("installed") and "error" not in ort:
        why = ("auto picks OpenVINO, which is installed but does not load (see the problems): "
               "--engine onnxruntime runs")
    else:
        why = "no engine that loads: see the problems"
    torch_version = package_version("torch")
    return {
        "supermvs-deploy": package_version("supermvs-deploy"),
        "python": sys.version.split()[0], "platform": platform.platform(), "machine": platform.machine(),
        "cores": len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count(),
        "cpu_flags": cpu_flags(), "onnxruntime": ort, "openvino": ov, "cuda": cuda_info(ort),
        "torch": torch_version or f"not installed (export, training and --backend torch need it: {EXPORT_EXTRA})",
        "onnx": package_version("onnx"),
        "open3d": package_version("open3d"), "opencv": package_version("opencv-python-headless"),
        "numpy": package_version("numpy"),
        # the extras: sfm and reconstruct from photos, undistortion; supermvs-infer --cluster
        "pycolmap": package_version("pycolmap") or "not installed (sfm, reconstruct from photos and undistorting "
                                                   "need it: pip install 'supermvs-deploy[colmap]')",
        "ray": package_version("ray") or "not installed (--cluster needs it: pip install 'supermvs-deploy[ray]')",
        "infer_default": {"engine": engine, "precision": precision, "why": why},
        "problems": problems,  # what keeps commands from running here: supermvs doctor exits 1 with any
    }


def format_report(rep: dict) -> str:
    """Plain text, one fact a line: what users paste into a bug report."""
    lines = [f"supermvs-deploy {rep['supermvs-deploy']}", f"python {rep['python']} on {rep['platform']}",
             f"cores: {rep['cores']}",
             "cpu: " + ", ".join(f"{k} {'yes' if v else 'no'}" for k, v in rep["cpu_flags"].items())]
    ort, ov = rep["onnxruntime"], rep["openvino"]
    wheels = ", ".join(f"{name} {v}" for name, v in ort.get("wheels", {}).items())
    lines.append("onnxruntime: " + ("not installed" if not ort["installed"] else "cannot be loaded" if "error" in ort
                                    else f"{ort['version']} (providers: {', '.join(ort['providers'])})")
                 + (f"; wheels: {wheels}" if wheels else ""))
    lines.append("openvino: " + ("not installed" if not ov["installed"] else "cannot be loaded" if "error" in ov
                                 else f"{ov['version']} (devices: "
                                 + "; ".join(f"{d} [{', '.join(c)}]" for d, c in ov["devices"].items()) + ")"))
    cuda = rep["cuda"]
    lines.append(f"cuda: onnxruntime provider {'yes' if cuda['onnxruntime_cuda_provider'] else 'no'}, "
                 f"nvidia-smi {cuda['nvidia_smi'] or 'not found'}, "
                 + (f"CUDA_VISIBLE_DEVICES={cuda['CUDA_VISIBLE_DEVICES']}" if cuda["CUDA_VISIBLE_DEVICES"] is not None
                    else "CUDA_VISIBLE_DEVICES unset"))
    for name in ("torch", "onnx", "open3d", "opencv", "numpy", "pycolmap", "ray"):
        lines.append(f"{name}: {rep[name] or 'not installed'}")
    d = rep["infer_default"]
    lines.append(f"supermvs-infer would run: engine {d['engine']}, precision {d['precision']} ({d['why']})")
    lines += [f"problem: {p}" for p in rep["problems"]]
    return "\n".join(lines)

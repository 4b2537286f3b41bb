"""Benchmarks: runtime per piece and peak memory of the inference chain, against the paper's table.

Each (size, views, backend, mode) configuration runs in its own child process, so memory figures
do not contaminate each other: the child's peak RSS on the CPU. Modes: ``chain`` (what infer runs:
on OpenVINO one graph from images to depth, elsewhere each view's features then the chain graph,
with the per-map figure when features are reused across a scene) and ``pieces`` (the pieces one by one, for the per-piece
breakdown; the PyTorch reference runs the same modules either way, so only ``pieces``). Runtime:
median, min and max over ``repeat`` runs after ``warmup`` runs, per piece (features, stage 1,
SampleNet k, stage k) and in total, on the synthetic rig of
:func:`supermvs_deploy.prepare.synthetic_rig` (random-init weights are fine for runtime and
memory, and the report says which weights ran). The machine's matrix-multiply throughput (fp32
and bf16, OpenVINO) is measured in the same run, so each piece's convolution FLOPs (counted by
``supermvs_export.profile.conv_gflops`` where PyTorch is installed) can be read as a fraction of
what this machine does at best.
"""

from __future__ import annotations

import json
import re
import statistics
import subprocess
import sys
import time

from .config import ModelConfig
from .errors import OptionsError, SupermvsError
from .manifest import piece_names
from .memory import peak_rss_mb
from .prepare import check_network_size, synthetic_rig
from .runner import FUSED, cpu_runs_bf16, run_chain

PRESETS = {
    "dtu": [(1152, 1600, 5)],
    "tnt": [(1024, 1920, 10)],
    "train": [(512, 640, 5)],
    "views": [(1152, 1600, 5), (1152, 1600, 6), (1152, 1600, 7)],
    "scaling": [(256, 320, 5), (512, 640, 5), (768, 1024, 5), (1152, 1600, 5)],
}
BACKENDS = ("onnx", "onnxruntime", "openvino", "torch")

# The paper's figures (RTX 3070 8 GB) and CasMVSNet's own code on a 2-core CPU like this one.
REFERENCE = [
    {"method": "SuperMVS (paper)", "hardware": "RTX 3070 8 GB", "size": "1152x1600", "views": 5, "seconds": 0.51, "memory_gb": 5.4},
    {"method": "CasMVSNet (paper)", "hardware": "RTX 3070 8 GB", "size": "1152x1600", "views": 5, "seconds": 0.76, "memory_gb": 6.6},
    {"method": "UCS-Net (paper)", "hardware": "RTX 3070 8 GB", "size": "1152x1600", "views": 5, "seconds": 0.84, "memory_gb": 6.9},
    {"method": "R-MVSNet (paper)", "hardware": "RTX 3070 8 GB", "size": "1152x1600", "views": 5, "seconds": 3.72, "memory_gb": 6.7},
    {"method": "SuperMVS N=5/6/7 (paper)", "hardware": "RTX 3070 8 GB", "size": "1152x1600", "views": "5/6/7",
     "seconds": "0.45/0.51/0.57", "memory_gb": "5.41/5.44/5.46"},
    {"method": "SuperMVS T&T (paper)", "hardware": "RTX 3070 8 GB", "size": "1024x2048", "views": 10, "seconds": 0.88, "memory_gb": 6.5},
    {"method": "SampleNet alone (paper)", "hardware": "RTX 3070 8 GB", "size": "-", "views": "-", "seconds": 0.02, "memory_gb": "-"},
    {"method": "CasMVSNet code, random weights", "hardware": "2-core Xeon (CPU)", "size": "1152x1600", "views": 5, "seconds": 26.5, "memory_gb": 5.45},
    {"method": "CasMVSNet code, random weights", "hardware": "2-core Xeon (CPU)", "size": "512x640", "views": 5, "seconds": 4.9, "memory_gb": 1.46},
]


def cpu_name() -> str:
    """The processor's model name (Linux), else the machine type."""
    import platform

    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.machine()


def matmul_gflops(size: int = 2048, repeat: int = 5) -> dict:
    """Best-of-``repeat`` GFLOP/s of one ``size`` x ``size`` matrix product, fp32 and bf16 (OpenVINO's
    CPU plugin; bf16 through its inference-precision hint, AMX where the CPU has it)."""
    import numpy as np

    try:
        import openvino as ov
        import openvino.opset13 as ops
    except ImportError:
        return {}
    a = np.random.default_rng(0).standard_normal((size, size)).astype(np.float32)
    out = {}
    for prec in ("fp32", "bf16") if cpu_runs_bf16() else ("fp32",):  # else OpenVINO quietly runs f32
        x = ops.parameter([size, size], ov.Type.f32)
        model = ov.Model([ops.matmul(x, ops.constant(a), False, False)], [x])
        compiled = ov.Core().compile_model(model, "CPU", {"INFERENCE_PRECISION_HINT": "f32" if prec == "fp32" else "bf16",
                                                          "PERFORMANCE_HINT": "LATENCY"})
        req = compiled.create_infer_request()
        req.infer({0: a})
        best = float("inf")
        for _ in range(repeat):
            t = time.perf_counter()
            req.infer({0: a})
            best = min(best, time.perf_counter() - t)
        out[prec] = 2.0 * size ** 3 / best / 1e9
    return out


def time_backend(backend, height: int, width: int, views: int, repeat: int = 3, warmup: int = 1,
                 whole: bool = True) -> dict:
    """Run the chain ``warmup + repeat`` times; per-call and total seconds (median, min, max)."""
    inputs = synthetic_rig(views, height, width)
    runs = []
    for i in range(warmup + repeat):
        t = {}
        t0 = time.perf_counter()
        run_chain(backend, *inputs, timings=t, whole=whole)
        t["total"] = time.perf_counter() - t0
        if "features" in t and "chain" in t:  # in a scene each view's features are computed once, not per map
            t["total_with_feature_reuse"] = t["chain"] + t["features"] / views
        if i >= warmup:
            runs.append(t)
    pieces = {k: {"median": statistics.median(r[k] for r in runs), "min": min(r[k] for r in runs),
                  "max": max(r[k] for r in runs)} for k in runs[0]}
    return {"seconds": pieces, "peak_rss_mb": peak_rss_mb()}


def parse_configs(preset: str | None, size: tuple[int, int] | None, views: int | None) -> list:
    if preset and (size or views is not None):
        raise OptionsError("preset: give either --preset or --size/--views")
    if views is not None and views < 2:
        raise OptionsError(f"views: at least 2 (the reference and a source), got {views}")
    if preset:
        if preset not in PRESETS:
            raise OptionsError(f"preset: expected one of {', '.join(PRESETS)}, got {preset!r}")
        return PRESETS[preset]
    h, w = size or (512, 640)
    check_network_size(h, w)
    return [(h, w, 5 if views is None else views)]


def check_backends(backends) -> list:
    """``backends`` as given, refused (:class:`OptionsError`) where empty or naming one that is not ours."""
    if not backends:
        raise OptionsError("backends: name at least one of " + ", ".join(BACKENDS))
    for b in backends:
        if b not in BACKENDS:
            raise OptionsError(f"backends: expected some of {', '.join(BACKENDS)}, got {b!r}")
    return list(backends)


def run_configs(configs, backends, model: str, device: str, precision: str, repeat: int, progress=print) -> list:
    """Each configuration and mode in a child process (``python -m supermvs_cli.bench_child``)."""
    check_backends(backends)
    results = []
    for h, w, views in configs:
        for b, mode in [(b, m) for b in backends for m in (("pieces",) if b == "torch" else ("chain", "pieces"))]:
            spec = {"model": model, "backend": b, "mode": mode, "device": device, "precision": precision,
                    "height": h, "width": w, "views": views, "repeat": repeat}
            progress(f"bench {b} ({mode}) {h}x{w} N={views} ({precision}, {device})")
            proc = subprocess.run([sys.executable, "-m", "supermvs_cli.bench_child", json.dumps(spec)],
                                  capture_output=True, text=True)
            lines = [ln for ln in proc.stdout.splitlines() if ln.startswith("{")]
            if proc.returncode != 0 or not lines:
                err = re.sub(r"^[\w.]+(Error|Exception): ", "", (proc.stderr.strip().splitlines() or ["no output"])[-1])
                raise SupermvsError(f"benchmark child for {b} ({mode}) at {h}x{w} N={views} failed: {err}")
            results.append({**spec, **json.loads(lines[-1])})
    return results


PIECES = piece_names(ModelConfig())


def to_markdown(results: list, machine: str, throughput: dict | None = None, flops: dict | None = None) -> str:
    rows = ["| backend | mode | provider | size | N | " + " | ".join(PIECES + ["chain"])
            + " | total s (min-max) | with feature reuse s | peak RSS GB |",
            "|" + "---|" * (len(PIECES) + 9)]
    for r in results:
        sec = r["seconds"]
        sec = {**sec, "chain": sec.get("chain", sec.get(FUSED))}
        cells = [f"{sec[p]['median']:.3f}" if sec.get(p) else "-" for p in PIECES + ["chain"]]
        tot = sec["total"]
        reuse = f"{sec['total_with_feature_reuse']['median']:.2f}" if "total_with_feature_reuse" in sec else "-"
        rows.append(f"| {r['backend']} | {r['mode']} | {r['provider']} | {r['height']}x{r['width']} | "
                    f"{r['views']} | " + " | ".join(cells) + f" | {tot['median']:.2f} ({tot['min']:.2f}-{tot['max']:.2f}) | "
                    f"{reuse} | {r['peak_rss_mb'] / 1024:.2f} |")
    text = f"Measured on {machine}; weights: {results[0].get('weights', '?') if results else '?'}.\n\n" + "\n".join(rows)
    if throughput:
        text += ("\n\nMatrix-multiply throughput of this machine (OpenVINO, 2048x2048, best of 5): "
                 + ", ".join(f"{k} {v:.0f} GFLOP/s" for k, v in throughput.items()) + ".")
    if flops:
        text += "\n\nConvolution GFLOPs per piece and the share of that throughput each piece reached (pieces mode):\n\n"
        text += "| size | backend | " + " | ".join(PIECES) + " |\n|" + "---|" * (len(PIECES) + 2) + "\n"
        for r in results:
            key = f"{r['height']}x{r['width']}x{r['views']}"
            if r["mode"] != "pieces" or key not in flops:
                continue
            peak = (throughput or {}).get("bf16" if r["precision"] == "bf16" else "fp32")
            cells = []
            for p in PIECES:
                g = flops[key].get(p, 0.0)
                share = f" ({100 * g / r['seconds'][p]['median'] / peak:.1f} %)" if peak and p in r["seconds"] else ""
                cells.append(f"{g:.1f}{share}")
            text += f"| {r['height']}x{r['width']} N={r['views']} | {r['backend']} | " + " | ".join(cells) + " |\n"
    ref = ["| method | hardware | size | N | seconds | memory GB |", "|---|---|---|---|---|---|"]
    ref += [f"| {x['method']} | {x['hardware']} | {x['size']} | {x['views']} | {x['seconds']} | {x['memory_gb']} |"
            for x in REFERENCE]
    return text + "\n\nReference figures:\n\n" + "\n".join(ref) + "\n"


def plot(results: list, path, title: str = "") -> None:
    """PNG chart: per-piece runtime stacked per backend and size (pieces mode, with the chain's
    total marked), and peak memory per configuration."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from .formats import atomic_path

    fig, (ax_t, ax_m) = plt.subplots(1, 2, figsize=(13, 4.8))
    pieces = [r for r in results if r["mode"] == "pieces"]
    labels = [f"{r['backend']}\n{r['height']}x{r['width']} N={r['views']}" for r in pieces]
    bottom = [0.0] * len(pieces)
    colors = plt.get_cmap("tab10")
    for i, p in enumerate(PIECES):
        vals = [r["seconds"].get(p, {"median": 0.0})["median"] for r in pieces]
        ax_t.bar(range(len(pieces)), vals, bottom=bottom, label=p, color=colors(i % 10))
        bottom = [b + v for b, v in zip(bottom, vals)]
    labelled = False
    for i, r in enumerate(pieces):
        chain = [c for c in results if c["mode"] == "chain" and c["backend"] == r["backend"]
                 and (c["height"], c["width"], c["views"]) == (r["height"], r["width"], r["views"])]
        if chain:
            ax_t.plot([i - 0.4, i + 0.4], [chain[0]["seconds"]["total"]["median"]] * 2, "k-", lw=2,
                      label=None if labelled else "whole chain")
            labelled = True
    ax_t.set_xticks(range(len(pieces)), labels, fontsize=8)
    ax_t.set_ylabel("seconds per depth map (median)")
    ax_t.legend(fontsize=7, ncol=2)
    mem_labels = [f"{r['backend']} {r['mode']}\n{r['height']}x{r['width']} N={r['views']}" for r in results]
    ax_m.bar(range(len(results)), [r["peak_rss_mb"] / 1024 for r in results], color="gray")
    ax_m.set_xticks(range(len(results)), mem_labels, fontsize=7)
    ax_m.set_ylabel("peak RSS (GB)")
    fig.suptitle(title, fontsize=9)
    fig.tight_layout()
    with atomic_path(path) as tmp:
        fig.savefig(tmp, format="png", dpi=110)
    plt.close(fig)

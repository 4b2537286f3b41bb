"""Benchmarks: runtime per piece and peak memory of the inference chain, against the paper's table.

Each (size, views, backend) configuration runs in its own child process, so memory figures do
not contaminate each other: the child's peak RSS on the CPU. Runtime: median, min and max over
``repeat`` runs after ``warmup`` runs, per piece (features, stage 1, SampleNet k, stage k) and in
total, on the synthetic rig of :func:`supermvs_deploy.prepare.synthetic_rig` (random-init weights
are fine for runtime and memory, and the report says which weights ran).
"""

from __future__ import annotations

import json
import statistics
import subprocess
import sys
import time

from .errors import OptionsError, SupermvsError
from .memory import peak_rss_mb
from .prepare import check_network_size, synthetic_rig
from .runner import run_chain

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


def time_backend(backend, height: int, width: int, views: int, repeat: int = 3, warmup: int = 1) -> dict:
    """Run the chain ``warmup + repeat`` times; per-piece and total seconds (median, min, max)."""
    inputs = synthetic_rig(views, height, width)
    runs = []
    for i in range(warmup + repeat):
        t = {}
        t0 = time.perf_counter()
        run_chain(backend, *inputs, timings=t)
        t["total"] = time.perf_counter() - t0
        if i >= warmup:
            runs.append(t)
    pieces = {k: {"median": statistics.median(r[k] for r in runs), "min": min(r[k] for r in runs),
                  "max": max(r[k] for r in runs)} for k in runs[0]}
    return {"seconds": pieces, "peak_rss_mb": peak_rss_mb()}


def parse_configs(preset: str | None, size: tuple[int, int] | None, views: int | None) -> list:
    if preset and (size or views):
        raise OptionsError("preset: give either --preset or --size/--views")
    if preset:
        if preset not in PRESETS:
            raise OptionsError(f"preset: expected one of {', '.join(PRESETS)}, got {preset!r}")
        return PRESETS[preset]
    h, w = size or (512, 640)
    check_network_size(h, w)
    return [(h, w, views or 5)]


def run_configs(configs, backends, model: str, device: str, precision: str, repeat: int, progress=print) -> list:
    """Each configuration in a child process (``python -m supermvs_cli.bench_child``)."""
    for b in backends:
        if b not in BACKENDS:
            raise OptionsError(f"backends: expected some of {', '.join(BACKENDS)}, got {b!r}")
    results = []
    for h, w, views in configs:
        for b in backends:
            spec = {"model": model, "backend": b, "device": device, "precision": precision, "height": h,
                    "width": w, "views": views, "repeat": repeat}
            progress(f"bench {b} {h}x{w} N={views} ({precision}, {device})")
            proc = subprocess.run([sys.executable, "-m", "supermvs_cli.bench_child", json.dumps(spec)],
                                  capture_output=True, text=True)
            lines = [ln for ln in proc.stdout.splitlines() if ln.startswith("{")]
            if proc.returncode != 0 or not lines:
                err = (proc.stderr.strip().splitlines() or ["no output"])[-1]
                raise SupermvsError(f"benchmark child for {b} at {h}x{w} N={views} failed: {err}")
            results.append({**spec, **json.loads(lines[-1])})
    return results


def to_markdown(results: list, machine: str) -> str:
    pieces = ["features", "stage1", "samplenet2", "stage2", "samplenet3", "stage3", "samplenet4", "stage4"]
    rows = ["| backend | provider | size | N | " + " | ".join(pieces) + " | total s (min-max) | peak RSS GB |",
            "|" + "---|" * (len(pieces) + 6)]
    for r in results:
        sec = r["seconds"]
        cells = [f"{sec[p]['median']:.3f}" if p in sec else "-" for p in pieces]
        tot = sec["total"]
        rows.append(f"| {r['backend']} | {r['provider']} | {r['height']}x{r['width']} | {r['views']} | "
                    + " | ".join(cells) + f" | {tot['median']:.2f} ({tot['min']:.2f}-{tot['max']:.2f}) | "
                    f"{r['peak_rss_mb'] / 1024:.2f} |")
    ref = ["| method | hardware | size | N | seconds | memory GB |", "|---|---|---|---|---|---|"]
    ref += [f"| {x['method']} | {x['hardware']} | {x['size']} | {x['views']} | {x['seconds']} | {x['memory_gb']} |"
            for x in REFERENCE]
    return (f"Measured on {machine}; weights: {results[0].get('weights', '?') if results else '?'}.\n\n"
            + "\n".join(rows) + "\n\nReference figures:\n\n" + "\n".join(ref) + "\n")

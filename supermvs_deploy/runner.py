"""The runner: chains features, the four stages and SampleNet over an interchangeable backend.

Backends expose ``run(piece, inputs) -> {output: value}``, ``put(array)`` (host array to the
backend's memory) and ``to_numpy(value)``; values stay in the backend's memory between
pieces (on CUDA, ONNX Runtime OrtValues bound with I/O binding), so only the inputs and the
final depth and confidence cross to the host; the exception are the per-view feature maps of the
default path, which come back to the host so that :class:`FeatureCache` can reuse them across
depth maps. ``OnnxBackend`` (here, no PyTorch) runs the exported graphs; the PyTorch reference
backend lives in ``supermvs_export.torch_backend``.

Conventions: view 0 is the reference; images ``(N, 3, H, W)`` float32 RGB in [0, 1]; per-stage
projections ``(S, N-1, 4, 4)`` and inverse intrinsics ``(S, 3, 3)`` from
:func:`supermvs_deploy.prepare.stage_projections`; ``depth_range`` ``(2,)`` = (d_min, d_max)
in the scene's units.
"""

from __future__ import annotations

import contextlib
import hashlib
import importlib.util
import json
import os
import re
import time
from collections import OrderedDict
from pathlib import Path

import numpy as np

from .errors import DependencyError, ModelContractError
from .formats import write_bytes_atomic
from .manifest import check_contract, contracts, read_manifest

DEVICES = ("cpu", "cuda")
FUSED = "features+chain"  # OpenVINO's one graph from images to depth (see _fused_chain)
ENGINES = ("auto", "onnxruntime", "openvino")
PRECISIONS = ("auto", "fp32", "bf16", "fp16")


def _timed(backend, timings):
    """``backend.run`` adding its seconds to ``timings``, less any compile inside the call (a
    backend's ``compile_seconds``: run.json records those apart, as engine_compile)."""
    def run(name, inputs):
        t, compiling = time.perf_counter(), getattr(backend, "compile_seconds", 0.0)
        out = backend.run(name, inputs)
        if timings is not None:
            compiled = getattr(backend, "compile_seconds", 0.0) - compiling
            timings[name] = timings.get(name, 0.0) + time.perf_counter() - t - compiled
        return out
    return run


def view_features(backend, image, timings: dict | None = None) -> list[np.ndarray]:
    """The four feature maps of one view, host arrays ``(1, C_k, H/s_k, W/s_k)``: image ``(1, 3, H, W)``.

    One view per call, so an engine that compiles for static shapes compiles the feature net once.
    """
    out = _timed(backend, timings)("features", {"images": backend.put(np.ascontiguousarray(image, dtype=np.float32))})
    return [backend.to_numpy(out[f"features{k + 1}"]) for k in range(backend.config.stages)]


def run_cascade(backend, features: list[list[np.ndarray]], image, proj, kinv, depth_range,
                timings: dict | None = None, buffers: list[np.ndarray] | None = None):
    """Depth ``(H, W)`` and confidence ``(H, W)`` from each view's feature maps (view 0 the
    reference; :func:`view_features`), through the ``chain`` graph. ``image`` ``(1, 3, H, W)``.

    ``buffers``: arrays ``(N, C_k, H/s_k, W/s_k)`` to stack the views' maps into, kept by the
    caller from one depth map to the next. At 1152x1600 the stacked maps are 550 MB: allocating
    them afresh for every map (page faults on new memory) cost a quarter of the engine's time.
    """
    stacked = []
    for k in range(backend.config.stages):
        if buffers is None:
            stacked.append(np.concatenate([f[k] for f in features]))
            continue
        for j, f in enumerate(features):
            np.copyto(buffers[k][j: j + 1], f[k])
        stacked.append(buffers[k])
    inputs = {f"features{k + 1}": backend.put(a) for k, a in enumerate(stacked)}
    inputs.update(image=backend.put(np.ascontiguousarray(image, dtype=np.float32)),
                  proj=backend.put(np.ascontiguousarray(proj, dtype=np.float32)),
                  kinv=backend.put(np.ascontiguousarray(kinv, dtype=np.float32)),
                  depth_range=backend.put(np.asarray(depth_range, dtype=np.float32)))
    out = _timed(backend, timings)("chain", inputs)
    return backend.to_numpy(out["depth"])[0], backend.to_numpy(out["confidence"])[0]


def run_chain(backend, images, proj, kinv, depth_range, timings: dict | None = None, whole: bool | None = None):
    """Depth ``(H, W)`` and confidence ``(H, W)`` of the reference (view 0).

    ``whole``: each view's features (:func:`view_features`), then one call of the ``chain`` graph,
    so the engine plans memory over the whole cascade and keeps one set of buffers between runs;
    otherwise the pieces one at a time (per-piece timings; the exporter's check). ``None``: what
    the backend runs best (``prefers_chain``). ``timings``, when given, gets the wall seconds of
    each call added to it (``features`` and ``chain``, or each piece).
    """
    cfg = backend.config
    if whole is None:
        whole = getattr(backend, "prefers_chain", True)
    images = np.ascontiguousarray(images, dtype=np.float32)
    if whole and FUSED in getattr(backend, "models", {}):
        out = _timed(backend, timings)(FUSED, {
            "images": images, "proj": np.ascontiguousarray(proj, dtype=np.float32),
            "kinv": np.ascontiguousarray(kinv, dtype=np.float32), "depth_range": np.asarray(depth_range, np.float32)})
        return out["depth"][0], out["confidence"][0]
    if whole:
        feats = [view_features(backend, images[i: i + 1], timings) for i in range(len(images))]
        return run_cascade(backend, feats, images[:1], proj, kinv, depth_range, timings)
    run = _timed(backend, timings)
    proj = np.ascontiguousarray(proj, dtype=np.float32)
    kinv = np.ascontiguousarray(kinv, dtype=np.float32)
    rng = backend.put(np.asarray(depth_range, dtype=np.float32))
    feats = run("features", {"images": backend.put(images)})
    ref_image = backend.put(np.ascontiguousarray(images[:1]))
    out = None
    for k in range(cfg.stages):
        inputs = {"features": feats[f"features{k + 1}"], "proj": backend.put(proj[k]), "kinv": backend.put(kinv[k])}
        if k > 0:
            hyp = run(f"samplenet{k + 1}", {"sample_cost": out["sample_cost"], "depth": out["depth"],
                                            "image": ref_image, "depth_range": rng})
            inputs["hypotheses"] = hyp["hypotheses"]
            inputs["previous_confidence"] = out["confidence"]
        inputs["depth_range"] = rng
        out = run(f"stage{k + 1}", inputs)
    return backend.to_numpy(out["depth"])[0], backend.to_numpy(out["confidence"])[0]


class FeatureCache:
    """Each view's feature maps, computed once and kept while they fit in ``max_bytes``.

    Least recently used views go first; a view needed again after that is recomputed (as fast as
    reading it back from disk would be: the feature net is a small share of a depth map). Counts
    hits and misses and the seconds spent computing, for run.json.
    """

    def __init__(self, backend, max_bytes: int):
        self.backend, self.max_bytes = backend, max_bytes
        self.maps: OrderedDict = OrderedDict()
        self.bytes = 0
        self.hits = self.misses = 0
        self.seconds = 0.0

    def get(self, key, image, timings: dict | None = None) -> list[np.ndarray]:
        """Features of view ``key`` (``image`` ``(1, 3, H, W)``, computed on a miss; ``timings`` as
        :func:`run_chain`'s)."""
        if key in self.maps:
            self.hits += 1
            self.maps.move_to_end(key)
            return self.maps[key]
        self.misses += 1
        t = time.perf_counter()
        feats = view_features(self.backend, image, timings)
        self.seconds += time.perf_counter() - t
        size = sum(f.nbytes for f in feats)
        while self.maps and self.bytes + size > self.max_bytes:
            _, old = self.maps.popitem(last=False)
            self.bytes -= sum(f.nbytes for f in old)
        if size <= self.max_bytes:
            self.maps[key] = feats
            self.bytes += size
        return feats

    def stats(self) -> dict:
        n = self.hits + self.misses
        return {"hits": self.hits, "misses": self.misses, "hit_rate": round(self.hits / n, 4) if n else 0.0,
                "seconds_per_view": round(self.seconds / self.misses, 4) if self.misses else 0.0,
                "max_mb": round(self.max_bytes / 2**20, 1)}


def resolve_precision(precision: str, engine: str, device: str = "cpu") -> str:
    """``auto``: bf16 where OpenVINO runs it natively on the CPU (as accurate as fp32 on the
    held-out scenes, see benchmarks/README.md), fp32 otherwise; other values as given."""
    if precision != "auto":
        return precision
    return "bf16" if engine == "openvino" and device == "cpu" and cpu_runs_bf16() else "fp32"


# Each engine's module and a name its working install has: onnxruntime-gpu and onnxruntime install the same
# package, and uninstalling one of them leaves the other's folder empty (an importable namespace, no sessions).
ENGINE_MODULES = {"onnxruntime": ("onnxruntime", "InferenceSession"), "openvino": ("openvino", "Core")}
GPU_ORT = "pip uninstall -y onnxruntime && pip install --force-reinstall --no-deps onnxruntime-gpu"
ORT_REINSTALL = (f"pip install --force-reinstall --no-deps onnxruntime (for CUDA: {GPU_ORT}; both wheels install "
                 "the same package, the one installed last owning it)")


def load_engine_module(engine: str):
    """The engine's Python module, imported, or :class:`DependencyError` saying why not: not
    installed, a broken install (a shared library missing), or an incomplete one."""
    name, needed = ENGINE_MODULES[engine]
    fix = ORT_REINSTALL if engine == "onnxruntime" else f"pip install --force-reinstall {name} (or --engine onnxruntime)"
    if importlib.util.find_spec(name) is None:
        raise DependencyError(f"{name} is not installed: pip install {name}")
    try:
        module = importlib.import_module(name)
    except Exception as exc:  # noqa: BLE001 - whatever a broken install raises, it is one line to the user
        raise DependencyError(f"{name} is installed but cannot be loaded ({type(exc).__name__}: {exc}): {fix}") from None
    if not hasattr(module, needed):
        raise DependencyError(f"{name} is installed but incomplete (no {name}.{needed}): {fix}")
    return module


def choose_engine(engine: str = "auto", device: str = "cpu") -> str:
    """The engine ``auto`` stands for: OpenVINO on the CPU when it is installed, else ONNX Runtime."""
    if engine not in ENGINES:
        raise DependencyError(f"engine: expected one of {ENGINES}, got {engine!r}")
    if engine != "auto":
        return engine
    return "openvino" if device == "cpu" and importlib.util.find_spec("openvino") is not None else "onnxruntime"


def open_engine(folder, engine: str = "auto", device: str = "cpu", precision: str = "auto",
                threads: int | None = None):
    """The backend for an export folder. ``auto``: OpenVINO on the CPU when it is installed (the
    fastest here, same graphs, fp32 parity ~1e-6; compiled graphs kept in :func:`engine_cache_dir`),
    else ONNX Runtime; ONNX Runtime for CUDA. Precision as :func:`resolve_precision`."""
    engine, precision = check_engine(engine, device, precision)
    if engine == "openvino":
        return OpenVinoBackend(folder, device=device, precision=precision, threads=threads,
                               cache_dir=engine_cache_dir())
    return OnnxBackend(folder, device=device, threads=threads)


def check_engine(engine: str = "auto", device: str = "cpu", precision: str = "auto") -> tuple[str, str]:
    """``(engine, precision)`` as :func:`open_engine` resolves them, refused in one line
    (:class:`DependencyError`) where this machine cannot run them, without opening a model."""
    if precision not in PRECISIONS:
        raise DependencyError(f"precision: expected one of {PRECISIONS}, got {precision!r}")
    engine = choose_engine(engine, device)
    module = load_engine_module(engine)  # before its precision is asked of it
    precision = resolve_precision(precision, engine, device)
    if engine == "openvino":
        if device != "cpu":
            raise DependencyError(f"OpenVINO runs on the CPU here, not {device} (--device cpu)")
        if precision not in ("fp32", "bf16"):
            raise DependencyError(f"OpenVINO: precision {precision} is not offered (fp32, bf16)")
    if engine == "onnxruntime":
        if precision != "fp32":
            raise DependencyError(f"--precision {precision}: ONNX Runtime runs these graphs in fp32 only here "
                                  "(use --engine openvino for bf16 on the CPU)")
        if device == "cuda" and "CUDAExecutionProvider" not in module.get_available_providers():
            raise DependencyError("--device cuda: this onnxruntime has no CUDAExecutionProvider; not falling back "
                                  "to CPU. It needs a CUDA runtime and the onnxruntime-gpu wheel owning the package "
                                  f"the CPU wheel shares with it: {GPU_ORT}")
    return engine, precision


def _unroll_source_sums(model, max_sources: int = 16) -> int:
    """Rewrite each sum over the sources of a warped volume (a 6-D ``ReduceSum`` over axis 1, its
    size now static) as a split and a chain of adds, squares moved onto the parts.

    The graphs cannot unroll it themselves (the number of views is a symbolic axis). Unrolled,
    OpenVINO fuses the whole variance into one element-wise pass that reads each warped source
    once, straight from the sampler's output, instead of squaring the stack and reducing it twice
    (1152x1600, 5 views: 5.4 s to 5.1 s in fp32, 3.8 s to 2.9 s in bf16). Returns the sums rewritten.
    """
    import openvino.opset13 as ops

    parts_cache = {}  # one split per warped volume, shared by its sum and its sum of squares

    def parts(out):
        key = (out.get_node().get_instance_id(), out.get_index())
        if key not in parts_cache:
            n = out.get_partial_shape()[1].get_length()
            split = ops.split(out, ops.constant(np.int64(1)), n)
            parts_cache[key] = [ops.squeeze(split.output(i), ops.constant(np.array([1], np.int64))).output(0)
                                for i in range(n)]
        return parts_cache[key]

    count = 0
    for op in model.get_ordered_ops():
        if op.get_type_name() != "ReduceSum" or op.get_attributes().get("keep_dims"):
            continue
        data, axes = op.input_value(0), op.input_value(1).get_node()
        shape = data.get_partial_shape()
        if (not shape.is_static or shape.rank.get_length() != 6 or shape[1].get_length() > max_sources
                or axes.get_type_name() != "Constant" or axes.get_data().reshape(-1).tolist() != [1]):
            continue
        src = data.get_node()
        if src.get_type_name() == "Multiply" and src.input_value(0) == src.input_value(1):
            terms = [ops.multiply(p, p).output(0) for p in parts(src.input_value(0))]
        else:
            terms = parts(data)
        total = terms[0]
        for t in terms[1:]:
            total = ops.add(total, t).output(0)
        for target in list(op.output(0).get_target_inputs()):
            target.replace_source_output(total)
        count += 1
    model.validate_nodes_and_infer_types()
    return count


def _fused_chain(features, chain):
    """One OpenVINO model from images to depth: the ``features`` graph's outputs wired into the
    ``chain`` graph's feature inputs, the reference image sliced from the images.

    Inputs ``images`` ``(N, 3, H, W)``, ``proj``, ``kinv``, ``depth_range``; outputs as the chain's.
    On OpenVINO's CPU plugin the feature net inside the graph costs about a third of what it
    costs run alone (no host round trip of 550 MB of feature maps at 1152x1600, no layout
    conversions at the border), which is more than reusing features across depth maps saves.
    """
    import openvino as ov
    import openvino.opset13 as ops

    f, c = features.clone(), chain.clone()
    images = f.input("images").get_node()
    params = {p.get_friendly_name(): p for p in c.get_parameters()}
    sources = {out.get_any_name(): out.get_node().input_value(0) for out in f.outputs}
    for name, src in sources.items():
        for target in params[name].output(0).get_target_inputs():
            target.replace_source_output(src)
    ref = ops.slice(images, np.array([0]), np.array([1]), np.array([1]), np.array([0]))
    for target in params["image"].output(0).get_target_inputs():
        target.replace_source_output(ref.output(0))
    kept = [images] + [params[n] for n in ("proj", "kinv", "depth_range")]
    model = ov.Model(c.get_results(), kept, FUSED)
    model.validate_nodes_and_infer_types()
    return model


def _reduce_precision(model, scopes) -> int:
    """Run the float operations whose names lie in ``scopes`` (the manifest's
    ``reduced_precision_scopes``: the feature net and the 3D U-Nets) in bf16, everything else in fp32.

    OpenVINO's own bf16 hint also rounds the warping coordinates, the hypotheses and SampleNet
    (on the trained demo model: 2.3 % of the depth range on average, median error 0.22 % -> 1.3 %);
    marking nodes to keep fp32 is ignored by its CPU plugin. So the types are set in the graph:
    bf16 conversions where a region's inputs enter (weights fold into bf16 constants) and fp32
    ones where its outputs leave. Returns the number of operations in bf16.
    """
    import openvino as ov
    import openvino.opset13 as ops

    skip = ("Parameter", "Result", "Constant")
    region = {op.get_instance_id(): op for op in model.get_ordered_ops()
              if op.get_type_name() not in skip and any(sc in op.get_friendly_name() for sc in scopes)
              and all(o.get_element_type() == ov.Type.f32 for o in op.outputs())}
    for op in region.values():
        for out in op.outputs():
            leaving = [t for t in out.get_target_inputs() if t.get_node().get_instance_id() not in region]
            if leaving:
                back = ops.convert(out, ov.Type.f32).output(0)
                for t in leaving:
                    t.replace_source_output(back)
    for op in region.values():
        for i in range(op.get_input_size()):
            src = op.input_value(i)
            if src.get_element_type() == ov.Type.f32 and src.get_node().get_instance_id() not in region:
                op.input(i).replace_source_output(ops.convert(src, ov.Type.bf16).output(0))
    model.validate_nodes_and_infer_types()
    return len(region)


# Compiled graphs kept across runs, at most: about 40 MB for each image size at 1152x1600.
ENGINE_CACHE_BYTES = 1 << 30


def cache_home() -> Path:
    """The toolkit's cache folder: ``$SUPERMVS_CACHE``, else ``supermvs`` in ``$XDG_CACHE_HOME`` or ``~/.cache``."""
    if os.environ.get("SUPERMVS_CACHE"):
        return Path(os.environ["SUPERMVS_CACHE"])
    return Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "supermvs"


def engine_cache_dir() -> Path | None:
    """Where compiled OpenVINO graphs are kept across runs (:func:`_compile_cached`):
    ``openvino/`` in :func:`cache_home`; ``None`` (compile every run) where it cannot be made."""
    try:
        path = cache_home() / "openvino"
        path.mkdir(parents=True, exist_ok=True)
    except (OSError, RuntimeError):  # RuntimeError: no home folder (HOME unset, no passwd entry)
        return None
    return path if os.access(path, os.W_OK | os.X_OK) else None


def _cpu_flags() -> str:
    """The CPU's instruction-set flags (Linux), for cache keys: a brand name such as "AMD EPYC"
    can stand for CPUs with and without AVX-512."""
    try:
        with open("/proc/cpuinfo") as f:
            return next((line for line in f if line.startswith("flags")), "")
    except OSError:
        return ""


def _graph_digest(model):
    """SHA-256 (a ``hashlib`` object) of ``model``'s operations in order: type, version,
    attributes, where each input comes from, output types and shapes, constants' values, and the
    inputs' and outputs' order and tensor names. Layer names are left out (the runner's own nodes
    get counters that differ from model to model); computed in memory, so a full disk or a
    file-size limit does not stop a run here."""
    ops = model.get_ordered_ops()
    index = {op.get_instance_id(): i for i, op in enumerate(ops)}
    key = hashlib.sha256()
    for op in ops:
        info = op.get_type_info()
        sources = [(index[v.get_node().get_instance_id()], v.get_index()) for v in op.input_values()]
        outputs = [(str(o.get_element_type()), str(o.get_partial_shape())) for o in op.outputs()]
        key.update(repr((info.name, info.version_id, sorted(op.get_attributes().items()), sources,
                         outputs)).encode())
        if info.name == "Constant":
            key.update(op.get_data().tobytes())
    # The compiled model's inputs and outputs keep their order and names from here.
    ends = [(index[p.get_instance_id()], sorted(p.output(0).get_names())) for p in model.get_parameters()]
    ends += [(index[r.get_instance_id()], sorted(r.input_value(0).get_names())) for r in model.get_results()]
    key.update(repr(ends).encode())
    return key


def _compile_cached(core, model, props: dict, cache_dir: Path | None):
    """``(compiled model, whether it came from cache_dir)``: ``model`` compiled for the CPU.

    An entry is keyed on the graph as it will be compiled (weights included, layer names left
    out), the compile options, OpenVINO's version and the CPU (a folder shared by machines of
    another kind must not hand them a blob for other instructions). Our own entries rather than
    OpenVINO's ``CACHE_DIR``: each holds the SHA-256 of its blob before it, so a damaged or
    cut-short entry is compiled anew, and is written under a temporary name and renamed, so a
    killed run or two workers writing at once leave none half-written.
    """
    import openvino as ov

    if cache_dir is None:
        return core.compile_model(model, "CPU", props), False
    key = _graph_digest(model)
    key.update(json.dumps([props, ov.get_version(), core.get_property("CPU", "FULL_DEVICE_NAME"),
                           core.get_property("CPU", "OPTIMIZATION_CAPABILITIES"), _cpu_flags()],
                          sort_keys=True).encode())
    entry = cache_dir / f"{key.hexdigest()[:32]}.blob"
    try:
        data = entry.read_bytes()
    except OSError:
        data = b""
    if len(data) > 32 and hashlib.sha256(memoryview(data)[32:]).digest() == data[:32]:
        try:
            compiled = core.import_model(data[32:], "CPU", props)
        except Exception:  # an intact blob this OpenVINO cannot import after all: compile anew
            pass
        else:
            with contextlib.suppress(OSError):
                os.utime(entry)  # its age is the time since it was last used
            return compiled, True
    compiled = core.compile_model(model, "CPU", props)
    try:
        blob = compiled.export_model().getvalue()
        write_bytes_atomic(entry, hashlib.sha256(blob).digest() + blob)
        _prune_engine_cache(cache_dir, entry)
    except Exception:  # a full, read-only or flaky cache costs the next run a compile, not this one its result
        pass
    return compiled, False


def _prune_engine_cache(cache_dir: Path, keep: Path):
    """Delete the least recently used entries of ``cache_dir`` beyond :data:`ENGINE_CACHE_BYTES`
    in all (``keep``, the entry just written, stays), and temporaries a killed writer left over an
    hour ago (a younger one may be another process's write in progress)."""
    for path in cache_dir.glob(".*.tmp.blob"):
        with contextlib.suppress(OSError):
            if time.time() - path.stat().st_mtime > 3600:
                path.unlink()
    entries = []
    for path in cache_dir.glob("[0-9a-f]*.blob"):
        with contextlib.suppress(OSError):
            st = path.stat()
            entries.append((st.st_mtime, st.st_size, path))
    total = sum(size for _, size, _ in entries)
    for _, size, path in sorted(entries, key=lambda e: e[0]):
        if total <= ENGINE_CACHE_BYTES:
            break
        if path != keep:
            with contextlib.suppress(OSError):
                path.unlink()
            total -= size


def engine_reason(exc) -> str:
    """An engine's exception as one line: OpenVINO's messages open with source locations
    ("Exception from src/...:84:", "Check '...' failed at ...") and end with the reason."""
    lines = [line.strip() for line in str(exc).splitlines() if line.strip()]
    said = [line for line in lines if not re.match(r"(Exception from |Check '.*' failed at )", line)]
    return (said[-1] if said else lines[0] if lines else type(exc).__name__)[:200]


def _openvino_core():
    """An OpenVINO ``Core`` where OpenVINO is installed (the base install has it), else ``None``."""
    try:
        import openvino as ov

        return ov.Core()
    except Exception:  # noqa: BLE001 - not installed, or broken: check_engine names the fault where it is used
        return None


def check_finite_constants(model, path) -> None:
    """Refuse a graph (an OpenVINO model read from ``path``) whose float constants, its weights,
    hold NaN or inf: such a graph runs, and gives wrong depth without a word or fails deep inside an
    engine. None of ours has any (masks are comparisons, not infinities). Only the types numpy
    holds as they are (our exporter writes f32): OpenVINO hands bf16 out as f16 bit patterns."""
    import openvino as ov

    exact = (ov.Type.f32, ov.Type.f64, ov.Type.f16)
    for op in model.get_ops():
        if op.get_type_name() == "Constant" and op.get_output_element_type(0) in exact:
            if not np.isfinite(op.get_data()).all():
                raise ModelContractError(f"{path}: non-finite weights in {op.get_friendly_name()}")


def cpu_runs_bf16() -> bool:
    """Whether OpenVINO's CPU plugin runs bf16 natively here (AVX512-BF16 or AMX)."""
    core = _openvino_core()
    return core is not None and "BF16" in core.get_property("CPU", "OPTIMIZATION_CAPABILITIES")


class OpenVinoBackend:
    """OpenVINO's runtime reading the same ONNX graphs (CPU).

    ``precision``: ``fp32``, or ``bf16``: the feature net and the 3D U-Nets in bf16, the warping,
    variance, SampleNet and depth regression in fp32 (see :func:`_reduce_precision`).
    ``cache_dir``: where compiled graphs are kept across runs (``None``: compile every run);
    ``compiled`` records each graph's compile seconds, how many compiles and whether all came from there.
    """

    def __init__(self, folder, device: str = "cpu", precision: str = "fp32", threads: int | None = None,
                 cache_dir: Path | None = None):
        precision = check_engine("openvino", device, precision)[1]  # installed, on the CPU, a precision it offers
        import openvino as ov

        self.folder = Path(folder)
        self.manifest = read_manifest(self.folder)
        self.config = self.manifest["config_obj"]
        self.precision = precision
        core = ov.Core()
        # The hint stays f32: bf16 comes from the types _reduce_precision puts in the graph.
        props = {"INFERENCE_PRECISION_HINT": "f32", "PERFORMANCE_HINT": "LATENCY"}
        if threads:
            props["INFERENCE_NUM_THREADS"] = threads
        self.cache_dir, self.compiled = cache_dir, {}
        self.compile_seconds = 0.0  # all compiles (and cache loads) so far, which _timed leaves out of the maps' times
        specs = contracts(self.config)
        self.models, self.requests, self.outputs = {}, {}, {}
        for name, entry in self.manifest["graphs"].items():
            path = self.folder / entry["file"]
            try:
                model = core.read_model(str(path))
            except Exception as exc:  # OpenVINO raises RuntimeError subclasses of its own
                raise ModelContractError(f"{path}: OpenVINO cannot read it: {engine_reason(exc)}") from None

            def describe(ports):
                return [(p.get_any_name(), "float" if p.get_element_type() == ov.Type.f32 else str(p.get_element_type()),
                         [d.get_length() if d.is_static else None for d in p.get_partial_shape()]) for p in ports]

            check_contract(name, describe(model.inputs), describe(model.outputs), specs[name], path)
            check_finite_constants(model, path)
            self.models[name] = model
            self.outputs[name] = [p.get_any_name() for p in model.outputs]
        self.models[FUSED] = _fused_chain(self.models["features"], self.models["chain"])
        self.outputs[FUSED] = self.outputs["chain"]
        self._core, self._props = core, props
        self.provider = f"OpenVINO CPU ({precision})"

    def _request(self, name, inputs):
        """The graph compiled for these input shapes (on first use, and again when they change).

        Static shapes let OpenVINO plan one set of buffers for the whole graph and reuse it on
        every run (1152x1600: 3.7 GB peak with the symbolic axes left open, 2.6 GB without), and
        let :func:`_unroll_source_sums` see the number of sources; a scene's views share one
        size, and its maps come grouped by their number of views (``infer.reference_order``), so
        it compiles once for each number.
        """
        shapes = {k: tuple(np.shape(v)) for k, v in inputs.items()}
        held = self.requests.get(name)
        if held is not None and held[0] == shapes:
            return held[1]
        # free the old buffers before planning new ones (a name left holding the old request kept
        # them through the compile: 130 MB more peak at 576x768, 0.4 GB at 1152x1600)
        held = self.requests.pop(name, None)
        del held
        graph = "chain" if name == FUSED else name
        path = self.folder / self.manifest["graphs"][graph]["file"]
        try:
            model = self.models[name].clone()
            model.reshape({k: list(v) for k, v in shapes.items()})
            _unroll_source_sums(model)
            if self.precision == "bf16":
                _reduce_precision(model, self.manifest["reduced_precision_scopes"])
            start = time.perf_counter()
            compiled, from_cache = _compile_cached(self._core, model, self._props, self.cache_dir)
        except Exception as exc:
            raise ModelContractError(f"{path}: OpenVINO cannot compile it for inputs {shapes}: "
                                     f"{engine_reason(exc)}") from None
        # Summed over the run's compiles (one per number of views and size, see infer.reference_order).
        spent = time.perf_counter() - start
        held = self.compiled.get(name, {"seconds": 0.0, "from_cache": True, "compiles": 0})
        self.compile_seconds += spent
        self.compiled[name] = {"seconds": round(held["seconds"] + spent, 3),
                               "from_cache": held["from_cache"] and from_cache, "compiles": held["compiles"] + 1}
        self.requests[name] = (shapes, compiled.create_infer_request())
        return self.requests[name][1]

    def put(self, array):
        return array

    def run(self, name, inputs):
        req = self._request(name, inputs)
        # share_inputs: the request reads the caller's arrays in place (the chain's feature maps are
        # 550 MB at 1152x1600 with 5 views: copying them cost time and a second copy's memory)
        req.infer({k: np.ascontiguousarray(v) for k, v in inputs.items()}, share_inputs=True)
        # Output buffers belong to the request and are reused by its next run: copy them out.
        return {n: req.get_output_tensor(i).data.copy() for i, n in enumerate(self.outputs[name])}

    def to_numpy(self, value):
        return np.asarray(value)


class OnnxBackend:
    """ONNX Runtime sessions for every piece of an export folder, created once and reused."""

    def __init__(self, folder, device: str = "cpu", threads: int | None = None):
        import onnxruntime as ort

        if device not in DEVICES:
            raise DependencyError(f"device: expected one of {DEVICES}, got {device!r}")
        self.folder = Path(folder)
        self.manifest = read_manifest(self.folder)
        self.config = self.manifest["config_obj"]
        self.device = device
        self.precision = "fp32"
        # On the CPU, ONNX Runtime holds more at once in the one big graph (DTU size: 7.1 GB against
        # 5.8 GB piece by piece) for 6 % less time, so it runs the pieces; on CUDA the chain keeps
        # everything in one call on the device.
        self.prefers_chain = device == "cuda"
        self._ort = ort
        so = ort.SessionOptions()
        so.graph_optimization_level = ort.GraphOptimizationLevel.ORT_ENABLE_ALL
        so.intra_op_num_threads = threads or len(os.sched_getaffinity(0))
        so.inter_op_num_threads = 1
        # One arena per session would keep every graph's peak at once; without it buffers go back.
        so.enable_cpu_mem_arena = False
        if device == "cuda":
            check_engine("onnxruntime", device, "fp32")
            # Refuse graphs that CUDA does not cover whole rather than run parts on the CPU silently.
            so.add_session_config_entry("session.disable_cpu_ep_fallback", "1")
            providers = ["CUDAExecutionProvider"]
        else:
            providers = ["CPUExecutionProvider"]
        specs = contracts(self.config)
        self.sessions = {}
        reader = _openvino_core()
        for name, entry in self.manifest["graphs"].items():
            path = self.folder / entry["file"]
            if reader is not None:  # ONNX Runtime does not show a session's weights; OpenVINO reads them in 0.2 s
                try:
                    weights = reader.read_model(str(path))
                except Exception:  # a graph OpenVINO cannot read is ONNX Runtime's to judge, just below
                    weights = None
                if weights is not None:
                    check_finite_constants(weights, path)
            try:
                sess = ort.InferenceSession(str(path), so, providers=providers)
            except Exception as exc:  # ORT raises its own exception types; report one line naming the graph
                raise ModelContractError(f"{path}: ONNX Runtime cannot load it on {device}: "
                                         f"{engine_reason(exc)}") from None
            if sess.get_providers()[0] != providers[0]:
                raise DependencyError(f"{path}: ran on {sess.get_providers()[0]}, not {providers[0]}")
            check_contract(name, *[[(a.name, a.type.replace("tensor(", "").rstrip(")"), list(a.shape)) for a in seq]
                                   for seq in (sess.get_inputs(), sess.get_outputs())], specs[name], path)
            self.sessions[name] = sess
        self.outputs = {name: [o.name for o in s.get_outputs()] for name, s in self.sessions.items()}
        self.provider = providers[0]

    def put(self, array):
        if self.device == "cuda":
            return self._ort.OrtValue.ortvalue_from_numpy(np.ascontiguousarray(array, dtype=np.float32), "cuda", 0)
        return array

    def run(self, name, inputs):
        sess = self.sessions[name]
        if self.device == "cpu":
            outs = sess.run(None, inputs)
            return dict(zip(self.outputs[name], outs))
        binding = sess.io_binding()
        for key, value in inputs.items():
            if isinstance(value, self._ort.OrtValue):
                binding.bind_ortvalue_input(key, value)
            else:
                binding.bind_cpu_input(key, np.ascontiguousarray(value, dtype=np.float32))
        for key in self.outputs[name]:
            binding.bind_output(key, "cuda")
        sess.run_with_iobinding(binding)
        return dict(zip(self.outputs[name], binding.get_outputs()))

    def to_numpy(self, value):
        return value.numpy() if isinstance(value, self._ort.OrtValue) else np.asarray(value)

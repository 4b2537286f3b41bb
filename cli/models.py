"""Which model a command runs: the bundled demo, an exported folder, or a checkpoint.

A ``.pt`` checkpoint is exported on the fly into a cache keyed by its sha256, the sampler and
the exporter's source, so the next run loads the graphs directly. The ONNX backend never imports
PyTorch unless such an export is needed.
"""

from __future__ import annotations

import importlib.util
from pathlib import Path

from supermvs_deploy.errors import EXPORT_EXTRA, DependencyError, ModelContractError, OptionsError, SupermvsError
from supermvs_deploy.formats import read_json_object
from supermvs_deploy.manifest import read_manifest, sha256



def bundled_model() -> Path:
    import supermvs_deploy

    path = Path(supermvs_deploy.__file__).parent / "models" / "demo"
    if not (path / "manifest.json").is_file():
        raise SupermvsError(f"{path}: no bundled demo model in this build; pass --model (an exported folder or "
                            "a .pt checkpoint, e.g. from 'supermvs init-checkpoint')")
    return path


def cache_root() -> Path:
    from supermvs_deploy.runner import cache_home

    return cache_home() / "exports"


def check_cache_writable(path: Path) -> None:
    """Refuse, naming the way out, a cache ``path`` where nothing can be written (a read-only home)."""
    from supermvs_deploy.errors import SceneError
    from supermvs_deploy.formats import check_writable

    try:
        check_writable(path)
    except SceneError as exc:
        raise SceneError(exc.path, f"{exc.fault} (the toolkit's cache: set SUPERMVS_CACHE to a writable folder)") from None


def exporter_digest() -> str:
    """A digest of the exporter's source, so a cached export is redone when the graphs it would
    write change (without importing PyTorch)."""
    import hashlib
    import importlib.util

    from importlib.metadata import PackageNotFoundError, version

    import supermvs_deploy

    spec = importlib.util.find_spec("supermvs_export")
    if spec is None or not spec.submodule_search_locations:
        return "none"
    h = hashlib.sha256()
    try:
        h.update(version("torch").encode())  # the tracer's version shapes the graphs too
    except PackageNotFoundError:
        pass
    files = sorted(Path(next(iter(spec.submodule_search_locations))).glob("*.py"))
    files += [Path(supermvs_deploy.__file__).parent / "config.py"]  # the model it builds
    for path in files:
        h.update(path.name.encode() + path.read_bytes())
    return h.hexdigest()[:8]


def _usable(folder: Path, log) -> bool:
    if not (folder / "manifest.json").is_file():
        return False
    try:
        read_manifest(folder)
        return True
    except SupermvsError as exc:
        log(f"{folder}: cached export unusable ({str(exc)[len(str(folder)):].strip(' /:')[:120]})")
        return False


def export_cached(checkpoint: Path, sampler: str, log=print) -> Path:
    """The export folder of ``checkpoint``, exporting it first when the cache lacks it.

    Without PyTorch nothing can be exported, and the exporter digest cannot include the torch
    version that made the cached graphs: any valid cached export of the same checkpoint and sampler
    is used then (the newest).
    """
    digest = sha256(checkpoint)
    folder = cache_root() / f"{digest[:16]}-{sampler}-{exporter_digest()}"
    if _usable(folder, log):
        return folder
    if importlib.util.find_spec("torch") is None:
        cached = sorted(cache_root().glob(f"{digest[:16]}-{sampler}-*"), key=lambda p: p.stat().st_mtime, reverse=True)
        for other in cached:
            if _usable(other, log):
                return other
        raise DependencyError(f"{checkpoint}: no cached export of this checkpoint, and exporting it needs PyTorch, "
                              f"which is in the 'export' extra: {EXPORT_EXTRA} (or export it elsewhere with "
                              "supermvs-export and pass the folder)")
    from supermvs_export.onnx_export import export_model

    check_cache_writable(folder)
    if folder.exists():  # a damaged entry (a truncated manifest): the cache's own, so replaced, not refused
        import shutil

        shutil.rmtree(folder, ignore_errors=True)
    log(f"exporting {checkpoint} to {folder}")
    export_model(checkpoint, folder, sampler=sampler, log=lambda m: log(m) if m.startswith("warning") else None)
    return folder


def check_torch_precision(precision: str, device: str) -> None:
    """Refuse fp16 for PyTorch on the CPU, where it runs 8x slower than fp32 (an audit's 15.5 s a view)."""
    if precision == "fp16" and device == "cpu":
        raise DependencyError("--precision fp16: for --device cuda; on the CPU PyTorch runs fp32 or bf16")


def check_threads(threads: int | None) -> None:
    """``--threads``: a count of at least 1, or None for all cores."""
    if threads is not None and threads < 1:
        raise OptionsError(f"threads: at least 1, got {threads}")


def model_path(model) -> Path:
    """``--model``'s path (the bundled model without it), refused in one line where it is not there."""
    path = Path(model) if model else bundled_model()
    if not path.exists():
        raise SupermvsError(f"{path}: model not found")
    return path


def open_backend(model, backend: str = "onnx", device: str = "cpu", sampler: str = "native",
                 threads: int | None = None, engine: str = "auto", precision: str = "auto", log=print):
    """``(backend object, model info for run.json)`` for ``--model``, ``--backend``, ``--engine``,
    ``--device`` and ``--precision``."""
    check_threads(threads)
    path = model_path(model)
    is_ckpt = path.is_file()
    if backend == "torch":
        try:
            import torch

            from supermvs_export.checkpoint import CONFIG_ASSUMED, load_model
            from supermvs_export.torch_backend import TorchBackend
        except ImportError as exc:
            raise DependencyError(f"--backend torch needs PyTorch ({exc}), which is in the 'export' extra: "
                                  f"{EXPORT_EXTRA}") from None
        ckpt = path if is_ckpt else path / "model.pt"
        digest = None
        if not is_ckpt and (path / "manifest.json").is_file() and ckpt.is_file():
            # an export folder's graphs came from one checkpoint: run that one, not another (a folder
            # holding only model.pt, as training writes, has nothing to agree with)
            made_from = read_json_object(path / "manifest.json").get("checkpoint_sha256")
            digest = sha256(ckpt)
            if made_from and digest != made_from:
                raise ModelContractError(f"{ckpt}: not the checkpoint {path}'s graphs were exported from "
                                         f"(sha256 {digest[:12]}, the manifest's {str(made_from)[:12]})")
        if device == "cuda" and not torch.cuda.is_available():
            raise DependencyError("--device cuda: PyTorch sees no CUDA device; not falling back to CPU")
        if threads:
            torch.set_num_threads(threads)
        from supermvs_deploy.runner import resolve_precision

        precision = resolve_precision(precision, "torch", device)
        check_torch_precision(precision, device)
        net, meta = load_model(ckpt)
        if meta.get("config_assumed"):
            log(f"warning: {ckpt} {CONFIG_ASSUMED}")
        runner = TorchBackend(net, device=device, precision=precision, source=ckpt)
        return runner, {"name": str(path), "backend": "torch", "precision": runner.precision,
                                                   "checkpoint_sha256": digest or sha256(ckpt), "checkpoint_meta": meta,
                                                   "config": net.cfg.to_dict()}
    folder = export_cached(path, sampler, log) if is_ckpt else path
    from supermvs_deploy.runner import open_engine

    runner = open_engine(folder, engine=engine, device=device, precision=precision, threads=threads)
    return runner, {**folder_info(path, folder), "engine": type(runner).__name__, "precision": runner.precision}


def model_folder(model, sampler: str = "native", log=print) -> tuple[Path, dict]:
    """The export folder for ``--model`` (the bundled model, a folder, or a ``.pt`` exported into
    the cache) and its model info for run.json, without opening an engine (a cluster's workers do)."""
    path = model_path(model)
    folder = export_cached(path, sampler, log) if path.is_file() else path
    return folder, folder_info(path, folder)


def folder_info(path: Path, folder: Path) -> dict:
    m = read_manifest(folder)
    return {"name": str(path), "backend": "onnx", "folder": str(folder), "checkpoint_meta": m.get("checkpoint_meta"),
            "checkpoint_sha256": m.get("checkpoint_sha256"), "manifest_sha256": sha256(folder / "manifest.json"),
            "sampler": m.get("sampler"), "opset": m.get("opset"), "config": m.get("config")}

"""Checkpoints: ``model.pt`` is a dict ``{format, version, config, state_dict, meta}``.

A checkpoint is untrusted input: it is read only with ``torch.load(weights_only=True)``,
which refuses pickled code. Bare state dicts (with or without a ``module.`` prefix) and
the common ``{"model": state_dict}`` / ``{"state_dict": ...}`` wrappers load with the
default configuration (``meta["config_assumed"]``; the exporter warns). Missing, unexpected or
mis-shaped keys fail naming them.
"""

from __future__ import annotations

import contextlib
import io
import pickle
import re
import warnings
import zipfile
from dataclasses import replace
from pathlib import Path

import numpy as np
import torch

from supermvs_deploy.config import WEIGHTLESS, ModelConfig
from supermvs_deploy.errors import CheckpointError, OptionsError
from supermvs_deploy.formats import write_bytes_atomic

FORMAT = "supermvs-checkpoint"
VERSION = 1


def save_checkpoint(path, model, meta: dict | None = None):
    """Write ``model`` (a :class:`SuperMVS`) and its configuration, atomically."""
    payload = {"format": FORMAT, "version": VERSION, "config": model.cfg.to_dict(),
               "state_dict": {k: v.detach().cpu().clone() for k, v in model.state_dict().items()},
               "meta": dict(meta or {})}
    buf = io.BytesIO()
    torch.save(payload, buf)
    write_bytes_atomic(path, buf.getvalue())


def _torch_reason(exc) -> str:
    """The point of a torch loading error, in one line: its first line's first sentence, without the
    source location torch puts first ("[enforce fail at inline_container.cc:180] . file ...") or
    what it goes on to say ("... This is an internal miniz error. If you are seeing ...")."""
    first = (str(exc).strip().splitlines() or [""])[0]
    return re.sub(r"^\[enforce fail at [^\]]*\]\s*\.?\s*", "", first).split(". ")[0].rstrip(".")[:160]


@contextlib.contextmanager
def forward_faults(path):
    """A forward pass of ``path``'s weights that fails inside PyTorch as one :class:`CheckpointError`:
    finite weights so large that activations overflow to NaN, and an index made from them then lies
    out of range (a 1e38 weight); the configuration's own faults are refused before (``validate``)."""
    try:
        yield
    except RuntimeError as exc:
        reason = _torch_reason(exc)
        hint = "" if "memory" in reason.lower() else ": damaged weights?"
        raise CheckpointError(f"{path}: the network's forward pass failed ({reason}){hint}") from None


def _refusal(path, exc) -> CheckpointError:
    text = str(exc)
    # torch's message goes on to suggest allow-listing the global: not advice to pass on for untrusted files.
    # (torch before 2.7: "Unsupported global: GLOBAL x.y"; since: "Trying to load unsupported GLOBAL x.y whose ...")
    found = re.search(r"GLOBAL [\w.]+|operand \d+", text, re.IGNORECASE)
    detail = f"unsupported {found.group(0)}" if found else _torch_reason(exc) or type(exc).__name__
    return CheckpointError(f"{path}: refused: it holds Python objects beyond tensors and plain containers "
                           f"({detail}); read with torch.load(weights_only=True), none of its code was run")


CONFIG_ASSUMED = ("holds no model configuration, only weights: the default configuration is assumed, and "
                  "its weightless settings (ranges, depth spacing, regression windows) may not be the ones "
                  "the weights were trained with; save the checkpoint with its config")


def saved_config(obj: dict, path) -> ModelConfig:
    """The configuration a training file (tools/train.py's ``{"model", "step", "config"}``) or other
    dict checkpoint saved; the defaults for files from before configurations were saved."""
    try:
        return ModelConfig.from_dict(obj["config"]) if isinstance(obj.get("config"), dict) else ModelConfig()
    except OptionsError as exc:
        raise CheckpointError(f"{path}: {exc}") from None


def read_checkpoint(path) -> tuple[ModelConfig, dict, dict]:
    """Load ``(config, state_dict, meta)`` from a checkpoint file, safely."""
    path = Path(path)
    if not path.is_file():
        raise CheckpointError(f"{path}: checkpoint not found")
    try:
        with open(path, "rb") as f:
            head = f.read(2)
    except OSError as exc:
        raise CheckpointError(f"{path}: unreadable checkpoint ({exc.strerror or exc})") from None
    # torch.save writes a zip archive (a binary pickle before torch 1.6); anything else only confuses the unpickler
    if not head:
        raise CheckpointError(f"{path}: empty file, not a checkpoint")
    if head != b"PK" and head[:1] != b"\x80":
        raise CheckpointError(f"{path}: not a PyTorch checkpoint (neither a zip archive nor a binary pickle)")
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # torch's pickle-protocol notes are noise for a user
            obj = torch.load(path, map_location="cpu", weights_only=True)
    except pickle.UnpicklingError as exc:
        raise _refusal(path, exc) from None
    except (RuntimeError, EOFError, zipfile.BadZipFile, ValueError, OSError, AttributeError, KeyError) as exc:
        # a zip archive cut short has no central directory: torch reports an OSError or a RuntimeError
        whole = head != b"PK" or zipfile.is_zipfile(path)
        raise CheckpointError(f"{path}: unreadable checkpoint ({'' if whole else 'truncated or damaged: '}"
                              f"{type(exc).__name__}: {_torch_reason(exc) or 'no detail'})") from None
    if not isinstance(obj, dict):
        raise CheckpointError(f"{path}: expected a dict, found {type(obj).__name__}")
    meta = {}
    if obj.get("format") == FORMAT:
        if obj.get("version") != VERSION:
            raise CheckpointError(f"{path}: checkpoint version {obj.get('version')!r}, this toolkit reads {VERSION}")
        try:
            cfg = ModelConfig.from_dict(obj.get("config"))
        except OptionsError as exc:
            raise CheckpointError(f"{path}: {exc}") from None
        state = obj.get("state_dict")
        meta = obj.get("meta") or {}
    else:  # a bare state dict, a wrapped one, or a training file
        cfg = saved_config(obj, path)
        state = obj.get("state_dict", obj.get("model", obj))
        meta = dict(obj["meta"]) if isinstance(obj.get("meta"), dict) else {}
        if not isinstance(obj.get("config"), dict):  # said where the model is exported (CONFIG_ASSUMED)
            meta["config_assumed"] = True
    if not isinstance(state, dict) or not state or not all(isinstance(v, torch.Tensor) for v in state.values()):
        raise CheckpointError(f"{path}: no state_dict of tensors found")
    state = {k[len("module."):] if k.startswith("module.") else k: v for k, v in state.items()}
    sparse = [k for k, v in state.items() if v.layout != torch.strided]
    if sparse:
        raise CheckpointError(f"{path}: sparse or other non-dense tensors in {len(sparse)} tensor(s): "
                              f"{', '.join(sparse[:3])}{' ...' if len(sparse) > 3 else ''}")
    # BatchNorm's batch counter is the one integer tensor; integer or complex weights would be cast
    # into garbage without a word
    odd = [f"{k} ({v.dtype})" for k, v in state.items()
           if not v.is_floating_point() and not k.endswith("num_batches_tracked")]
    if odd:
        raise CheckpointError(f"{path}: weights that are not floating point in {len(odd)} tensor(s): "
                              f"{', '.join(odd[:3])}{' ...' if len(odd) > 3 else ''}")
    # NaN or inf weights run, and fail deep inside the network (an index from a NaN depth) or give NaN maps;
    # so does a negative BatchNorm variance (the square root of it)
    bad = [k for k, v in state.items() if v.is_floating_point() and not bool(torch.isfinite(v).all())]
    bad += [k for k, v in state.items() if k.endswith("running_var") and bool((v < 0).any())]
    if bad:
        raise CheckpointError(f"{path}: non-finite weights or negative BatchNorm variances in {len(bad)} tensor(s): "
                              f"{', '.join(bad[:3])}{' ...' if len(bad) > 3 else ''}")
    return cfg, state, meta


def load_model(path, sampler: str = "native"):
    """Build a :class:`SuperMVS` from a checkpoint, in eval mode; returns ``(model, meta)``."""
    from .network import SuperMVS

    cfg, state, meta = read_checkpoint(path)
    model = SuperMVS(cfg, sampler=sampler)
    own = model.state_dict()
    missing = sorted(set(own) - set(state))
    unexpected = sorted(set(state) - set(own))
    shapes = sorted(f"{k} {tuple(state[k].shape)} vs {tuple(own[k].shape)}"
                    for k in set(own) & set(state) if state[k].shape != own[k].shape)
    faults = []
    for label, keys in (("missing", missing), ("unexpected", unexpected), ("mis-shaped", shapes)):
        if keys:
            shown = ", ".join(keys[:4]) + (f" (+{len(keys) - 4} more)" if len(keys) > 4 else "")
            faults.append(f"{len(keys)} {label} key(s): {shown}")
    if faults:
        raise CheckpointError(f"{path}: does not match the model configuration: " + "; ".join(faults))
    model.load_state_dict(state)
    return model.eval(), meta


def calibration_inputs(batch=2, views=3, height=128, width=192, seed=0):
    """The model's forward arguments for a batch of synthetic rigs (:func:`synthetic_rig`).

    Used to set BatchNorm statistics of randomly initialised checkpoints so that activations
    stay in range, and to count FLOPs.
    """
    from supermvs_deploy.prepare import synthetic_rig

    rigs = [synthetic_rig(views, height, width, seed=seed * 1000 + b) for b in range(batch)]
    images, proj, kinv, rng = (torch.from_numpy(np.stack(x)) for x in zip(*rigs))
    return images, proj, kinv, rng[:, 0].contiguous(), rng[:, 1].contiguous()


def calibrate_batchnorm(model, batches) -> None:
    """Set every BatchNorm's running statistics to the plain average over ``batches`` (tuples of
    forward arguments), without gradients; the layers keep their momenta, the model ends in eval mode."""
    norms = [m for m in model.modules() if isinstance(m, torch.nn.modules.batchnorm._BatchNorm)]
    momenta = [m.momentum for m in norms]
    for m in norms:
        m.reset_running_stats()
        m.momentum = None  # cumulative average
    model.train()
    with torch.no_grad():
        for args in batches:
            model(*args)
    for m, momentum in zip(norms, momenta):
        m.momentum = momentum
    model.eval()


def init_model(seed: int = 0, uniform: bool = False, calibrate: bool = True):
    """A randomly initialised :class:`SuperMVS` with BatchNorm statistics set on calibration data."""
    from .network import SuperMVS

    torch.manual_seed(seed)
    cfg = ModelConfig.uniform() if uniform else ModelConfig()
    model = SuperMVS(cfg)
    if calibrate:
        calibrate_batchnorm(model, (calibration_inputs(seed=seed * 7 + s) for s in range(2)))
    return model.eval()


def with_graph_options(model, **options):
    """``model``'s weights under other values of ``ModelConfig``'s weightless fields
    (``config.WEIGHTLESS``: ``ranges``, ``regression_window``, ``initial_spacing``, ``later_spacing``,
    ``min_seen_sources``); an option given as ``None`` keeps the model's own, and with nothing to
    change ``model`` itself is returned."""
    from .network import SuperMVS

    unknown = sorted(set(options) - set(WEIGHTLESS))
    if unknown:
        raise ValueError(f"not a weightless configuration field: {', '.join(unknown)}")
    cfg = replace(model.cfg, **{k: tuple(v) if isinstance(v, list) else v for k, v in options.items() if v is not None})
    if not model.cfg.weightless_changes(cfg):
        return model
    out = SuperMVS(cfg)
    out.load_state_dict(model.state_dict())
    return out.train(model.training)

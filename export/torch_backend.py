"""The PyTorch reference backend: the same pieces and the same chain as the ONNX runner."""

from __future__ import annotations

import numpy as np
import torch

from supermvs_deploy.manifest import contracts

from .graphs import graph_modules


class TorchBackend:
    """Runs :mod:`supermvs_export.graphs` modules; values stay torch tensors between pieces."""

    def __init__(self, model, device: str = "cpu", precision: str = "fp32", source=None):
        self.source = source  # the checkpoint, named when a forward pass fails
        if precision not in ("fp32", "bf16", "fp16"):
            raise ValueError(f"precision: expected fp32, bf16 or fp16, got {precision!r}")
        self.config = model.cfg
        self.precision = precision
        self.device = torch.device(device)
        self.autocast = {"fp32": None, "bf16": torch.bfloat16, "fp16": torch.float16}[precision]
        self.modules = {n: m.eval().to(self.device) for n, m in graph_modules(model).items()}
        self.outputs = {n: [o for o, _ in c["outputs"]] for n, c in contracts(model.cfg).items()}
        self.provider = f"torch-{self.device.type} ({precision})"

    def put(self, array):
        return torch.as_tensor(np.asarray(array, dtype=np.float32), device=self.device)

    def run(self, name, inputs):
        args = [v if isinstance(v, torch.Tensor) else self.put(v) for v in inputs.values()]
        with torch.no_grad(), torch.autocast(self.device.type, dtype=self.autocast or torch.float32,
                                             enabled=self.autocast is not None):
            out = self.modules[name](*args)
        out = out if isinstance(out, tuple) else (out,)
        return {k: v.float() for k, v in zip(self.outputs[name], out)}

    def to_numpy(self, value):
        return value.detach().cpu().numpy() if isinstance(value, torch.Tensor) else np.asarray(value)

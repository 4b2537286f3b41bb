"""The PyTorch reference backend: the same pieces and the same chain as the ONNX runner."""

from __future__ import annotations

import numpy as np
import torch

from supermvs_deploy.manifest import contracts

from .graphs import graph_modules


class TorchBackend:
    """Runs :mod:`supermvs_export.graphs` modules; values stay torch tensors between pieces."""

    def __init__(self, model, device: str = "cpu"):
        self.config = model.cfg
        self.device = torch.device(device)
        self.modules = {n: m.eval().to(self.device) for n, m in graph_modules(model).items()}
        self.outputs = {n: [o for o, _ in c["outputs"]] for n, c in contracts(model.cfg).items()}
        self.provider = f"torch-{self.device.type}"

    def put(self, array):
        return torch.as_tensor(np.asarray(array, dtype=np.float32), device=self.device)

    def run(self, name, inputs):
        args = [v if isinstance(v, torch.Tensor) else self.put(v) for v in inputs.values()]
        with torch.no_grad():
            out = self.modules[name](*args)
        out = out if isinstance(out, tuple) else (out,)
        return dict(zip(self.outputs[name], out))

    def to_numpy(self, value):
        return value.detach().cpu().numpy() if isinstance(value, torch.Tensor) else np.asarray(value)

"""Parameter and FLOP counts per piece of the network (for model-info and the benchmarks).

FLOPs count the multiply-adds of convolutions (2 FLOPs each), which dominate this network;
element-wise glue (warping, softmax, variance) is left out and said so where reported.
"""

from __future__ import annotations

import torch
from torch import nn

_CONVS = (nn.Conv2d, nn.Conv3d, nn.ConvTranspose2d, nn.ConvTranspose3d)


def piece_of(name: str) -> str:
    """``features``, ``stage1``..``stage4`` or ``samplenet2``..``samplenet4`` for a module name."""
    head, _, rest = name.partition(".")
    if head == "stages":
        return f"stage{int(rest.split('.')[0]) + 1}"
    if head == "hypotheses":
        return f"samplenet{int(rest.split('.')[0]) + 2}"
    return head


def conv_gflops(model, height: int, width: int, views: int) -> dict:
    """Convolution GFLOPs per piece at ``height x width`` with ``views`` views (:func:`scaled_flops`)."""
    return {p: v["gflops"] for p, v in scaled_flops(model, height, width, views)["pieces"].items()}


def scaled_flops(model, height: int, width: int, views: int) -> dict:
    """:func:`count_flops`'s report at ``height x width``, counted at 128x128 and scaled by the
    pixel ratio: every convolution's output grows exactly with ``H x W`` (sizes are multiples of
    64), so this is exact without running (and allocating) the full size."""
    from supermvs_deploy.prepare import check_network_size

    check_network_size(height, width)
    small = count_flops(model, 128, 128, views)
    ratio = height * width / (128 * 128)
    return {"parameters": small["parameters"], "gflops": small["gflops"] * ratio,
            "pieces": {p: dict(v, gflops=v["gflops"] * ratio) for p, v in small["pieces"].items()}}


def count_flops(model, height: int, width: int, views: int) -> dict:
    """Run one forward pass at ``height x width`` with ``views`` views and count conv FLOPs per piece."""
    from supermvs_deploy.prepare import check_network_size

    from .checkpoint import calibration_inputs

    check_network_size(height, width)
    flops: dict[str, float] = {}
    params: dict[str, int] = {}
    for name, p in model.named_parameters():
        params[piece_of(name)] = params.get(piece_of(name), 0) + p.numel()
    hooks = []

    def hook(piece):
        def fn(mod, inp, out):
            kernel = mod.weight.shape[2:].numel()
            if isinstance(mod, (nn.ConvTranspose2d, nn.ConvTranspose3d)):
                macs = inp[0].numel() * mod.out_channels * kernel // mod.groups
            else:
                macs = out.numel() * (mod.in_channels // mod.groups) * kernel
            flops[piece] = flops.get(piece, 0.0) + 2.0 * macs
        return fn

    for name, mod in model.named_modules():
        if isinstance(mod, _CONVS):
            hooks.append(mod.register_forward_hook(hook(piece_of(name))))
    try:
        with torch.no_grad():
            model(*calibration_inputs(batch=1, views=views, height=height, width=width))
    finally:
        for h in hooks:
            h.remove()
    order = ["features"] + [p for k in range(1, 5) for p in (f"samplenet{k}", f"stage{k}")]
    pieces = {p: {"parameters": params.get(p, 0), "gflops": flops.get(p, 0.0) / 1e9}
              for p in order if p in params or p in flops}
    return {"parameters": sum(params.values()), "gflops": sum(flops.values()) / 1e9, "pieces": pieces}

"""The pieces the network is exported as, with deployment-friendly signatures.

Batch size is 1 (one reference view at a time); view 0 of ``features`` is the reference.
The same modules run the PyTorch reference backend, so both backends chain identical
pieces. Contracts (names, shapes) are declared in :mod:`supermvs_deploy.manifest`.

- ``features``: images ``(N, 3, H, W)`` -> four maps ``(N, C_k, H/s_k, W/s_k)``.
- ``stage1``: features ``(N, C, h, w)``, proj ``(N-1, 4, 4)``, kinv ``(3, 3)``, depth_range ``(2,)``
  -> depth ``(1, h, w)``, confidence ``(1, h, w)``, sample_cost ``(1, D, h, w)``.
- ``samplenet{k}``: sample_cost ``(1, D_{k-1}, h/2, w/2)``, depth ``(1, h/2, w/2)``,
  image ``(1, 3, H, W)``, depth_range -> hypotheses ``(1, D_k, h, w)``.
- ``stage{k}``: features, proj, kinv, hypotheses, previous_confidence ``(1, h/2, w/2)`` (stage k-1's confidence), depth_range
  -> depth, confidence (the cascade's so far: ``network.cascade_confidence``), sample_cost.
- ``chain``: the cascade after the feature net in one graph: the four feature maps of all views
  ``features1..4`` ``(N, C_k, H/s_k, W/s_k)``, the reference image ``(1, 3, H, W)``, proj
  ``(S, N-1, 4, 4)``, kinv ``(S, 3, 3)``, depth_range -> depth ``(1, H, W)``, confidence ``(1, H, W)``.
  Same modules, same order; one graph lets the engine plan memory over the whole cascade (buffers of
  finished stages reused by later ones) instead of each piece keeping its own. The feature net stays
  a graph of its own so that each view's features are computed once per scene and reused by every
  depth map that uses the view.
"""

from __future__ import annotations

from torch import nn

from .network import SuperMVS, initial_hypotheses

# Node-name scopes (the ``net`` of FeaturesGraph, each Stage's ``reg``) that tolerate bf16: the
# feature net and the 3D U-Nets. Warping coordinates, hypotheses, SampleNet and the depth
# regression do not (with SampleNet's convolutions in bf16 as well, the demo model's depth moved by
# 0.66 % of the range on average instead of 0.13 %; benchmarks/README.md).
REDUCED_PRECISION_SCOPES = ["/net/", "/reg/"]


class FeaturesGraph(nn.Module):
    def __init__(self, model: SuperMVS):
        super().__init__()
        self.net = model.features

    def forward(self, images):
        return self.net(images)


class Stage1Graph(nn.Module):
    def __init__(self, model: SuperMVS):
        super().__init__()
        self.stage = model.stages[0]
        self.cfg = model.cfg

    def forward(self, features, proj, kinv, depth_range):
        ref, src = features[:1], features[1:].unsqueeze(0)
        dmin, dmax = depth_range[:1], depth_range[1:]
        hyp = initial_hypotheses(ref, self.cfg, dmin, dmax)
        return self.stage(ref, src, proj.unsqueeze(0), kinv.unsqueeze(0), hyp, dmin, dmax)


class StageGraph(nn.Module):
    def __init__(self, model: SuperMVS, k: int):
        super().__init__()
        self.stage = model.stages[k]

    def forward(self, features, proj, kinv, hypotheses, previous_confidence, depth_range):
        return self.stage(features[:1], features[1:].unsqueeze(0), proj.unsqueeze(0), kinv.unsqueeze(0),
                          hypotheses, depth_range[:1], depth_range[1:], previous_confidence)


class SampleNetGraph(nn.Module):
    def __init__(self, model: SuperMVS, k: int):
        super().__init__()
        self.hyp = model.hypotheses[k - 1]

    def forward(self, sample_cost, depth, image, depth_range):
        return self.hyp(sample_cost, depth, image, depth_range[:1], depth_range[1:])


class ChainGraph(nn.Module):
    def __init__(self, pieces: dict[str, nn.Module], stages: int):
        super().__init__()
        self.pieces = nn.ModuleDict(pieces)
        self.stages = stages

    def forward(self, features1, features2, features3, features4, image, proj, kinv, depth_range):
        feats = (features1, features2, features3, features4)
        depth, conf, cost = self.pieces["stage1"](feats[0], proj[0], kinv[0], depth_range)
        for k in range(1, self.stages):
            hyp = self.pieces[f"samplenet{k + 1}"](cost, depth, image, depth_range)
            depth, conf, cost = self.pieces[f"stage{k + 1}"](feats[k], proj[k], kinv[k], hyp, conf, depth_range)
        return depth, conf


def graph_modules(model: SuperMVS) -> dict[str, nn.Module]:
    """The exported pieces by name, in chain order, then the whole chain; in eval mode.

    (Eval matters beyond BatchNorm: the ONNX exporter restores each wrapper's own mode on
    the shared submodules afterwards, so a wrapper left in training mode flips the model.)
    """
    mods = {"features": FeaturesGraph(model), "stage1": Stage1Graph(model)}
    for k in range(1, model.cfg.stages):
        mods[f"samplenet{k + 1}"] = SampleNetGraph(model, k)
        mods[f"stage{k + 1}"] = StageGraph(model, k)
    mods["chain"] = ChainGraph({k: v for k, v in mods.items() if k != "features"}, model.cfg.stages)
    return {name: mod.eval() for name, mod in mods.items()}

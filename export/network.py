"""The assembled SuperMVS network and the pieces it is exported as.

Pieces (each exported as one ONNX graph): ``FeatureNet`` over all views; ``Stage`` k =
warping + variance cost volume (a few planes at a time) + 3D U-Net + depth regression, confidence and sample cost;
``HypothesisNet`` k (k >= 2) = SampleNet (or uniform shares) + hypothesis placement from
the previous stage. Stage 1 builds its own hypotheses over the whole range (:func:`initial_hypotheses`).

No Python-side data-dependent control flow, no ``.item()``, no matrix inverse in the graph:
projections and inverse intrinsics come from the host.
"""

from __future__ import annotations

import torch
import torch.nn.functional as F
from torch import nn

from supermvs_deploy.config import STAGE_SCALES, ModelConfig

from .cost_volume import cost_volume, planes_per_chunk
from .features import FeatureNet
from .hypotheses import depth_floor, log_depth_extent, log_depth_span, place_hypotheses, uniform_hypotheses
from .regularization import CostRegNet, photometric_confidence, regress_depth, sample_cost
from .samplenet import SampleNet


def cascade_confidence(conf: torch.Tensor, previous: torch.Tensor | None) -> torch.Tensor:
    """The network's confidence after a stage: this stage's photometric confidence ``(B, h, w)``
    times the previous stages' ``(B, h/2, w/2)``, upsampled bilinearly.

    A narrow late stage (8 planes over 4 % of the range) puts nearly all its mass near its
    expected plane wherever the surface is, so its own confidence is ~1 everywhere and ranks
    nothing; whether the coarse stages found the surface is what separates good depth from bad
    (measured on held-out real frames: README, "The bundled model").
    """
    if previous is None:
        return conf
    return conf * F.interpolate(previous.unsqueeze(1), scale_factor=2.0, mode="bilinear",
                                align_corners=False).squeeze(1)


class Stage(nn.Module):
    """One cascade stage on given hypotheses.

    ``forward(ref (B, C, h, w), src (B, V, C, h, w), proj (B, V, 4, 4), kinv (B, 3, 3),
    hyp (B, D, h, w), depth_min (B,), depth_max (B,), previous_confidence (B, h/2, w/2) or None)``
    -> depth ``(B, h, w)``, confidence ``(B, h, w)`` (see :func:`cascade_confidence`), sample cost
    ``(B, D, h, w)``.
    """

    def __init__(self, cfg: ModelConfig, k: int, sampler: str = "native"):
        super().__init__()
        self.planes = cfg.planes[k]
        self.range_share = cfg.ranges[k]
        self.confidence_planes = cfg.confidence_planes
        self.window = cfg.regression_window[k]
        self.min_seen = cfg.min_seen_sources[k]
        self.sampler = sampler
        self.chunk = planes_per_chunk(cfg.feature_channels[k], STAGE_SCALES[k])
        self.reg = CostRegNet(cfg.feature_channels[k], cfg.reg_base)

    def probability(self, ref, src, proj, kinv, hyp):
        """The probability volume ``P_k`` over the hypotheses, ``(B, D, h, w)``."""
        return torch.softmax(self.reg(cost_volume(ref, src, proj, kinv, hyp, self.chunk, self.sampler,
                                                      self.min_seen)), 1)

    def forward(self, ref, src, proj, kinv, hyp, depth_min, depth_max, previous_confidence=None):
        return self.outputs(self.probability(ref, src, proj, kinv, hyp), hyp, depth_min, depth_max,
                            previous_confidence)

    def outputs(self, prob, hyp, depth_min, depth_max, previous_confidence=None):
        """Depth, confidence and sample cost from the probability volume over ``hyp``."""
        depth = regress_depth(prob, hyp, self.window)
        conf = cascade_confidence(photometric_confidence(prob, self.confidence_planes), previous_confidence)
        spacing = self.range_share * (depth_max - depth_min) / self.planes
        return depth, conf, sample_cost(prob, hyp, depth, spacing)


def initial_hypotheses(ref: torch.Tensor, cfg: ModelConfig, depth_min, depth_max):
    """Stage 1's ``cfg.planes[0]`` planes over ``cfg.ranges[0]`` of the range, centred in it,
    ``(B, D, h, w)`` for ``ref`` ``(B, C, h, w)``: evenly spaced in depth, or with
    ``cfg.initial_spacing == "log_depth"`` in log depth (plane j at ``d_lo (d_max / d_lo)^t_j``,
    ``t_j`` the cell centres, ``d_lo = max(d_min, floor)``), so one plane step is the same share of
    the depth everywhere: unit-free, as depth itself is. The planes span the ratio ``d_max / d_lo``:
    a range that starts near 0 puts most of them close to the camera.
    """
    b, _, h, w = ref.shape
    planes, share = cfg.planes[0], cfg.ranges[0]
    if cfg.initial_spacing == "depth":
        center = (0.5 * (depth_min + depth_max)).view(b, 1, 1).expand(b, h, w)
        return uniform_hypotheses(center, planes, share * (depth_max - depth_min), depth_floor(depth_min, depth_max))
    low, ratio = log_depth_extent(depth_min, depth_max)
    # in the range's dtype: under bf16 autocast ``ref`` is bf16, and planes rounded to it are uneven
    t = 0.5 + share * ((torch.arange(planes, dtype=depth_min.dtype, device=depth_min.device) + 0.5) / planes - 0.5)
    hyp = low.view(b, 1) * torch.exp(t.view(1, planes) * ratio.view(b, 1))
    return hyp.view(b, planes, 1, 1).expand(b, planes, h, w)


class HypothesisNet(nn.Module):
    """Hypotheses of stage k (k >= 2, zero-based k >= 1) from stage k-1.

    ``forward(cost (B, D_{k-1}, h/2, w/2), depth (B, h/2, w/2), image (B, 3, H, W),
    depth_min (B,), depth_max (B,))`` -> hypotheses ``(B, D_k, h, w)``. With uniform sampling
    there is no SampleNet and the shares are 1/D. They span ``cfg.ranges[k]`` of the range in depth
    or, with ``cfg.later_spacing == "log_depth"``, in log depth (:func:`hypotheses.log_depth_span`).
    """

    def __init__(self, cfg: ModelConfig, k: int):
        super().__init__()
        self.planes = cfg.planes[k]
        self.range_share = cfg.ranges[k]
        self.scale = STAGE_SCALES[k]
        self.log_spans = cfg.later_spacing == "log_depth"
        self.samplenet = (SampleNet(cfg.planes[k - 1], cfg.planes[k], cfg.patch_size, cfg.sample_channels)
                          if cfg.sampling[k] == "nonuniform" else None)

    def forward(self, cost, depth, image, depth_min, depth_max):
        depth = F.interpolate(depth.unsqueeze(1), scale_factor=2.0, mode="bilinear", align_corners=False)
        span = (log_depth_span(self.range_share, depth, depth_min, depth_max) if self.log_spans
                else self.range_share * (depth_max - depth_min))
        floor = depth_floor(depth_min, depth_max)
        if self.samplenet is None:
            return uniform_hypotheses(depth.squeeze(1), self.planes, span, floor)
        cost = F.interpolate(cost, scale_factor=2.0, mode="bilinear", align_corners=False)
        if self.scale > 1:
            image = F.avg_pool2d(image, self.scale)
        rng = (depth_max - depth_min).view(-1, 1, 1, 1)
        norm = (depth - depth_min.view(-1, 1, 1, 1)) / rng
        return place_hypotheses(self.samplenet(cost, norm, image), depth.squeeze(1), span, floor)


class SuperMVS(nn.Module):
    """The whole cascade, for training and as the PyTorch reference.

    ``forward(images (B, N, 3, H, W), proj (B, 4, N-1, 4, 4), kinv (B, 4, 3, 3),
    depth_min (B,), depth_max (B,))`` with view 0 the reference returns per-stage lists
    ``depths`` and ``confidences`` (:func:`cascade_confidence`), each ``(B, H/s_k, W/s_k)``; the
    last is at full resolution. ``H`` and ``W`` must be multiples of 64. With ``volumes=True`` (training) a
    third list holds each stage's ``(probability, hypotheses)``, both ``(B, D_k, h, w)``; ``stages``
    (training) runs only the first that many stages.
    """

    def __init__(self, cfg: ModelConfig | None = None, sampler: str = "native"):
        super().__init__()
        self.cfg = (cfg or ModelConfig()).validate()
        self.features = FeatureNet(self.cfg.feature_channels, self.cfg.feature_base)
        self.stages = nn.ModuleList(Stage(self.cfg, k, sampler) for k in range(self.cfg.stages))
        self.hypotheses = nn.ModuleList(HypothesisNet(self.cfg, k) for k in range(1, self.cfg.stages))

    def set_sampler(self, sampler: str):
        for stage in self.stages:
            stage.sampler = sampler

    def forward(self, images, proj, kinv, depth_min, depth_max, volumes: bool = False, stages: int | None = None):
        b, n = images.shape[:2]
        feats = self.features(images.flatten(0, 1))
        depths, confs, vols = [], [], []
        depth = cost = conf = None
        for k, stage in enumerate(self.stages[:stages]):
            f = feats[k].unflatten(0, (b, n))
            if k == 0:
                hyp = initial_hypotheses(f[:, 0], self.cfg, depth_min, depth_max)
            else:
                hyp = self.hypotheses[k - 1](cost, depth, images[:, 0], depth_min, depth_max)
            prob = stage.probability(f[:, 0], f[:, 1:], proj[:, k], kinv[:, k], hyp)
            depth, conf, cost = stage.outputs(prob, hyp, depth_min, depth_max, conf)
            depths.append(depth)
            confs.append(conf)
            vols.append((prob, hyp))
        return (depths, confs, vols) if volumes else (depths, confs)

"""Depth hypotheses: uniform planes, and the non-uniform placement of SPEC section 1."""

from __future__ import annotations

import torch

_MIN_DEPTH_SHARE = 1e-4  # hypotheses are clamped to this share of the depth range above zero


def place_hypotheses(prob: torch.Tensor, center: torch.Tensor, span: torch.Tensor, floor: torch.Tensor) -> torch.Tensor:
    """Planes from interval shares.

    ``prob`` ``(B, D, h, w)`` sums to 1 over planes; intervals ``dd_j = P_j * span``; with
    ``S_j = sum_{i<=j} dd_i`` the planes are ``L_j = center - (S_{D/2-1} + S_{D/2}) / 2 + S_j``,
    so ``center`` ``(B, h, w)`` sits midway between the two middle planes. ``span`` is the
    hypothesis range, ``(B,)`` (``R_k (d_max - d_min)``) or per pixel ``(B, 1, h, w)``
    (:func:`log_depth_span`); ``floor`` ``(B,)`` the smallest depth allowed. Returns
    ``(B, D, h, w)``, increasing along planes where ``prob > 0``.
    """
    d = prob.shape[1]
    cum = torch.cumsum(prob * (span.view(-1, 1, 1, 1) if span.dim() == 1 else span), 1)
    mid = 0.5 * (cum[:, d // 2 - 1: d // 2] + cum[:, d // 2: d // 2 + 1])
    hyp = center.unsqueeze(1) - mid + cum
    return torch.maximum(hyp, floor.view(-1, 1, 1, 1))


def uniform_hypotheses(center: torch.Tensor, planes: int, span: torch.Tensor, floor: torch.Tensor) -> torch.Tensor:
    """Uniform planes (``P_j = 1/D``): spacing ``span / D``, symmetric about ``center`` ``(B, h, w)``."""
    b, h, w = center.shape
    prob = torch.full((b, planes, h, w), 1.0 / planes, dtype=center.dtype, device=center.device)
    return place_hypotheses(prob, center, span, floor)


def log_depth_extent(depth_min: torch.Tensor, depth_max: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
    """The range in log depth: its start ``d_lo = max(d_min, floor)`` and extent ``ln(d_max / d_lo)``, both ``(B,)``."""
    low = torch.maximum(depth_min, depth_floor(depth_min, depth_max))
    return low, torch.log(depth_max / low)


def log_depth_span(share: float, depth: torch.Tensor, depth_min: torch.Tensor, depth_max: torch.Tensor) -> torch.Tensor:
    """The span of ``share`` of the range in log depth around ``depth`` ``(B, 1, h, w)``, in depth units
    (to first order): ``share ln(d_max / d_lo) depth``, ``(B, 1, h, w)``. Where the range is loose, one
    share of ``d_max - d_min`` at every pixel is far too wide near the camera and narrow far from it;
    this span keeps the same width relative to the depth everywhere.
    """
    return share * log_depth_extent(depth_min, depth_max)[1].view(-1, 1, 1, 1) * depth


def depth_floor(depth_min: torch.Tensor, depth_max: torch.Tensor) -> torch.Tensor:
    """The small positive depth that hypotheses are clamped to, ``(B,)``: a share of the range, unit-free."""
    return _MIN_DEPTH_SHARE * (depth_max - depth_min)

"""Variance cost volume over the reference and its warped sources."""

from __future__ import annotations

import torch


def variance_volume(ref: torch.Tensor, warped: torch.Tensor) -> torch.Tensor:
    """Per-channel variance across views.

    ref ``(B, C, h, w)``, warped ``(B, V, C, D, h, w)`` (V sources) -> ``(B, C, D, h, w)``.
    """
    n = warped.shape[1] + 1
    ref = ref.unsqueeze(2)
    total = warped.sum(1) + ref
    total_sq = (warped * warped).sum(1) + ref * ref
    mean = total / n
    return total_sq / n - mean * mean

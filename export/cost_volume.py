"""Variance cost volume over the reference and its warped sources, built a few planes at a time."""

from __future__ import annotations

import torch

from .warping import rays_to_grid, sample, source_rays

CHUNK_ELEMENTS = 8  # per-source volume elements per full-resolution pixel held at once


def variance_volume(ref: torch.Tensor, warped: torch.Tensor, seen: torch.Tensor | None = None,
                    min_seen: int = 0) -> torch.Tensor:
    """Per-channel variance across views.

    ref ``(B, C, h, w)``, warped ``(B, V, C, D, h, w)`` (V sources) -> ``(B, C, D, h, w)``. With
    ``min_seen`` > 0 and ``seen`` ``(B, V, D, h, w)`` (whether each source sees each sample), the
    variance is over the reference and the sources that see the sample wherever at least
    ``min_seen`` do, and over all views elsewhere. An unseen sample is zero (the sampler pads with
    zeros), so only the count changes.
    """
    n = warped.shape[1] + 1
    if min_seen > 0:
        count = seen.sum(1, dtype=ref.dtype).unsqueeze(1)                       # (B, 1, D, h, w)
        # the view count as a traced size (a Python number would be frozen into the graph)
        n = torch.where(count >= min_seen, count, count * 0 + warped.shape[1]) + 1.0
    ref = ref.unsqueeze(2)
    total = warped.sum(1) + ref
    total_sq = (warped * warped).sum(1) + ref * ref
    mean = total / n
    return total_sq / n - mean * mean


def planes_per_chunk(channels: int, scale: int) -> int:
    """Planes warped together at a stage of ``channels`` features and resolution ``H / scale``.

    Warping every plane at once holds ``V x C x D`` values per pixel (1.9 GB for stage 4 at
    1152x1600 with 4 sources) before the variance reduces them; a chunk holds
    ``CHUNK_ELEMENTS`` per source and full-resolution pixel instead (stage 4: one plane; stage 1
    at H/8 with 64 channels: eight).
    """
    return max(1, CHUNK_ELEMENTS * scale * scale // channels)


def seen_by_sources(grid: torch.Tensor) -> torch.Tensor:
    """Whether each sample of grid ``(B, V, D, h, w, 2)`` lies inside its source image (between the
    centres of its first and last pixels; points behind the camera are outside) -> ``(B, V, D, h, w)``."""
    # the two coordinates apart, not a reduction over the last axis: OpenVINO fuses this into the
    # element-wise pass that writes the grid, where a ReduceMax re-read every grid (0.26 s of a
    # 1152x1600 map over the four stages)
    return torch.maximum(grid[..., 0].abs(), grid[..., 1].abs()) <= 1.0


def cost_volume(ref: torch.Tensor, src: torch.Tensor, proj: torch.Tensor, kinv: torch.Tensor, hyp: torch.Tensor,
                chunk: int, sampler: str = "native", min_seen: int = 0) -> torch.Tensor:
    """Variance volume of ref ``(B, C, h, w)`` and sources ``(B, V, C, h, w)`` warped onto hypotheses
    ``(B, D, h, w)``, ``chunk`` planes at a time -> ``(B, C, D, h, w)`` (the same values as warping
    all planes at once; the graph's intermediates shrink by ``D / chunk``). ``min_seen``: see
    :func:`variance_volume`."""
    rays = source_rays(proj, kinv, *hyp.shape[2:], *src.shape[3:])  # once per stage, shared by every chunk
    parts = []
    for j in range(0, hyp.shape[1], chunk):
        grid = rays_to_grid(rays, hyp[:, j: j + chunk])
        seen = seen_by_sources(grid) if min_seen > 0 else None
        parts.append(variance_volume(ref, sample(src, grid, sampler), seen, min_seen))
    return parts[0] if len(parts) == 1 else torch.cat(parts, 2)

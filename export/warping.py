"""Homography warping of source features onto per-pixel depth hypotheses of the reference.

For reference pixel ``p = (u, v)`` (integer coordinates at pixel centres) and hypothesis
depth ``d``, the source pixel is ``proj @ [d K_ref^-1 p~, 1]`` after the perspective
division, with ``proj = [[K_src, 0], [0, 1]] E_src E_ref^-1`` and ``K_ref^-1`` computed on
the host (:func:`supermvs_deploy.prepare.stage_projections`). Sampling is bilinear, zero
outside the image. Two interchangeable samplers: the framework's ``grid_sample`` and a
gather-based one for runtimes whose GridSample is missing or wrong.
"""

from __future__ import annotations

import torch
import torch.nn.functional as F

SAMPLERS = ("native", "gather")
_MIN_Z = 1e-6


def source_coordinates(proj: torch.Tensor, kinv: torch.Tensor, hyp: torch.Tensor):
    """Source pixel coordinates of every reference pixel and hypothesis.

    proj ``(B, V, 4, 4)``, kinv ``(B, 3, 3)``, hyp ``(B, D, h, w)`` ->
    ``u, v`` each ``(B, V, D, h, w)``; points behind a source camera get ``u = v = -2``
    (outside the image, so they sample zero).
    """
    b, d, h, w = hyp.shape
    ys = torch.arange(h, dtype=hyp.dtype, device=hyp.device).view(h, 1).expand(h, w)
    xs = torch.arange(w, dtype=hyp.dtype, device=hyp.device).view(1, w).expand(h, w)
    pix = torch.stack([xs, ys, torch.ones_like(xs)], 0).reshape(1, 3, h * w)
    rays = torch.matmul(kinv, pix)                                  # (B, 3, hw)
    pts = rays.unsqueeze(2) * hyp.reshape(b, 1, d, h * w)           # (B, 3, D, hw)
    pts = pts.reshape(b, 1, 3, d * h * w)
    cam = torch.matmul(proj[:, :, :3, :3], pts) + proj[:, :, :3, 3:4]  # (B, V, 3, D*hw)
    z = cam[:, :, 2]
    front = z > _MIN_Z
    z = torch.where(front, z, torch.ones_like(z))
    u = torch.where(front, cam[:, :, 0] / z, torch.full_like(z, -2.0))
    v = torch.where(front, cam[:, :, 1] / z, torch.full_like(z, -2.0))
    shape = (b, -1, d, h, w)
    return u.reshape(shape), v.reshape(shape)


def sample_native(src: torch.Tensor, u: torch.Tensor, v: torch.Tensor) -> torch.Tensor:
    """Bilinear sampling with ``grid_sample``: src ``(B, V, C, h, w)``, u/v ``(B, V, D, h, w)`` -> ``(B, V, C, D, h, w)``."""
    b, nv, c, hs, ws = src.shape
    _, _, d, h, w = u.shape
    gx = u * (2.0 / (ws - 1)) - 1.0
    gy = v * (2.0 / (hs - 1)) - 1.0
    grid = torch.stack([gx, gy], -1).reshape(b * nv, d * h, w, 2)
    out = F.grid_sample(src.reshape(b * nv, c, hs, ws), grid, mode="bilinear", padding_mode="zeros",
                        align_corners=True)
    return out.reshape(b, nv, c, d, h, w)


def sample_gather(src: torch.Tensor, u: torch.Tensor, v: torch.Tensor) -> torch.Tensor:
    """Bilinear sampling by gathering the four neighbours (same contract as :func:`sample_native`)."""
    b, nv, c, hs, ws = src.shape
    _, _, d, h, w = u.shape
    n = d * h * w
    table = src.permute(0, 1, 3, 4, 2).reshape(b * nv * hs * ws, c)
    offset = (torch.arange(b * nv, device=src.device) * (hs * ws)).view(b * nv, 1)
    u = u.reshape(b * nv, n)
    v = v.reshape(b * nv, n)
    u0 = torch.floor(u)
    v0 = torch.floor(v)
    fu = u - u0
    fv = v - v0
    out = None
    for dy, wy in ((0, 1 - fv), (1, fv)):
        for dx, wx in ((0, 1 - fu), (1, fu)):
            ui = u0 + dx
            vi = v0 + dy
            inside = (ui >= 0) & (ui <= ws - 1) & (vi >= 0) & (vi <= hs - 1)
            idx = (vi.clamp(0, hs - 1) * ws + ui.clamp(0, ws - 1)).long() + offset
            weight = (wx * wy * inside.to(src.dtype)).reshape(b * nv * n, 1)
            term = table[idx.reshape(-1)] * weight
            out = term if out is None else out + term
    return out.reshape(b, nv, d, h, w, c).permute(0, 1, 5, 2, 3, 4)


def warp_sources(src: torch.Tensor, proj: torch.Tensor, kinv: torch.Tensor, hyp: torch.Tensor,
                 sampler: str = "native") -> torch.Tensor:
    """Warp source features ``(B, V, C, h, w)`` onto hypotheses ``(B, D, h, w)`` -> ``(B, V, C, D, h, w)``."""
    u, v = source_coordinates(proj, kinv, hyp)
    if sampler == "native":
        return sample_native(src, u, v)
    if sampler == "gather":
        return sample_gather(src, u, v)
    raise ValueError(f"sampler must be one of {SAMPLERS}, got {sampler!r}")

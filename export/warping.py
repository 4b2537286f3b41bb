"""Homography warping of source features onto per-pixel depth hypotheses of the reference.

For reference pixel ``p = (u, v)`` (integer coordinates at pixel centres) and hypothesis
depth ``d``, the source pixel is ``proj @ [d K_ref^-1 p~, 1]`` after the perspective
division, with ``proj = [[K_src, 0], [0, 1]] E_src E_ref^-1`` and ``K_ref^-1`` computed on
the host (:func:`supermvs_deploy.prepare.stage_projections`). Sampling is bilinear, zero
outside the image. Two interchangeable samplers: the framework's ``grid_sample`` and a
gather-based one for runtimes whose GridSample is missing or wrong.

The source point is ``d (M p~) + t`` with ``M = K_src R K_ref^-1`` (the reference pixel's ray
through the source projection, in grid units): ``M p~`` does not depend on the depth, so it is computed once per stage (:func:`source_rays`) and every
hypothesis costs element-wise work only, written straight into the ``(..., 2)`` grid layout
the sampler reads (no matrix product over all hypotheses, no stacking of u and v), already
normalised to grid units.
"""

from __future__ import annotations

import torch
import torch.nn.functional as F

SAMPLERS = ("native", "gather")
_MIN_Z = 1e-6
_OUTSIDE = -2.0  # grid coordinate of points behind a source camera


def source_rays(proj: torch.Tensor, kinv: torch.Tensor, h: int, w: int, hs: int, ws: int):
    """Each reference pixel's ray in every source camera, in the sampler's grid units.

    proj ``(B, V, 4, 4)``, kinv ``(B, 3, 3)``, reference size ``h x w``, source size ``hs x ws``
    -> ``(xy, z, t_xy, t_z)``: the image part ``(B, V, 1, h*w, 2)`` and depth part
    ``(B, V, 1, h*w, 1)`` of ``K_src R K_ref^-1 p~``, and the translation's ``(B, V, 1, 1, 2)`` and ``(B, V, 1, 1, 1)``. The
    source point at depth ``d`` is ``d * ray + t``; its image part over its depth is the grid
    coordinate: -1 and 1 at the centres of the first and last pixel (``align_corners=True``).
    """
    # Rows of the source projection in grid units: u' = 2u / (ws - 1) - 1 = (2X / (ws - 1) - Z) / Z.
    p = proj[:, :, :3]                                                            # (B, V, 3, 4)
    rows = torch.cat([p[:, :, :1] * (2.0 / (ws - 1)) - p[:, :, 2:], p[:, :, 1:2] * (2.0 / (hs - 1)) - p[:, :, 2:],
                      p[:, :, 2:]], 2)                                            # (B, V, 3, 4)
    ray_map = torch.matmul(rows[..., :3], kinv.unsqueeze(1))                      # (B, V, 3, 3)
    ys = torch.arange(h, dtype=kinv.dtype, device=kinv.device).view(h, 1, 1).expand(h, w, 1)
    xs = torch.arange(w, dtype=kinv.dtype, device=kinv.device).view(1, w, 1).expand(h, w, 1)
    pix = torch.cat([xs, ys, torch.ones_like(xs)], 2).reshape(1, 1, 1, h * w, 3)  # pixels as rows
    maps = ray_map.transpose(2, 3).unsqueeze(2)                                   # (B, V, 1, 3, 3)
    t = rows[..., 3].unsqueeze(2).unsqueeze(2)                                    # (B, V, 1, 1, 3)
    # Products straight into the (..., h*w, 2) layout the sampler reads: no transpose, no stacking.
    return torch.matmul(pix, maps[..., :2]), torch.matmul(pix, maps[..., 2:]), t[..., :2], t[..., 2:]


def rays_to_grid(rays, hyp: torch.Tensor) -> torch.Tensor:
    """Grid coordinates ``(B, V, D, h, w, 2)`` (x, y) of the hypotheses ``(B, D, h, w)`` along
    :func:`source_rays`; points behind a source camera get -2 (outside, so they sample zero)."""
    xy, z, t_xy, t_z = rays
    b, d, h, w = hyp.shape
    depth = hyp.reshape(b, 1, d, h * w, 1)
    cam_z = depth * z + t_z
    front = cam_z > _MIN_Z
    # Scalars, not ones_like/full_like: exported, those become ConstantOfShape, which an engine that
    # fixes the shapes folds into dense constants (660 MB at 1152x1600, held in memory and read per run).
    grid = torch.where(front, (depth * xy + t_xy) / torch.where(front, cam_z, 1.0), _OUTSIDE)
    return grid.reshape(b, -1, d, h, w, 2)


def source_grid(proj: torch.Tensor, kinv: torch.Tensor, hyp: torch.Tensor, hs: int, ws: int) -> torch.Tensor:
    """Grid coordinates ``(B, V, D, h, w, 2)`` of every reference pixel and hypothesis in sources of
    size ``hs x ws``. proj ``(B, V, 4, 4)``, kinv ``(B, 3, 3)``, hyp ``(B, D, h, w)``."""
    return rays_to_grid(source_rays(proj, kinv, *hyp.shape[2:], hs, ws), hyp)


def sample_native(src: torch.Tensor, grid: torch.Tensor) -> torch.Tensor:
    """Bilinear sampling with ``grid_sample``: src ``(B, V, C, h, w)``, grid ``(B, V, D, h, w, 2)`` -> ``(B, V, C, D, h, w)``."""
    b, nv, c, hs, ws = src.shape
    _, _, d, h, w, _ = grid.shape
    out = F.grid_sample(src.reshape(b * nv, c, hs, ws), grid.reshape(b * nv, d * h, w, 2), mode="bilinear",
                        padding_mode="zeros", align_corners=True)
    return out.reshape(b, nv, c, d, h, w)


def sample_gather(src: torch.Tensor, grid: torch.Tensor) -> torch.Tensor:
    """Bilinear sampling by gathering the four neighbours (same contract as :func:`sample_native`)."""
    b, nv, c, hs, ws = src.shape
    _, _, d, h, w, _ = grid.shape
    n = d * h * w
    table = src.permute(0, 1, 3, 4, 2).reshape(b * nv * hs * ws, c)
    offset = (torch.arange(b * nv, device=src.device) * (hs * ws)).view(b * nv, 1)
    u = ((grid[..., 0] + 1) * ((ws - 1) / 2)).reshape(b * nv, n)  # grid units back to pixels
    v = ((grid[..., 1] + 1) * ((hs - 1) / 2)).reshape(b * nv, n)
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


def sample(src: torch.Tensor, grid: torch.Tensor, sampler: str = "native") -> torch.Tensor:
    """Source features ``(B, V, C, h, w)`` at grid coordinates ``(B, V, D, h, w, 2)`` -> ``(B, V, C, D, h, w)``."""
    if sampler == "native":
        return sample_native(src, grid)
    if sampler == "gather":
        return sample_gather(src, grid)
    raise ValueError(f"sampler must be one of {SAMPLERS}, got {sampler!r}")


def warp_sources(src: torch.Tensor, proj: torch.Tensor, kinv: torch.Tensor, hyp: torch.Tensor,
                 sampler: str = "native") -> torch.Tensor:
    """Warp source features ``(B, V, C, h, w)`` onto hypotheses ``(B, D, h, w)`` -> ``(B, V, C, D, h, w)``."""
    return sample(src, source_grid(proj, kinv, hyp, *src.shape[3:]), sampler)

"""SampleNet: predicts how the hypothesis range is shared among the planes of a stage."""

from __future__ import annotations

import math

import torch
import torch.nn.functional as F
from torch import nn


def plane_encoding(planes: int, amplitude: float = 0.1) -> torch.Tensor:
    """A sinusoidal encoding of plane index, one value per plane: ``(1, D, 1, 1)``."""
    j = torch.arange(planes, dtype=torch.float32)
    return (amplitude * torch.sin(math.pi * (j + 0.5) / planes)).view(1, planes, 1, 1)


class ResBlock(nn.Module):
    def __init__(self, channels):
        super().__init__()
        self.body = nn.Sequential(
            nn.Conv2d(channels, channels, 3, 1, 1, bias=False), nn.BatchNorm2d(channels), nn.ReLU(inplace=True),
            nn.Conv2d(channels, channels, 3, 1, 1, bias=False), nn.BatchNorm2d(channels))

    def forward(self, x):
        return F.relu(x + self.body(x))


class PatchConv(nn.Sequential):
    """The paper's PatchConv block: two residual blocks over patch embeddings."""

    def __init__(self, channels):
        super().__init__(ResBlock(channels), ResBlock(channels))


class SampleNet(nn.Module):
    """``P_k = F(dS_{k-1}, L^_{k-1}, I_1)``.

    Inputs at stage-k resolution: ``cost`` ``(B, D_{k-1}, h, w)`` (dS, upsampled),
    ``depth`` ``(B, 1, h, w)`` (previous depth normalised to the depth range), ``image``
    ``(B, 3, h, w)``. Output ``(B, D_k, h, w)``, a softmax over planes. Patches of
    ``patch`` pixels are embedded in ``channels`` channels, pass two PatchConv blocks, and a
    head unfolds them back to per-pixel logits, to which a light per-pixel branch adds
    detail. A plane-index encoding is added to the dS input and to the output logits.
    """

    def __init__(self, prev_planes: int, planes: int, patch: int = 8, channels: int = 32):
        super().__init__()
        cin = prev_planes + 1 + 3
        self.patch = patch
        self.pe_in = nn.Parameter(plane_encoding(prev_planes))
        self.pe_out = nn.Parameter(plane_encoding(planes))
        self.embed = nn.Sequential(nn.Conv2d(cin, channels, patch, patch, bias=False),
                                   nn.BatchNorm2d(channels), nn.ReLU(inplace=True))
        self.blocks = nn.Sequential(PatchConv(channels), PatchConv(channels))
        self.patch_head = nn.Conv2d(channels, planes * patch * patch, 1)
        self.pixel_head = nn.Conv2d(cin, planes, 3, 1, 1)

    def forward(self, cost, depth, image):
        x = torch.cat([cost + self.pe_in, depth, image], 1)
        y = self.blocks(self.embed(x))
        logits = F.pixel_shuffle(self.patch_head(y), self.patch) + self.pixel_head(x) + self.pe_out
        return torch.softmax(logits, 1)

    def zero_heads(self):
        """Start from uniform shares (training starts from the uniform cascade)."""
        for head in (self.patch_head, self.pixel_head):
            nn.init.zeros_(head.weight)
            nn.init.zeros_(head.bias)
        with torch.no_grad():
            self.pe_out.zero_()

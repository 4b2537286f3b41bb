"""Feature extraction: a 2D U-Net shared by all views, four output scales (H/8 ... H)."""

from __future__ import annotations

import torch
from torch import nn


def conv_bn_relu(cin, cout, k=3, stride=1):
    return nn.Sequential(nn.Conv2d(cin, cout, k, stride, k // 2, bias=False), nn.BatchNorm2d(cout), nn.ReLU(inplace=True))


def deconv_bn_relu(cin, cout):
    return nn.Sequential(nn.ConvTranspose2d(cin, cout, 3, 2, 1, output_padding=1, bias=False),
                         nn.BatchNorm2d(cout), nn.ReLU(inplace=True))


class FeatureNet(nn.Module):
    """U-Net: stride-2 encoder to H/8, transposed-conv decoder with concatenated skips.

    ``forward(images (N, 3, H, W))`` returns four maps ``(N, C_k, H/s_k, W/s_k)`` for the
    stages at s = 8, 4, 2, 1 with ``C_k = out_channels[k]``.
    """

    def __init__(self, out_channels=(64, 32, 16, 8), base=8):
        super().__init__()
        b = base
        w = [b, 2 * b, 4 * b, 8 * b]
        self.enc0 = nn.Sequential(conv_bn_relu(3, w[0]), conv_bn_relu(w[0], w[0]))
        self.enc1 = nn.Sequential(conv_bn_relu(w[0], w[1], stride=2), conv_bn_relu(w[1], w[1]))
        self.enc2 = nn.Sequential(conv_bn_relu(w[1], w[2], stride=2), conv_bn_relu(w[2], w[2]))
        self.enc3 = nn.Sequential(conv_bn_relu(w[2], w[3], stride=2), conv_bn_relu(w[3], w[3]))
        self.up2 = deconv_bn_relu(w[3], w[2])
        self.dec2 = conv_bn_relu(2 * w[2], w[2])
        self.up1 = deconv_bn_relu(w[2], w[1])
        self.dec1 = conv_bn_relu(2 * w[1], w[1])
        self.up0 = deconv_bn_relu(w[1], w[0])
        self.dec0 = conv_bn_relu(2 * w[0], w[0])
        self.heads = nn.ModuleList(nn.Conv2d(c_in, c_out, 1, bias=False)
                                   for c_in, c_out in zip((w[3], w[2], w[1], w[0]), out_channels))

    def forward(self, images: torch.Tensor):
        e0 = self.enc0(images)
        e1 = self.enc1(e0)
        e2 = self.enc2(e1)
        e3 = self.enc3(e2)
        d2 = self.dec2(torch.cat([self.up2(e3), e2], 1))
        d1 = self.dec1(torch.cat([self.up1(d2), e1], 1))
        d0 = self.dec0(torch.cat([self.up0(d1), e0], 1))
        return tuple(head(x) for head, x in zip(self.heads, (e3, d2, d1, d0)))

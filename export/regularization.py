"""Cost volume regularization (3D U-Net), depth regression, confidence and sample cost."""

from __future__ import annotations

import torch
import torch.nn.functional as F
from torch import nn


def conv3d_bn_relu(cin, cout, stride=1):
    return nn.Sequential(nn.Conv3d(cin, cout, 3, stride, 1, bias=False), nn.BatchNorm3d(cout), nn.ReLU(inplace=True))


def deconv3d_bn_relu(cin, cout):
    return nn.Sequential(nn.ConvTranspose3d(cin, cout, 3, 2, 1, output_padding=1, bias=False),
                         nn.BatchNorm3d(cout), nn.ReLU(inplace=True))


class CostRegNet(nn.Module):
    """3D U-Net: three stride-2 downsamplings, transposed-conv upsampling, additive skips.

    ``(B, C, D, h, w) -> (B, D, h, w)`` logits; D, h and w must be multiples of 8.
    """

    def __init__(self, cin, base=8):
        super().__init__()
        b = base
        self.conv0 = conv3d_bn_relu(cin, b)
        self.conv1 = conv3d_bn_relu(b, 2 * b, 2)
        self.conv2 = conv3d_bn_relu(2 * b, 2 * b)
        self.conv3 = conv3d_bn_relu(2 * b, 4 * b, 2)
        self.conv4 = conv3d_bn_relu(4 * b, 4 * b)
        self.conv5 = conv3d_bn_relu(4 * b, 8 * b, 2)
        self.conv6 = conv3d_bn_relu(8 * b, 8 * b)
        self.up7 = deconv3d_bn_relu(8 * b, 4 * b)
        self.up9 = deconv3d_bn_relu(4 * b, 2 * b)
        self.up11 = deconv3d_bn_relu(2 * b, b)
        self.prob = nn.Conv3d(b, 1, 3, 1, 1)

    def forward(self, x):
        c0 = self.conv0(x)
        c2 = self.conv2(self.conv1(c0))
        c4 = self.conv4(self.conv3(c2))
        x = self.conv6(self.conv5(c4))
        x = c4 + self.up7(x)
        x = c2 + self.up9(x)
        x = c0 + self.up11(x)
        return self.prob(x).squeeze(1)


def regress_depth(prob: torch.Tensor, hyp: torch.Tensor, window: int = 0) -> torch.Tensor:
    """Expected depth ``sum_j L_j P_j``: prob, hyp ``(B, D, h, w)`` -> ``(B, h, w)``.

    With ``window`` > 0 the expectation is over the planes within ``window`` of the most probable
    one, renormalised: where the probability is split between two distant surfaces (a wide first
    stage on real images), the full expectation lands between them, on neither. The peak holds at
    least ``1/D`` of the mass, so the renormalisation never divides by 0. Ties go to the nearest
    plane (as ONNX ArgMax); flat probabilities (a backdrop) so regress near the front of the
    range, where their low confidence keeps them out of fusion.
    """
    if window <= 0:
        return (prob * hyp).sum(1)
    d = prob.shape[1]
    index = torch.arange(d, device=prob.device).view(1, d, 1, 1)
    near = prob * ((index - prob.argmax(1, keepdim=True)).abs() <= window).to(prob.dtype)
    return (near * hyp).sum(1) / near.sum(1)


def photometric_confidence(prob: torch.Tensor, planes: int = 4) -> torch.Tensor:
    """Probability mass of the ``planes`` planes around the expected plane index.

    As in cascade MVS networks: the window ``[i - 1, i + planes - 2]`` around
    ``i = floor(sum_j j P_j)``, also where depth is regressed over a window around the peak
    (:func:`regress_depth`): mass split between surfaces then reads as low confidence, which ranks
    error better (the two held-out HoloLens sets, real7 step 500: sparsification 0.62 and 0.56,
    centred on the peak 0.64 and 0.58).
    prob ``(B, D, h, w)`` -> ``(B, h, w)``.
    """
    d = prob.shape[1]
    before = 1 if planes > 1 else 0
    padded = F.pad(prob.unsqueeze(1), (0, 0, 0, 0, before, planes - 1 - before))
    window = F.avg_pool3d(padded, (planes, 1, 1), stride=1).squeeze(1) * planes  # (B, D, h, w)
    index = torch.arange(d, dtype=prob.dtype, device=prob.device).view(1, d, 1, 1)
    expected = torch.floor((prob * index).sum(1, keepdim=True)).clamp(0, d - 1).long()
    return torch.gather(window, 1, expected).squeeze(1)


def sample_cost(prob: torch.Tensor, hyp: torch.Tensor, depth: torch.Tensor, spacing: torch.Tensor) -> torch.Tensor:
    """SampleNet's input dS: softmax over planes of ``sqrt((L_j - L^)^2 P_j)``.

    The spread is measured in units of the stage's nominal plane spacing ``spacing``
    (``R_k (d_max - d_min) / D_k``, shape ``(B,)``) rather than in scene units, so dS means the
    same in millimetre and metre scenes. prob, hyp ``(B, D, h, w)``, depth ``(B, h, w)`` ->
    ``(B, D, h, w)``.
    """
    offset = (hyp - depth.unsqueeze(1)) / spacing.view(-1, 1, 1, 1)
    spread = torch.sqrt(offset * offset * prob + 1e-12)
    return torch.softmax(spread, 1)

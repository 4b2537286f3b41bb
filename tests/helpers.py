"""Shared synthetic fixtures for the tests: cameras with asymmetric intrinsics, scene writers."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np

from supermvs_deploy.scene import Camera, write_cam, write_image, write_pair

SHARED = Path(__file__).resolve().parents[1].parent / "shared"
HOLOLENS = SHARED / "data" / "hololens-000"


def rotation(axis_angle) -> np.ndarray:
    """Rodrigues: a 3x3 rotation from an axis-angle vector."""
    import cv2

    return cv2.Rodrigues(np.asarray(axis_angle, dtype=np.float64))[0]


def asym_camera(height=48, width=64, axis_angle=(0.1, -0.2, 0.05), t=(0.3, -0.1, 2.0),
                depth_min=0.5, depth_max=5.0) -> Camera:
    """A camera whose fx != fy and principal point sits off centre, so a swapped axis fails."""
    e = np.eye(4)
    e[:3, :3] = rotation(axis_angle)
    e[:3, 3] = t
    k = np.array([[1.1 * width, 0.0, 0.43 * width], [0.0, 0.93 * width, 0.58 * height], [0.0, 0.0, 1.0]])
    return Camera(extrinsic=e, intrinsic=k, depth_min=depth_min, depth_max=depth_max, depth_num=64)


def write_tiny_scene(root, n_views=3, height=48, width=64, seed=0) -> Path:
    """A small valid MVSNet-layout scene of random images (for reader and error-path tests)."""
    root = Path(root)
    rng = np.random.default_rng(seed)
    pairs = {}
    for i in range(n_views):
        cam = asym_camera(height, width, axis_angle=(0.1, -0.2 + 0.05 * i, 0.05), t=(0.3 + 0.1 * i, -0.1, 2.0))
        write_cam(root / "cams" / f"{i:08d}_cam.txt", cam)
        write_image(root / "images" / f"{i:08d}.png", rng.random((height, width, 3)))
        pairs[i] = [(j, float(10 - abs(i - j))) for j in range(n_views) if j != i]
    write_pair(root / "pair.txt", pairs)
    return root


def cli_without_torch(*args) -> subprocess.CompletedProcess:
    """Run ``supermvs ARGS`` in a fresh interpreter where ``import torch`` fails."""
    code = ("import sys; sys.modules['torch'] = None\n"
            "from supermvs_cli.main import cli\n"
            f"cli({[str(a) for a in args]!r})\n")
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)

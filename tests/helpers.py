"""Shared synthetic fixtures for the tests: cameras with asymmetric intrinsics, scene writers."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np

from supermvs_deploy.scene import Camera, write_cam, write_image, write_pair

SHARED = Path(__file__).resolve().parents[1].parent / "shared"
HOLOLENS = SHARED / "data" / "hololens-000"
DTU_SCAN = SHARED / "data" / "train" / "dtu-scan106"   # a real DTU scan: 64 views of an object on a table
# For an export whose own parity checks are not what a test is about: one small shape, not the
# exporter's two (9 s less an export here; `onnx_export.CHECK_SHAPES`).
ONE_CHECK_SHAPE = ((128, 128, 2),)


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


def write_masks(folder, masks: dict) -> Path:
    """Object masks ``folder/NAME.png`` (0 or 255) from ``{NAME: (H, W) bool}``; returns ``folder``."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    for name, mask in masks.items():
        write_image(folder / f"{name}.png", np.asarray(mask, bool).astype(np.uint8) * 255)
    return folder


def cli_without(module, *args) -> subprocess.CompletedProcess:
    """Run ``supermvs ARGS`` in a fresh interpreter where ``import MODULE`` fails."""
    code = (f"import sys; sys.modules[{module!r}] = None\n"
            "from supermvs_cli.main import cli\n"
            f"cli({[str(a) for a in args]!r})\n")
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)


def cli_without_torch(*args) -> subprocess.CompletedProcess:
    return cli_without("torch", *args)


def surface_points(scene, step=6) -> np.ndarray:
    """World points (P, 3) on a synthetic scene's surface: every ``step``-th pixel of each view's exact depth."""
    from supermvs_deploy.formats import read_pfm
    from supermvs_deploy.geometry import depth_to_points

    pts = []
    for vid, view in scene.views.items():
        depth = read_pfm(scene.root / "depth_gt" / f"{vid:08d}.pfm")
        world = depth_to_points(depth, view.camera.intrinsic, view.camera.extrinsic)[::step, ::step]
        pts.append(world[depth[::step, ::step] > 0])
    return np.concatenate(pts)


def pycolmap_model(cams, names, points, sizes, model="PINHOLE", extra=()):
    """A ``pycolmap.Reconstruction`` built by the package itself from our cameras (list of
    :class:`Camera`), image names, world points (P, 3) and image sizes [(h, w)], one COLMAP camera
    per view. ``model`` and its ``extra`` (distortion) parameters follow COLMAP; each point is
    observed wherever it projects in front of a camera and inside its image, at the pixel COLMAP's
    own projection gives (its pixel centres sit at +0.5)."""
    import pycolmap

    rec = pycolmap.Reconstruction()
    tracks = {}
    for i, (cam, name, (h, w)) in enumerate(zip(cams, names, sizes), 1):
        k = cam.intrinsic
        focal = [k[0, 0]] if model.startswith("SIMPLE") or model == "RADIAL" else [k[0, 0], k[1, 1]]
        ccam = pycolmap.Camera(model=model, width=w, height=h, camera_id=i,
                               params=[*focal, k[0, 2] + 0.5, k[1, 2] + 0.5, *extra])
        rec.add_camera_with_trivial_rig(ccam)
        pose = pycolmap.Rigid3d(cam.extrinsic[:3])
        xy = [ccam.img_from_cam(pose * p) if (pose * p)[2] > 0 else None for p in points]
        seen = [j for j, q in enumerate(xy) if q is not None and 0 <= q[0] < w and 0 <= q[1] < h]
        image = pycolmap.Image(name=name, camera_id=i, image_id=i,
                               points2D=pycolmap.Point2DList([pycolmap.Point2D(xy[j]) for j in seen]))
        rec.add_image_with_trivial_frame(image, pose)
        for idx, j in enumerate(seen):
            tracks.setdefault(j, []).append(pycolmap.TrackElement(i, idx))
    for j, xyz in enumerate(points):
        if len(tracks.get(j, [])) >= 2:
            rec.add_point3D(np.asarray(xyz, float), pycolmap.Track(tracks[j]), np.array([j % 256, 7, 9], np.uint8))
    return rec

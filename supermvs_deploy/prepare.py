"""Preparation: network inputs from views and cameras (host side, numpy).

Conventions: world-to-camera extrinsics; pixel centres at integer coordinates; depth as
camera z. Images are resized (cv2 area/linear, centre-exact: ``Camera.scaled``) and
cropped to multiples of 64, never beyond a maximum size. Per-stage intrinsics follow the
network's stride-2 features, whose pixel ``i`` sits on input pixel ``2 i``: ``K_s =
diag(1/s, 1/s, 1) K`` for a stage at ``H / s``. Relative projections and inverse
intrinsics are computed here so the graphs need no matrix inverse.
"""

from __future__ import annotations

import numpy as np

from .config import STAGE_SCALES
from .errors import OptionsError
from .geometry import relative_projection
from .scene import Camera

MULTIPLE = 64


def check_network_size(height: int, width: int):
    """The network needs H and W to be positive multiples of 64 (six 2x downsamplings to its coarsest volume)."""
    if height <= 0 or width <= 0 or height % MULTIPLE or width % MULTIPLE:
        raise OptionsError(f"size: {height}x{width}: both sides must be positive multiples of {MULTIPLE}")


def stage_intrinsics(intrinsic: np.ndarray, scale: int) -> np.ndarray:
    """Intrinsics at a stage of resolution ``H / scale`` (feature pixel i on image pixel scale*i)."""
    k = np.array(intrinsic, dtype=np.float64)
    k[:2] /= scale
    return k


def stage_projections(ref: Camera, sources: list[Camera], scales=STAGE_SCALES) -> tuple[np.ndarray, np.ndarray]:
    """Per-stage relative projections ``(S, V-1, 4, 4)`` and reference inverse intrinsics ``(S, 3, 3)``.

    ``proj[s, i]`` maps reference-camera points at stage ``s`` to source ``i``'s pixels
    at the same stage (see :func:`relative_projection`).
    """
    proj = np.empty((len(scales), len(sources), 4, 4))
    kinv = np.empty((len(scales), 3, 3))
    for s, scale in enumerate(scales):
        kinv[s] = np.linalg.inv(stage_intrinsics(ref.intrinsic, scale))
        for i, src in enumerate(sources):
            proj[s, i] = relative_projection(ref.extrinsic, stage_intrinsics(src.intrinsic, scale), src.extrinsic)
    return proj.astype(np.float32), kinv.astype(np.float32)


def network_size(height: int, width: int, max_size: tuple[int, int] | None = None) -> tuple[int, int]:
    """The processed size of an image: multiples of 64, never upscaled, within ``max_size``, covered by
    one uniform scale that crops under 64 of its pixels from either side's length.

    Of each side's floor (the image scaled to ``max_size``, floored to 64) and the multiple above
    it, the largest pair that holds: the floors alone could lose a whole 64-pixel band (COLMAP's
    undistorted 238x318 photos at most 192x256 gave 128x256), where a slightly larger scale
    covers 192x256 and crops half a pixel.
    """
    lim_h, lim_w = (height, width) if max_size is None else (min(height, max_size[0]), min(width, max_size[1]))
    s = min(lim_h / height, lim_w / width)
    base_h = int(height * s + 1e-6) // MULTIPLE * MULTIPLE
    base_w = int(width * s + 1e-6) // MULTIPLE * MULTIPLE
    best, best_key = None, None
    for th in (base_h, base_h + MULTIPLE):
        for tw in (base_w, base_w + MULTIPLE):
            if not (0 < th <= lim_h and 0 < tw <= lim_w):
                continue
            cover = max(th / height, tw / width)
            crop_h, crop_w = height * cover - th, width * cover - tw
            if crop_h >= MULTIPLE - 1e-6 or crop_w >= MULTIPLE - 1e-6:
                continue
            key = (th * tw, -(crop_h + crop_w))
            if best_key is None or key > best_key:
                best, best_key = (th, tw), key
    if best is None:
        raise OptionsError(f"size: a {height}x{width} image (max size {max_size}) leaves less than "
                           f"{MULTIPLE} pixels on a side")
    return best


def prepare_view(image: np.ndarray, cam: Camera, size: tuple[int, int], nearest: bool = False):
    """Resize ``image`` ``(h, w, C)`` or ``(h, w)`` uniformly to cover ``size`` and centre-crop to it.

    Returns the ``(H, W, ...)`` float32 image and the camera with its intrinsics scaled and
    shifted to match (exact at pixel centres, see ``Camera.scaled``). ``nearest`` resamples
    without mixing values (depth maps, masks), pixel centres aligned as the camera's are (OpenCV's
    ``INTER_NEAREST`` takes ``floor(x / s)``, up to half a source pixel towards the top left).
    """
    import cv2

    th, tw = size
    h, w = image.shape[:2]
    (rh, rw), (top, left) = _resize_and_crop(h, w, size)
    if (rh, rw) != (h, w):
        interp = cv2.INTER_NEAREST_EXACT if nearest else cv2.INTER_AREA if max(th / h, tw / w) < 1 else cv2.INTER_LINEAR
        image = cv2.resize(image, (rw, rh), interpolation=interp)
    if top or left or (rh, rw) != (th, tw):
        image = image[top: top + th, left: left + tw]
    return np.ascontiguousarray(image, dtype=np.float32), prepared_camera(cam, (h, w), size)


def _resize_and_crop(h: int, w: int, size: tuple[int, int]):
    """The resized size ``(rh, rw)`` covering ``size`` and the crop's ``(top, left)`` (see :func:`prepare_view`)."""
    th, tw = size
    s = max(th / h, tw / w)
    rh, rw = max(th, int(np.ceil(h * s - 1e-6))), max(tw, int(np.ceil(w * s - 1e-6)))
    return (rh, rw), ((rh - th) // 2, (rw - tw) // 2)


def prepared_camera(cam: Camera, image_size: tuple[int, int], size: tuple[int, int]) -> Camera:
    """The camera of an ``image_size`` ``(h, w)`` image after :func:`prepare_view` to ``size``."""
    h, w = image_size
    (rh, rw), (top, left) = _resize_and_crop(h, w, size)
    if (rh, rw) != (h, w):
        cam = cam.scaled(rw / w, rh / h)
    if top or left:
        cam = cam.cropped(left, top)
    return cam


def synthetic_rig(views: int, height: int, width: int, seed: int = 0):
    """Chain inputs on a synthetic rig: smooth random images and fronto-parallel cameras with
    sideways baselines, depth range [1, 10]. For calibration, export checks and benchmarks.

    Returns images ``(N, 3, H, W)`` float32, proj ``(4, N-1, 4, 4)``, kinv ``(4, 3, 3)`` and
    depth_range ``(2,)``.
    """
    import cv2

    rng = np.random.default_rng(seed)
    low = rng.random((views, max(height // 8, 1), max(width // 8, 1), 3), dtype=np.float32)
    images = np.stack([cv2.resize(x, (width, height), interpolation=cv2.INTER_LINEAR) for x in low])
    k = np.array([[1.2 * width, 0, width / 2], [0, 1.2 * width, height / 2], [0, 0, 1.0]])
    cams = []
    for i in range(views):
        e = np.eye(4)
        e[0, 3] = -0.1 * i
        cams.append(Camera(extrinsic=e, intrinsic=k, depth_min=1.0, depth_max=10.0))
    proj, kinv = stage_projections(cams[0], cams[1:])
    return (np.ascontiguousarray(images.transpose(0, 3, 1, 2)), proj, kinv, np.array([1.0, 10.0], np.float32))

"""COLMAP's file formats in numpy and struct (no pycolmap): sparse models and dense maps.

Sparse models are COLMAP's ``cameras``, ``images`` and ``points3D`` files, binary (``.bin``) or
text (``.txt``), in COLMAP's own layouts. The ``rigs`` and ``frames`` files of COLMAP 3.12+ are
not needed: ``images`` still holds each image's own pose. Dense maps
(``stereo/depth_maps/NAME.geometric.bin``, ``stereo/normal_maps/...``) are an ASCII header
``W&H&C&`` then little-endian float32, channel planes one after another, each row-major.

Readers check what they read: a truncated file, a count that runs past the end, a non-finite
value, an image that refers to a missing camera or a point observed by a missing image or
keypoint raise :class:`SceneError` (or :class:`FormatError`) naming the file and the fault.

Conventions. ``Image.cam_from_world`` (quaternion ``qw qx qy qz``, Hamilton, and translation)
is world-to-camera like our extrinsics. COLMAP puts the centre of the top-left pixel at
(0.5, 0.5) while we put it at (0, 0): a COLMAP principal point ``(cx, cy)`` is
``(cx - 0.5, cy - 0.5)`` here, as is every 2D observation (and back on writing). COLMAP's
scale is arbitrary: nothing here assumes a unit.
"""

from __future__ import annotations

import re
import struct
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .errors import FormatError, SceneError
from .formats import atomic_path, read_file, read_text, write_bytes_atomic, write_text_atomic

# model id -> (name, number of parameters), as in COLMAP's sensor/models.h
CAMERA_MODELS = {
    0: ("SIMPLE_PINHOLE", 3), 1: ("PINHOLE", 4), 2: ("SIMPLE_RADIAL", 4), 3: ("RADIAL", 5),
    4: ("OPENCV", 8), 5: ("OPENCV_FISHEYE", 8), 6: ("FULL_OPENCV", 12), 7: ("FOV", 5),
    8: ("SIMPLE_RADIAL_FISHEYE", 4), 9: ("RADIAL_FISHEYE", 5), 10: ("THIN_PRISM_FISHEYE", 12),
    11: ("RAD_TAN_THIN_PRISM_FISHEYE", 16), 12: ("SIMPLE_DIVISION", 4), 13: ("DIVISION", 5),
    14: ("SIMPLE_FISHEYE", 3), 15: ("FISHEYE", 4), 16: ("EUCM", 6), 17: ("EQUIRECTANGULAR", 2),
}
MODEL_IDS = {name: (mid, n) for mid, (name, n) in CAMERA_MODELS.items()}
# Perspective models that are a pinhole when their distortion parameters are all zero:
# name -> (index of fx, index of fy, index of cx, index of cy)
_PINHOLE_LIKE = {"SIMPLE_PINHOLE": (0, 0, 1, 2), "PINHOLE": (0, 1, 2, 3), "SIMPLE_RADIAL": (0, 0, 1, 2),
                 "RADIAL": (0, 0, 1, 2), "OPENCV": (0, 1, 2, 3), "FULL_OPENCV": (0, 1, 2, 3)}
INVALID_POINT3D = -1  # COLMAP writes 2**64 - 1 in binary files
_U64_MAX = 2**64 - 1
MODEL_FILES = ("cameras", "images", "points3D")


@dataclass
class ColmapCamera:
    """One COLMAP camera: model name, image size and parameters ``(P,)`` in COLMAP's pixel convention."""

    id: int
    model: str
    width: int
    height: int
    params: np.ndarray

    def intrinsic(self, offset: float = 0.5) -> np.ndarray | None:
        """Our 3x3 intrinsic (top-left pixel centre at (0, 0)), or None where the camera has lens distortion.
        ``offset``: where the model puts our pixel centres (0.5 for SfM's models, 0 for the dense
        workspaces COLMAP's MVS reads, as :mod:`~supermvs_deploy.colmap_export` writes them)."""
        idx = _PINHOLE_LIKE.get(self.model)
        if idx is None:
            return None
        used = set(idx)
        if any(self.params[i] != 0 for i in range(len(self.params)) if i not in used):
            return None
        fx, fy, cx, cy = (float(self.params[i]) for i in idx)
        return np.array([[fx, 0.0, cx - offset], [0.0, fy, cy - offset], [0.0, 0.0, 1.0]])


def pinhole_camera(camera_id: int, intrinsic: np.ndarray, width: int, height: int, offset: float = 0.5) -> ColmapCamera:
    """A COLMAP ``PINHOLE`` camera from our intrinsic (3, 3); skew, which that model lacks, is dropped.

    ``offset`` is where the model's reader puts our pixel centres: 0.5 for COLMAP's SfM, 0 for its
    MVS code (see :mod:`supermvs_deploy.colmap_export`).
    """
    k = np.asarray(intrinsic, dtype=np.float64)
    return ColmapCamera(camera_id, "PINHOLE", int(width), int(height),
                        np.array([k[0, 0], k[1, 1], k[0, 2] + offset, k[1, 2] + offset]))


@dataclass
class ColmapImage:
    """One registered image: pose ``qvec`` (4,) ``w x y z`` and ``tvec`` (3,) (world-to-camera), its
    keypoints ``xys`` (N, 2) in COLMAP's pixel convention and their 3D point ids ``point3d_ids`` (N,)
    (-1 where none)."""

    id: int
    qvec: np.ndarray
    tvec: np.ndarray
    camera_id: int
    name: str
    xys: np.ndarray = field(default_factory=lambda: np.zeros((0, 2)))
    point3d_ids: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int64))

    @property
    def extrinsic(self) -> np.ndarray:
        """The 4x4 world-to-camera matrix."""
        e = np.eye(4)
        e[:3, :3] = quaternion_to_rotation(self.qvec)
        e[:3, 3] = self.tvec
        return e


@dataclass
class ColmapPoints:
    """The 3D points as arrays: ``ids`` (P,), ``xyz`` (P, 3), ``rgb`` (P, 3) uint8, ``error`` (P,), and
    their tracks flattened: point ``i`` is seen in ``track_image[track_start[i]:track_start[i + 1]]``
    at keypoint ``track_point2d[...]`` (``track_start`` is (P + 1,))."""

    ids: np.ndarray
    xyz: np.ndarray
    rgb: np.ndarray
    error: np.ndarray
    track_start: np.ndarray
    track_image: np.ndarray
    track_point2d: np.ndarray

    @classmethod
    def empty(cls) -> "ColmapPoints":
        return cls(np.zeros(0, np.int64), np.zeros((0, 3)), np.zeros((0, 3), np.uint8), np.zeros(0),
                   np.zeros(1, np.int64), np.zeros(0, np.int64), np.zeros(0, np.int64))

    def __len__(self) -> int:
        return len(self.ids)

    @property
    def track_point(self) -> np.ndarray:
        """For each track element (T,), the index (not id) of its point."""
        return np.repeat(np.arange(len(self.ids)), np.diff(self.track_start))


@dataclass
class ColmapModel:
    cameras: dict[int, ColmapCamera]
    images: dict[int, ColmapImage]
    points: ColmapPoints
    path: Path | None = None


def quaternion_to_rotation(q) -> np.ndarray:
    """A unit quaternion ``(4,)`` ``w x y z`` (normalised here) to a 3x3 rotation."""
    w, x, y, z = np.asarray(q, dtype=np.float64) / np.linalg.norm(q)
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
    ])


def rotation_to_quaternion(r) -> np.ndarray:
    """A 3x3 rotation to its quaternion ``(4,)`` ``w x y z`` with ``w >= 0``."""
    r = np.asarray(r, dtype=np.float64)
    # The eigenvector of largest eigenvalue of this symmetric matrix (Bar-Itzhack) is stable for any angle.
    k = np.array([
        [r[0, 0] - r[1, 1] - r[2, 2], r[1, 0] + r[0, 1], r[2, 0] + r[0, 2], r[2, 1] - r[1, 2]],
        [r[1, 0] + r[0, 1], r[1, 1] - r[0, 0] - r[2, 2], r[2, 1] + r[1, 2], r[0, 2] - r[2, 0]],
        [r[2, 0] + r[0, 2], r[2, 1] + r[1, 2], r[2, 2] - r[0, 0] - r[1, 1], r[1, 0] - r[0, 1]],
        [r[2, 1] - r[1, 2], r[0, 2] - r[2, 0], r[1, 0] - r[0, 1], r[0, 0] + r[1, 1] + r[2, 2]],
    ]) / 3.0
    vals, vecs = np.linalg.eigh(k)
    x, y, z, w = vecs[:, np.argmax(vals)]
    q = np.array([w, x, y, z])
    return q if w >= 0 else -q


# ---------------------------------------------------------------- finding models

def model_files(folder) -> dict[str, Path] | None:
    """The three model files of ``folder`` (binary preferred, as COLMAP does), or None when it holds no model.

    A folder with some of the files of one kind but not all raises :class:`SceneError` naming the missing one.
    """
    folder = Path(folder)
    for ext in (".bin", ".txt"):
        paths = {name: folder / f"{name}{ext}" for name in MODEL_FILES}
        present = [p.is_file() for p in paths.values()]
        if all(present):
            return paths
        if any(present):
            missing = next(p for p, ok in zip(paths.values(), present) if not ok)
            raise SceneError(missing, "missing model file (a COLMAP model has cameras, images and points3D)")
    return None


# ---------------------------------------------------------------- binary

class _Bytes:
    """A cursor over a file's bytes whose reads fail with the file's name when they run past the end."""

    def __init__(self, path: Path):
        self.path = path
        self.data = read_file(path)
        self.pos = 0

    def take(self, fmt: str, what: str) -> tuple:
        size = struct.calcsize(fmt)
        if self.pos + size > len(self.data):
            raise FormatError(self.path, f"truncated: ends inside {what} (byte {len(self.data)})")
        out = struct.unpack_from(fmt, self.data, self.pos)
        self.pos += size
        return out

    def array(self, dtype, count: int, what: str) -> np.ndarray:
        dtype = np.dtype(dtype)
        if count < 0 or self.pos + dtype.itemsize * count > len(self.data):
            raise FormatError(self.path, f"truncated: {what} needs {count} records past byte {len(self.data)}")
        out = np.frombuffer(self.data, dtype=dtype, count=count, offset=self.pos)
        self.pos += dtype.itemsize * count
        return out

    def name(self, what: str) -> str:
        end = self.data.find(b"\0", self.pos)
        if end < 0:
            raise FormatError(self.path, f"truncated: ends inside {what}")
        raw = self.data[self.pos:end]
        self.pos = end + 1
        try:
            return raw.decode("utf-8")
        except UnicodeDecodeError:
            raise FormatError(self.path, f"{what} is not UTF-8 text") from None

    def done(self):
        if self.pos != len(self.data):
            raise FormatError(self.path, f"{len(self.data) - self.pos} unexpected bytes after the last record")


def _finite(path, values, what):
    if not np.all(np.isfinite(values)):
        raise FormatError(path, f"{what}: NaN or infinite value")


def _read_cameras_bin(path: Path) -> dict[int, ColmapCamera]:
    b = _Bytes(path)
    (n,) = b.take("<Q", "the camera count")
    cams = {}
    for i in range(n):
        cid, mid, w, h = b.take("<IiQQ", f"camera {i + 1} of {n}")
        if mid not in CAMERA_MODELS:
            raise FormatError(path, f"camera {cid}: unknown camera model id {mid}")
        name, count = CAMERA_MODELS[mid]
        params = b.array("<f8", count, f"camera {cid}'s parameters").astype(np.float64)
        cams[cid] = _camera(path, cid, name, w, h, params, cams)
    b.done()
    return cams


def _camera(path, cid, name, w, h, params, cams) -> ColmapCamera:
    if cid in cams:
        raise FormatError(path, f"camera id {cid} listed twice")
    _check_id(path, "camera", cid)
    if not (0 < w < 2**31 and 0 < h < 2**31):
        raise FormatError(path, f"camera {cid}: bad image size {w}x{h}")
    _finite(path, params, f"camera {cid}")
    if name in _PINHOLE_LIKE and not all(params[i] > 0 for i in _PINHOLE_LIKE[name][:2]):
        raise FormatError(path, f"camera {cid}: focal length must be positive, found "
                                f"{', '.join(f'{params[i]:g}' for i in sorted(set(_PINHOLE_LIKE[name][:2])))}")
    return ColmapCamera(int(cid), name, int(w), int(h), params)


_POINT2D = np.dtype([("x", "<f8"), ("y", "<f8"), ("id", "<u8")])


def _point_ids(raw: np.ndarray) -> np.ndarray:
    """uint64 point ids with COLMAP's 2**64 - 1 for "none" as int64 with -1."""
    ids = raw.astype(np.int64)  # wraps 2**64 - 1 to -1
    return np.where(raw == np.uint64(_U64_MAX), INVALID_POINT3D, ids)


def _read_images_bin(path: Path) -> dict[int, ColmapImage]:
    b = _Bytes(path)
    (n,) = b.take("<Q", "the image count")
    images = {}
    for i in range(n):
        rec = b.take("<I7dI", f"image {i + 1} of {n}")
        iid = rec[0]
        name = b.name(f"image {iid}'s name")
        (m,) = b.take("<Q", f"image {iid}'s keypoint count")
        pts = b.array(_POINT2D, m, f"image {iid}'s keypoints")
        images[iid] = _image(path, iid, rec[1:5], rec[5:8], rec[8], name,
                             np.stack([pts["x"], pts["y"]], 1), _point_ids(pts["id"]), images)
    b.done()
    return images


def _check_id(path, what: str, value: int):
    """COLMAP's camera and image ids are unsigned 32-bit (a text model can hold any number)."""
    if not 0 <= value < 2**32:
        raise FormatError(path, f"{what} id {value} outside COLMAP's 0..{2**32 - 1}")


def _image(path, iid, q, t, cid, name, xys, pids, images) -> ColmapImage:
    if iid in images:
        raise FormatError(path, f"image id {iid} listed twice")
    _check_id(path, "image", iid)
    _check_id(path, "camera", cid)
    q, t = np.asarray(q, np.float64), np.asarray(t, np.float64)
    _finite(path, np.concatenate([q, t]), f"image {iid} ({name}) pose")
    _finite(path, xys, f"image {iid} ({name}) keypoints")
    with np.errstate(over="ignore"):  # a finite 1e200 overflows to a norm of inf: refused all the same
        norm = float(np.linalg.norm(q))
    if not 0.5 < norm < 2.0:  # a unit quaternion, give or take rounding in text files
        raise FormatError(path, f"image {iid} ({name}): rotation quaternion of norm {norm:g}")
    check_image_name(path, name, f"image {iid}")
    return ColmapImage(int(iid), q, t, int(cid), name, xys.astype(np.float64), pids.astype(np.int64))


_POINT3D = np.dtype([("id", "<u8"), ("xyz", "<f8", 3), ("rgb", "u1", 3), ("error", "<f8"), ("n", "<u8")])


def _read_points_bin(path: Path) -> ColmapPoints:
    b = _Bytes(path)
    (n,) = b.take("<Q", "the point count")
    heads, starts, tracks = [], [], []
    for i in range(n):
        head = b.array(_POINT3D, 1, f"point {i + 1} of {n}")
        heads.append(head)
        tracks.append(b.array("<u4", 2 * int(head["n"][0]), f"point {int(head['id'][0])}'s track"))
        starts.append(len(tracks[-1]) // 2)
    b.done()
    if not heads:
        return ColmapPoints.empty()
    head = np.concatenate(heads)
    track = np.concatenate(tracks).reshape(-1, 2).astype(np.int64)
    return ColmapPoints(ids=head["id"].astype(np.int64), xyz=head["xyz"].astype(np.float64), rgb=head["rgb"].copy(),
                        error=head["error"].astype(np.float64), track_start=np.concatenate([[0], np.cumsum(starts)]),
                        track_image=track[:, 0], track_point2d=track[:, 1])


# ---------------------------------------------------------------- text

def _text_lines(path: Path) -> list[tuple[int, str]]:
    """(line number, line) pairs of a text model file, comments and blank lines kept (images.txt needs them)."""
    try:
        text = read_text(path, "utf-8-sig")  # a BOM, as Windows editors write, is no text
    except UnicodeDecodeError:
        raise FormatError(path, "not UTF-8 text") from None
    except OSError as exc:
        raise FormatError(path, f"cannot read: {exc.strerror or exc}") from None
    return list(enumerate(text.splitlines(), 1))


def _records(lines):
    return [(i, ln.strip()) for i, ln in lines if ln.strip() and not ln.lstrip().startswith("#")]


def _parse(path, lineno, tokens, kinds, what):
    try:
        return [k(t) for k, t in zip(kinds, tokens)]
    except (ValueError, OverflowError):
        raise FormatError(path, f"line {lineno}: bad {what}: {' '.join(tokens)[:80]!r}") from None


def _read_cameras_txt(path: Path) -> dict[int, ColmapCamera]:
    cams = {}
    for lineno, line in _records(_text_lines(path)):
        tok = line.split()
        if len(tok) < 4 or tok[1] not in MODEL_IDS:
            raise FormatError(path, f"line {lineno}: expected 'CAMERA_ID MODEL WIDTH HEIGHT PARAMS...', found {line[:80]!r}")
        count = MODEL_IDS[tok[1]][1]
        if len(tok) != 4 + count:
            raise FormatError(path, f"line {lineno}: {tok[1]} has {count} parameters, found {len(tok) - 4}")
        cid, w, h = _parse(path, lineno, [tok[0], tok[2], tok[3]], (int, int, int), "camera id or image size")
        params = np.array(_parse(path, lineno, tok[4:], [float] * count, "camera parameters"))
        cams[cid] = _camera(path, cid, tok[1], w, h, params, cams)
    return cams


def _read_images_txt(path: Path) -> dict[int, ColmapImage]:
    lines = _text_lines(path)
    images = {}
    pos = 0
    while pos < len(lines):
        lineno, line = lines[pos]
        pos += 1
        if not line.strip() or line.lstrip().startswith("#"):
            continue
        tok = line.split(maxsplit=9)
        if len(tok) < 10:
            raise FormatError(path, f"line {lineno}: expected 'IMAGE_ID QW QX QY QZ TX TY TZ CAMERA_ID NAME', "
                                    f"found {line.strip()[:80]!r}")
        vals = _parse(path, lineno, tok[:9], [int] + [float] * 7 + [int], "image record")
        name = tok[9].strip()
        # The keypoint line always follows its image line, even when it is empty.
        pts_line = lines[pos][1] if pos < len(lines) else ""
        pts_no = lines[pos][0] if pos < len(lines) else lineno + 1
        pos += 1
        ptok = pts_line.split()
        if len(ptok) % 3:
            raise FormatError(path, f"line {pts_no}: keypoints come in 'X Y POINT3D_ID' triples, found {len(ptok)} numbers")
        try:
            arr = np.array(ptok, dtype=np.float64).reshape(-1, 3)
        except ValueError:
            raise FormatError(path, f"line {pts_no}: bad keypoint list of image {vals[0]}") from None
        pids = arr[:, 2]
        if np.any(pids != np.round(pids)) or np.any(pids < -1):
            raise FormatError(path, f"line {pts_no}: bad 3D point id in the keypoints of image {vals[0]}")
        images[vals[0]] = _image(path, vals[0], vals[1:5], vals[5:8], vals[8], name, arr[:, :2],
                                 pids.astype(np.int64), images)
    return images


def _read_points_txt(path: Path) -> ColmapPoints:
    ids, xyz, rgb, err, starts, track = [], [], [], [], [0], []
    for lineno, line in _records(_text_lines(path)):
        tok = line.split()
        if len(tok) < 8 or (len(tok) - 8) % 2:
            raise FormatError(path, f"line {lineno}: expected 'POINT3D_ID X Y Z R G B ERROR (IMAGE_ID POINT2D_IDX)...'")
        vals = _parse(path, lineno, tok[:8], [int, float, float, float, int, int, int, float], "point record")
        if not all(0 <= c <= 255 for c in vals[4:7]):
            raise FormatError(path, f"line {lineno}: colour out of 0..255")
        t = _parse(path, lineno, tok[8:], [int] * (len(tok) - 8), "track")
        ids.append(vals[0])
        xyz.append(vals[1:4])
        rgb.append(vals[4:7])
        err.append(vals[7])
        track += t
        starts.append(starts[-1] + len(t) // 2)
    if not ids:
        return ColmapPoints.empty()
    try:
        track = np.array(track, dtype=np.int64).reshape(-1, 2)
        ids = np.array(ids, np.int64)
    except OverflowError:  # found by fuzzing: ids beyond 64 bits
        raise FormatError(path, "a point or track id does not fit in 64 bits") from None
    return ColmapPoints(ids=ids, xyz=np.array(xyz, np.float64), rgb=np.array(rgb, np.uint8),
                        error=np.array(err, np.float64), track_start=np.array(starts, np.int64),
                        track_image=track[:, 0], track_point2d=track[:, 1])


# ---------------------------------------------------------------- the model

def check_image_name(path, name: str, what: str):
    """Refuse (:class:`FormatError` naming ``path``) an image name that is not a relative path inside
    the images folder: empty, absolute (``/`` or ``\\`` first) or with a ``..`` part. Readers join it to
    that folder and writers (the importer's masks, the exporter's workspace) to theirs, so such a name
    would read or overwrite files elsewhere. Subfolders (``cam1/0001.jpg``) are COLMAP's own and
    allowed; a line break is not (a text model would break)."""
    parts = name.replace("\\", "/").split("/")
    if not name or parts[0] == "" or ".." in parts or "\0" in name:
        raise FormatError(path, f"{what}: name {name!r} is not a relative path inside the images folder")
    if len(name.splitlines()) != 1:  # images.txt holds a name a line (as splitlines cuts them): it would break
        raise FormatError(path, f"{what}: name {name!r} holds a line break")


def image_count(folder) -> int:
    """How many images the model in ``folder`` registers: a binary ``images.bin``'s first 8 bytes
    (a mapper's numbered models are compared so, without reading their points), else the model read."""
    paths = model_files(folder)
    if paths is not None and paths["images"].suffix == ".bin":
        head = read_file(paths["images"], 8)
        if len(head) < 8:
            raise FormatError(paths["images"], "truncated: ends inside the image count")
        return struct.unpack("<Q", head)[0]
    return len(read_model(folder).images)


def read_model(folder) -> ColmapModel:
    """Read a sparse model folder (binary or text) and check that its three files agree."""
    folder = Path(folder)
    paths = model_files(folder)
    if paths is None:
        raise SceneError(folder, "no COLMAP model here (expected cameras, images and points3D as .bin or .txt)")
    binary = paths["cameras"].suffix == ".bin"
    cams = (_read_cameras_bin if binary else _read_cameras_txt)(paths["cameras"])
    images = (_read_images_bin if binary else _read_images_txt)(paths["images"])
    points = (_read_points_bin if binary else _read_points_txt)(paths["points3D"])
    _finite(paths["points3D"], points.xyz, "point coordinates")
    if not images:
        raise SceneError(paths["images"], "the model has no registered images")
    names = sorted(im.name for im in images.values())
    twice = next((a for a, b in zip(names, names[1:]) if a == b), None)
    if twice is not None:
        raise FormatError(paths["images"], f"image name {twice!r} listed twice")
    for im in images.values():
        if im.camera_id not in cams:
            raise SceneError(paths["images"], f"image {im.id} ({im.name}) refers to camera {im.camera_id}, "
                                              f"which {paths['cameras'].name} lacks")
    _check_tracks(paths["points3D"], points, images)
    return ColmapModel(cameras=cams, images=images, points=points, path=folder)


def _check_tracks(path, points: ColmapPoints, images: dict[int, ColmapImage]):
    if len(np.unique(points.ids)) != len(points.ids):
        raise FormatError(path, "a point id is listed twice")
    if not len(points.track_image):
        return
    ids = np.array(sorted(images))
    sizes = np.array([len(images[i].xys) for i in ids])
    where = np.searchsorted(ids, points.track_image)
    where_c = np.minimum(where, len(ids) - 1)
    known = ids[where_c] == points.track_image
    if not known.all():
        k = int(np.argmin(known))
        pid = points.ids[points.track_point[k]]
        raise SceneError(path, f"point {pid} is observed in image {points.track_image[k]}, which the model's "
                               "images file lacks")
    bad = (points.track_point2d < 0) | (points.track_point2d >= sizes[where_c])
    if bad.any():
        k = int(np.argmax(bad))
        pid = points.ids[points.track_point[k]]
        raise SceneError(path, f"point {pid} is observed at keypoint {points.track_point2d[k]} of image "
                               f"{points.track_image[k]}, which has {sizes[where_c][k]} keypoints")


def write_model(folder, model: ColmapModel, binary: bool = True):
    """Write ``model`` as COLMAP's three files (each one atomically) into ``folder``."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    if binary:
        write_bytes_atomic(folder / "cameras.bin", _cameras_bin(model.cameras))
        write_bytes_atomic(folder / "images.bin", _images_bin(model.images))
        write_bytes_atomic(folder / "points3D.bin", _points_bin(model.points))
    else:
        write_text_atomic(folder / "cameras.txt", _cameras_txt(model.cameras))
        write_text_atomic(folder / "images.txt", _images_txt(model.images))
        write_text_atomic(folder / "points3D.txt", _points_txt(model.points))


def _cameras_bin(cams) -> bytes:
    out = [struct.pack("<Q", len(cams))]
    for c in cams.values():
        mid, count = MODEL_IDS[c.model]
        if len(c.params) != count:
            raise ValueError(f"camera {c.id}: {c.model} has {count} parameters, got {len(c.params)}")
        out.append(struct.pack("<IiQQ", c.id, mid, c.width, c.height))
        out.append(np.asarray(c.params, "<f8").tobytes())
    return b"".join(out)


def _images_bin(images) -> bytes:
    out = [struct.pack("<Q", len(images))]
    for im in images.values():
        out.append(struct.pack("<I7dI", im.id, *im.qvec, *im.tvec, im.camera_id))
        out.append(im.name.encode("utf-8") + b"\0")
        pts = np.empty(len(im.xys), _POINT2D)
        pts["x"], pts["y"] = im.xys[:, 0], im.xys[:, 1]
        pts["id"] = np.where(im.point3d_ids < 0, np.uint64(_U64_MAX), im.point3d_ids.astype(np.uint64))
        out.append(struct.pack("<Q", len(pts)) + pts.tobytes())
    return b"".join(out)


def _points_bin(p: ColmapPoints, chunk: int = 1 << 16) -> bytes:
    """Each point's record then its track, ``chunk`` points at a time (one at a time took 20 s a
    million; the scatter's indices are 43 a point, so all at once would hold 350 MB a million)."""
    start = np.asarray(p.track_start, np.int64)
    out = [struct.pack("<Q", len(p))]
    for a in range(0, len(p), chunk):
        b = min(a + chunk, len(p))
        lens = np.diff(start[a: b + 1])
        head = np.empty(b - a, _POINT3D)
        head["id"], head["xyz"], head["rgb"], head["error"], head["n"] = (p.ids[a:b], p.xyz[a:b], p.rgb[a:b],
                                                                         p.error[a:b], lens)
        track = np.stack([p.track_image[start[a]: start[b]], p.track_point2d[start[a]: start[b]]], 1).astype("<u4")
        buf = np.empty(head.nbytes + track.nbytes, np.uint8)
        # point i's record follows i records and their tracks; track entry j follows its owner's record
        at = np.arange(b - a) * _POINT3D.itemsize + 8 * (start[a:b] - start[a])
        buf[(at[:, None] + np.arange(_POINT3D.itemsize)).ravel()] = head.view(np.uint8)
        owner = np.repeat(np.arange(b - a), lens)
        track_at = (owner + 1) * _POINT3D.itemsize + 8 * np.arange(len(track))
        buf[(track_at[:, None] + np.arange(8)).ravel()] = track.view(np.uint8).ravel()
        out.append(buf.tobytes())
    return b"".join(out)


def _cameras_txt(cams) -> str:
    rows = ["# Camera list with one line of data per camera:", "#   CAMERA_ID, MODEL, WIDTH, HEIGHT, PARAMS[]",
            f"# Number of cameras: {len(cams)}"]
    rows += [f"{c.id} {c.model} {c.width} {c.height} " + " ".join(repr(float(v)) for v in c.params) for c in cams.values()]
    return "\n".join(rows) + "\n"


def _images_txt(images) -> str:
    rows = ["# Image list with two lines of data per image:",
            "#   IMAGE_ID, QW, QX, QY, QZ, TX, TY, TZ, CAMERA_ID, NAME",
            "#   POINTS2D[] as (X, Y, POINT3D_ID)", f"# Number of images: {len(images)}"]
    for im in images.values():
        rows.append(" ".join([str(im.id), *(repr(float(v)) for v in (*im.qvec, *im.tvec)), str(im.camera_id), im.name]))
        rows.append(" ".join(f"{x!r} {y!r} {int(i)}" for (x, y), i in zip(im.xys.tolist(), im.point3d_ids)))
    return "\n".join(rows) + "\n"


def _points_txt(p: ColmapPoints) -> str:
    rows = ["# 3D point list with one line of data per point:",
            "#   POINT3D_ID, X, Y, Z, R, G, B, ERROR, TRACK[] as (IMAGE_ID, POINT2D_IDX)",
            f"# Number of points: {len(p)}"]
    for i in range(len(p)):
        a, b = p.track_start[i], p.track_start[i + 1]
        track = " ".join(f"{im} {k}" for im, k in zip(p.track_image[a:b], p.track_point2d[a:b]))
        rows.append(f"{p.ids[i]} " + " ".join(repr(float(v)) for v in p.xyz[i]) + " "
                    + " ".join(str(int(c)) for c in p.rgb[i]) + f" {float(p.error[i])!r} {track}".rstrip())
    return "\n".join(rows) + "\n"


# ---------------------------------------------------------------- dense maps

_DENSE_HEADER = re.compile(rb"\s*(\d+)\s*&\s*(\d+)\s*&\s*(\d+)\s*&")


def read_dense_map(path) -> np.ndarray:
    """Read a COLMAP dense map (``.bin``): float32 ``(H, W)`` for one channel, ``(H, W, C)`` otherwise."""
    path = Path(path)
    raw = read_file(path)
    m = _DENSE_HEADER.match(raw[:64])
    if m is None:
        raise FormatError(path, "not a COLMAP dense map (expected a 'WIDTH&HEIGHT&CHANNELS&' header)")
    w, h, c = (int(g) for g in m.groups())
    if w <= 0 or h <= 0 or c <= 0:
        raise FormatError(path, f"bad dense map size {w}x{h}x{c}")
    count = w * h * c
    if len(raw) - m.end() != 4 * count:
        raise FormatError(path, f"{'truncated' if len(raw) - m.end() < 4 * count else 'oversized'} dense map: "
                                f"{len(raw) - m.end()} data bytes, expected {4 * count} for {w}x{h}x{c}")
    data = np.frombuffer(raw, dtype="<f4", count=count, offset=m.end()).reshape(c, h, w)
    return np.ascontiguousarray(data[0] if c == 1 else data.transpose(1, 2, 0)).astype(np.float32)


def write_dense_map(path, array: np.ndarray):
    """Write ``(H, W)`` or ``(H, W, C)`` as a COLMAP dense map, atomically."""
    a = np.asarray(array, dtype=np.float32)
    if a.ndim == 2:
        a = a[..., None]
    if a.ndim != 3:
        raise ValueError(f"a dense map is (H, W) or (H, W, C), got shape {a.shape}")
    h, w, c = a.shape
    with atomic_path(path) as tmp:
        with open(tmp, "wb") as f:
            f.write(f"{w}&{h}&{c}&".encode("ascii"))
            f.write(np.ascontiguousarray(a.transpose(2, 0, 1)).astype("<f4").tobytes())


def model_summary(model: ColmapModel) -> str:
    cams = {c.model for c in model.cameras.values()}
    return (f"{len(model.images)} images, {len(model.cameras)} camera(s) ({', '.join(sorted(cams))}), "
            f"{len(model.points):,} points")


"""Scene reading and writing in the MVSNet layout (DTU, Tanks and Temples, BlendedMVS).

Layout: ``images/NNNNNNNN.{jpg,png}``, ``cams/NNNNNNNN_cam.txt``, ``pair.txt``.

Conventions: extrinsics are 4x4 world-to-camera matrices ``[R | t]`` (``x_cam = R x_world
+ t``); intrinsics are 3x3 in pixels, with integer pixel coordinates at pixel centres
(pixel ``(u, v)`` is column ``u``, row ``v``); depth is the camera-space z, in the scene's
own units (millimetres for DTU, metres elsewhere: nothing here assumes a unit).

A cam file's last line holds ``depth_min depth_interval [depth_num [depth_max]]``. With
two or three numbers the count defaults to 192 and ``depth_max = depth_min +
depth_interval * (depth_num - 1)``. Datasets that write ``depth_min depth_max`` instead
are read with ``depth_line="minmax"``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np

from .errors import SceneError
from .formats import file_ends_with, read_text, write_bytes_atomic, write_text_atomic

DEFAULT_DEPTH_NUM = 192
DEPTH_LINE_MODES = ("interval", "minmax")
IMAGE_EXTENSIONS = (".jpg", ".png", ".jpeg", ".JPG", ".PNG", ".JPEG")


@dataclass(frozen=True)
class Camera:
    """One view's camera: ``extrinsic`` (4, 4) world-to-camera, ``intrinsic`` (3, 3), depth range."""

    extrinsic: np.ndarray
    intrinsic: np.ndarray
    depth_min: float
    depth_max: float
    depth_num: int = DEFAULT_DEPTH_NUM

    @property
    def depth_interval(self) -> float:
        return (self.depth_max - self.depth_min) / max(self.depth_num - 1, 1)

    @property
    def center(self) -> np.ndarray:
        """Camera centre in world coordinates, (3,)."""
        r, t = self.extrinsic[:3, :3], self.extrinsic[:3, 3]
        return -r.T @ t

    @property
    def axis(self) -> np.ndarray:
        """Unit optical axis (the camera's +z) in world coordinates, (3,)."""
        z = self.extrinsic[2, :3].astype(np.float64)
        return z / np.linalg.norm(z)

    def scaled(self, sx: float, sy: float) -> "Camera":
        """The camera after resizing its image by ``sx`` horizontally and ``sy`` vertically.

        Pixel centres map as ``u' = (u + 0.5) * sx - 0.5``, so the principal point shifts
        by half a pixel's change along with the scaling.
        """
        k = self.intrinsic.astype(np.float64).copy()
        k[0, 0] *= sx
        k[0, 1] *= sx
        k[0, 2] = (k[0, 2] + 0.5) * sx - 0.5
        k[1, 1] *= sy
        k[1, 2] = (k[1, 2] + 0.5) * sy - 0.5
        return replace(self, intrinsic=k)

    def cropped(self, left: float, top: float) -> "Camera":
        """The camera after cropping ``left`` columns and ``top`` rows off its image."""
        k = self.intrinsic.astype(np.float64).copy()
        k[0, 2] -= left
        k[1, 2] -= top
        return replace(self, intrinsic=k)


@dataclass
class View:
    """A view of a scene: its id, image path and camera (images load on demand)."""

    id: int
    image_path: Path
    camera: Camera


@dataclass
class Scene:
    """An MVSNet-layout scene: views by id and, per reference id, its ranked sources."""

    root: Path
    views: dict[int, View]
    pairs: dict[int, list[tuple[int, float]]] = field(default_factory=dict)

    @property
    def ids(self) -> list[int]:
        return sorted(self.pairs) if self.pairs else sorted(self.views)

    def sources(self, ref: int, count: int | None = None) -> list[int]:
        """The best ``count`` source ids of ``ref`` from pair.txt (all of them without ``count``;
        fewer where the list is shorter: never padded with a repeated source, which would count twice)."""
        return [i for i, _ in self.pairs.get(ref, [])][:count]


# ---------------------------------------------------------------- cams

FLOAT32_MAX = float(np.finfo(np.float32).max)


def _numbers(path, line: str, count: int | None, what: str) -> list[float]:
    try:
        values = [float(x) for x in line.split()]
    except ValueError:
        raise SceneError(path, f"{what}: not a number in {line.strip()!r}") from None
    if count is not None and len(values) != count:
        raise SceneError(path, f"{what}: expected {count} numbers, found {len(values)} in {line.strip()!r}")
    if not all(math.isfinite(v) for v in values):
        raise SceneError(path, f"{what}: NaN or infinite value in {line.strip()!r}")
    if not all(abs(v) <= FLOAT32_MAX for v in values):  # the graphs compute in float32
        raise SceneError(path, f"{what}: a value beyond float32's range in {line.strip()!r}")
    return values


def parse_cam(text: str, path="<cam>", depth_line: str = "interval", depth_num: int = DEFAULT_DEPTH_NUM) -> Camera:
    """Parse the text of an MVSNet cam file into a :class:`Camera`."""
    if depth_line not in DEPTH_LINE_MODES:
        raise ValueError(f"depth_line must be one of {DEPTH_LINE_MODES}, got {depth_line!r}")
    lines = [ln for ln in text.splitlines() if ln.strip() and not ln.lstrip().startswith("#")]
    try:
        i_ext = next(i for i, ln in enumerate(lines) if ln.strip().lower() == "extrinsic")
        i_int = next(i for i, ln in enumerate(lines) if ln.strip().lower() == "intrinsic")
    except StopIteration:
        raise SceneError(path, "not a cam file: needs an 'extrinsic' and an 'intrinsic' line") from None
    if len(lines) < i_ext + 5 or len(lines) < i_int + 4:
        raise SceneError(path, "cam file ends early: missing matrix rows")
    ext = np.array([_numbers(path, lines[i_ext + 1 + r], 4, f"extrinsic row {r + 1}") for r in range(4)])
    k = np.array([_numbers(path, lines[i_int + 1 + r], 3, f"intrinsic row {r + 1}") for r in range(3)])
    tail = i_int + 4
    if len(lines) <= tail:
        raise SceneError(path, "missing the depth line (depth_min depth_interval [depth_num [depth_max]])")
    depth = _numbers(path, lines[tail], None, "depth line")
    if not 2 <= len(depth) <= 4:
        raise SceneError(path, f"depth line: expected 2 to 4 numbers, found {len(depth)}")

    if abs(np.linalg.det(ext[:3, :3])) < 1e-12:
        raise SceneError(path, "extrinsic rotation is not invertible")
    # The geometry inverts poses by transposing: a scaled or sheared 3x3 would put every depth
    # elsewhere (a mirrored world, determinant -1, is consistent). Printed rotations are off by
    # ~1e-6 (DTU's, HoloLens's); 1e-2 leaves room for coarser printing.
    if np.abs(ext[:3, :3] @ ext[:3, :3].T - np.eye(3)).max() > 1e-2:
        raise SceneError(path, "extrinsic's 3x3 is not a rotation (its rows must be orthonormal)")
    if not np.allclose(ext[3], [0, 0, 0, 1], atol=1e-6):
        raise SceneError(path, f"extrinsic last row must be 0 0 0 1, found {' '.join(f'{v:g}' for v in ext[3])}")
    if k[0, 0] <= 0 or k[1, 1] <= 0 or abs(np.linalg.det(k)) < 1e-12:
        raise SceneError(path, "intrinsic is not invertible (focal lengths must be positive)")
    if not np.allclose(k[2], [0, 0, 1], atol=1e-6):
        raise SceneError(path, f"intrinsic last row must be 0 0 1, found {' '.join(f'{v:g}' for v in k[2])}")

    dmin = depth[0]
    if depth_line == "minmax":
        if len(depth) != 2:
            raise SceneError(path, f"depth line: 'minmax' mode expects 'depth_min depth_max', found {len(depth)} numbers")
        dmax, num = depth[1], depth_num
    else:
        num = int(round(depth[2])) if len(depth) >= 3 else depth_num
        if num < 2:
            raise SceneError(path, f"depth line: depth_num must be at least 2, found {depth[2]:g}")
        dmax = depth[3] if len(depth) == 4 else dmin + depth[1] * (num - 1)
    if not dmin > 0:  # depth 0 is the camera centre: no hypothesis can lie there (found by fuzzing)
        raise SceneError(path, f"depth_min must be positive (in front of the camera), found {dmin:g}")
    if not dmax > dmin:
        raise SceneError(path, f"inverted or empty depth range: depth_min {dmin:g}, depth_max {dmax:g}")
    if not dmax <= FLOAT32_MAX:
        raise SceneError(path, f"depth_max {dmax:g} is beyond float32's range")
    if not np.float32(dmax) > np.float32(dmin):  # the network and the maps work in float32
        raise SceneError(path, f"depth range {dmin!r}-{dmax!r} is empty in float32")
    return Camera(extrinsic=ext, intrinsic=k, depth_min=float(dmin), depth_max=float(dmax), depth_num=int(num))


def read_cam(path, depth_line: str = "interval", depth_num: int = DEFAULT_DEPTH_NUM) -> Camera:
    """Read ``cams/NNNNNNNN_cam.txt``; a malformed file raises :class:`SceneError` naming it."""
    path = Path(path)
    try:
        text = read_text(path, "utf-8-sig")  # a BOM (Windows editors) is no text
    except FileNotFoundError:
        raise SceneError(path, "missing cam file") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise SceneError(path, f"cannot read cam file: {exc}") from None
    return parse_cam(text, path, depth_line=depth_line, depth_num=depth_num)


def check_same_pose(run_cam_path, scene_cam_path) -> tuple[Camera, Camera]:
    """A run's camera and the scene's (read from ``run_cam_path`` and ``scene_cam_path``), refused
    (:class:`SceneError`) where its pose is not that of the scene's camera: inference scales and
    crops the intrinsics, never the pose, so another pose is another scene's view. Tolerances allow
    for the cam files' 10 significant digits."""
    cam, scene_cam = read_cam(run_cam_path), read_cam(scene_cam_path)
    t0 = scene_cam.extrinsic[:3, 3]
    if not (np.allclose(cam.extrinsic[:3, :3], scene_cam.extrinsic[:3, :3], rtol=0, atol=1e-4)
            and np.allclose(cam.extrinsic[:3, 3], t0, rtol=0, atol=1e-4 * (1 + np.abs(t0).max()))):
        raise SceneError(run_cam_path, f"the camera's pose is not that of {scene_cam_path}: the run was made "
                                       "from another scene")
    return cam, scene_cam


def format_cam(cam: Camera) -> str:
    """The MVSNet text of a cam, with all four numbers on the depth line."""
    rows = ["extrinsic"]  # as exact as the pose (shortest round trip): a georeferenced one has translations of 1e6
    rows += [" ".join(repr(float(v)) for v in r) for r in cam.extrinsic]
    rows += ["", "intrinsic"]
    rows += [" ".join(f"{v:.10g}" for v in r) for r in cam.intrinsic]
    rows += ["", f"{cam.depth_min:.10g} {cam.depth_interval:.10g} {cam.depth_num:d} {cam.depth_max:.10g}"]
    return "\n".join(rows) + "\n"


def write_cam(path, cam: Camera):
    write_text_atomic(path, format_cam(cam))


def cam_is_whole(path) -> bool:
    """Whether ``path`` holds a cam whole as :func:`format_cam` writes it: it parses, and its depth
    line has all four numbers and its line break. A write cut short by a crash (nothing is synced)
    can still parse, with a depth line short of digits or of its depth_max; a prefix ending in a line
    break lacks a section or the depth line."""
    try:
        text = read_text(path)
        parse_cam(text, path)
        return text.endswith("\n") and len(text.splitlines()[-1].split()) == 4
    except (OSError, UnicodeDecodeError, SceneError):
        return False


# ---------------------------------------------------------------- pair.txt

MAX_VIEW_ID = 99_999_999  # files are named by eight digits


def read_pair(path, warn=print) -> dict[int, list[tuple[int, float]]]:
    """Read ``pair.txt``: view count, then per view its id and ``M id score id score ...``.

    Converters in the wild list a view among its own sources, or append every other view with
    score 0 (no overlap). Both are dropped, with one ``warn`` line per file: a zero (or negative)
    score only where the same view lists a positive one, since an all-zero list still carries
    its ranking. What cannot be read as view ids and scores raises :class:`SceneError`.
    """
    path = Path(path)
    try:
        lines = read_text(path, "utf-8-sig").splitlines()
    except FileNotFoundError:
        if not path.parent.is_dir():  # the folder itself mistyped: say that, not what it lacks
            raise SceneError(path.parent, "no such folder") from None
        raise SceneError(path, "missing pair.txt") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise SceneError(path, f"cannot read: {exc}") from None
    tokens, line_of = [], []  # each token and its line
    for i, line in enumerate(lines):
        words = line.split()
        tokens += words
        line_of += [i] * len(words)
    pos = 0

    def take(kind, what):
        nonlocal pos
        if pos >= len(tokens):
            raise SceneError(path, f"ends early: expected {what}")
        tok = tokens[pos]
        pos += 1
        try:
            value = kind(tok)
        except ValueError:
            raise SceneError(path, f"expected {what}, found {tok!r}") from None
        if kind is float and not math.isfinite(value):
            raise SceneError(path, f"expected {what}, found {tok!r}")
        return value

    n = take(int, "the view count")
    if n <= 0:
        raise SceneError(path, f"view count must be positive, found {n}")
    pairs: dict[int, list[tuple[int, float]]] = {}
    dropped_self = dropped_zero = 0
    for _ in range(n):
        ref = take(int, "a reference view id")
        if not 0 <= ref <= MAX_VIEW_ID:  # ids need not run 0..n-1: a run's pair.txt leaves out the views it skipped
            raise SceneError(path, f"view id {ref} out of range 0..{MAX_VIEW_ID}")
        if ref in pairs:
            raise SceneError(path, f"view id {ref} listed twice")
        m = take(int, f"the source count of view {ref}")
        count_line = line_of[pos - 1]
        if m < 0:
            raise SceneError(path, f"negative source count for view {ref}")
        srcs, seen = [], set()
        try:
            for _ in range(m):
                src = take(int, f"a source id of view {ref}")
                score = take(float, f"a score of view {ref}")
                if not 0 <= src <= MAX_VIEW_ID:
                    raise SceneError(path, f"source id {src} of view {ref} out of range 0..{MAX_VIEW_ID}")
                if src == ref:
                    dropped_self += 1
                    continue
                if src in seen:  # it would count twice in the map's variance
                    raise SceneError(path, f"source {src} listed twice for view {ref}")
                seen.add(src)
                srcs.append((src, score))
        except SceneError as exc:
            if line_of[min(pos, len(tokens)) - 1] == count_line:
                raise
            # the count is larger than the pairs on its line: reading went on into the next view's
            raise SceneError(path, f"{exc.fault} (view {ref} gives {m} sources: are {m} id-score pairs listed?)") from None
        if any(score > 0 for _, score in srcs):
            dropped_zero += sum(score <= 0 for _, score in srcs)
            srcs = [(s, score) for s, score in srcs if score > 0]
        pairs[ref] = srcs
    if pos != len(tokens):
        raise SceneError(path, f"unexpected text after {n} views: {tokens[pos]!r}")
    for ref, srcs in pairs.items():
        unlisted = next((src for src, _ in srcs if src not in pairs), None)
        if unlisted is not None:
            raise SceneError(path, f"source id {unlisted} of view {ref} is not one of the {n} views listed")
    if dropped_self or dropped_zero:
        warn(f"warning: {path}: dropped {dropped_self} self-reference(s) and {dropped_zero} zero-score source(s) "
             "(no overlap)")
    return pairs


def format_pair(pairs: dict[int, list[tuple[int, float]]]) -> str:
    rows = [str(len(pairs))]
    for ref in sorted(pairs):
        rows.append(str(ref))
        rows.append(" ".join([str(len(pairs[ref]))] + [f"{s} {score:.6g}" for s, score in pairs[ref]]))
    return "\n".join(rows) + "\n"


def write_pair(path, pairs):
    write_text_atomic(path, format_pair(pairs))


# ---------------------------------------------------------------- images

def find_images(images_dir, view_id: int) -> list[Path]:
    """The image files of view ``view_id`` in ``images_dir``, in ``IMAGE_EXTENSIONS`` order, each file
    once (a case-insensitive file system finds ``.jpg`` and ``.JPG`` as one)."""
    found = []
    for ext in IMAGE_EXTENSIONS:
        p = Path(images_dir) / f"{view_id:08d}{ext}"
        if p.is_file() and not any(p.samefile(q) for q in found):
            found.append(p)
    return found


def find_image(images_dir, view_id: int) -> Path | None:
    found = find_images(images_dir, view_id)
    return found[0] if found else None


def read_image(path) -> np.ndarray:
    """Read an 8- or 16-bit jpg/png as float32 RGB ``(H, W, 3)`` in [0, 1].

    Grayscale is promoted to RGB and an alpha channel dropped.
    """
    img, scale = _decode(path)
    return img.astype(np.float32) / scale


def read_image_u8(path) -> np.ndarray:
    """Read an image as uint8 RGB ``(H, W, 3)`` (16-bit samples keep their high byte)."""
    img, scale = _decode(path)
    return img if img.dtype == np.uint8 else (img >> 8).astype(np.uint8)


def read_mask(path) -> np.ndarray:
    """An object mask ``(H, W)`` bool from an image file: object wherever a colour channel is above
    0 (DTU's masks; COLMAP's convention, where black pixels are left out), or, in an image with an
    alpha channel (a cut-out), wherever alpha is."""
    img, _ = _decode(path, "mask", alpha=True)
    return (img[..., 3] if img.shape[2] == 4 else img.max(axis=2)) > 0


def read_mask_sized(path, height: int, width: int) -> np.ndarray:
    """:func:`read_mask`, refusing a mask of another size than its image's ``height x width``
    (:class:`SceneError` naming the file)."""
    mask = read_mask(path)
    if mask.shape != (height, width):
        raise SceneError(path, f"mask is {mask.shape[1]} wide by {mask.shape[0]} high, its image {width} by {height}")
    return mask


def _decode(path, what: str = "image", alpha: bool = False) -> tuple[np.ndarray, float]:
    """Decode to RGB (or RGB-promoted grayscale; RGBA with ``alpha`` where the file has it) in the
    file's own sample type, with its full scale."""
    import cv2

    path = Path(path)
    if path.is_dir():
        raise SceneError(path, f"a folder, not {'an' if what[0] in 'aeiou' else 'a'} {what} file")
    data = np.fromfile(path, dtype=np.uint8) if path.is_file() else None
    if data is None:
        raise SceneError(path, f"missing {what}")
    img = cv2.imdecode(data, cv2.IMREAD_UNCHANGED) if data.size else None
    if img is None:
        raise SceneError(path, f"unreadable {what} (truncated or not an image)")
    if img.dtype == np.uint8:
        scale = 255.0
    elif img.dtype == np.uint16:
        scale = 65535.0
    else:
        raise SceneError(path, f"unsupported image sample type {img.dtype}")
    if img.ndim == 2:
        img = cv2.cvtColor(img, cv2.COLOR_GRAY2RGB)
    elif img.shape[2] == 4:
        img = cv2.cvtColor(img, cv2.COLOR_BGRA2RGBA if alpha else cv2.COLOR_BGRA2RGB)
    elif img.shape[2] == 3:
        img = cv2.cvtColor(img, cv2.COLOR_BGR2RGB)
    else:
        raise SceneError(path, f"unsupported channel count {img.shape[2]}")
    return img, scale


def principal_point_outside(camera: Camera, size: tuple[int, int]) -> str | None:
    """What is odd about a camera whose principal point lies outside its image of ``size`` ``(H, W)``,
    or None: intrinsics written for an image of another size (a photo resized, its intrinsics not,
    the commonest fault of custom data) put it there, but so does a crop of the image's side with
    its intrinsics shifted, which is right; so this is a warning, not a refusal."""
    cx, cy = camera.intrinsic[0, 2], camera.intrinsic[1, 2]
    h, w = size
    if 0 <= cx <= w and 0 <= cy <= h:
        return None
    return f"principal point ({cx:g}, {cy:g}) lies outside its image ({w}x{h}): is the cam for an image of another size?"


def write_image(path, image: np.ndarray):
    """Write float RGB in [0, 1] (or uint8 RGB) ``(H, W, 3)``, or gray ``(H, W)``, as an 8-bit image, atomically."""
    import cv2

    img = np.asarray(image)
    if img.dtype != np.uint8:
        img = np.clip(np.round(img * 255.0), 0, 255).astype(np.uint8)
    if img.ndim == 3:
        img = cv2.cvtColor(img, cv2.COLOR_RGB2BGR)
    path = Path(path)
    ok, buf = cv2.imencode(path.suffix or ".png", img)
    if not ok:
        raise SceneError(path, "could not encode image")
    write_bytes_atomic(path, buf.tobytes())


_PNG_START = b"\x89PNG\r\n\x1a\n"
_PNG_END = b"\0\0\0\0IEND\xaeB`\x82"  # a PNG's last chunk, empty, and its CRC


def png_is_whole(path) -> bool:
    """Whether ``path`` is a PNG that ends in its IEND chunk, from its first and last bytes alone
    (the image is not decoded): a write cut short by a crash leaves less."""
    try:
        with open(path, "rb") as f:
            if f.read(len(_PNG_START)) != _PNG_START:
                return False
    except OSError:
        return False
    return file_ends_with(path, _PNG_END)


# ---------------------------------------------------------------- scenes

def _inside(root: Path):
    """A check that a path below ``root`` resolves (through any symbolic link) to a place inside it."""
    real = root.resolve()

    def check(path: Path) -> Path:
        target = path.resolve()
        if target != real and real not in target.parents:
            raise SceneError(path, f"symbolic link to {target}, outside the scene folder: refused "
                                   "(copy the file into the scene)")
        return path

    return check


def read_scene(root, depth_line: str = "interval", depth_num: int = DEFAULT_DEPTH_NUM, warn=print) -> Scene:
    """Read and validate an MVSNet-layout scene (cams and pairs now, images on demand).

    Every view named in pair.txt must have a cam file and an image file; the first fault
    found raises :class:`SceneError` naming the file. ``warn`` gets pair.txt's one line about
    dropped entries (see :func:`read_pair`). A file (or folder) that is a symbolic link to a
    place outside the scene folder is refused before it is read.
    """
    root = Path(root)
    if not root.is_dir():
        raise SceneError(root, "scene folder does not exist")
    inside = _inside(root)
    for sub in ("images", "cams"):
        if not (root / sub).is_dir():
            raise SceneError(root / sub, "missing folder (an MVSNet scene has images/, cams/ and pair.txt)")
        inside(root / sub)
    pairs = read_pair(inside(root / "pair.txt"), warn=warn)
    views = {}
    for vid in sorted(pairs):
        cam = read_cam(inside(root / "cams" / f"{vid:08d}_cam.txt"), depth_line=depth_line, depth_num=depth_num)
        imgs = find_images(root / "images", vid)
        if not imgs:
            raise SceneError(root / "images" / f"{vid:08d}.jpg", "missing image (looked for .jpg and .png)")
        if len(imgs) > 1:  # which one the user meant is not ours to guess
            raise SceneError(imgs[0], f"view {vid} has more than one image ({', '.join(p.name for p in imgs)}): keep one")
        views[vid] = View(id=vid, image_path=inside(imgs[0]), camera=cam)
    return Scene(root=root, views=views, pairs=pairs)

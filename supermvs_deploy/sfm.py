"""Structure from motion: a folder of photos to a COLMAP sparse model, on the CPU through pycolmap.

Steps, each with a progress bar: SIFT extraction (photos scaled to ``max_image_size`` on the long
side, at most ``max_features`` per photo), matching (exhaustive for up to
``exhaustive_max_images`` photos, sequential beyond or when asked: each photo against its
``overlap`` successors by name and, quadratically, farther ones, as COLMAP's sequential matcher
does for video), geometric verification and incremental mapping. The largest model is kept as
``WS/sparse/0``; photos outside it are listed by name with what to try. ``WS/database.db`` is
COLMAP's database, ``WS/sfm.json`` (written last) records the photo folder, what registered and
the seconds per step. The workspace is built in a temporary folder and appears whole or not at all;
its database meanwhile lives in ``.WS.sfm-work`` beside it (:func:`work_folder`), which a killed run
leaves for the next run to take up.

Photos are used as stored, as COLMAP reads them: a phone stores its sensor's pixels and an EXIF
orientation for portraits, so that all its photos share one camera. HEIC/HEIF photos (a phone's
default), which COLMAP cannot read, are used as JPEGs of the same stored pixels (through
pillow-heif, the ``colmap`` extra; :func:`heif_to_jpeg`): ``WS/images`` then holds every photo,
those converted under their own names and links to the others, and the steps after read the photos
from there (COLMAP's workspace layout).

With ``masks`` (COLMAP's layout, ``NAME.png`` for photo ``NAME``, object where a channel is above
0 or, with an alpha channel, where alpha is) no features are extracted outside the objects, so
nothing is matched on a background. Every photo needs its mask, of its size as stored.

Photos are the image files at the top of the folder (.jpg, .jpeg, .png, .tif, .tiff, .bmp, .heic, .heif, any case),
in name order. Cameras: ``camera_mode`` ``auto`` gives all photos one shared camera when they have
the same size and the same EXIF focal length (or none), as photos of one camera do, and one camera
each otherwise; ``single`` and ``per-image`` force either.

Conventions: COLMAP's model (world-to-camera poses, its own half-pixel convention, see
:mod:`supermvs_deploy.colmap_formats`) at COLMAP's arbitrary scale: nothing assumes a unit.
:func:`camera_center_agreement` compares recovered camera centres with known ones after a
similarity alignment, the check to run where a calibration is known.
"""

from __future__ import annotations

import contextlib
import importlib.util
import math
import os
import shutil
import struct
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np

from .errors import DependencyError, OptionsError, SceneError
from .formats import (atomic_dir, check_replaceable, file_stamps, read_json_object, write_bytes_atomic, write_fault,
                      write_json_atomic)

MARKER = "sfm.json"
HEIF_EXTENSIONS = (".heic", ".heif")  # a phone's photos, which neither COLMAP nor OpenCV reads: pillow-heif does
PHOTO_EXTENSIONS = (".jpg", ".jpeg", ".png", ".tif", ".tiff", ".bmp") + HEIF_EXTENSIONS
MATCHERS = ("auto", "exhaustive", "sequential")
CAMERA_MODES = ("auto", "single", "per-image")


def advice(matcher: str) -> str:
    """What to try when photos do not register, after matching with ``matcher``."""
    other = "--matcher exhaustive" if matcher == "sequential" else "--matcher sequential for video frames"
    return (f"try more features (--max-features 16384, --max-image-size 3200), --guided-matching, {other}, "
            "or photos with more overlap and texture")


@dataclass
class SfmOptions:
    """Options of :func:`run_sfm`; ``validate()`` names the first bad field."""

    max_image_size: int = 1200       # long side SIFT sees, in pixels (photos are never upscaled)
    max_features: int = 4096         # per photo
    matcher: str = "auto"            # auto: exhaustive up to exhaustive_max_images photos, else sequential
    exhaustive_max_images: int = 60
    overlap: int = 10                # sequential: successors each photo is matched with
    camera_mode: str = "auto"
    camera_model: str = "SIMPLE_RADIAL"
    guided_matching: bool = False
    threads: int = -1                # -1: all cores
    seed: int = 0
    masks: str | None = None         # object masks, COLMAP's layout (NAME.png): no features outside them

    def validate(self) -> "SfmOptions":
        if self.max_image_size < 100:
            raise OptionsError(f"max_image_size: at least 100 pixels, got {self.max_image_size}")
        if self.max_features < 100:
            raise OptionsError(f"max_features: at least 100, got {self.max_features}")
        if self.matcher not in MATCHERS:
            raise OptionsError(f"matcher: expected one of {MATCHERS}, got {self.matcher!r}")
        if self.exhaustive_max_images < 2:
            raise OptionsError(f"exhaustive_max_images: at least 2, got {self.exhaustive_max_images}")
        if self.overlap < 1:
            raise OptionsError(f"overlap: at least 1, got {self.overlap}")
        if self.camera_mode not in CAMERA_MODES:
            raise OptionsError(f"camera_mode: expected one of {CAMERA_MODES}, got {self.camera_mode!r}")
        from .colmap_formats import MODEL_IDS

        if self.camera_model not in MODEL_IDS:
            raise OptionsError(f"camera_model: not a COLMAP camera model: {self.camera_model!r}")
        if self.threads == 0 or self.threads < -1:
            raise OptionsError(f"threads: -1 (all cores) or a positive count, got {self.threads}")
        if self.masks is not None and not Path(self.masks).is_dir():
            raise OptionsError(f"masks: not a folder: {self.masks}")
        return self

    def matcher_for(self, n_photos: int) -> str:
        if self.matcher != "auto":
            return self.matcher
        return "exhaustive" if n_photos <= self.exhaustive_max_images else "sequential"


@dataclass
class SfmReport:
    workspace: Path
    photos: list = field(default_factory=list)
    registered: list = field(default_factory=list)
    unregistered: list = field(default_factory=list)
    matcher: str = ""
    camera_mode: str = ""            # what auto resolved to
    points: int = 0
    mean_reprojection_px: float = float("nan")
    seconds: dict = field(default_factory=dict)
    turned: list = field(default_factory=list)   # photos with an EXIF rotation (used as stored)
    converted: list = field(default_factory=list)  # HEIC/HEIF photos, used as JPEGs from images/
    copies: dict = field(default_factory=dict)   # photo -> the photo it is a copy of (left out)
    resumed: dict = field(default_factory=dict)  # what a killed run's database held: photos with features, pairs

    @property
    def model_dir(self) -> Path:
        return self.workspace / "sparse" / "0"


def list_photos(folder) -> list[str]:
    """The photo file names at the top of ``folder``, in name order."""
    folder = Path(folder)
    if not folder.is_dir():
        raise SceneError(folder, "no such folder")
    return sorted(p.name for p in folder.iterdir() if p.is_file() and p.suffix.lower() in PHOTO_EXTENSIONS)


def is_heif(name: str) -> bool:
    return Path(name).suffix.lower() in HEIF_EXTENSIONS


def exif_orientation(path) -> int:
    """A JPEG's EXIF orientation (1: upright as stored; 3, 6, 8: turned 180, 90 or 270 degrees; 2,
    4, 5, 7 mirrored; 1 where there is none or the file is not a JPEG), from its first 64 KiB."""
    try:
        with open(path, "rb") as f:
            data = f.read(1 << 16)
    except OSError:
        return 1
    i = 2
    while data[:2] == b"\xff\xd8" and i + 4 <= len(data) and data[i] == 0xFF and data[i + 1] not in (0xD9, 0xDA):
        size = struct.unpack(">H", data[i + 2:i + 4])[0]
        tiff = data[i + 10:i + 2 + size]
        if data[i + 1] == 0xE1 and data[i + 4:i + 10] == b"Exif\0\0" and tiff[:2] in (b"II", b"MM"):
            order = "<" if tiff[:2] == b"II" else ">"
            try:
                ifd = struct.unpack(order + "I", tiff[4:8])[0]
                for k in range(struct.unpack(order + "H", tiff[ifd:ifd + 2])[0]):
                    tag, _, _, value = struct.unpack(order + "HHIH", tiff[ifd + 2 + 12 * k:ifd + 12 + 12 * k])
                    if tag == 0x0112:
                        return value if 1 <= value <= 8 else 1
            except struct.error:  # an IFD beyond what was read, or cut short
                return 1
            return 1
        i += 2 + size
    return 1


# PIL's transposes that undo each EXIF orientation's display transform (a turn's inverse; a mirror is its own)
_TO_STORED = {2: "FLIP_LEFT_RIGHT", 3: "ROTATE_180", 4: "FLIP_TOP_BOTTOM", 5: "TRANSPOSE", 6: "ROTATE_90",
              7: "TRANSVERSE", 8: "ROTATE_270"}


def heif_to_jpeg(path) -> bytes:
    """A HEIC/HEIF photo as a JPEG (quality 95) with the pixels as stored and its EXIF, orientation
    included, kept: as a phone's JPEG of the same shot is, so that COLMAP sees one sensor (and one
    camera) and reads the focal length. pillow-heif turns the pixels upright; this turns them back."""
    import io

    import pillow_heif
    from PIL import Image

    pillow_heif.register_heif_opener()
    try:
        with Image.open(path) as img:
            orientation = img.info.get("original_orientation") or 1
            pixels = img.convert("RGB")
            exif = img.getexif()
    except Exception as exc:  # pillow-heif's and PIL's errors have no common base
        raise SceneError(path, f"unreadable image ({exc})") from None
    if orientation in _TO_STORED:
        pixels = pixels.transpose(getattr(Image.Transpose, _TO_STORED[orientation]))
    exif[0x0112] = orientation
    buf = io.BytesIO()
    try:
        pixels.save(buf, "JPEG", quality=95, exif=exif.tobytes())
    except ValueError:  # EXIF over a JPEG segment's 64 KiB (a HEIC has no such limit): without the maker note
        exif.get_ifd(0x8769).pop(0x927C, None)
        buf = io.BytesIO()
        try:
            pixels.save(buf, "JPEG", quality=95, exif=exif.tobytes())
        except ValueError as exc:
            raise SceneError(path, f"its EXIF does not fit a JPEG ({exc})") from None
    return buf.getvalue()


def _readable_folder(photos_dir: Path, names: list, out: Path, progress: bool) -> Path:
    """``out`` holding every photo of ``names`` as COLMAP reads it: HEIC/HEIF ones as JPEGs under
    their own names (:func:`heif_to_jpeg`), the others linked (hard links, else symbolic ones: never
    a copy of the set). A photo that does not convert is left out, so the import lists it among the
    unreadable ones."""
    from concurrent.futures import ThreadPoolExecutor

    from tqdm import tqdm

    out.mkdir(parents=True)

    def place(name):
        src, dst = photos_dir / name, out / name
        try:
            if is_heif(name):
                write_bytes_atomic(dst, heif_to_jpeg(src))
                return
            try:
                os.link(src, dst)
            except OSError:  # another file system
                dst.symlink_to(src.resolve())
        except (SceneError, OSError):  # unreadable: the import names it
            pass

    with ThreadPoolExecutor(max_workers=min(4, os.cpu_count() or 1)) as pool:  # decoding releases the GIL
        list(tqdm(pool.map(place, names), total=len(names), desc="convert", unit="photo", disable=not progress))
    return out


def identical_photos(photos_dir, names: list) -> dict:
    """``{photo: the first photo in name order it is a byte-for-byte copy of}`` among ``names`` in
    ``photos_dir``; only photos of one file size and one first 64 KiB are read whole."""
    from .manifest import sha256

    by_size = {}
    for name in names:
        try:
            by_size.setdefault(os.path.getsize(Path(photos_dir) / name), []).append(name)
        except OSError:  # unreadable: the import names it
            pass

    def heads(group):  # photos of one size (every BMP of a set) whose first 64 KiB agree
        out = {}
        for name in group:
            try:
                with open(Path(photos_dir) / name, "rb") as f:
                    out.setdefault(f.read(1 << 16), []).append(name)
            except OSError:
                pass
        return out.values()

    copies = {}
    for group in (g for same in by_size.values() if len(same) > 1 for g in heads(same) if len(g) > 1):
        first = {}
        for name in group:
            try:
                digest = sha256(Path(photos_dir) / name)
            except OSError:
                continue
            if digest in first:
                copies[name] = first[digest]
            else:
                first[digest] = name
    return copies


# ---------------------------------------------------------------- the alignment check

def align_similarity(src: np.ndarray, dst: np.ndarray) -> tuple[float, np.ndarray, np.ndarray]:
    """The similarity ``dst ~ s R src + t`` of least squared error (Umeyama) for points (N, 3), N >= 3.

    Returns ``(s, R (3, 3), t (3,))`` with ``R`` a proper rotation.
    """
    src, dst = np.asarray(src, np.float64), np.asarray(dst, np.float64)
    ms, md = src.mean(0), dst.mean(0)
    a, b = src - ms, dst - md
    u, sig, vt = np.linalg.svd(b.T @ a / len(src))
    d = np.diag([1.0, 1.0, np.sign(np.linalg.det(u @ vt)) or 1.0])
    r = u @ d @ vt
    s = float(np.trace(np.diag(sig) @ d) / (a**2).sum(1).mean())
    return s, r, md - s * r @ ms


def camera_center_agreement(estimated: np.ndarray, reference: np.ndarray) -> dict:
    """How well recovered camera centres (N, 3) match known ones (N, 3) after a similarity alignment.

    Errors are in the reference's units and as shares of its extent (the diagonal of the reference
    centres' bounding box): ``median``, ``max``, ``extent``, ``median_share``, ``max_share``, ``scale``.
    """
    s, r, t = align_similarity(estimated, reference)
    err = np.linalg.norm(s * np.asarray(estimated) @ r.T + t - reference, axis=1)
    extent = float(np.linalg.norm(np.ptp(reference, axis=0)))
    return {"cameras": len(err), "median": float(np.median(err)), "max": float(err.max()), "extent": extent,
            "median_share": float(np.median(err)) / extent, "max_share": float(err.max()) / extent, "scale": s}


# ---------------------------------------------------------------- the step

def exhaustive_pairs(names: list, block: int) -> list:
    """Every pair of ``names``, in chunks of one block of photos against another, so each chunk needs
    the features of at most ``2 * block`` photos."""
    blocks = [names[i:i + block] for i in range(0, len(names), block)]
    chunks = []
    for a, first in enumerate(blocks):
        for b in range(a, len(blocks)):
            chunk = [(x, y) for i, x in enumerate(first) for y in (first[i + 1:] if a == b else blocks[b])]
            if chunk:
                chunks.append(chunk)
    return chunks


def sequential_pairs(names: list, overlap: int) -> list:
    """COLMAP's sequential pairs (quadratic overlap): each photo with its ``overlap`` successors in name
    order and with those ``2**k`` ahead, k < ``overlap``."""
    n = len(names)
    pairs = []
    for i in range(n):
        ahead = set(range(i + 1, min(n, i + overlap + 1))) | {i + 2**k for k in range(overlap) if i + 2**k < n}
        pairs += [(names[i], names[j]) for j in sorted(ahead)]
    return pairs


def run_sfm(photos_dir, workspace, opts: SfmOptions | None = None, progress: bool = True, warn=print) -> SfmReport:
    """Photos to ``workspace`` (``database.db``, ``sparse/0``, ``sfm.json``); see the module docstring."""
    from ._pycolmap import quiet, require_pycolmap

    opts = (opts or SfmOptions()).validate()
    photos_dir, ws = Path(photos_dir).resolve(), Path(workspace)
    names = list_photos(photos_dir)
    if not names:
        raise SceneError(photos_dir, f"no photos here ({', '.join(PHOTO_EXTENSIONS)})")
    if len(names) == 1:
        raise SceneError(photos_dir / names[0], "the only photo: structure from motion needs at least 2 "
                                                "overlapping photos (10 or more work best)")
    pycolmap = require_pycolmap("Structure from motion")
    report = SfmReport(workspace=ws, photos=names, matcher=opts.matcher_for(len(names)))
    report.converted = [n for n in names if is_heif(n)]
    if report.converted and importlib.util.find_spec("pillow_heif") is None:
        raise DependencyError(f"{photos_dir / report.converted[0]}: {len(report.converted)} HEIC/HEIF photo(s) here; "
                              "reading them needs pillow-heif, in the 'colmap' extra: "
                              "pip install 'supermvs-deploy[colmap]'")
    report.copies = identical_photos(photos_dir, names)
    if report.copies:  # at one pose, a copy adds no view but counts twice in fusion's agreement
        some = [f"{c} (= {o})" for c, o in sorted(report.copies.items())[:3]]
        warn(f"warning: {len(report.copies)} photo(s) are byte-for-byte copies of others and are left out: "
             f"{', '.join(some)}{' ...' if len(report.copies) > 3 else ''}")
    check_replaceable(ws, MARKER)  # before the work folder goes beside it
    with quiet(pycolmap), work_folder(ws) as work, atomic_dir(ws, MARKER) as tmp:
        images = photos_dir
        if report.converted:
            warn(f"note: {len(report.converted)} HEIC/HEIF photo(s), which COLMAP cannot read, are used as JPEGs "
                 f"({ws / 'images'} holds the photos: JPEGs of those under their own names, links to the others)")
            images = _readable_folder(photos_dir, names, tmp / "images", progress)
        orientation = {n: exif_orientation(images / n) for n in names}  # a HEIC's from its JPEG
        report.turned = [n for n in names if orientation[n] != 1]
        if len(set(orientation.values())) > 1:  # as a phone stores them: the sensor's pixels, one camera for all
            warn(f"note: {len(report.turned)} photo(s) carry an EXIF rotation ({', '.join(report.turned[:3])}"
                 f"{' ...' if len(report.turned) > 3 else ''}): used as stored, as COLMAP reads them, so they share "
                 "the others' camera (the network then sees them turned against the others)")
        _run(pycolmap, photos_dir, images, names, tmp, work, opts, report, progress, warn)
        os.replace(work / "database.db", tmp / "database.db")
    return report


@contextlib.contextmanager
def work_folder(ws: Path):
    """``.WS.sfm-work`` beside the workspace ``ws``, locked while a run lives: the COLMAP database
    of features and matches, which a killed or interrupted (Ctrl-C) run leaves behind and the next
    run into ``ws`` with the same photos and options takes up (COLMAP skips photos with features and
    pairs with matches). Removed when the run ends otherwise, whole or failed."""
    import fcntl

    work = ws.parent / f".{ws.name}.sfm-work"
    try:
        work.mkdir(parents=True, exist_ok=True)
        lock = open(work / ".lock", "a")
    except OSError as exc:
        raise SceneError(ws, write_fault(ws, exc)) from None
    try:
        try:
            fcntl.flock(lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            raise SceneError(ws, "another supermvs sfm is writing it") from None
        try:
            yield work
        except KeyboardInterrupt:
            raise  # kept for the next run
        except BaseException:
            shutil.rmtree(work, ignore_errors=True)
            raise
        shutil.rmtree(work, ignore_errors=True)
    finally:
        lock.close()


def _match(pycolmap, db: Path, photos: list, opts: SfmOptions, matcher: str, progress: bool):
    """Match and verify the pairs of ``matcher``, a chunk of pairs per call so the bar moves (see
    :mod:`supermvs_deploy._pycolmap` for why the bar does not follow the database)."""
    from tqdm import tqdm

    match = pycolmap.FeatureMatchingOptions()
    match.num_threads = opts.threads
    match.guided_matching = opts.guided_matching
    device = pycolmap.Device.cpu
    if any(ch.isspace() for name in photos for ch in name):  # COLMAP's pair lists split names at spaces
        if matcher == "exhaustive":
            pycolmap.match_exhaustive(db, matching_options=match, device=device)
        else:
            pairing = pycolmap.SequentialPairingOptions()
            pairing.overlap = opts.overlap
            pycolmap.match_sequential(db, matching_options=match, pairing_options=pairing, device=device)
        return
    if matcher == "exhaustive":
        chunks = exhaustive_pairs(photos, max(2, math.ceil(len(photos) / 5)))
    else:
        pairs = sequential_pairs(photos, opts.overlap)
        size = max(1, math.ceil(len(pairs) / 20))
        chunks = [pairs[a:a + size] for a in range(0, len(pairs), size)]
    pairing = pycolmap.ImportedPairingOptions()
    pairing.match_list_path = db.with_name("pairs.txt")
    with tqdm(total=sum(map(len, chunks)), desc=f"match ({matcher})", unit="pair", disable=not progress) as bar:
        for chunk in chunks:
            pairing.match_list_path.write_text("".join(f"{a} {b}\n" for a, b in chunk))
            pycolmap.match_image_pairs(db, matching_options=match, pairing_options=pairing, device=device)
            bar.update(len(chunk))
    pairing.match_list_path.unlink()


def _extraction_masks(pycolmap, db: Path, masks: Path, out: Path) -> Path:
    """Each imported photo's mask (``masks/NAME.png``, read as everywhere in the toolkit:
    :func:`~supermvs_deploy.scene.read_mask`) checked against the photo's size and written to
    ``out/NAME.png`` as 0 or 255, which COLMAP's extraction reads as grey levels (black: no
    features). A missing, unreadable or mis-sized mask stops the run, naming the file."""
    from .scene import read_mask_sized, write_image

    with pycolmap.Database.open(db) as d:
        cams = {c.camera_id: c for c in d.read_all_cameras()}
        images = d.read_all_images()
    for im in images:
        cam = cams[im.camera_id]
        mask = read_mask_sized(masks / f"{im.name}.png", cam.height, cam.width)
        write_image(out / f"{im.name}.png", mask.astype(np.uint8) * 255)
    return out


def photo_stamps(photos_dir, names: list, masks_dir) -> dict:
    """The photos' and masks' names, sizes and times (:func:`~supermvs_deploy.formats.file_stamps`):
    a photo replaced under its own name changes them."""
    masks = None
    if masks_dir is not None:
        masks = file_stamps(masks_dir, sorted(p.name for p in Path(masks_dir).iterdir() if p.is_file()))
    return {"files": file_stamps(photos_dir, names), "masks": masks}


def work_key(photos_dir: Path, names: list, opts: SfmOptions) -> dict:
    """What a database of features and matches depends on: a killed run's is taken up only where
    all of it is the same (the photos' and masks' names, sizes and times, every option but threads)."""
    return {"photos": str(photos_dir), "options": {k: v for k, v in asdict(opts).items() if k != "threads"},
            "masks_dir": opts.masks and str(Path(opts.masks).resolve()), **photo_stamps(photos_dir, names, opts.masks)}


def _taken_up(pycolmap, db: Path, names: list):
    """``(cameras, what it holds)`` of a killed run's database ``db`` where it passes SQLite's own
    check and holds exactly ``names``, else None (damaged, as a crash with COLMAP's unsynced writes
    can leave it: started afresh)."""
    import sqlite3

    try:
        with contextlib.closing(sqlite3.connect(f"file:{db}?mode=ro", uri=True)) as con:
            if con.execute("PRAGMA quick_check").fetchone() != ("ok",):
                return None
        with pycolmap.Database.open(db) as d:
            images = d.read_all_images()
            if sorted(im.name for im in images) != sorted(names):
                return None
            return d.read_all_cameras(), {"photos with features": sum(d.exists_keypoints(im.image_id) for im in images),
                                          "pairs matched": d.num_verified_image_pairs()}
    except Exception:  # sqlite3's DatabaseError, pycolmap's RuntimeError for a file that is not a database
        return None


def _decodable(photos_dir: Path, names: list, progress: bool) -> list:
    """The ``names`` whose photos decode whole (:func:`~supermvs_deploy.scene.read_image_u8`)."""
    from concurrent.futures import ThreadPoolExecutor

    from tqdm import tqdm

    from .scene import read_image_u8

    def ok(name):
        try:
            read_image_u8(photos_dir / name)
            return True
        except (SceneError, OSError):  # OSError: a photo without read permission
            return False

    with ThreadPoolExecutor(max_workers=min(4, os.cpu_count() or 1)) as pool:  # decoding releases the GIL
        flags = list(tqdm(pool.map(ok, names), total=len(names), desc="read", unit="photo", disable=not progress))
    return [name for name, good in zip(names, flags) if good]


def _run(pycolmap, photos_dir: Path, images: Path, names: list, tmp: Path, work: Path, opts: SfmOptions,
         report: SfmReport, progress, warn):
    """Structure from motion of ``names`` read from ``images`` (``photos_dir``, or
    :func:`_readable_folder`'s) into ``tmp``, the database in ``work`` (:func:`work_folder`);
    messages name ``photos_dir``."""
    from tqdm import tqdm

    from ._pycolmap import quiet

    db = work / "database.db"
    n = len(names)
    device = pycolmap.Device.cpu
    pycolmap.set_random_seed(opts.seed)
    t0 = time.perf_counter()
    reader = pycolmap.ImageReaderOptions()
    reader.camera_model = opts.camera_model
    modes = {"single": pycolmap.CameraMode.SINGLE, "per-image": pycolmap.CameraMode.PER_IMAGE}

    # COLMAP reads a truncated photo as far as it goes (the rest grey, then matched and imported
    # into the scene): every photo is decoded as the rest of the toolkit decodes it, and left out where it cannot be
    readable = set(_decodable(images, [name for name in names if name not in report.copies], progress))
    names_in = [name for name in names if name in readable]

    def import_photos(mode):
        db.unlink(missing_ok=True)
        pycolmap.Database.open(db).close()
        pycolmap.import_images(db, images, camera_mode=modes[mode], image_names=names_in, options=reader)
        with pycolmap.Database.open(db) as d:
            return d.read_all_cameras()

    key = work_key(photos_dir, names_in, opts)
    inputs = photo_stamps(photos_dir, names, opts.masks)  # before the work: a photo changed meanwhile runs again
    try:
        state = read_json_object(work / "work.json")
    except SceneError:
        state = {}
    taken = None
    if state.get("key") == key:
        taken = _taken_up(pycolmap, db, names_in) if state.get("camera_mode") in ("single", "per-image") else None
        if taken is None:
            warn(f"note: {db}: a killed run's database, damaged: starting afresh")
    elif state:
        warn(f"note: {work} holds a killed run's features of other photos or options: starting afresh")
    if taken is not None:
        (cams, report.resumed), report.camera_mode = taken, state["camera_mode"]
        warn(f"note: taking up a killed run's features ({report.resumed['photos with features']} photos) and "
             f"matches ({report.resumed['pairs matched']} pairs) from {work}")
    else:
        (work / "work.json").unlink(missing_ok=True)
        with quiet(pycolmap, level=3):  # a line for each unreadable photo, each import: ours below names them all
            cams = import_photos("per-image" if opts.camera_mode == "auto" else opts.camera_mode)  # sizes, EXIF focal
            report.camera_mode = opts.camera_mode
            if opts.camera_mode == "auto":
                # Photos of one camera (one size, one EXIF focal length or none) share it: separate focal lengths
                # per photo leave depth and focal length trading off (measured: sparse points 6x farther off).
                shared = len({(c.width, c.height, tuple(c.params), c.has_prior_focal_length) for c in cams}) == 1
                report.camera_mode = "single" if shared else "per-image"
                if shared:
                    import_photos("single")
        write_json_atomic(work / "work.json", {"key": key, "camera_mode": report.camera_mode})
    with pycolmap.Database.open(db) as d:
        imported = {im.name for im in d.read_all_images()}
    unreadable = [name for name in names if name not in imported and name not in report.copies]
    if unreadable:
        warn(f"warning: {len(unreadable)} photo(s) could not be read and are left out: {', '.join(unreadable[:10])}")
    if len(imported) < 2:
        raise SceneError(photos_dir, f"only {len(imported)} readable photo(s); structure from motion needs at least 2")

    if opts.masks is not None:
        reader.mask_path = str(_extraction_masks(pycolmap, db, Path(opts.masks), tmp / "masks"))
    ext = pycolmap.FeatureExtractionOptions()
    ext.max_image_size = opts.max_image_size
    ext.num_threads = opts.threads
    ext.sift.max_num_features = opts.max_features
    # SIFT's upsampled first octave finds fine features small photos need; from 1000 px on, the cap on
    # features fills without it (measured: the same count and matches, half the extraction time).
    seen = min(opts.max_image_size, min(max(c.width, c.height) for c in cams))
    ext.sift.first_octave = 0 if seen >= 1000 else -1
    photos = sorted(imported)
    cores = opts.threads if opts.threads > 0 else os.cpu_count() or 1
    step = max(2 * cores, math.ceil(len(photos) / 20))  # a call per chunk moves the bar; each keeps all cores busy
    with tqdm(total=len(photos), desc="extract", unit="photo", disable=not progress) as bar:
        for a in range(0, len(photos), step):
            pycolmap.extract_features(db, images, image_names=photos[a:a + step], reader_options=reader,
                                      extraction_options=ext, device=device)
            bar.update(len(photos[a:a + step]))
    shutil.rmtree(tmp / "masks", ignore_errors=True)  # the features are extracted: not part of the workspace
    t1 = time.perf_counter()
    _match(pycolmap, db, photos, opts, report.matcher, progress)
    t2 = time.perf_counter()
    m = len(photos)

    mapper = pycolmap.IncrementalPipelineOptions()
    mapper.num_threads = opts.threads
    mapper.random_seed = opts.seed
    # COLMAP's 10 would discard the few photos of a hard set that do register; only the largest model is kept
    mapper.min_model_size = min(3, m)
    with tqdm(total=m, desc="map", unit="photo", disable=not progress) as bar:
        def registered():
            bar.update(1 if bar.n < m else 0)

        models = pycolmap.incremental_mapping(db, images, tmp / "mapper", mapper,
                                              initial_image_pair_callback=lambda: bar.update(min(2, m - bar.n)),
                                              next_image_callback=registered)
    t3 = time.perf_counter()
    if not models:
        raise SceneError(photos_dir, f"no model: no two of the {m} photos could be matched well enough to start "
                                     f"one (do they overlap?); {advice(report.matcher)}")
    best = max(models.values(), key=lambda r: r.num_reg_images())
    (tmp / "sparse" / "0").mkdir(parents=True)
    best.write(tmp / "sparse" / "0")
    shutil.rmtree(tmp / "mapper", ignore_errors=True)

    report.registered = sorted(best.images[i].name for i in best.reg_image_ids())
    done = set(report.registered)
    report.unregistered = [name for name in names if name not in done]
    report.points = best.num_points3D()
    report.mean_reprojection_px = round(float(best.compute_mean_reprojection_error()), 4)
    report.seconds = {"extract": round(t1 - t0, 2), "match": round(t2 - t1, 2), "map": round(t3 - t2, 2)}
    unmatched = [name for name in report.unregistered if name not in unreadable and name not in report.copies]
    if unmatched:
        warn(f"warning: {len(unmatched)} of {n} photos are not in the model: "
             f"{', '.join(unmatched[:20])}{' ...' if len(unmatched) > 20 else ''}; {advice(report.matcher)}")
    record = {"photos": str(photos_dir), "options": asdict(opts), "matcher": report.matcher,
              "camera_mode": report.camera_mode, "turned": report.turned, "converted": report.converted,
              "copies": report.copies,
              "resumed": report.resumed,
              "models": len(models), "registered": report.registered, "unregistered": report.unregistered,
              "points": report.points, "mean_reprojection_px": report.mean_reprojection_px,
              "seconds": report.seconds, "inputs": inputs}
    write_json_atomic(tmp / MARKER, record)  # last: marks the workspace complete

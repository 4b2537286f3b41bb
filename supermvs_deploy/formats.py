"""File formats: PFM depth maps, binary PLY point clouds, and atomic writes.

Conventions: images and maps are row-major ``(H, W)`` or ``(H, W, C)`` arrays with row 0
at the top (PFM stores rows bottom-up; the reader and writer flip). Point clouds are
``(N, 3)`` float32 positions in scene units with optional ``(N, 3)`` float32 normals and
``(N, 3)`` uint8 colours. Every writer writes to a temporary name in the target folder
and renames it into place, so an interrupted run never leaves a half-written file.
"""

from __future__ import annotations

import contextlib
import fnmatch
import glob
import json
import os
import re
import secrets
import stat
import tempfile
from pathlib import Path

import numpy as np

from .errors import FormatError, SceneError

_UMASK = os.umask(0)
os.umask(_UMASK)
_TEMPORARY = ".*.tmp*"  # the names atomic_path gives its temporaries
_WRITER_LOCK = ".writer.lock"  # held by an atomic_dir writer inside its temporary folder


def _blocked(path) -> str | None:
    """Why ``path`` cannot be written where one of its folders is a file (the first such), else None."""
    blocker = next((f for f in reversed(Path(path).parents) if f.exists() and not f.is_dir()), None)
    return None if blocker is None else f"cannot write: {blocker} is a file, not a folder"


def write_fault(path, exc: OSError) -> str:
    """What an ``OSError`` writing ``path`` means, in a few words: where a folder on the way is a
    file, that file (the OS says only "File exists" or "Not a directory")."""
    blocked = _blocked(path) if isinstance(exc, (FileExistsError, NotADirectoryError)) else None
    return blocked or f"cannot write: {exc.strerror or exc}"


def _output_path(path) -> Path:
    """``path`` absolute, its folders resolved but not a link at its end: an atomic write replaces
    such a link in its own folder, never writing through it."""
    return Path(path).parent.resolve() / Path(path).name


def check_not_an_input(path, reads, reader: str = "this command"):
    """Refuse (:class:`SceneError`) an output ``path`` that is, or lies in, one of the files and
    folders ``reads`` (None entries skipped)."""
    where = _output_path(path)
    among = next((r for r in (Path(r).resolve() for r in reads if r) if where == r or r in where.parents), None)
    if among is not None:
        raise SceneError(path, f"is among what {reader} reads ({among}): choose another output")


def check_made_here(folder, marks, what: str):
    """Refuse (:class:`SceneError`) an existing ``folder`` that holds something (hidden entries
    aside) but none of ``marks``, the names a ``what`` has: the user's files, not an earlier output."""
    folder = Path(folder)
    if not folder.is_dir() or any((folder / m).exists() for m in marks):
        return
    shown = sorted(p.name for p in folder.iterdir() if not p.name.startswith("."))
    if shown:
        raise SceneError(folder, f"holds {shown[0]!r}{f' and {len(shown) - 1} more' if len(shown) > 1 else ''} "
                                 f"and nothing of {what}: choose another output (or an empty or new folder)")


def check_output_file(*paths, reads=(), reader: str = "this command"):
    """Refuse (:class:`SceneError`) an output file (None: not asked for) before the work that fills
    it (figures printed, then no file, otherwise): one whose folder is blocked by a file, is not
    writable (probed with a temporary file in the nearest existing folder), or is, or lies in, one
    of the files and folders the command ``reads`` (a figure written over a depth map or the cloud),
    or is given for two outputs (the second would be written over the first)."""
    seen = set()
    for path in filter(None, paths):
        check_writable(path)  # first: a file on the way is the fault to name
        if _output_path(path).is_dir():
            raise SceneError(path, "is a folder, not a file")
        check_not_an_input(path, reads, reader)
        if _output_path(path) in seen:
            raise SceneError(path, "given for two outputs: one would be written over the other")
        seen.add(_output_path(path))


def check_writable(path, whole: bool = False):
    """Refuse (:class:`SceneError`) an output ``path`` (file or folder) where nothing can be written:
    a folder on its way is a file, or a temporary file cannot be made (it is removed again) in
    ``path`` itself where it is a folder written into, else the nearest folder on its way (``whole``:
    a folder replaced whole, written beside it and renamed, as :func:`atomic_dir` does)."""
    blocked = _blocked(path)
    if blocked:
        raise SceneError(path, blocked)
    where = _output_path(path)
    folder = next(f for f in ((() if whole else (where,)) + tuple(where.parents)) if f.is_dir() and not f.is_symlink())
    try:
        fd, probe = tempfile.mkstemp(prefix=".probe.", dir=folder)
        os.close(fd)
        os.unlink(probe)
    except OSError as exc:
        raise SceneError(path, write_fault(path, exc)) from None


@contextlib.contextmanager
def atomic_path(path):
    """Yield a temporary path next to ``path``; rename it onto ``path`` on success.

    The temporary keeps the target's suffix so writers that pick a format by extension
    (OpenCV) still work. On any exception the temporary is removed.
    A full disk, a file-size limit or a folder that cannot be written ends in one
    :class:`SceneError` naming ``path``.
    """
    import fcntl

    path = Path(path)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix=f".{path.stem}.", suffix=f".tmp{path.suffix}", dir=path.parent)
    except OSError as exc:
        raise SceneError(path, write_fault(path, exc)) from None
    fcntl.flock(fd, fcntl.LOCK_EX)  # held while it is written: remove_stale_siblings leaves it alone
    try:
        yield Path(tmp)
        os.chmod(tmp, 0o666 & ~_UMASK)  # mkstemp makes 0600; outputs should read like any file
        os.replace(tmp, path)
    except BaseException as exc:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(tmp)
        if isinstance(exc, OSError):
            raise SceneError(path, write_fault(path, exc)) from None
        raise
    finally:
        os.close(fd)


def remove_stale_siblings(path) -> int:
    """Delete the temporaries that killed writers of ``path`` left beside it (:func:`atomic_path`'s,
    and those of a rewrite of one: ``.NAME.*.tmp.EXT``, ``..NAME.*.tmp.*.tmp.EXT``), as large as the
    output; those a live writer holds locked are left alone. For outputs written without a folder
    lock (a cloud: two fusions into one PLY may run at once)."""
    path = Path(path)
    ours = re.compile(r"\.+" + re.escape(path.stem) + r"\..*\.tmp" + re.escape(path.suffix))
    count = 0
    for p in path.parent.glob(".*"):
        if ours.fullmatch(p.name) and p.is_file() and _unlocked(p):
            p.unlink(missing_ok=True)
            count += 1
    return count


def _unlocked(path: Path) -> bool:
    """Whether no process holds a ``flock`` on ``path`` (its writer is gone); False where it is held
    or ``path`` cannot be opened (gone already: renamed into place just now)."""
    import fcntl

    try:
        with open(path, "rb") as f:
            fcntl.flock(f, fcntl.LOCK_EX | fcntl.LOCK_NB)  # released again when closed
        return True
    except OSError:  # BlockingIOError among them: held
        return False


def _cwd_and_parents() -> tuple:
    try:
        cwd = Path.cwd()
    except OSError:  # the current folder was removed
        return ()
    return (cwd, *cwd.parents)


def _marked(path: Path, marker: str, owner: tuple[str, str] | None) -> bool:
    """Whether ``path`` holds ``marker``, and where ``owner`` = (key, value) is given, a JSON object
    with that key and value in it (a name as common as manifest.json does not make a folder ours)."""
    if not (path / marker).is_file():
        return False
    try:
        return owner is None or read_json_object(path / marker).get(owner[0]) == owner[1]
    except SceneError:
        return False


def check_replaceable(path, marker: str, owner: tuple[str, str] | None = None):
    """Refuse (:class:`SceneError`) an output folder that exists, is not empty and lacks ``marker``
    (the file an earlier run of the same step wrote last; with ``owner``, see :func:`_marked`): a
    user's unrelated folder is never replaced."""
    path = Path(path)
    if path.exists() and not (path.is_dir() and (not any(path.iterdir()) or _marked(path, marker, owner))):
        raise SceneError(path, f"exists and was not written by this step (no {marker}"
                               f"{f' of {owner[0]} {owner[1]!r}' if owner else ''}); choose another output")
    if path.is_dir() and path.resolve() in _cwd_and_parents():  # replaced whole, it would leave the shell nowhere
        raise SceneError(path, "is the current folder (or holds it), which this step replaces whole; "
                               "give it by name from the folder above")


@contextlib.contextmanager
def atomic_dir(path, marker: str, owner: tuple[str, str] | None = None):
    """Yield a temporary folder next to ``path``; on success it takes ``path``'s place.

    ``path`` must pass :func:`check_replaceable`. On any exception the temporary folder is removed
    and ``path`` is left as it was. A killed writer's folder (``.NAME.*.tmp`` beside ``path``, as large
    as the output: a COLMAP workspace, a scene with its images) is removed by the next writer of
    ``path``: the folder holds a ``flock`` on a file of its own while it is written, which the kernel
    releases when the writer dies, so a folder being written by another process is left alone.
    """
    import fcntl
    import shutil

    path = Path(path)
    check_replaceable(path, marker, owner)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise SceneError(path, write_fault(path, exc)) from None
    remove_stale_dirs(path)
    try:
        tmp = Path(tempfile.mkdtemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent))
    except OSError as exc:  # a read-only or full disk: one line naming the output
        raise SceneError(path, write_fault(path, exc)) from None
    # locked before it takes its name: a cleaner never sees the lock file unlocked while we live
    lock = open(tmp / ".writer.new", "w")
    try:
        fcntl.flock(lock, fcntl.LOCK_EX)
        os.replace(tmp / ".writer.new", tmp / _WRITER_LOCK)
        yield tmp
        os.chmod(tmp, 0o777 & ~_UMASK)
        # Unlinked while still held: the output never carries it, and a cleaner meanwhile sees a
        # folder just modified (too young to be stale).
        (tmp / _WRITER_LOCK).unlink()
        if path.exists():
            # renamed straight to its .old name: a .old folder exists only holding the previous output
            old = path.parent / f".{path.name}.{secrets.token_hex(4)}.old"
            os.replace(path, old)
            os.replace(tmp, path)
            shutil.rmtree(old, ignore_errors=True)
        else:
            os.replace(tmp, path)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    finally:
        lock.close()


def remove_stale_dirs(path, min_age_s: float = 60.0) -> int:
    """Delete the folders killed :func:`atomic_dir` writers of ``path`` left beside it: a ``.tmp`` folder
    whose writer lock nobody holds (or, without one, older than ``min_age_s``: killed between making it
    and locking it), and a ``.old`` one (the previous output, killed while swapped out) once ``path``
    exists again. Returns how many were removed."""
    import shutil
    import time

    path, count = Path(path), 0
    # mkdtemp's names: ours is ".NAME.<8 random>.tmp", never another output's (".NAME.v2.<8>.tmp")
    ours = re.compile(rf"\.{re.escape(path.name)}\.[a-z0-9_]{{8}}\.(tmp|old)")
    for p in path.parent.glob(f".{glob.escape(path.name)}.*"):
        if not (ours.fullmatch(p.name) and p.is_dir()):
            continue
        if p.suffix == ".old":
            stale = path.exists()
        elif (p / _WRITER_LOCK).is_file():
            stale = _unlocked(p / _WRITER_LOCK)  # not while being written, nor renamed into place just now
        else:
            try:
                stale = time.time() - p.stat().st_mtime > min_age_s
            except FileNotFoundError:
                stale = False
        if stale:
            shutil.rmtree(p, ignore_errors=True)
            count += 1
    return count


@contextlib.contextmanager
def folder_lock(folder, what: str):
    """Hold ``folder/run.lock`` exclusively while a step writes into ``folder``.

    An advisory ``flock``: the kernel releases it when the process ends, SIGKILL included, so a
    killed run never leaves the folder locked. A second writer gets one :class:`SceneError`. A
    folder the lock created that holds nothing else when it is released (the step stopped before
    writing anything) is removed again.
    """
    import fcntl

    folder = Path(folder)
    created = not folder.exists()
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise SceneError(folder, write_fault(folder, exc)) from None
    try:
        f = open(folder / "run.lock", "a+")
    except OSError as exc:  # a folder in its place, or a folder not to write in
        if created:
            with contextlib.suppress(OSError):  # the error to give is the lock's
                folder.rmdir()
        raise SceneError(folder / "run.lock", write_fault(folder / "run.lock", exc)) from None
    try:
        fcntl.flock(f, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        f.close()
        raise SceneError(folder, f"another {what} is writing into this folder (run.lock is held); "
                                 "wait for it to finish or choose another output") from None
    try:
        f.truncate(0)
        f.write(f"{os.getpid()}\n")
        f.flush()
        yield
    finally:
        try:  # still holding the lock: no other writer can have started in here
            if created and [p.name for p in folder.iterdir()] == ["run.lock"]:
                (folder / "run.lock").unlink()
                folder.rmdir()
        except OSError:
            pass
        finally:
            f.close()


def remove_stale_temporaries(folder) -> int:
    """Delete what killed writers left: :func:`atomic_path`'s temporaries under ``folder``. Call it
    only while holding :func:`folder_lock`, when no writer of this folder can be running."""
    count = 0
    for p in Path(folder).rglob(_TEMPORARY):
        if p.is_file():
            p.unlink(missing_ok=True)
            count += 1
    return count


def finished_files(folder, pattern: str) -> list[Path]:
    """The files in ``folder`` matching ``pattern`` (``"*.pfm"``), sorted, without :func:`atomic_path`'s
    temporaries: they end in the target's suffix too, and a killed writer leaves them behind."""
    return sorted(p for p in Path(folder).glob(pattern) if not fnmatch.fnmatch(p.name, _TEMPORARY))


def file_stamps(folder, names) -> list:
    """``[name, size, mtime_ns]`` of each of ``names`` in ``folder``, ``[name]`` alone for one that
    cannot be read: what a record compares to tell whether its inputs changed since."""
    stamps = []
    for name in names:
        try:
            st = (Path(folder) / name).stat()
            stamps.append([name, st.st_size, st.st_mtime_ns])
        except OSError:
            stamps.append([name])
    return stamps


def write_bytes_atomic(path, data: bytes):
    with atomic_path(path) as tmp:
        Path(tmp).write_bytes(data)


def text_bytes(text: str) -> bytes:
    """``text`` as UTF-8; a path that is not UTF-8 (Python holds its bytes as lone surrogates) is
    written back as the bytes it was named with, not refused."""
    return text.encode("utf-8", errors="surrogateescape")


def write_text_atomic(path, text: str):
    write_bytes_atomic(path, text_bytes(text))


def _finite(obj):
    """``obj`` with every non-finite float (NaN, inf; numpy's too) replaced by None."""
    if isinstance(obj, dict):
        return {k: _finite(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_finite(v) for v in obj]
    if isinstance(obj, (float, np.floating)):
        return float(obj) if np.isfinite(obj) else None
    return obj


def json_text(obj, indent: int | None = 2, default=None) -> str:
    """``obj`` as strict JSON text (a newline after it when indented): NaN and infinities, which
    Python's ``json`` writes as tokens no other JSON reader takes, become ``null``."""
    text = json.dumps(_finite(obj), indent=indent, default=default, allow_nan=False)
    return text + "\n" if indent is not None else text


def write_json_atomic(path, obj, indent: int | None = 2, default=None):
    """``obj`` written to ``path`` as :func:`json_text`, atomically."""
    write_text_atomic(path, json_text(obj, indent, default))


def check_finite_points(path, points: np.ndarray) -> None:
    """Refuse a cloud's points ``(N, 3)`` holding NaN or inf (:class:`SceneError` naming ``path``)."""
    if not np.isfinite(points).all():
        raise SceneError(path, "point cloud holds NaN or infinite coordinates")


def _no_figure(word: str) -> None:
    """NaN and Infinity, which JSON has not but Python's reader takes (and `supermvs-eval --json`
    wrote before 2026-12-23), read as null: a figure without a value."""
    return None


def read_json_object(path) -> dict:
    """The JSON object in ``path``; a missing or unreadable file, or JSON that is not an object, is a
    :class:`SceneError` naming it (records are read by key, so a list or a number must stop here)."""
    try:
        data = json.loads(read_text(path), parse_constant=_no_figure)
    except FileNotFoundError:
        raise SceneError(path, "missing file") from None
    except (OSError, ValueError) as exc:  # JSON and UTF-8 decoding errors are ValueErrors
        raise SceneError(path, f"unreadable: {exc}") from None
    except RecursionError:  # a few kB of nested brackets
        raise SceneError(path, "unreadable: nested too deeply") from None
    if not isinstance(data, dict):
        raise SceneError(path, f"not a JSON object (a {type(data).__name__})")
    return data


# ---------------------------------------------------------------- PFM

def _regular_size(path) -> int | None:
    """``path``'s size; what is there but not a regular file (a FIFO would wait for ever, a device
    such as ``/dev/zero`` never end) is a :class:`FormatError`; None where it cannot be looked at
    (the read that follows says why)."""
    try:
        info = os.stat(path)
    except OSError:
        return None
    if not stat.S_ISREG(info.st_mode):
        raise FormatError(path, "not a regular file")
    return info.st_size


def file_ends_with(path, tail: bytes) -> bool:
    """Whether ``path`` is a file whose last bytes are ``tail`` (a format's closing mark), read alone."""
    try:
        with open(path, "rb") as f:
            f.seek(0, 2)
            if f.tell() < len(tail):
                return False
            f.seek(-len(tail), 2)
            return f.read() == tail
    except OSError:
        return False


def read_text(path, encoding: str = "utf-8") -> str:
    """``Path(path).read_text(encoding)``, its exceptions included, of a regular file only."""
    _regular_size(path)
    return Path(path).read_text(encoding=encoding)


def read_file(path: Path, limit: int | None = None) -> bytes:
    """``path``'s bytes, its first ``limit`` of them when given; an unreadable file, or one that is
    not a regular file, is a :class:`FormatError` naming it."""
    size = _regular_size(path)
    try:
        with open(path, "rb") as f:  # a read allocates its whole size first: never more than the file
            return f.read() if limit is None or size is None else f.read(min(limit, size))
    except OSError as exc:
        raise FormatError(path, f"cannot read: {exc.strerror or exc}") from None


PFM_HEADER_LIMIT = 128  # bytes: three short tokens


def _pfm_header(path: Path, raw: bytes) -> tuple[int, int, int, float, int]:
    """``(channels, width, height, scale, data offset)`` of a PFM file's first bytes."""
    # Header: three whitespace-separated tokens lines, then exactly one whitespace byte.
    m = re.match(rb"(P[Ff])\s+(\d+)\s+(\d+)\s+([-+0-9.eE]+)\s", raw)
    if m is None:
        raise FormatError(path, "not a PFM file (bad header)")
    channels = 3 if m.group(1) == b"PF" else 1
    width, height = int(m.group(2)), int(m.group(3))
    try:
        scale = float(m.group(4))
    except ValueError:
        raise FormatError(path, "not a PFM file (bad scale)") from None
    if width <= 0 or height <= 0 or scale == 0:
        raise FormatError(path, f"bad PFM header (size {width}x{height}, scale {scale})")
    return channels, width, height, scale, m.end()


def read_pfm(path) -> np.ndarray:
    """Read a PFM file into float32 ``(H, W)`` (``Pf``) or ``(H, W, 3)`` (``PF``), top row first."""
    path = Path(path)
    channels, width, height, scale, offset = _pfm_header(path, read_file(path, PFM_HEADER_LIMIT))
    dtype = "<f4" if scale < 0 else ">f4"
    count = width * height * channels
    body = read_file(path, offset + 4 * count)[offset:]
    if len(body) < 4 * count:
        raise FormatError(path, f"truncated PFM: {len(body)} data bytes, expected {4 * count}")
    data = np.frombuffer(body, dtype=dtype, count=count).astype(np.float32)
    shape = (height, width, 3) if channels == 3 else (height, width)
    return np.ascontiguousarray(np.flipud(data.reshape(shape)))


def read_depth_pfm(path) -> np.ndarray:
    """A depth map ``(H, W)`` float32 from a one-channel PFM; NaN, inf and depths <= 0 read as 0 (no
    depth), as fusion and the evaluations treat them (another tool's maps may mark holes so)."""
    depth = read_pfm(path)
    if depth.ndim != 2:
        raise FormatError(path, "depth map must have one channel")
    return np.where(np.isfinite(depth) & (depth > 0), depth, 0).astype(np.float32)


def read_pfm_like(path, shape: tuple, like) -> np.ndarray:
    """A PFM map (confidence, ground truth) that must be ``shape``, the size of the map in ``like``."""
    data = read_pfm(path)
    if data.shape != tuple(shape):
        raise FormatError(path, f"size {data.shape} differs from {like}'s {tuple(shape)}")
    return data


def has_confidence(run_dir) -> bool:
    """Whether the run ``run_dir`` has confidence maps (a ``confidence/`` folder; a run without them
    is read without its photometric filter); a file of that name is a :class:`SceneError`, not a run
    without confidence."""
    path = Path(run_dir) / "confidence"
    if path.exists() and not path.is_dir():
        raise SceneError(path, "not a folder")
    return path.is_dir()


def read_confidence_pfm(path, shape: tuple, like) -> np.ndarray:
    """A confidence map that must be ``shape``, the size of the depth map in ``like``; NaN and inf read
    as 0 (no confidence), so that no threshold keeps them and no cloud's ``quality`` is infinite."""
    conf = read_pfm_like(path, shape, like)
    return np.where(np.isfinite(conf), conf, 0).astype(np.float32)


def pfm_is_whole(path) -> bool:
    """Whether ``path`` is a PFM file with all the data its header announces, from its header and
    size alone (the data is not read): a write cut short by a crash leaves less."""
    path = Path(path)
    try:
        channels, width, height, _, offset = _pfm_header(path, read_file(path, PFM_HEADER_LIMIT))
        return path.stat().st_size >= offset + 4 * width * height * channels
    except (OSError, FormatError):
        return False


def write_pfm(path, image: np.ndarray):
    """Write float32 ``(H, W)`` or ``(H, W, 3)`` as little-endian PFM, atomically."""
    image = np.asarray(image, dtype=np.float32)
    if image.ndim == 3 and image.shape[2] == 1:
        image = image[:, :, 0]
    if image.ndim == 2:
        tag = b"Pf"
    elif image.ndim == 3 and image.shape[2] == 3:
        tag = b"PF"
    else:
        raise ValueError(f"PFM holds (H, W) or (H, W, 3) arrays, got shape {image.shape}")
    h, w = image.shape[:2]
    header = tag + b"\n%d %d\n-1.0\n" % (w, h)
    body = np.flipud(image).astype("<f4").tobytes()
    write_bytes_atomic(path, header + body)


# ---------------------------------------------------------------- PLY

_PLY_TYPES = {
    "char": "i1", "int8": "i1", "uchar": "u1", "uint8": "u1",
    "short": "i2", "int16": "i2", "ushort": "u2", "uint16": "u2",
    "int": "i4", "int32": "i4", "uint": "u4", "uint32": "u4",
    "float": "f4", "float32": "f4", "double": "f8", "float64": "f8",
}
_PLY_NAMES = {code: name for name, code in reversed(_PLY_TYPES.items())}  # each code's first (PLY 1.0) name
_PLY_BINARY = ("binary_little_endian", "binary_big_endian")
PLY_HEADER_LIMIT = 1 << 16  # bytes: a header is a few lines; a file without end_header in these is no PLY


def ply_header(record: np.dtype, count: str) -> bytes:
    """The header of a binary little-endian PLY whose vertices are ``record``s (little-endian
    fields), ``count`` of them (as written: a fixed-width count can be patched later)."""
    props = "".join(f"property {_PLY_NAMES[record[n].str[1:]]} {n}\n" for n in record.names)
    return f"ply\nformat binary_little_endian 1.0\nelement vertex {count}\n{props}end_header\n".encode("ascii")


def write_ply(path, points: np.ndarray, colors: np.ndarray | None = None, normals: np.ndarray | None = None):
    """Write a binary little-endian PLY: float32 x y z, optional float32 nx ny nz, uchar red green blue.

    ``points`` is ``(N, 3)``; ``colors`` ``(N, 3)`` uint8 (floats in [0, 1] are scaled);
    ``normals`` ``(N, 3)``.
    """
    points = np.asarray(points, dtype=np.float32).reshape(-1, 3)
    n = len(points)
    fields = [("x", "<f4"), ("y", "<f4"), ("z", "<f4")]
    if normals is not None:
        fields += [("nx", "<f4"), ("ny", "<f4"), ("nz", "<f4")]
    if colors is not None:
        fields += [("red", "u1"), ("green", "u1"), ("blue", "u1")]
    rec = np.empty(n, dtype=fields)
    rec["x"], rec["y"], rec["z"] = points.T
    if normals is not None:
        normals = np.asarray(normals, dtype=np.float32).reshape(n, 3)
        rec["nx"], rec["ny"], rec["nz"] = normals.T
    if colors is not None:
        colors = np.asarray(colors)
        if colors.dtype != np.uint8:
            colors = np.clip(np.round(colors * 255.0), 0, 255).astype(np.uint8)
        colors = colors.reshape(n, 3)
        rec["red"], rec["green"], rec["blue"] = colors.T
    write_bytes_atomic(path, ply_header(rec.dtype, str(n)) + rec.tobytes())


def _ply_header(path: Path) -> tuple[str | None, int, list, int]:
    """``(format, vertex count, [(property, numpy type)], body offset)`` of a PLY's header, read
    alone (its body is read once its size is known)."""
    raw = read_file(path, PLY_HEADER_LIMIT)
    end = raw.find(b"end_header")
    if not raw.startswith(b"ply") or end < 0:
        raise FormatError(path, "not a PLY file")
    newline = raw.find(b"\n", end)
    if newline < 0:
        raise FormatError(path, "PLY header does not end with a line break")
    body_start = newline + 1
    header = raw[:end].decode("ascii", errors="replace").splitlines()
    fmt, count, fields, in_vertex = None, None, [], False
    for number, line in enumerate(header, 1):
        tok = line.split()
        if not tok:
            continue
        try:
            if tok[0] == "format":
                fmt = tok[1]
            elif tok[0] == "element":
                in_vertex = tok[1] == "vertex"
                if in_vertex:
                    count = int(tok[2])
                    if count < 0:
                        raise ValueError
                elif count is None:
                    raise FormatError(path, "PLY elements before 'vertex' are not supported")
            elif tok[0] == "property" and in_vertex:
                if tok[1] == "list" or tok[1] not in _PLY_TYPES:
                    raise FormatError(path, f"unsupported vertex property: {line.strip()[:80]}")
                fields.append((tok[2], _PLY_TYPES[tok[1]]))
        except (IndexError, ValueError):
            raise FormatError(path, f"malformed PLY header line {number}: {line.strip()[:80]!r}") from None
    if count is None or not fields:
        raise FormatError(path, "PLY has no vertex element")
    names = [f[0] for f in fields]
    if len(set(names)) != len(names):
        raise FormatError(path, "PLY vertex properties repeat a name")
    if not {"x", "y", "z"} <= set(names):
        raise FormatError(path, "PLY vertices lack x, y, z")
    return fmt, count, fields, body_start


def ply_is_whole(path) -> bool:
    """Whether ``path`` is a binary PLY with all the vertices its header announces, from its header
    and size alone (an ASCII one is read whole): a write cut short by a crash leaves less."""
    path = Path(path)
    try:
        fmt, count, fields, body_start = _ply_header(path)
        if fmt not in _PLY_BINARY:  # ASCII (or no PLY format): what reading it says
            read_ply(path)
            return True
        return path.stat().st_size >= body_start + np.dtype([(n, t) for n, t in fields]).itemsize * count
    except (OSError, FormatError):
        return False


def read_ply(path) -> dict[str, np.ndarray]:
    """Read the vertices of a PLY (ascii or binary, either endianness) without Open3D.

    Returns ``{"points": (N, 3)}`` (float64 where the file holds doubles or text, such as a
    georeferenced cloud's, float32 otherwise) plus ``"colors"`` ``(N, 3)`` uint8 and
    ``"normals"`` ``(N, 3)`` float32 and ``"quality"`` ``(N,)`` float32 when present. Faces and other elements are ignored
    when they follow the vertices.
    """
    path = Path(path)
    fmt, count, fields, body_start = _ply_header(path)
    names = [f[0] for f in fields]
    if fmt == "ascii":
        raw = read_file(path)
        lines = raw[body_start:].decode("ascii", errors="replace").split("\n")
        rows = [r.split()[: len(fields)] for r in lines if r.strip()][:count]
        if len(rows) < count:
            raise FormatError(path, f"truncated ASCII PLY body: {len(rows)} of {count} vertices")
        try:  # a row short of fields makes the array ragged, or the reshape fail
            table = np.array(rows, dtype=np.float64).reshape(count, len(fields))
        except ValueError:
            raise FormatError(path, "malformed ASCII PLY body") from None
        rec = {name: table[:, i] for i, name in enumerate(names)}
    elif fmt in _PLY_BINARY:
        order = "<" if fmt == "binary_little_endian" else ">"
        dtype = np.dtype([(n, order + t) for n, t in fields])
        raw = read_file(path, body_start + dtype.itemsize * count)
        if len(raw) - body_start < dtype.itemsize * count:
            raise FormatError(path, "truncated binary PLY body")
        rec = np.frombuffer(raw, dtype=dtype, count=count, offset=body_start)
    else:
        raise FormatError(path, f"unknown PLY format {fmt!r}")
    wide = fmt == "ascii" or any(np.dtype(t).itemsize > 4 for n, t in fields if n in ("x", "y", "z"))
    out = {"points": np.stack([rec["x"], rec["y"], rec["z"]], axis=1).astype(np.float64 if wide else np.float32)}
    if {"red", "green", "blue"} <= set(names):
        colors = np.stack([rec["red"], rec["green"], rec["blue"]], axis=1)
        if colors.dtype.kind == "f" and not ((colors >= 0) & (colors <= 255)).all():  # ASCII rows are read as floats
            raise FormatError(path, "colour values outside 0-255 (or not numbers)")
        out["colors"] = colors.astype(np.uint8)
    if {"nx", "ny", "nz"} <= set(names):
        out["normals"] = np.stack([rec["nx"], rec["ny"], rec["nz"]], axis=1).astype(np.float32)
    if "quality" in names:
        out["quality"] = np.asarray(rec["quality"], dtype=np.float32)
    return out

"""Lazy access to pycolmap (the optional 'colmap' extra): only the steps that run COLMAP import it.

COLMAP's calls block in C++ without the GIL, so :func:`run_with_progress` runs one in a thread
and moves a tqdm bar from what it has written so far (files). Never from COLMAP's database: a
second SQLite library in the process (Python's) breaks SQLite's locks on it (measured: SIGBUS).
"""

from __future__ import annotations

import contextlib
import threading

from .errors import COLMAP_EXTRA, DependencyError


def require_pycolmap(what: str):
    """Import and return ``pycolmap``, or raise :class:`DependencyError` saying ``what`` needs it."""
    try:
        import pycolmap
    except ImportError:
        raise DependencyError(f"{what} needs pycolmap, which is in the 'colmap' extra: {COLMAP_EXTRA}") from None
    return pycolmap


@contextlib.contextmanager
def quiet(pycolmap, level: int = 2):
    """COLMAP logs every step on stderr, which buries the progress bars (and our reports say what
    matters): errors only (glog's level 2), or none (3) where we report its errors ourselves."""
    before = pycolmap.logging.minloglevel
    pycolmap.logging.minloglevel = level
    try:
        yield
    finally:
        pycolmap.logging.minloglevel = before


def run_with_progress(fn, poll, total: int, desc: str, unit: str, progress: bool, interval: float = 0.5):
    """Run ``fn()`` in a thread while a bar of ``total`` follows ``poll()`` (a count); return what ``fn`` returns."""
    from tqdm import tqdm

    result, error = [], []

    def work():
        try:
            result.append(fn())
        except BaseException as exc:  # re-raised in the caller's thread
            error.append(exc)

    thread = threading.Thread(target=work, daemon=True)
    with tqdm(total=total, desc=desc, unit=unit, disable=not progress) as bar:
        thread.start()
        while thread.is_alive():
            thread.join(interval)
            done = min(total, poll())
            bar.update(done - bar.n)
        if not error:
            bar.update(total - bar.n)
    if error:
        raise error[0]
    return result[0]

"""Lazy access to Open3D: only code that needs it pays for it, and a missing system
library (Open3D's wheel links libusb-1.0) breaks only those commands, with one line."""

from .errors import DependencyError


def require_open3d():
    """Import and return the ``open3d`` module, or raise :class:`DependencyError`."""
    try:
        import open3d
    except ImportError as exc:  # e.g. "libusb-1.0.so.0: cannot open shared object file"
        hint = ""
        if "libusb" in str(exc):
            hint = " (install the system library: apt-get install libusb-1.0-0)"
        raise DependencyError(f"Open3D could not be loaded: {exc}{hint}") from None
    return open3d

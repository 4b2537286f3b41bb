#!/usr/bin/env bash
# Set up .venv on a fresh machine that has only python3 (what `make demo` and `make test` run first).
set -euo pipefail
PY=${PYTHON:-python3}
VENV=${VENV:-.venv}
is_root() { [ "$(id -u)" = 0 ]; }
apt_install() { # install Debian packages when root, else stop with one line
  if is_root && command -v apt-get >/dev/null; then
    (apt-get install -y -qq "$@" >/dev/null 2>&1) || { apt-get update -qq >/dev/null && apt-get install -y -qq "$@" >/dev/null; }
  else
    echo "error: missing system package(s) $*: run 'sudo apt-get install $*' and try again" >&2; exit 1
  fi
}
if ! "$PY" -c 'import venv, ensurepip' 2>/dev/null; then
  ver=$("$PY" -c 'import sys; print(f"{sys.version_info[0]}.{sys.version_info[1]}")')
  apt_install "python${ver}-venv"
fi
# Open3D's wheel links libusb-1.0 (synthetic scenes, fusion and evaluation need Open3D).
if ! { ldconfig -p 2>/dev/null || /sbin/ldconfig -p 2>/dev/null; } | grep -q 'libusb-1.0.so.0'; then
  apt_install libusb-1.0-0
fi
# The report's test opens pages in a real headless Chromium (Debian's): installed where we can, else it skips.
if ! command -v chromium >/dev/null && is_root && command -v apt-get >/dev/null; then
  apt_install chromium || echo "note: could not install chromium; the report's browser test will skip" >&2
fi
# A .venv whose interpreter is gone (Python upgraded or removed) is made anew, not half-reused.
"$VENV/bin/python" -c '' 2>/dev/null || "$PY" -m venv --clear "$VENV"
# The constraints file pins torch to the CPU build that lies on this project's machines (an
# unpinned torch pulls a multi-GB CUDA build); the package itself asks only for torch>=2.2.
# pip's own status decides (pipefail), not grep's: a failed install never leaves an older .venv marked done.
"$VENV/bin/python" -m pip install -q --disable-pip-version-check -c tools/constraints.txt -e '.[export,test,colmap,ray]' 2>&1 \
  | { grep -v '^WARNING: Location' || true; }
"$VENV/bin/python" -c 'import supermvs_deploy, supermvs_cli, supermvs_export, torch, onnxruntime, open3d' \
  || { echo "error: .venv is incomplete; see the pip messages above" >&2; exit 1; }

"""Property-based fuzzing of every reader: valid files mutated at random must parse or raise our own error.

Each harness starts from a valid file of its format (made by our writers), applies a random
list of mutations (truncation, byte flips, inserted or deleted runs, numbers swapped for huge,
negative or non-finite ones) and calls the reader. The only acceptable outcomes are data and a
:class:`SupermvsError`; any other exception, a run past the deadline or a huge allocation (the
harness traces every case's allocations and allows 64 MB) fails. A short run is part of ``make test``;
``SUPERMVS_FUZZ_EXAMPLES=20000 python -m pytest tests/test_fuzz.py``
is the long one. A crash found becomes a plain regression test below.
"""

import json
import os
import re
import tracemalloc
import shutil
from pathlib import Path

import numpy as np
import pytest

hypothesis = pytest.importorskip("hypothesis", reason="hypothesis is in the 'test' extra")
from hypothesis import HealthCheck, given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

from helpers import asym_camera, write_tiny_scene  # noqa: E402
from supermvs_deploy.errors import SupermvsError  # noqa: E402
from supermvs_deploy.formats import read_pfm, read_ply, write_pfm, write_ply  # noqa: E402
from supermvs_deploy.scene import format_cam, read_cam, read_image, read_pair, write_pair  # noqa: E402

EXAMPLES = int(os.environ.get("SUPERMVS_FUZZ_EXAMPLES", "120"))
FUZZ = settings(max_examples=EXAMPLES, deadline=5000, derandomize=EXAMPLES <= 1000,
                suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow], database=None)
MAX_BYTES = 64 << 20  # the seeds are a few kB; 64 MB is generous
HUGE = [b"0", b"-1", b"4294967296", b"100000", b"99999999999999999999", b"nan", b"inf", b"-inf", b"1e308", b""]


@pytest.fixture(scope="module", autouse=True)
def traced_memory():
    """Python's and NumPy's allocations are traced, so a harness can bound each case's peak."""
    tracemalloc.start()
    yield
    tracemalloc.stop()


def bounded(call, *args):
    """``call(*args)``, failing if it allocated more than ``MAX_BYTES`` at its peak: a mutated size
    field must fail before allocating (an address-space limit would also starve the suite's other
    libraries' threads, which segfaulted)."""
    tracemalloc.reset_peak()
    base = tracemalloc.get_traced_memory()[0]
    try:
        return call(*args)
    finally:
        peak = tracemalloc.get_traced_memory()[1] - base
        assert peak < MAX_BYTES, f"{call.__name__} allocated {peak / 2**20:.0f} MB for a small file"


@st.composite
def mutated(draw, seed: bytes) -> bytes:
    data = bytearray(seed)
    for _ in range(draw(st.integers(1, 4))):
        op = draw(st.sampled_from(["truncate", "flip", "insert", "delete", "number"]))
        n = len(data)
        if op == "truncate":
            del data[draw(st.integers(0, n)):]
        elif op == "flip" and n:
            i = draw(st.integers(0, n - 1))
            data[i] = draw(st.integers(0, 255))
        elif op == "insert":
            i = draw(st.integers(0, n))
            data[i:i] = draw(st.binary(min_size=1, max_size=16))
        elif op == "delete" and n:
            i = draw(st.integers(0, n - 1))
            del data[i:i + draw(st.integers(1, 16))]
        elif op == "number":
            spans = [m.span() for m in re.finditer(rb"-?\d+(\.\d+)?(e[-+]?\d+)?", bytes(data))][:200]
            if spans:
                a, b = draw(st.sampled_from(spans))
                data[a:b] = draw(st.sampled_from(HUGE))
    return bytes(data)


def parses_or_refuses(read, path: Path, payload: bytes):
    path.write_bytes(payload)
    try:
        bounded(read, path)
    except SupermvsError:
        pass


# ------------------------------------------------------------------ seeds

def _cam_seed(minmax: bool) -> bytes:
    text = format_cam(asym_camera())
    if minmax:  # the 'min max' form of the depth line
        lines = text.rstrip("\n").split("\n")
        lines[-1] = "0.5 5.0"
        text = "\n".join(lines) + "\n"
    return text.encode()


def _pair_seed(tmp: Path) -> bytes:
    write_pair(tmp / "pair.txt", {i: [(j, 10.0 - j) for j in range(4) if j != i] for i in range(4)})
    return (tmp / "pair.txt").read_bytes()


def _file_seed(tmp: Path, name: str, write) -> bytes:
    write(tmp / name)
    return (tmp / name).read_bytes()


@pytest.fixture(scope="module")
def seeds(tmp_path_factory):
    d = tmp_path_factory.mktemp("fuzz-seeds")
    rng = np.random.default_rng(0)
    out = {
        "cam": _cam_seed(False), "cam_minmax": _cam_seed(True), "pair": _pair_seed(d),
        "pfm": _file_seed(d, "a.pfm", lambda p: write_pfm(p, rng.random((5, 7)).astype(np.float32))),
        "pfm3": _file_seed(d, "b.pfm", lambda p: write_pfm(p, rng.random((4, 3, 3)).astype(np.float32))),
        "ply": _file_seed(d, "a.ply", lambda p: write_ply(p, rng.random((6, 3)), colors=rng.random((6, 3)),
                                                          normals=rng.random((6, 3)))),
        "ply_ascii": b"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                     b"property float z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n"
                     b"end_header\n1 2 3 4 5 6\n7 8 9 10 11 12\n1.5 2.5 3.5 0 0 0\n",
    }
    tiny = write_tiny_scene(d / "scene", n_views=1, height=8, width=8)
    out["png"] = (tiny / "images" / "00000000.png").read_bytes()
    return out


@pytest.mark.parametrize("kind", ["cam", "cam_minmax"])
def test_cam_parser(seeds, tmp_path, kind):
    @FUZZ
    @given(payload=mutated(seeds[kind]))
    def run(payload):
        (tmp_path / "c_cam.txt").write_bytes(payload)
        for line in ("interval", "minmax"):
            try:
                cam = bounded(read_cam, tmp_path / "c_cam.txt", line)
            except SupermvsError:
                continue
            assert np.isfinite(cam.extrinsic).all() and np.isfinite(cam.intrinsic).all()
            assert cam.depth_max > cam.depth_min > 0

    run()


@pytest.mark.parametrize("kind,reader", [("pair", lambda p: read_pair(p, warn=lambda m: None)), ("pfm", read_pfm),
                                         ("pfm3", read_pfm), ("ply", read_ply), ("ply_ascii", read_ply),
                                         ("png", read_image)])
def test_file_readers(seeds, tmp_path, kind, reader):
    @FUZZ
    @given(payload=mutated(seeds[kind]))
    def run(payload):
        parses_or_refuses(reader, tmp_path / f"fuzz.{kind[:3]}", payload)

    run()


def test_manifest_reader(tmp_path):
    from supermvs_deploy.manifest import read_manifest, sha256

    from supermvs_cli.models import bundled_model

    src = Path(bundled_model())
    seed = json.loads((src / "manifest.json").read_text())
    for entry in seed["graphs"].values():  # tiny stand-ins keep hashing cheap; the hashes match
        (tmp_path / entry["file"]).write_bytes(entry["file"].encode())
        entry["sha256"] = sha256(tmp_path / entry["file"])
    read_manifest_seed = json.dumps(seed, indent=1).encode()
    (tmp_path / "manifest.json").write_bytes(read_manifest_seed)
    read_manifest(tmp_path)  # the seed itself is valid
    from supermvs_deploy.formats import read_json_object

    (tmp_path / "deep.json").write_text('{"a":' * 3000 + "1" + "}" * 3000)  # 6 kB was a RecursionError
    (tmp_path / "manifest.json").write_text('{"a":' * 3000 + "1" + "}" * 3000)
    with pytest.raises(SupermvsError, match="deep.json: unreadable: nested too deeply"):
        read_json_object(tmp_path / "deep.json")
    with pytest.raises(SupermvsError, match="manifest.json: unreadable manifest: nested too deeply"):
        read_manifest(tmp_path)

    @FUZZ
    @given(payload=mutated(read_manifest_seed))
    def run(payload):
        (tmp_path / "manifest.json").write_bytes(payload)
        try:
            bounded(read_manifest, tmp_path)
        except SupermvsError:
            pass

    run()


@pytest.mark.parametrize("binary", [True, False])
def test_colmap_model_reader(tmp_path, binary):
    pytest.importorskip("pycolmap")
    from helpers import pycolmap_model
    from supermvs_deploy.colmap_formats import read_model

    cams = [asym_camera(axis_angle=(0.1, -0.2 + 0.05 * i, 0.05), t=(0.3 + 0.1 * i, -0.1, 2.0)) for i in range(3)]
    pts = np.random.default_rng(0).uniform([-0.4, -0.3, 0.3], [0.4, 0.3, 1.0], (8, 3))
    rec = pycolmap_model(cams, ["a.png", "b.png", "c.png"], pts, [(48, 64)] * 3)
    seed_dir = tmp_path / "seed"
    seed_dir.mkdir()
    (rec.write_binary if binary else rec.write_text)(str(seed_dir))
    files = sorted(p.name for p in seed_dir.iterdir())
    read_model(seed_dir)

    @FUZZ
    @given(which=st.sampled_from(files), data=st.data())
    def run(which, data):
        work = tmp_path / "work"
        shutil.rmtree(work, ignore_errors=True)
        shutil.copytree(seed_dir, work)
        (work / which).write_bytes(data.draw(mutated((seed_dir / which).read_bytes())))
        try:
            bounded(read_model, work)
        except SupermvsError:
            pass

    run()


def test_colmap_dense_map_reader(tmp_path):
    from supermvs_deploy.colmap_formats import read_dense_map, write_dense_map

    write_dense_map(tmp_path / "seed.bin", np.random.default_rng(0).random((5, 6)).astype(np.float32))
    seed = (tmp_path / "seed.bin").read_bytes()

    @FUZZ
    @given(payload=mutated(seed))
    def run(payload):
        parses_or_refuses(read_dense_map, tmp_path / "fuzz.bin", payload)

    run()


# ------------------------------------------------------------------ what the fuzzers found, kept as plain tests

def test_huge_pfm_header_fails_before_allocating(tmp_path):
    (tmp_path / "h.pfm").write_bytes(b"Pf\n100000 100000\n-1.0\n" + b"\0" * 16)
    with pytest.raises(SupermvsError, match="truncated PFM"):
        read_pfm(tmp_path / "h.pfm")


@pytest.mark.parametrize("header,fault", [
    (b"ply\nformat binary_little_endian 1.0\nelement vertex\nproperty float x\nend_header\n", "malformed PLY header"),
    (b"ply\nformat binary_little_endian 1.0\nelement vertex \x00\nproperty float x\nend_header\n", "malformed PLY header"),
    (b"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float x\nproperty float y\n"
     b"property float z\nend_header\n1 2 3 4\n", "repeat a name"),
    (b"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nend_header", "does not end with a line break"),
])
def test_ply_headers_the_fuzzer_broke(tmp_path, header, fault):
    (tmp_path / "a.ply").write_bytes(header)
    with pytest.raises(SupermvsError, match=fault):
        read_ply(tmp_path / "a.ply")


def test_cam_with_depth_min_zero_is_refused(tmp_path):
    (tmp_path / "c_cam.txt").write_bytes(_cam_seed(True).replace(b"0.5 5.0", b"0 5.0"))
    with pytest.raises(SupermvsError, match="depth_min must be positive"):
        read_cam(tmp_path / "c_cam.txt", depth_line="interval")


def test_colmap_text_ids_beyond_64_bits(tmp_path):
    from supermvs_deploy.colmap_formats import _read_points_txt

    (tmp_path / "points3D.txt").write_text("99999999999999999999 0 0 1 10 20 30 0.5 1 0\n")
    with pytest.raises(SupermvsError, match="does not fit in 64 bits"):
        _read_points_txt(tmp_path / "points3D.txt")

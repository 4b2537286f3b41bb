import json
import os
from pathlib import Path

import numpy as np
import pytest

from supermvs_deploy.errors import FormatError, SceneError
from supermvs_deploy.formats import (atomic_dir, atomic_path, finished_files, folder_lock, json_text, pfm_is_whole,
                                     read_depth_pfm, read_json_object, read_pfm, read_pfm_like, read_ply,
                                     remove_stale_dirs, write_pfm, write_ply)


@pytest.mark.parametrize("shape", [(7, 5), (4, 6, 3)])
def test_pfm_round_trip(tmp_path, shape):
    a = np.random.default_rng(0).normal(size=shape).astype(np.float32)
    write_pfm(tmp_path / "a.pfm", a)
    b = read_pfm(tmp_path / "a.pfm")
    assert b.shape == shape and b.dtype == np.float32
    np.testing.assert_array_equal(a, b)


def test_pfm_big_endian_and_row_order(tmp_path):
    a = np.arange(12, dtype=np.float32).reshape(3, 4)  # row 0 on top
    body = np.flipud(a).astype(">f4").tobytes()  # PFM stores the bottom row first
    (tmp_path / "b.pfm").write_bytes(b"Pf\n4 3\n1.0\n" + body)
    np.testing.assert_array_equal(read_pfm(tmp_path / "b.pfm"), a)


@pytest.mark.parametrize("data,fault", [(b"P6\n4 3\n255\n", "bad header"),
                                        (b"Pf\n4 3\n-1.0\n" + b"\0" * 10, "truncated")])
def test_pfm_malformed(tmp_path, data, fault):
    (tmp_path / "x.pfm").write_bytes(data)
    with pytest.raises(FormatError, match=fault) as err:
        read_pfm(tmp_path / "x.pfm")
    assert "x.pfm" in str(err.value)


@pytest.mark.parametrize("data,whole", [(b"Pf\n4 3\n-1.0\n" + b"\0" * 48, True), (b"PF\n4 3\n-1.0\n" + b"\0" * 143, False),
                                        (b"Pf\n4 3\n-1.0\n" + b"\0" * 47, False), (b"P6\n4 3\n255\n", False), (b"", False)])
def test_a_pfm_is_whole_when_it_has_the_data_its_header_announces(tmp_path, data, whole):
    (tmp_path / "x.pfm").write_bytes(data)
    assert pfm_is_whole(tmp_path / "x.pfm") is whole
    assert not pfm_is_whole(tmp_path / "missing.pfm")


def test_ply_round_trip_with_normals_and_colors(tmp_path):
    rng = np.random.default_rng(1)
    p = rng.normal(size=(50, 3)).astype(np.float32)
    n = rng.normal(size=(50, 3)).astype(np.float32)
    c = rng.integers(0, 256, size=(50, 3)).astype(np.uint8)
    write_ply(tmp_path / "p.ply", p, colors=c, normals=n)
    head = (tmp_path / "p.ply").read_bytes()[:200]
    assert b"format binary_little_endian 1.0" in head and b"property uchar red" in head
    out = read_ply(tmp_path / "p.ply")
    np.testing.assert_array_equal(out["points"], p)
    np.testing.assert_array_equal(out["normals"], n)
    np.testing.assert_array_equal(out["colors"], c)


def test_ply_reads_ascii_and_big_endian(tmp_path):
    (tmp_path / "a.ply").write_text("ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
                                    "property float z\nend_header\n1 2 3\n4 5 6\n")
    np.testing.assert_array_equal(read_ply(tmp_path / "a.ply")["points"], [[1, 2, 3], [4, 5, 6]])
    body = np.array([[1, 2, 3]], ">f4").tobytes()
    (tmp_path / "b.ply").write_bytes(b"ply\nformat binary_big_endian 1.0\nelement vertex 1\nproperty float x\n"
                                     b"property float y\nproperty float z\nend_header\n" + body)
    np.testing.assert_array_equal(read_ply(tmp_path / "b.ply")["points"], [[1, 2, 3]])
    head = "ply\nformat ascii 1.0\nelement vertex {}\nproperty float x\nproperty float y\nproperty float z\nend_header\n"
    (tmp_path / "e.ply").write_text(head.format(0))  # an empty cloud is a cloud (it read as "truncated")
    assert read_ply(tmp_path / "e.ply")["points"].shape == (0, 3)
    (tmp_path / "t.ply").write_text(head.format(5) + "1 2 3\n4 5 6\n")  # it read as "malformed"
    with pytest.raises(FormatError, match="t.ply: truncated ASCII PLY body: 2 of 5 vertices"):
        read_ply(tmp_path / "t.ply")
    (tmp_path / "m.ply").write_text(head.format(2) + "1 2 3\n4 5\n")
    with pytest.raises(FormatError, match="m.ply: malformed ASCII PLY body"):
        read_ply(tmp_path / "m.ply")
    rgb = ("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\n"
           "property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n1 2 3 {}\n")
    (tmp_path / "c.ply").write_text(rgb.format("0 128 255"))
    assert read_ply(tmp_path / "c.ply")["colors"].tolist() == [[0, 128, 255]]
    for colour in ("0 nan 255", "0 300 1", "-1 0 0"):  # cast to uint8 they were other colours, with a warning
        (tmp_path / "c.ply").write_text(rgb.format(colour))
        with pytest.raises(FormatError, match="c.ply: colour values outside 0-255"):
            read_ply(tmp_path / "c.ply")


def test_a_reader_refuses_what_is_not_a_regular_file(tmp_path):
    from supermvs_deploy.scene import read_cam, read_pair

    os.mkfifo(tmp_path / "fifo")  # opening it would wait for a writer for ever; /dev/zero never ends
    for reader in (read_ply, read_pfm, read_json_object, read_cam, read_pair):
        for path in (tmp_path / "fifo", Path("/dev/zero")):
            with pytest.raises(FormatError, match=f"{path.name}: not a regular file"):
                reader(path)


def test_a_reader_reads_no_more_than_the_header_announces_and_the_file_holds(tmp_path):
    import tracemalloc

    head = (b"ply\nformat binary_little_endian 1.0\nelement vertex {}\n"
            b"property float x\nproperty float y\nproperty float z\nend_header\n")
    with open(tmp_path / "tail.ply", "wb") as f:  # 2 points, then 256 MB (sparse: no disk) a reader must leave
        f.write(head.replace(b"{}", b"2") + np.ones((2, 3), "<f4").tobytes())
        f.truncate(1 << 28)
    (tmp_path / "big.ply").write_bytes(head.replace(b"{}", b"100000000000") + b"\0" * 24)  # 1.2 TB announced
    tracemalloc.start()
    try:
        assert read_ply(tmp_path / "tail.ply")["points"].shape == (2, 3)
        with pytest.raises(FormatError, match="big.ply: truncated binary PLY body"):
            read_ply(tmp_path / "big.ply")
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert peak < 4 << 20, peak
    (tmp_path / "long.ply").write_bytes(b"ply\n" + b"comment x\n" * 10000 + b"end_header\n")  # header over 64 KiB
    with pytest.raises(FormatError, match="long.ply: not a PLY file"):
        read_ply(tmp_path / "long.ply")


def test_ply_readable_by_open3d(tmp_path):
    from supermvs_deploy._open3d import require_open3d

    o3d = require_open3d()
    p = np.random.default_rng(2).normal(size=(20, 3)).astype(np.float32)
    write_ply(tmp_path / "o.ply", p, colors=np.full((20, 3), 200, np.uint8))
    pc = o3d.io.read_point_cloud(str(tmp_path / "o.ply"))
    np.testing.assert_allclose(np.asarray(pc.points), p, rtol=1e-6)
    np.testing.assert_allclose(np.asarray(pc.colors), 200 / 255, rtol=1e-6)


def test_atomic_write_leaves_nothing_on_failure(tmp_path):
    with pytest.raises(RuntimeError):
        with atomic_path(tmp_path / "out.pfm") as tmp:
            tmp.write_bytes(b"half")
            raise RuntimeError("interrupted")
    assert list(tmp_path.iterdir()) == []


def test_a_file_on_the_way_to_an_output_is_named(tmp_path):
    (tmp_path / "f").write_text("x")
    for target in (tmp_path / "f" / "o.ply", tmp_path / "f" / "sub" / "o.ply"):  # the OS said "File exists"
        with pytest.raises(SceneError, match=f"cannot write: {tmp_path / 'f'} is a file, not a folder"):
            with atomic_path(target) as tmp:
                tmp.write_bytes(b"x")
        with pytest.raises(SceneError, match=f"cannot write: {tmp_path / 'f'} is a file, not a folder"):
            with atomic_dir(target.parent / "out", "marker.json"):
                pass


def test_depth_maps_read_one_channel_with_holes_as_zero(tmp_path):
    write_pfm(tmp_path / "d.pfm", np.array([[1.5, np.nan, np.inf], [-2, 0, 3]], np.float32))
    np.testing.assert_array_equal(read_depth_pfm(tmp_path / "d.pfm"), [[1.5, 0, 0], [0, 0, 3]])
    write_pfm(tmp_path / "c.pfm", np.ones((2, 3, 3), np.float32))
    with pytest.raises(FormatError, match="depth map must have one channel") as err:
        read_depth_pfm(tmp_path / "c.pfm")
    assert str(err.value).startswith(str(tmp_path / "c.pfm"))
    # a confidence map of another size (or with three channels) than its depth map
    for shape in ((2, 4), (2, 3, 3)):
        write_pfm(tmp_path / "k.pfm", np.ones(shape, np.float32))
        with pytest.raises(FormatError, match=rf"k.pfm: size \({shape[0]}, {shape[1]}.* differs from .*d.pfm's \(2, 3\)"):
            read_pfm_like(tmp_path / "k.pfm", (2, 3), tmp_path / "d.pfm")
    write_pfm(tmp_path / "k.pfm", np.ones((2, 3), np.float32))
    assert read_pfm_like(tmp_path / "k.pfm", (2, 3), tmp_path / "d.pfm").shape == (2, 3)


@pytest.mark.parametrize("data,fault", [(b"[1, 2]", "not a JSON object \\(a list\\)"), (b"3", "not a JSON object"),
                                        (b"{1", "unreadable"), (b"\xff{}", "unreadable")])
def test_a_record_that_is_not_a_json_object_is_one_error(tmp_path, data, fault):
    path = tmp_path / "rec.json"
    path.write_bytes(data)
    with pytest.raises(SceneError, match=fault) as err:
        read_json_object(path)
    assert str(err.value).startswith(str(path)) and "\n" not in str(err.value)
    path.write_text('{"f_score": 0.8}')
    assert read_json_object(path) == {"f_score": 0.8}
    # not JSON, but older records hold them: no figure (the report showed nan and inf)
    path.write_text('{"accuracy": NaN, "fscore": -Infinity, "tau": Infinity}')
    assert read_json_object(path) == {"accuracy": None, "fscore": None, "tau": None}
    with pytest.raises(SceneError, match="missing file"):
        read_json_object(tmp_path / "none.json")


def test_json_text_is_strict_json_with_nan_as_null():
    obj = {"a": float("nan"), "b": [1.5, float("inf"), np.float32("-inf")], "c": (np.float64(2.0), None, "x"),
           "d": {"e": True, "f": 3}}
    text = json_text(obj)
    assert text.endswith("}\n") and "NaN" not in text and "Infinity" not in text
    back = json.loads(text, parse_constant=lambda c: pytest.fail(f"not JSON: {c}"))
    assert back == {"a": None, "b": [1.5, None, None], "c": [2.0, None, "x"], "d": {"e": True, "f": 3}}
    assert json_text([float("nan")], indent=None) == "[null]"


def test_finished_files_leave_out_a_writers_temporary(tmp_path):
    """A temporary keeps the target's suffix; one left by a killed run is not an output."""
    write_pfm(tmp_path / "00000000.pfm", np.zeros((2, 3), np.float32))
    with atomic_path(tmp_path / "00000001.pfm") as tmp:
        tmp.write_bytes(b"half")
        assert tmp.name.endswith(".pfm") and len(list(tmp_path.glob("*.pfm"))) == 2
        assert finished_files(tmp_path, "*.pfm") == [tmp_path / "00000000.pfm"]
    assert finished_files(tmp_path, "*.pfm") == [tmp_path / "00000000.pfm", tmp_path / "00000001.pfm"]



def _writer_in_atomic_dir(out):
    """A process inside ``atomic_dir(out)``, its folder written, waiting to be killed."""
    import subprocess
    import sys

    code = ("import sys, time\nfrom supermvs_deploy.formats import atomic_dir\n"
            f"with atomic_dir({str(out)!r}, 'done.txt') as tmp:\n"
            "    (tmp / 'big.bin').write_bytes(b'x' * 1000)\n    print('ready', flush=True)\n    time.sleep(60)\n")
    proc = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, text=True)
    assert proc.stdout.readline().strip() == "ready"
    return proc


def test_a_killed_folder_writer_leaves_nothing_the_next_writer_keeps(tmp_path):
    import os
    import signal
    import time

    out = tmp_path / "scene"
    proc = _writer_in_atomic_dir(out)
    (left,) = tmp_path.glob(".scene.*.tmp")
    assert remove_stale_dirs(out) == 0 and left.is_dir()  # its writer lives: left alone
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait()
    proc.stdout.close()
    with atomic_dir(out, "done.txt") as tmp:  # the next writer of the same output
        (tmp / "done.txt").write_text("ok")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["scene"] and os.listdir(out) == ["done.txt"]
    # a temporary folder without a lock (killed before it locked) goes only once it is old
    bare = tmp_path / ".scene.abcd1234.tmp"
    bare.mkdir()
    assert remove_stale_dirs(out) == 0 and bare.is_dir()
    os.utime(bare, (time.time() - 120,) * 2)
    assert remove_stale_dirs(out) == 1 and not bare.exists()
    for other in (".scenery.abcd1234.tmp", ".scene.v2.abcd1234.tmp"):  # other outputs': not ours to remove
        (tmp_path / other).mkdir()
        os.utime(tmp_path / other, (time.time() - 120,) * 2)
    assert remove_stale_dirs(out) == 0



def test_the_current_folder_is_not_replaced_whole(tmp_path, monkeypatch):
    """An output given as '.' (or a folder above it): replacing it would leave the user's shell in a removed folder."""
    from supermvs_deploy.formats import check_replaceable

    (tmp_path / "ws" / "sub").mkdir(parents=True)
    (tmp_path / "ws" / "done.txt").write_text("an earlier run's")
    monkeypatch.chdir(tmp_path / "ws" / "sub")
    for given in (".", "..", str(tmp_path / "ws")):
        with pytest.raises(SceneError, match="is the current folder .or holds it."):
            with atomic_dir(given, "done.txt"):
                pass
    assert (tmp_path / "ws" / "sub").is_dir() and not list(tmp_path.glob(".*"))
    check_replaceable(tmp_path / "elsewhere", "done.txt")  # any other folder as before

def test_an_output_file_is_checked_before_the_work(tmp_path):
    """A figure file over an input (the cloud it scores, a depth map), in an input folder, on a folder
    that cannot be written, or that is a folder: refused before the work, nothing written."""
    from supermvs_deploy.formats import check_output_file

    (tmp_path / "run" / "depth").mkdir(parents=True)
    cloud = tmp_path / "run" / "fused.ply"
    cloud.write_text("ply")
    reads = (cloud, tmp_path / "run" / "depth", None)
    for out, fault in ((cloud, "is among what eval reads"), (tmp_path / "run" / "depth" / "0.pfm", "is among what"),
                       (tmp_path / "run", "is a folder, not a file"), (cloud / "x.json", "is a file, not a folder")):
        with pytest.raises(SceneError, match=fault):
            check_output_file(out, reads=reads, reader="eval")
    check_output_file(tmp_path / "run" / "metrics.json", tmp_path / "new" / "deeper" / "m.json", None, reads=reads)
    ro = tmp_path / "ro"
    ro.mkdir()
    ro.chmod(0o500)
    try:
        if not os.access(ro, os.W_OK):  # root writes anywhere: /proc stands in below
            with pytest.raises(SceneError, match="cannot write"):
                check_output_file(ro / "m.json")
    finally:
        ro.chmod(0o700)
    if Path("/proc/self").is_dir():
        with pytest.raises(SceneError, match="cannot write"):
            check_output_file(Path("/proc/m.json"))
    assert cloud.read_text() == "ply" and sorted(p.name for p in tmp_path.iterdir()) == ["ro", "run"]


def test_a_lock_that_cannot_be_taken_names_the_lock_file(tmp_path):
    (tmp_path / "run" / "run.lock").mkdir(parents=True)
    with pytest.raises(SceneError, match=r"run/run.lock: cannot write: Is a directory$"):
        with folder_lock(tmp_path / "run", "test"):
            pass


def test_stale_temporaries_beside_an_output_go_and_a_live_writers_stay(tmp_path):
    """A killed fusion's temporary cloud (and its post-processing rewrite's) is as large as the
    cloud and no lock guards the folder: removed by the next writer, unless a writer holds it."""
    from supermvs_deploy.formats import atomic_path, remove_stale_siblings

    out = tmp_path / "cloud.ply"
    stale = [tmp_path / ".cloud.ab12.tmp.ply", tmp_path / "..cloud.ab12.tmp.cd34.tmp.ply"]
    others = [tmp_path / ".bigcloud.ab12.tmp.ply", tmp_path / "cloud.ply.bak", tmp_path / ".cloud.ab12.tmp.json"]
    for p in stale + others:
        p.write_bytes(b"x")
    with atomic_path(out) as live:
        live.write_bytes(b"being written")
        assert remove_stale_siblings(out) == 2
        assert live.exists() and all(p.exists() for p in others) and not any(p.exists() for p in stale)
    assert out.read_bytes() == b"being written"

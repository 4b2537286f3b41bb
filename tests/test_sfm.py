import json

import numpy as np
import pytest

from helpers import rotation
from supermvs_deploy.colmap_formats import read_model
from supermvs_deploy.errors import OptionsError, SceneError
from supermvs_deploy.scene import read_scene, write_image
from supermvs_deploy.sfm import (SfmOptions, advice, align_similarity, camera_center_agreement, exif_orientation,
                                 heif_to_jpeg, run_sfm, work_key)


def test_similarity_alignment_recovers_a_known_transform():
    rng = np.random.default_rng(3)
    ref = rng.normal(size=(12, 3)) * 100
    r = rotation((0.3, -1.2, 2.0))
    est = (ref - [5, 1, 2]) @ r / 37.0  # the same cameras in another frame and scale
    s, r_fit, t = align_similarity(est, ref)
    np.testing.assert_allclose(s * est @ r_fit.T + t, ref, atol=1e-9)
    assert s == pytest.approx(37.0) and np.linalg.det(r_fit) == pytest.approx(1.0)
    moved = ref.copy()
    moved[0] += [0, 0, 4.0]  # one camera 4 units off
    agree = camera_center_agreement(est, moved)
    assert agree["max"] > 2.0 and agree["median"] < 1.0
    assert agree["extent"] == pytest.approx(np.linalg.norm(np.ptp(moved, axis=0)))
    assert agree["max_share"] == pytest.approx(agree["max"] / agree["extent"])


def test_sfm_recovers_the_rendered_cameras(sfm_workspace, photo_scene):
    ws, report, warnings = sfm_workspace
    truth = read_scene(photo_scene)
    names = {v.image_path.name: v.camera for v in truth.views.values()}
    assert sorted(report.registered) == sorted(names) and report.unregistered == ["zz_noise.png"]
    assert len(warnings) == 1 and "zz_noise.png" in warnings[0] and advice("exhaustive") in warnings[0]
    model = read_model(ws / "sparse" / "0")
    est = np.array([-im.extrinsic[:3, :3].T @ im.tvec for im in model.images.values()])
    ref = np.array([names[im.name].center for im in model.images.values()])
    assert camera_center_agreement(est, ref)["max_share"] < 0.01
    record = json.loads((ws / "sfm.json").read_text())
    assert record["unregistered"] == ["zz_noise.png"] and record["matcher"] == "exhaustive"
    assert set(record["seconds"]) == {"extract", "match", "map"} and (ws / "database.db").is_file()


def test_an_unreadable_photo_among_one_cameras_photos_is_our_warning_alone(photos, tmp_path, capfd):
    """Photos of one camera are imported a second time as a shared camera: COLMAP logged each
    unreadable photo there too, before our warning, which names them all. A byte-for-byte copy
    of a photo is left out in a warning of its own."""
    pytest.importorskip("pycolmap")
    import shutil

    folder = tmp_path / "photos"
    folder.mkdir()
    for name in ("00000000.png", "00000001.png", "00000002.png"):
        shutil.copy(photos / name, folder / name)
    shutil.copy(photos / "00000001.png", folder / "00000001_copy.png")  # a copy: left out, named once
    (folder / "bad.jpg").write_text("not a photo")
    whole = (photos / "00000003.png").read_bytes()  # COLMAP read a truncated photo, grey below the cut
    (folder / "cut.png").write_bytes(whole[: len(whole) * 4 // 5])
    warnings = []
    try:
        report = run_sfm(folder, tmp_path / "ws", progress=False, warn=warnings.append)
        assert report.camera_mode == "single"  # the second import ran
        assert "cut.png" not in report.registered
    except SceneError:
        pass  # no model from three photos: the import, which this is about, ran before
    unread = [w for w in warnings if "could not be read" in w]
    assert len(unread) == 1 and "bad.jpg" in unread[0] and "cut.png" in unread[0], warnings
    assert not any("bad.jpg" in w or "cut.png" in w or "copy" in w for w in warnings if "not in the model" in w)
    copies = [w for w in warnings if "copy" in w]
    assert copies == ["warning: 1 photo(s) are byte-for-byte copies of others and are left out: "
                      "00000001_copy.png (= 00000001.png)"], warnings
    assert "BITMAP_ERROR" not in capfd.readouterr().err


def test_sfm_bad_input_is_one_line_and_writes_nothing(tmp_path):
    pytest.importorskip("pycolmap")
    (tmp_path / "empty").mkdir()
    with pytest.raises(SceneError, match="empty: no photos here"):
        run_sfm(tmp_path / "empty", tmp_path / "ws", progress=False)
    rng = np.random.default_rng(1)
    write_image(tmp_path / "empty" / "a.png", rng.random((120, 160, 3)))
    with pytest.raises(SceneError, match="a.png: the only photo"):
        run_sfm(tmp_path / "empty", tmp_path / "ws", progress=False)
    for name in "bcd":  # noise: photos that share nothing
        write_image(tmp_path / "empty" / f"{name}.png", rng.random((120, 160, 3)))
    with pytest.raises(SceneError, match="no model: no two of the 4 photos") as err:
        run_sfm(tmp_path / "empty", tmp_path / "ws", progress=False)
    assert "\n" not in str(err.value)
    assert not (tmp_path / "ws").exists() and not list(tmp_path.glob(".ws.*"))
    with pytest.raises(OptionsError, match="matcher"):
        SfmOptions(matcher="vocab").validate()
    assert SfmOptions().matcher_for(61) == "sequential" and SfmOptions().matcher_for(60) == "exhaustive"


def _keypoint_columns(db):
    import pycolmap

    with pycolmap.Database.open(db) as d:
        return {im.name: d.read_keypoints(im.image_id)[:, 0] for im in d.read_all_images()}


def test_masks_keep_features_on_the_object(photos, sfm_workspace, tmp_path):
    """No SIFT feature outside an object mask (here: the photos' right quarter is 'background');
    without masks there are many. Missing or mis-sized masks stop the run naming the file."""
    from helpers import write_masks

    names = sorted(p.name for p in photos.iterdir())
    keep = np.ones((240, 320), bool)
    keep[:, 240:] = False
    masks = write_masks(tmp_path / "masks", {n: keep for n in names})
    report = run_sfm(photos, tmp_path / "ws", SfmOptions(masks=str(masks)), progress=False, warn=lambda m: None)
    assert len(report.registered) >= 8
    masked = _keypoint_columns(tmp_path / "ws" / "database.db")
    plain = _keypoint_columns(sfm_workspace[0] / "database.db")
    assert all(len(x) > 50 and x.max() < 240 for x in masked.values())  # COLMAP's x: pixel centres at +0.5
    assert sum(int((x >= 240).sum()) for x in plain.values()) > 500
    assert not (tmp_path / "ws" / "masks").exists()
    (masks / f"{names[3]}.png").unlink()
    with pytest.raises(SceneError, match=f"{names[3]}.png"):
        run_sfm(photos, tmp_path / "ws2", SfmOptions(masks=str(masks)), progress=False, warn=lambda m: None)
    write_masks(masks, {names[3]: keep[:200]})
    with pytest.raises(SceneError, match="mask is 320 wide by 200 high, its image 320 by 240"):
        run_sfm(photos, tmp_path / "ws2", SfmOptions(masks=str(masks)), progress=False, warn=lambda m: None)
    assert not (tmp_path / "ws2").exists()
    with pytest.raises(OptionsError, match="masks: not a folder"):
        SfmOptions(masks=str(tmp_path / "nowhere")).validate()


def _with_orientation(jpeg: bytes, value: int, order: str) -> bytes:
    """``jpeg`` with an EXIF segment (its IFD0 holding one orientation entry) after its start mark."""
    import struct

    o = "<" if order == "II" else ">"
    tiff = order.encode() + struct.pack(o + "HI", 42, 8) + struct.pack(o + "H", 1)
    tiff += struct.pack(o + "HHIHH", 0x0112, 3, 1, value, 0) + struct.pack(o + "I", 0)
    app1 = b"Exif\0\0" + tiff
    return jpeg[:2] + b"\xff\xe1" + struct.pack(">H", len(app1) + 2) + app1 + jpeg[2:]


def test_the_exif_orientation_of_a_photo_is_read(tmp_path):
    import cv2

    jpeg = cv2.imencode(".jpg", np.zeros((8, 12, 3), np.uint8))[1].tobytes()  # a JFIF segment first
    for value, order in ((6, "II"), (8, "MM"), (3, "II"), (1, "MM")):
        (tmp_path / "p.jpg").write_bytes(_with_orientation(jpeg, value, order))
        assert cv2.imread(str(tmp_path / "p.jpg")) is not None and exif_orientation(tmp_path / "p.jpg") == value
    (tmp_path / "plain.jpg").write_bytes(jpeg)
    (tmp_path / "cut.jpg").write_bytes(_with_orientation(jpeg, 6, "II")[:30])
    cv2.imwrite(str(tmp_path / "p.png"), np.zeros((8, 12, 3), np.uint8))
    assert [exif_orientation(tmp_path / n) for n in ("plain.jpg", "cut.jpg", "p.png", "missing.jpg")] == [1, 1, 1, 1]



# A photo stored as S shows, under each EXIF orientation, as (the EXIF 2.3 definitions):
SHOWN = {2: lambda s: s[:, ::-1], 3: lambda s: s[::-1, ::-1], 4: lambda s: s[::-1],
         5: lambda s: s.transpose(1, 0, 2), 6: lambda s: np.rot90(s, -1), 7: lambda s: s[::-1, ::-1].transpose(1, 0, 2),
         8: lambda s: np.rot90(s, 1)}


def _heic(path, rgb: np.ndarray, orientation: int = 1):
    """``rgb`` (H, W, 3) saved as HEIC by pillow-heif, with an EXIF orientation and a camera make."""
    pytest.importorskip("pillow_heif").register_heif_opener()
    from PIL import Image

    exif = Image.Exif()
    exif[0x0112], exif[0x010F] = orientation, "ACME"
    Image.fromarray(rgb).save(path, quality=95, exif=exif.tobytes())


def test_a_heic_photo_becomes_a_jpeg_of_its_stored_pixels_with_its_exif(tmp_path):
    """As a phone's JPEG of the shot would be: the sensor's pixels and the orientation tag, which
    OpenCV's default reading (an independent reader) applies to show it as a viewer does."""
    import cv2
    from PIL import Image

    yy, xx = np.mgrid[0:48, 0:64]
    rgb = np.stack([xx * 4, yy * 5, (xx // 16 + yy // 12) % 2 * 200], -1).astype(np.uint8)  # no symmetry
    for orientation in (1, 3, 6, 8):
        _heic(tmp_path / "p.HEIC", rgb, orientation)
        (tmp_path / "p.jpg").write_bytes(heif_to_jpeg(tmp_path / "p.HEIC"))
        stored = cv2.imread(str(tmp_path / "p.jpg"), cv2.IMREAD_UNCHANGED)[..., ::-1].astype(float)
        shown = cv2.imread(str(tmp_path / "p.jpg"))[..., ::-1].astype(float)
        assert stored.shape == rgb.shape and np.abs(stored - rgb).mean() < 8, orientation  # a wrong turn: ~100
        assert np.abs(shown - SHOWN.get(orientation, lambda x: x)(rgb)).mean() < 8, orientation
        assert exif_orientation(tmp_path / "p.jpg") == orientation
        with Image.open(tmp_path / "p.jpg") as img:
            assert img.getexif()[0x010F] == "ACME"
    exif = Image.Exif()
    exif[0x0112] = 6
    exif.get_ifd(0x8769)[0x927C] = b"A" * 70000  # a maker note beyond a JPEG segment's 64 KiB
    Image.fromarray(rgb).save(tmp_path / "big.heic", exif=exif.tobytes())
    (tmp_path / "big.jpg").write_bytes(heif_to_jpeg(tmp_path / "big.heic"))
    assert exif_orientation(tmp_path / "big.jpg") == 6
    (tmp_path / "bad.heic").write_bytes(b"\0\0\0\x18ftypheic" + b"\0" * 40)
    with pytest.raises(SceneError, match="bad.heic: unreadable image"):
        heif_to_jpeg(tmp_path / "bad.heic")


def test_turned_and_heic_photos_share_the_others_camera(photos, photo_scene, tmp_path):
    """Ten photos of one camera as a phone stores them: the sensor's pixels, three tagged with an
    EXIF rotation (portraits), two of them HEIC. All register on one camera; the workspace's
    images/ holds JPEGs of the HEIC ones under their own names and links the rest; the import
    reads the photos from there."""
    import os
    import shutil

    import cv2

    from supermvs_deploy.colmap_import import locate_model

    pytest.importorskip("pycolmap")
    folder = tmp_path / "photos"
    folder.mkdir()
    names = sorted(p.name for p in photos.iterdir() if p.name != "zz_noise.png")
    turned = {names[1]: 6, names[4]: 8, names[7]: 3, names[2]: 6}
    heic = {names[2]: names[2].replace(".png", ".HEIC"), names[8]: names[8].replace(".png", ".heif")}
    for name in names:
        rgb = cv2.imread(str(photos / name))[..., ::-1].copy()
        if name in heic:
            _heic(folder / heic[name], rgb, turned.get(name, 1))
        elif name in turned:
            jpeg = cv2.imencode(".jpg", rgb[..., ::-1], [cv2.IMWRITE_JPEG_QUALITY, 95])[1].tobytes()
            (folder / name).write_bytes(_with_orientation(jpeg, turned[name], "II"))
        else:
            shutil.copy(photos / name, folder / name)
    notes = []
    report = run_sfm(folder, tmp_path / "ws", progress=False, warn=notes.append)
    portrait_heic = heic[names[2]]
    names = sorted(heic.get(n, n) for n in names)
    assert sorted(report.registered) == names and report.camera_mode == "single"
    assert report.turned == sorted(heic.get(n, n) for n in turned) and report.converted == sorted(heic.values())
    assert len(notes) == 2 and "2 HEIC/HEIF" in notes[0] and "4 photo(s) carry an EXIF rotation" in notes[1], notes
    images = tmp_path / "ws" / "images"
    for name in names:
        if name in heic.values():
            assert cv2.imread(str(images / name), cv2.IMREAD_UNCHANGED).shape == (240, 320, 3)
        else:
            assert os.path.samefile(images / name, folder / name)
    assert exif_orientation(images / portrait_heic) == 6
    assert locate_model(tmp_path / "ws") == (tmp_path / "ws" / "sparse" / "0", images)
    truth = {heic.get(v.image_path.name, v.image_path.name): v.camera.center
             for v in read_scene(photo_scene).views.values()}
    model = read_model(tmp_path / "ws" / "sparse" / "0")
    est = np.array([-im.extrinsic[:3, :3].T @ im.tvec for im in model.images.values()])
    assert camera_center_agreement(est, np.array([truth[im.name] for im in model.images.values()]))["max_share"] < 0.01
    record = json.loads((tmp_path / "ws" / "sfm.json").read_text())
    assert record["turned"] == report.turned and record["converted"] == sorted(heic.values())


def test_an_interrupted_sfm_is_taken_up_where_it_stopped(photos, sfm_workspace, tmp_path, monkeypatch):
    """Ctrl-C in matching keeps the database beside the workspace (no workspace yet); the next run
    takes up its features, the same model comes out and the work folder goes. Other options start
    afresh; a second run beside a live one is refused."""
    import fcntl

    import supermvs_deploy.sfm as sfm

    def interrupted(*args, **kwargs):
        raise KeyboardInterrupt

    real = sfm._match
    monkeypatch.setattr(sfm, "_match", interrupted)
    with pytest.raises(KeyboardInterrupt):
        run_sfm(photos, tmp_path / "ws", progress=False, warn=lambda m: None)
    work = tmp_path / ".ws.sfm-work"
    assert (work / "database.db").is_file() and not (tmp_path / "ws").exists()
    with open(work / ".lock", "a") as held:
        fcntl.flock(held, fcntl.LOCK_EX)
        with pytest.raises(SceneError, match="ws: another supermvs sfm is writing it"):
            run_sfm(photos, tmp_path / "ws", progress=False, warn=lambda m: None)
    assert (work / "database.db").is_file()
    monkeypatch.setattr(sfm, "_match", real)
    notes = []
    report = run_sfm(photos, tmp_path / "ws", progress=False, warn=notes.append)
    assert report.resumed == {"photos with features": 11, "pairs matched": 0}
    assert [n for n in notes if "taking up" in n] == [f"note: taking up a killed run's features (11 photos) and "
                                                      f"matches (0 pairs) from {work}"]
    assert report.registered == sfm_workspace[1].registered and report.points > 0
    assert not work.exists() and (tmp_path / "ws" / "database.db").is_file()
    assert json.loads((tmp_path / "ws" / "sfm.json").read_text())["resumed"] == report.resumed

    monkeypatch.setattr(sfm, "_match", interrupted)
    with pytest.raises(KeyboardInterrupt):
        run_sfm(photos, tmp_path / "ws2", progress=False, warn=lambda m: None)
    monkeypatch.setattr(sfm, "_match", real)
    db = tmp_path / ".ws2.sfm-work" / "database.db"
    db.write_bytes(db.read_bytes()[:4096])  # a crash with COLMAP's unsynced writes can leave this
    notes = []
    report = run_sfm(photos, tmp_path / "ws2", progress=False, warn=notes.append)
    assert report.resumed == {} and not db.parent.exists() and report.registered == sfm_workspace[1].registered
    assert f"note: {db}: a killed run's database, damaged: starting afresh" in notes


def test_a_killed_runs_database_is_taken_up_only_for_the_same_photos_masks_and_options(photos, tmp_path):
    import os
    import shutil

    from helpers import write_masks

    folder = tmp_path / "photos"
    shutil.copytree(photos, folder)
    names = sorted(p.name for p in folder.iterdir())
    masks = write_masks(tmp_path / "masks", {n: np.ones((240, 320), bool) for n in names})
    opts = SfmOptions(masks=str(masks))
    key = work_key(folder, names, opts)
    assert work_key(folder, names, SfmOptions(masks=str(masks), threads=1)) == key  # threads change nothing
    assert work_key(folder, names, SfmOptions(masks=str(masks), max_features=2048)) != key
    assert work_key(folder, names[1:], opts) != key
    for changed in (folder / names[0], masks / f"{names[0]}.png"):
        st = changed.stat()
        os.utime(changed, ns=(st.st_atime_ns, st.st_mtime_ns + 1))  # a photo or mask drawn again
        assert work_key(folder, names, opts) != key
        os.utime(changed, ns=(st.st_atime_ns, st.st_mtime_ns))
        assert work_key(folder, names, opts) == key


def test_heic_photos_without_pillow_heif_are_one_line_naming_the_extra(tmp_path, monkeypatch):
    import importlib.util

    from supermvs_deploy.errors import DependencyError

    pytest.importorskip("pycolmap")
    find = importlib.util.find_spec
    monkeypatch.setattr(importlib.util, "find_spec", lambda name, *a: None if name == "pillow_heif" else find(name, *a))
    for name in ("a.HEIC", "b.jpg"):
        (tmp_path / name).write_bytes(b"x")
    with pytest.raises(DependencyError, match=r"a.HEIC: 1 HEIC/HEIF photo\(s\) here; .*supermvs-deploy\[colmap\]"):
        run_sfm(tmp_path, tmp_path / "ws", progress=False)
    assert not (tmp_path / "ws").exists()

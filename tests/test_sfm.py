import json

import numpy as np
import pytest

from helpers import rotation
from supermvs_deploy.colmap_formats import read_model
from supermvs_deploy.errors import OptionsError, SceneError
from supermvs_deploy.scene import read_scene, write_image
from supermvs_deploy.sfm import SfmOptions, advice, align_similarity, camera_center_agreement, exif_orientation, run_sfm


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
    unreadable photo there too, before our warning, which names them all."""
    pytest.importorskip("pycolmap")
    import shutil

    folder = tmp_path / "photos"
    folder.mkdir()
    for name in ("00000000.png", "00000001.png", "00000002.png"):
        shutil.copy(photos / name, folder / name)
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
    assert not any("bad.jpg" in w or "cut.png" in w for w in warnings if "not in the model" in w)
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
    with pytest.raises(SceneError, match="mask is 320x200, its image 320x240"):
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


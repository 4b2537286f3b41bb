from dataclasses import replace

import cv2
import numpy as np
import pytest

from helpers import HOLOLENS, asym_camera, write_tiny_scene
from supermvs_deploy.errors import SceneError
from supermvs_deploy.formats import read_pfm
from supermvs_deploy.geometry import depth_to_points, project_points
from supermvs_deploy.scene import (cam_is_whole, format_pair, parse_cam, read_cam, read_image, read_mask,
                                   read_mask_sized, read_pair, read_scene, write_cam, write_image, write_pair)

EXT = "extrinsic\n1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 1\n\n"
INT = "intrinsic\n100 0 32\n0 90 24\n0 0 1\n\n"


def test_cam_round_trip(tmp_path):
    cam = asym_camera()
    write_cam(tmp_path / "c.txt", cam)
    back = read_cam(tmp_path / "c.txt")
    np.testing.assert_allclose(back.extrinsic, cam.extrinsic, rtol=1e-9)
    np.testing.assert_allclose(back.intrinsic, cam.intrinsic, rtol=1e-9)
    assert (back.depth_min, back.depth_max, back.depth_num) == pytest.approx(
        (cam.depth_min, cam.depth_max, cam.depth_num))


@pytest.mark.parametrize("line,mode,expect", [
    ("425 2.5", "interval", (425, 425 + 2.5 * 191, 192)),        # two numbers: 192 planes
    ("425 2.5 128", "interval", (425, 425 + 2.5 * 127, 128)),
    ("0.5 0.01 100 2.0", "interval", (0.5, 2.0, 100)),           # depth_max given wins
    ("425 935", "minmax", (425, 935, 192)),
])
def test_cam_depth_lines(line, mode, expect):
    cam = parse_cam(EXT + INT + line + "\n", depth_line=mode)
    assert (cam.depth_min, cam.depth_max, cam.depth_num) == pytest.approx(expect)


@pytest.mark.parametrize("text,fault", [
    (EXT + INT, "missing the depth line"),
    (EXT + "intrinsic\n100 0 32\n0 90 24\n", "ends early"),
    ("hello world\n", "not a cam file"),
    (EXT + "intrinsic\nnan 0 32\n0 90 24\n0 0 1\n\n1 2\n", "NaN"),
    (EXT.replace("0 1 0 0", "0 0 0 0") + INT + "1 2\n", "not invertible"),
    (EXT + INT.replace("100 0 32", "0 0 32") + "1 2\n", "intrinsic is not invertible"),
    (EXT + INT + "5 -1 10\n", "inverted"),
    (EXT + INT + "5 0.1 10 2\n", "inverted"),
    (EXT + INT + "5\n", "expected 2 to 4"),
    (EXT + INT.replace("0 90 24", "0 90") + "1 2\n", "expected 3 numbers"),
    (EXT.replace("0 1 0 0", "0 2 0 0") + INT + "1 2\n", "not a rotation"),
    (EXT.replace("0 0 1 0", "0 0 1 3e39") + INT + "1 2\n", "extrinsic row 3: a value beyond float32's range"),
    (EXT + INT + "473 2.5 192 1e308\n", "beyond float32's range"),  # float32 graphs: NaN depth maps
    (EXT + INT + "1 1e37 192\n", "depth_max 1.91e\\+39 is beyond float32's range"),
    # distinct in float64, one number in float32: the run failed after the network, in its copy of the cam
    (EXT + INT + "434.6 1e-13 192 434.60000000001\n", "depth range 434.6-434.60000000001 is empty in float32"),
])
def test_cam_malformed(tmp_path, text, fault):
    p = tmp_path / "00000003_cam.txt"
    p.write_text(text)
    with pytest.raises(SceneError, match=fault) as err:
        read_cam(p)
    assert str(err.value).startswith(str(p))
    assert "\n" not in str(err.value)


def test_missing_cam(tmp_path):
    with pytest.raises(SceneError, match="missing cam file"):
        read_cam(tmp_path / "nope_cam.txt")


def test_pair_round_trip(tmp_path):
    pairs = {0: [(1, 30.5), (2, 10.0)], 1: [(0, 30.5)], 2: []}
    write_pair(tmp_path / "pair.txt", pairs)
    assert read_pair(tmp_path / "pair.txt") == pairs
    assert format_pair(pairs).splitlines()[:3] == ["3", "0", "2 1 30.5 2 10"]


def test_a_cam_is_whole_as_written_and_no_prefix_of_it_is(tmp_path):
    """What a resumed run keeps: every cam write_cam wrote (a range of 17 digits, whose interval
    does not survive the 10 written digits exactly), and no prefix a crash could leave."""
    cam = replace(asym_camera(), depth_min=0.57348732081234567, depth_max=1.5308712351234567)
    write_cam(tmp_path / "c.txt", cam)
    assert cam_is_whole(tmp_path / "c.txt")
    data = (tmp_path / "c.txt").read_bytes()
    for n in range(len(data)):
        (tmp_path / "p.txt").write_bytes(data[:n])
        assert not cam_is_whole(tmp_path / "p.txt"), data[:n]
    assert not cam_is_whole(tmp_path / "missing.txt")


def test_files_saved_with_a_byte_order_mark_read_as_without(tmp_path):
    """Windows editors start UTF-8 text with a BOM: a cam and a pair list saved so read as before."""
    cam = asym_camera()
    write_cam(tmp_path / "c.txt", cam)
    (tmp_path / "bom.txt").write_bytes(b"\xef\xbb\xbf" + (tmp_path / "c.txt").read_bytes())
    np.testing.assert_array_equal(read_cam(tmp_path / "bom.txt").intrinsic, read_cam(tmp_path / "c.txt").intrinsic)
    (tmp_path / "pair.txt").write_bytes(b"\xef\xbb\xbf2\n0\n1 1 3.0\n1\n1 0 3.0\n")
    assert read_pair(tmp_path / "pair.txt") == {0: [(1, 3.0)], 1: [(0, 3.0)]}
    (tmp_path / "pair.txt").write_text("2\n0\n1 2 3.0\n2\n1 0 3.0\n")  # a run's, without the view it skipped
    assert read_pair(tmp_path / "pair.txt") == {0: [(2, 3.0)], 2: [(0, 3.0)]}


@pytest.mark.parametrize("text,fault", [
    ("2\n0\n1 5 1.0\n1\n1 0 1.0\n", "source id 5 of view 0 is not one of the 2 views listed"),
    ("2\n0\n1 1 1.0\n7\n1 0 1.0\n", "source id 1 of view 0 is not one of the 2 views listed"),
    ("2\n0\n1 1 1.0\n100000000\n1 0 1.0\n", "view id 100000000 out of range 0..99999999"),
    ("1\n0\n1 -1 1.0\n", "source id -1 of view 0 out of range"),
    ("2\n0\n1 1 1.0\n", "ends early"),
    ("2\n0\n1 1 abc\n1\n1 0 1\n", "expected a score"),
    ("2\n0\n1 1 1.0\n0\n1 1 1\n", "listed twice"),
    ("3\n0\n2 1 1.0 1 0.5\n1\n1 0 1\n2\n1 0 1\n", "source 1 listed twice for view 0"),
    # a count above the pairs listed reads on into the next view's line: the count is the suspect
    ("3\n0\n4 1 9.0 2 5.0\n1\n1 0 9.0\n2\n1 0 5.0\n", r"view 0 gives 4 sources: are 4 id-score pairs listed\?"),
    ("", "ends early"),
])
def test_pair_malformed(tmp_path, text, fault):
    (tmp_path / "pair.txt").write_text(text)
    with pytest.raises(SceneError, match=fault):
        read_pair(tmp_path / "pair.txt")


def test_pair_drops_self_references_and_zero_scores_with_one_warning(tmp_path):
    # As a public 40-view scene's converter writes it: the view itself last, zero-score views after the real ones.
    (tmp_path / "pair.txt").write_text("3\n0\n3 1 5.5 2 0 0 0\n1\n2 0 5.5 1 0\n2\n2 0 0.0 1 0\n")
    warnings = []
    pairs = read_pair(tmp_path / "pair.txt", warn=warnings.append)
    assert pairs == {0: [(1, 5.5)], 1: [(0, 5.5)], 2: [(0, 0.0), (1, 0.0)]}  # an all-zero list keeps its ranking
    assert len(warnings) == 1 and "2 self-reference(s) and 1 zero-score" in warnings[0]
    write_pair(tmp_path / "clean.txt", pairs)
    read_pair(tmp_path / "clean.txt", warn=warnings.append)
    assert len(warnings) == 1  # a clean file says nothing


def test_images_8_16_bit_gray_and_rgba(tmp_path):
    rgb = np.random.default_rng(0).random((9, 11, 3))
    write_image(tmp_path / "a.png", rgb)
    a = read_image(tmp_path / "a.png")
    assert a.shape == (9, 11, 3) and a.dtype == np.float32
    np.testing.assert_allclose(a, rgb, atol=0.5 / 255 + 1e-6)  # channel order kept (RGB)
    cv2.imwrite(str(tmp_path / "g16.png"), np.full((5, 4), 65535 // 2, np.uint16))
    g = read_image(tmp_path / "g16.png")
    assert g.shape == (5, 4, 3)
    np.testing.assert_allclose(g, 0.5, atol=1e-4)
    cv2.imwrite(str(tmp_path / "rgba.png"), np.zeros((3, 3, 4), np.uint8))
    assert read_image(tmp_path / "rgba.png").shape == (3, 3, 3)
    cv2.imwrite(str(tmp_path / "j.jpg"), np.zeros((8, 8, 3), np.uint8))
    assert read_image(tmp_path / "j.jpg").shape == (8, 8, 3)


def test_truncated_image_names_file(tmp_path):
    write_image(tmp_path / "t.png", np.zeros((32, 32, 3)))
    data = (tmp_path / "t.png").read_bytes()
    (tmp_path / "t.png").write_bytes(data[: len(data) // 3])
    with pytest.raises(SceneError, match="t.png: unreadable image"):
        read_image(tmp_path / "t.png")


def test_masks_gray_and_colour_object_above_zero(tmp_path):
    gray = np.zeros((6, 7), np.uint8)
    gray[1:3, 2:6] = 255
    gray[5, 0] = 1  # any value above 0 is object
    cv2.imwrite(str(tmp_path / "g.png"), gray)
    np.testing.assert_array_equal(read_mask(tmp_path / "g.png"), gray > 0)
    colour = np.zeros((6, 7, 3), np.uint8)
    colour[4, 3, 2] = 200  # one channel is enough
    cv2.imwrite(str(tmp_path / "c.png"), colour)
    m = read_mask(tmp_path / "c.png")
    assert m.shape == (6, 7) and m.sum() == 1 and m[4, 3]
    cutout = np.full((6, 7, 4), 255, np.uint8)  # a cut-out: white everywhere, the object in alpha
    cutout[..., 3] = gray
    cv2.imwrite(str(tmp_path / "a.png"), cutout)
    np.testing.assert_array_equal(read_mask(tmp_path / "a.png"), gray > 0)
    with pytest.raises(SceneError, match="nothing.png: missing mask"):
        read_mask(tmp_path / "nothing.png")
    (tmp_path / "dir.png").mkdir()
    with pytest.raises(SceneError, match="dir.png: a folder, not a mask file"):
        read_mask(tmp_path / "dir.png")
    with pytest.raises(SceneError, match="dir.png: a folder, not an image file"):
        read_image(tmp_path / "dir.png")
    (tmp_path / "t.png").write_bytes((tmp_path / "g.png").read_bytes()[:20])
    with pytest.raises(SceneError, match="t.png: unreadable mask"):
        read_mask(tmp_path / "t.png")
    np.testing.assert_array_equal(read_mask_sized(tmp_path / "g.png", 6, 7), gray > 0)
    with pytest.raises(SceneError, match="g.png: mask is 7 wide by 6 high, its image 6 by 7"):  # width first, as image tools say
        read_mask_sized(tmp_path / "g.png", 7, 6)


def test_read_scene_and_sources(tmp_path):
    root = write_tiny_scene(tmp_path / "s", n_views=3)
    scene = read_scene(root)
    assert scene.ids == [0, 1, 2]
    assert scene.sources(0) == [1, 2]
    assert scene.sources(0, 1) == [1] and scene.sources(0, 4) == [1, 2]  # never padded
    assert scene.views[2].image_path.name == "00000002.png"


def test_views_of_different_sizes(tmp_path):
    root = write_tiny_scene(tmp_path / "s", n_views=2)
    write_image(root / "images" / "00000001.png", np.zeros((20, 30, 3)))
    scene = read_scene(root)
    sizes = {read_image(v.image_path).shape[:2] for v in scene.views.values()}
    assert sizes == {(48, 64), (20, 30)}


@pytest.mark.parametrize("damage,fault", [
    (lambda r: (r / "cams" / "00000001_cam.txt").unlink(), "00000001_cam.txt: missing cam file"),
    (lambda r: (r / "images" / "00000002.png").unlink(), "00000002.jpg: missing image"),
    (lambda r: (r / "pair.txt").unlink(), "pair.txt: missing"),
    (lambda r: (r / "cams" / "00000000_cam.txt").write_text("garbage"), "00000000_cam.txt: not a cam file"),
    (lambda r: write_image(r / "images" / "00000001.jpg", np.zeros((48, 64, 3))),
     r"00000001.jpg: view 1 has more than one image \(00000001.jpg, 00000001.png\): keep one"),
])
def test_read_scene_faults(tmp_path, damage, fault):
    root = write_tiny_scene(tmp_path / "s", n_views=3)
    damage(root)
    with pytest.raises(SceneError, match=fault):
        read_scene(root)


def test_empty_folder(tmp_path):
    with pytest.raises(SceneError, match="missing folder"):
        read_scene(tmp_path)


def test_scaled_camera_follows_image_resize():
    """A point's pixel in the resized image is its old pixel mapped the way cv2.resize maps centres."""
    cam = asym_camera(48, 64)
    sx, sy = 80 / 64, 36 / 48
    pts = np.array([[0.2, -0.1, 0.4], [-0.3, 0.25, 1.0]])
    uv, _ = project_points(pts, cam.intrinsic, cam.extrinsic)
    uv2, _ = project_points(pts, cam.scaled(sx, sy).intrinsic, cam.extrinsic)
    np.testing.assert_allclose(uv2[:, 0], (uv[:, 0] + 0.5) * sx - 0.5)
    np.testing.assert_allclose(uv2[:, 1], (uv[:, 1] + 0.5) * sy - 0.5)
    uv3, _ = project_points(pts, cam.cropped(5, 7).intrinsic, cam.extrinsic)
    np.testing.assert_allclose(uv3, uv - [5, 7])


@pytest.mark.skipif(not HOLOLENS.is_dir(), reason=f"real test scene not present at {HOLOLENS}")
def test_hololens_real_scene_reads():
    scene = read_scene(HOLOLENS)
    assert scene.ids == list(range(12))
    img = read_image(scene.views[0].image_path)
    assert img.shape == (360, 540, 3)
    cam = scene.views[0].camera
    assert 0 < cam.depth_min < cam.depth_max < 20  # metres, not millimetres
    assert all(len(scene.sources(i)) > 0 for i in scene.ids)
    # Ground truth of view 0, back-projected, lands inside its best source with consistent depth.
    depth = read_pfm(HOLOLENS / "depth_gt" / "00000000.pfm")
    assert depth.shape == (360, 540)
    src = scene.views[scene.sources(0)[0]].camera
    d_src = read_pfm(HOLOLENS / "depth_gt" / f"{scene.sources(0)[0]:08d}.pfm")
    pts = depth_to_points(depth, cam.intrinsic, cam.extrinsic)[depth > 0]
    uv, z = project_points(pts, src.intrinsic, src.extrinsic)
    ui, vi = np.round(uv[:, 0]), np.round(uv[:, 1])
    ok = (ui >= 0) & (ui < 540) & (vi >= 0) & (vi < 360)
    seen = d_src[vi[ok].astype(int), ui[ok].astype(int)]
    agree = np.abs(seen - z[ok]) < 0.05 * z[ok]
    assert ok.mean() > 0.3 and agree[seen > 0].mean() > 0.7


def test_a_mirrored_world_is_read(tmp_path):
    """Poses are inverted by transposing: an orthonormal 3x3 with determinant -1 (a left-handed world) is consistent."""
    (tmp_path / "c.txt").write_text(EXT.replace("1 0 0 0", "-1 0 0 0") + INT + "1 2\n")
    assert np.linalg.det(read_cam(tmp_path / "c.txt").extrinsic[:3, :3]) == pytest.approx(-1)

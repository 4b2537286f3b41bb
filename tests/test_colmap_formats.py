import numpy as np
import pytest

from helpers import asym_camera, pycolmap_model, rotation
from supermvs_deploy.colmap_formats import (ColmapCamera, check_image_name, read_dense_map, read_model, rotation_to_quaternion,
                                            quaternion_to_rotation, write_dense_map, write_model)
from supermvs_deploy.errors import FormatError, SceneError

pycolmap = pytest.importorskip("pycolmap")

NAMES = ["b/first.png", "second.jpg", "third.JPG"]


def _reference():
    """A model COLMAP's package builds from three asymmetric cameras and 60 points in front of them."""
    cams = [asym_camera(axis_angle=(0.1, -0.2 + 0.05 * i, 0.05), t=(0.3 + 0.1 * i, -0.1, 2.0)) for i in range(3)]
    pts = np.random.default_rng(0).uniform([-0.4, -0.3, 0.3], [0.4, 0.3, 1.0], (60, 3))
    return cams, pycolmap_model(cams, NAMES, pts, [(48, 64)] * 3, model="OPENCV", extra=[0.01, -0.02, 0.001, 0.0])


@pytest.mark.parametrize("binary", [True, False])
def test_reads_what_colmap_writes(tmp_path, binary):
    cams, rec = _reference()
    (rec.write_binary if binary else rec.write_text)(str(tmp_path))
    model = read_model(tmp_path)
    assert sorted(im.name for im in model.images.values()) == sorted(NAMES)
    for iid, im in rec.images.items():
        ours = model.images[iid]
        np.testing.assert_allclose(ours.extrinsic[:3], im.cam_from_world().matrix(), atol=1e-12)
        np.testing.assert_allclose(ours.xys, [p.xy for p in im.points2D], atol=1e-12)
        cam = model.cameras[ours.camera_id]
        assert cam.model == "OPENCV" and (cam.width, cam.height) == (64, 48)
        assert cam.intrinsic() is None  # distorted: needs undistortion first
    np.testing.assert_allclose(sorted(model.points.ids), sorted(rec.points3D))
    for i, pid in enumerate(model.points.ids):
        ref = rec.points3D[int(pid)]
        np.testing.assert_allclose(model.points.xyz[i], ref.xyz, atol=1e-12)
        a, b = model.points.track_start[i], model.points.track_start[i + 1]
        ours = sorted(zip(model.points.track_image[a:b].tolist(), model.points.track_point2d[a:b].tolist()))
        assert ours == sorted((e.image_id, e.point2D_idx) for e in ref.track.elements)
        assert tuple(model.points.rgb[i]) == tuple(ref.color)


@pytest.mark.parametrize("binary", [True, False])
def test_colmap_reads_what_we_write(tmp_path, binary):
    """Our writer, read back by COLMAP's own reader; the pinhole intrinsic comes back shifted by half a pixel."""
    cams, rec = _reference()
    rec.write_binary(str(tmp_path))
    model = read_model(tmp_path)
    for c in model.cameras.values():  # as a pinhole, so the intrinsic is checkable
        c.model, c.params = "PINHOLE", c.params[:4]
    write_model(tmp_path / "ours", model, binary=binary)
    back = pycolmap.Reconstruction(str(tmp_path / "ours"))
    assert back.num_points3D() == rec.num_points3D() and back.compute_num_observations() == rec.compute_num_observations()
    for iid, im in back.images.items():
        src = next(c for c, n in zip(cams, NAMES) if n == im.name)
        np.testing.assert_allclose(im.cam_from_world().matrix(), src.extrinsic[:3], atol=1e-9)
        k = back.cameras[im.camera_id].calibration_matrix()
        np.testing.assert_allclose(k[:2, 2], src.intrinsic[:2, 2] + 0.5, atol=1e-9)
        np.testing.assert_allclose(model.cameras[im.camera_id].intrinsic(), src.intrinsic, atol=1e-9)
    for pid, p in rec.points3D.items():
        np.testing.assert_allclose(back.points3D[pid].xyz, p.xyz, atol=1e-12)



def test_points_are_written_the_same_in_chunks(tmp_path):
    from supermvs_deploy.colmap_formats import _points_bin

    _, rec = _reference()
    rec.write_binary(str(tmp_path))
    points = read_model(tmp_path).points
    assert _points_bin(points, chunk=7) == _points_bin(points) == (tmp_path / "points3D.bin").read_bytes()

def test_camera_ids_past_two_to_the_31(tmp_path):
    """COLMAP's camera ids are unsigned 32-bit: one past 2^31 reads and writes as COLMAP's own reader has it."""
    _, rec = _reference()
    rec.write_binary(str(tmp_path))
    model = read_model(tmp_path)
    big = {cid: 2**31 + 7 + i for i, cid in enumerate(model.cameras)}
    for cid, cam in model.cameras.items():
        cam.id = big[cid]
    model.cameras = {cam.id: cam for cam in model.cameras.values()}
    for im in model.images.values():
        im.camera_id = big[im.camera_id]
    write_model(tmp_path / "ours", model, binary=True)
    back = pycolmap.Reconstruction(str(tmp_path / "ours"))
    assert sorted(back.cameras) == sorted(big.values())
    assert {im.camera_id for im in read_model(tmp_path / "ours").images.values()} == set(big.values())


def test_quaternions():
    for aa in [(0, 0, 0), (0.1, -0.2, 0.05), (3.1, 0, 0), (0, 3.14159, 0), (1.5, 1.5, -1.0)]:
        r = rotation(aa)
        q = rotation_to_quaternion(r)
        assert q[0] >= 0 and abs(np.linalg.norm(q) - 1) < 1e-12
        np.testing.assert_allclose(quaternion_to_rotation(q), r, atol=1e-12)
        xyzw = pycolmap.Rotation3d(r).quat  # COLMAP's own conversion, x y z w
        np.testing.assert_allclose(np.abs(np.dot(q, [xyzw[3], *xyzw[:3]])), 1, atol=1e-12)


def test_text_image_without_keypoints(tmp_path):
    (tmp_path / "cameras.txt").write_text("# c\n1 SIMPLE_PINHOLE 64 48 70 32 24\n")
    (tmp_path / "images.txt").write_text("# i\n1 1 0 0 0 0 0 1 1 a.png\n\n2 1 0 0 0 0.1 0 1 1 b c.png\n\n")
    (tmp_path / "points3D.txt").write_text("")
    model = read_model(tmp_path)
    assert [im.name for im in model.images.values()] == ["a.png", "b c.png"]
    np.testing.assert_allclose(model.cameras[1].intrinsic(), [[70, 0, 31.5], [0, 70, 23.5], [0, 0, 1]])


@pytest.mark.parametrize("camera,found", [("1 SIMPLE_PINHOLE 64 48 0 32 24", "0"), ("1 PINHOLE 64 48 70 -71 32 24", "70, -71")])
def test_a_camera_without_a_positive_focal_length_is_refused(tmp_path, camera, found):
    (tmp_path / "cameras.txt").write_text(f"# c\n{camera}\n")
    (tmp_path / "images.txt").write_text("# i\n1 1 0 0 0 0 0 1 1 a.png\n\n")
    (tmp_path / "points3D.txt").write_text("")
    with pytest.raises(FormatError, match=f"camera 1: focal length must be positive, found {found}$") as err:
        read_model(tmp_path)
    assert str(err.value).startswith(str(tmp_path / "cameras.txt"))


@pytest.mark.parametrize("name", ["../up.png", "a/../../up.png", "/abs/a.png", "\\abs\\a.png", "..\\up.png"])
def test_an_image_name_leaving_the_images_folder_is_refused(tmp_path, name):
    # the importer reads images by these names and the exporter writes files by them
    (tmp_path / "cameras.txt").write_text("# c\n1 SIMPLE_PINHOLE 64 48 70 32 24\n")
    (tmp_path / "images.txt").write_text(f"# i\n1 1 0 0 0 0 0 1 1 {name}\n\n")
    (tmp_path / "points3D.txt").write_text("")
    with pytest.raises(FormatError, match="not a relative path inside the images folder") as err:
        read_model(tmp_path)
    assert str(err.value).startswith(str(tmp_path / "images.txt"))
    (tmp_path / "images.txt").write_text("# i\n1 1 0 0 0 0 0 1 1 cam1//..a.png\n\n")  # inside, oddly written
    assert [im.name for im in read_model(tmp_path).images.values()] == ["cam1//..a.png"]
    (tmp_path / "images.txt").write_text("# i\n1 1 0 0 0 0 0 1 1 cam1/..a.png\n\n2 1 0 0 0 0.1 0 1 1 cam1/..a.png\n\n")
    with pytest.raises(FormatError, match="image name 'cam1/..a.png' listed twice"):
        read_model(tmp_path)
    # a name with a line break (from a binary model or an import record) would break images.txt
    for name in ("x\nname.png", "x\x85name.png", "x\u2028name.png"):
        with pytest.raises(FormatError, match=r"import.json: view 3: name .* holds a line break"):
            check_image_name(tmp_path / "import.json", name, "view 3")


def test_a_text_model_saved_with_a_byte_order_mark_reads_as_without(tmp_path):
    (tmp_path / "cameras.txt").write_bytes(b"\xef\xbb\xbf1 SIMPLE_PINHOLE 64 48 70 32 24\n")  # Windows editors
    (tmp_path / "images.txt").write_bytes(b"\xef\xbb\xbf# i\n1 1 0 0 0 0 0 1 1 a.png\n\n")
    (tmp_path / "points3D.txt").write_text("")
    model = read_model(tmp_path)
    assert list(model.cameras) == [1] and [im.name for im in model.images.values()] == ["a.png"]


def test_zero_distortion_is_a_pinhole():
    cam = ColmapCamera(1, "OPENCV", 64, 48, np.array([70, 71, 32, 24, 0, 0, 0, 0.0]))
    np.testing.assert_allclose(cam.intrinsic(), [[70, 0, 31.5], [0, 71, 23.5], [0, 0, 1]])
    cam.params[4] = 1e-3
    assert cam.intrinsic() is None


@pytest.mark.parametrize("name", ["cameras.bin", "images.bin", "points3D.bin"])
def test_truncated_binary_model(tmp_path, name):
    _, rec = _reference()
    rec.write_binary(str(tmp_path))
    data = (tmp_path / name).read_bytes()
    for cut in sorted({1, 7, 8, 13, len(data) // 3, len(data) // 2, len(data) - 1}):
        (tmp_path / name).write_bytes(data[:cut])
        with pytest.raises(FormatError, match="truncated") as err:
            read_model(tmp_path)
        assert str(err.value).startswith(str(tmp_path / name)) and "\n" not in str(err.value)
    (tmp_path / name).write_bytes(data + b"\0")
    with pytest.raises(FormatError, match="unexpected"):
        read_model(tmp_path)


def test_inconsistent_models(tmp_path):
    _, rec = _reference()
    rec.write_text(str(tmp_path))
    images = (tmp_path / "images.txt").read_text()
    points = (tmp_path / "points3D.txt").read_text()
    first = next(ln for ln in images.splitlines() if ln and not ln.startswith("#"))
    tok = first.split()
    (tmp_path / "images.txt").write_text(images.replace(first, " ".join(tok[:8] + ["99"] + tok[9:])))
    with pytest.raises(SceneError, match="refers to camera 99"):
        read_model(tmp_path)
    for at, value, fault in ((8, 2**32, "camera id 4294967296 outside"), (0, -3, "image id -3 outside")):
        (tmp_path / "images.txt").write_text(images.replace(first, " ".join(tok[:at] + [str(value)] + tok[at + 1:])))
        with pytest.raises(FormatError, match=fault):  # the binary writer (undistortion) packs them as uint32
            read_model(tmp_path)
    (tmp_path / "images.txt").write_text(images)
    line = next(ln for ln in points.splitlines() if ln and not ln.startswith("#"))
    (tmp_path / "points3D.txt").write_text(points.replace(line, line + " 7 0"))
    with pytest.raises(SceneError, match="image 7, which"):
        read_model(tmp_path)
    (tmp_path / "points3D.txt").write_text(points.replace(line, line + " 1 100000"))
    with pytest.raises(SceneError, match="keypoint 100000 of image 1"):
        read_model(tmp_path)
    (tmp_path / "points3D.txt").unlink()
    with pytest.raises(SceneError, match="points3D.txt: missing model file"):
        read_model(tmp_path)


def test_dense_maps_read_back_by_colmap(tmp_path):
    depth = np.random.default_rng(1).uniform(0.5, 5.0, (7, 11)).astype(np.float32)
    depth[2, 3] = 0
    write_dense_map(tmp_path / "d.bin", depth)
    ref = pycolmap.DepthMap()
    ref.read(str(tmp_path / "d.bin"))
    assert (ref.width, ref.height) == (11, 7)
    np.testing.assert_array_equal(ref.to_array(), depth)
    np.testing.assert_array_equal(read_dense_map(tmp_path / "d.bin"), depth)
    normals = np.random.default_rng(2).normal(size=(7, 11, 3)).astype(np.float32)
    write_dense_map(tmp_path / "n.bin", normals)
    ref = pycolmap.NormalMap()
    ref.read(str(tmp_path / "n.bin"))
    # COLMAP holds maps as channel planes (mvs/mat.h: slice * W * H + row * W + col); pycolmap's
    # to_array hands that buffer over as it is, shaped (H, W, 3).
    np.testing.assert_array_equal(ref.to_array().reshape(3, 7, 11).transpose(1, 2, 0), normals)
    np.testing.assert_array_equal(read_dense_map(tmp_path / "n.bin"), normals)
    (tmp_path / "n.bin").write_bytes((tmp_path / "n.bin").read_bytes()[:-4])
    with pytest.raises(FormatError, match="truncated dense map"):
        read_dense_map(tmp_path / "n.bin")

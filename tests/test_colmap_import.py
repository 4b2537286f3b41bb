import json
import math
import shutil
from pathlib import Path

import numpy as np
import pytest

from helpers import pycolmap_model, surface_points, write_masks
from supermvs_deploy.colmap_import import (ImportOptions, depths_to_range, import_colmap, locate_model,
                                           scores_to_pairs, tracks_to_view_scores)
from supermvs_deploy.errors import FormatError, OptionsError, SceneError
from supermvs_deploy.formats import read_pfm
from supermvs_deploy.geometry import project_points
from supermvs_deploy.scene import read_image, read_mask, read_scene

pycolmap = pytest.importorskip("pycolmap")


def _workspace(tmp_path, synth_scene, model="PINHOLE", extra=(), points=None, binary=True):
    """A COLMAP workspace (images/, sparse/0/) made by pycolmap from the synthetic scene's own cameras."""
    scene = read_scene(synth_scene)
    ws = tmp_path / "ws"
    shutil.copytree(synth_scene / "images", ws / "images")
    names = [scene.views[v].image_path.name for v in scene.ids]
    cams = [scene.views[v].camera for v in scene.ids]
    pts = surface_points(scene) if points is None else points
    rec = pycolmap_model(cams, names, pts, [(128, 160)] * len(cams), model=model, extra=extra)
    (ws / "sparse" / "0").mkdir(parents=True)
    (rec.write_binary if binary else rec.write_text)(str(ws / "sparse" / "0"))
    return scene, ws


@pytest.mark.parametrize("binary", [True, False])
def test_import_gives_back_the_scene_cams(tmp_path, synth_scene, binary):
    scene, ws = _workspace(tmp_path, synth_scene, binary=binary)
    model_dir, images = locate_model(ws)
    assert (model_dir, images) == (ws / "sparse" / "0", ws / "images")
    report = import_colmap(model_dir, images, tmp_path / "out", progress=False, warn=pytest.fail)
    out = read_scene(tmp_path / "out")
    record = json.loads((tmp_path / "out" / "import.json").read_text())
    assert report.views == len(scene.ids) and not report.undistorted and not report.skipped
    assert report.median_reprojection_px < 1e-6 and report.min_share_in_range >= 0.98
    for vid in out.ids:
        name = record["views"][f"{vid:08d}"]["name"]
        truth = next(v for v in scene.views.values() if v.image_path.name == name)
        cam = out.views[vid].camera
        np.testing.assert_allclose(cam.intrinsic, truth.camera.intrinsic, atol=1e-9)
        np.testing.assert_allclose(cam.extrinsic, truth.camera.extrinsic, atol=1e-9)
        assert out.views[vid].image_path.read_bytes() == truth.image_path.read_bytes()
        depth = read_pfm(synth_scene / "depth_gt" / f"{truth.id:08d}.pfm")
        inside = (depth >= cam.depth_min) & (depth <= cam.depth_max)
        assert inside[depth > 0].mean() > 0.95  # the range found from sparse points holds the rendered surface
        assert cam.depth_num == 192
        # the best source by shared points is one of the renderer's own best three
        best = record["views"][f"{out.sources(vid)[0]:08d}"]["name"]
        assert best in [scene.views[s].image_path.name for s in scene.sources(truth.id, 3)]


def test_distorted_model_is_undistorted_first(tmp_path, synth_scene):
    scene, ws = _workspace(tmp_path, synth_scene, model="SIMPLE_RADIAL", extra=[0.05])
    report = import_colmap(ws / "sparse" / "0", ws / "images", tmp_path / "out", progress=False)
    assert report.undistorted and report.views == len(scene.ids)
    # the undistorted keypoints, through our half-pixel shift, land where our pinhole cams project
    assert report.median_reprojection_px < 0.05
    out = read_scene(tmp_path / "out")
    assert not list(tmp_path.glob(".out.*"))  # the undistorter's scratch folder is gone
    k0 = scene.views[0].camera.intrinsic
    for view in out.views.values():
        assert view.camera.intrinsic[0, 0] == pytest.approx(k0[0, 0])  # COLMAP keeps the focal length


def test_images_the_undistorter_cannot_write_go_through_it_under_their_names(tmp_path, synth_scene):
    """COLMAP's undistorter writes by extension and has no writer for .HEIC (the name sfm keeps for
    a phone's photo, converted): such images come out as the others do, under their own names."""
    _, ws = _workspace(tmp_path / "a", synth_scene, model="SIMPLE_RADIAL", extra=[0.05])
    plain = import_colmap(ws / "sparse" / "0", ws / "images", tmp_path / "plain", progress=False)
    rec = pycolmap.Reconstruction(str(ws / "sparse" / "0"))
    first, second, third = list(rec.images.values())[:3]
    # content still PNG; the third's name is what a first try named the renamed first one for the undistorter
    renamed = {}
    for image, name in ((first, f"{first.name}.HEIC"), (second, f"{second.name}.heif"), (third, f"{first.name}.HEIC.png")):
        (ws / "images" / image.name).rename(ws / "images" / name)
        renamed[image.name], image.name = name, name
    rec.write(str(ws / "sparse" / "0"))
    odd = import_colmap(ws / "sparse" / "0", ws / "images", tmp_path / "odd", progress=False)
    assert odd.undistorted and odd.views == plain.views
    def views(run):
        return {v["name"]: k for k, v in json.loads((tmp_path / run / "import.json").read_text())["views"].items()}

    odd_views = views("odd")
    assert sum(n.endswith((".HEIC", ".heif")) for n in odd_views) == 2
    for name, vid in views("plain").items():  # each view as the plain import's, under its new name
        other = odd_views[renamed.get(name, name)]
        assert ((tmp_path / "odd" / "cams" / f"{other}_cam.txt").read_text()
                == (tmp_path / "plain" / "cams" / f"{vid}_cam.txt").read_text()), name
        np.testing.assert_array_equal(read_image(tmp_path / "odd" / "images" / f"{other}.png"),
                                      read_image(tmp_path / "plain" / "images" / f"{vid}.png"))
    assert not list(tmp_path.glob(".odd.*"))


def test_names_with_spaces_in_a_text_model_and_webp_images_are_undistorted(tmp_path, synth_scene):
    """COLMAP's text reader cuts a name at its first space and its undistorter reads no .webp: it is
    handed a binary model and PNGs; an image it cannot read after all is named in one line."""
    import cv2

    _, ws = _workspace(tmp_path / "a", synth_scene, model="SIMPLE_RADIAL", extra=[0.05])
    plain = import_colmap(ws / "sparse" / "0", ws / "images", tmp_path / "plain", progress=False)
    rec = pycolmap.Reconstruction(str(ws / "sparse" / "0"))
    for i, image in enumerate(rec.images.values()):
        name = f"IMG {i}.webp" if i < 2 else f"IMG {i}.png"
        picture = cv2.imread(str(ws / "images" / image.name))
        (ws / "images" / image.name).unlink()
        cv2.imwrite(str(ws / "images" / name), picture, [cv2.IMWRITE_WEBP_QUALITY, 101])  # lossless
        image.name = name
    rec.write_text(str(ws / "sparse" / "0"))
    for f in (ws / "sparse" / "0").glob("*.bin"):
        f.unlink()
    odd = import_colmap(ws / "sparse" / "0", ws / "images", tmp_path / "odd", progress=False)
    assert odd.undistorted and odd.views == plain.views
    names = sorted(v["name"] for v in json.loads((tmp_path / "odd" / "import.json").read_text())["views"].values())
    assert names == sorted(image.name for image in rec.images.values())
    webp_as_png = ws / "images" / "IMG 2.png"  # a WebP under a PNG name: OpenCV reads it, COLMAP does not
    webp_as_png.write_bytes((ws / "images" / "IMG 0.webp").read_bytes())
    with pytest.raises(SceneError, match=r"IMG 2.png: COLMAP's undistorter could not read it"):
        import_colmap(ws / "sparse" / "0", ws / "images", tmp_path / "bad", progress=False)
    assert not (tmp_path / "bad").exists() and not list(tmp_path.glob(".bad.*"))


def test_distorted_model_checks_its_images_before_the_undistorter(tmp_path, synth_scene):
    """COLMAP's undistorter aborted the process on an image of another size and filled a truncated one
    with grey: the originals are checked first, each fault one line naming the original."""
    import cv2

    _, ws = _workspace(tmp_path, synth_scene, model="SIMPLE_RADIAL", extra=[0.05])
    out = tmp_path / "out"
    image = sorted((ws / "images").iterdir())[2]
    good = image.read_bytes()
    cv2.imwrite(str(image), np.zeros((60, 80, 3), np.uint8))
    with pytest.raises(SceneError, match=f"{image}: is 80x60 but its camera [0-9]+ says 160x128"):
        import_colmap(ws / "sparse" / "0", ws / "images", out, progress=False)
    image.write_bytes(good[: len(good) * 4 // 5])
    with pytest.raises(SceneError, match=f"{image}: unreadable image"):
        import_colmap(ws / "sparse" / "0", ws / "images", out, progress=False)
    assert not out.exists() and not list(tmp_path.glob(".out.*"))


def test_a_camera_the_undistorter_leaves_as_it_is_is_one_line(tmp_path, synth_scene):
    _, ws = _workspace(tmp_path, synth_scene, binary=False)
    cams = ws / "sparse" / "0" / "cameras.txt"
    lines = cams.read_text().splitlines()
    lines = [" ".join(f.split()[:1] + ["OPENCV_FISHEYE"] + f.split()[2:] + ["0", "0", "0", "0"])
             if f and not f.startswith("#") else f for f in lines]
    cams.write_text("\n".join(lines) + "\n")
    with pytest.raises(SceneError, match=r"cameras.txt: camera 1 \(OPENCV_FISHEYE\) is not a pinhole camera"):
        import_colmap(ws / "sparse" / "0", ws / "images", tmp_path / "out", progress=False)
    assert not (tmp_path / "out").exists() and not list(tmp_path.glob(".out.*"))
    # a camera no image uses (COLMAP keeps unregistered images' cameras) decides nothing
    _, ws = _workspace(tmp_path / "unused", synth_scene, binary=False)
    cams = ws / "sparse" / "0" / "cameras.txt"
    cams.write_text(cams.read_text() + "77 OPENCV_FISHEYE 160 128 100 100 80 64 0 0 0 0\n")
    report = import_colmap(ws / "sparse" / "0", ws / "images", tmp_path / "unused" / "out", progress=False)
    assert not report.undistorted


def _disc_masks(ws, names, centres, radius):
    """COLMAP-layout masks (NAME.png): a disc of ``radius`` px around each image's centre (u, v)."""
    v, u = np.mgrid[0:128, 0:160]
    return write_masks(ws / "masks", {name: (u - cu) ** 2 + (v - cv) ** 2 <= radius**2
                                      for name, (cu, cv) in zip(names, centres)})


def test_masks_follow_their_images_by_name(tmp_path, synth_scene):
    scene, ws = _workspace(tmp_path, synth_scene)
    names = sorted(p.name for p in (ws / "images").iterdir())
    masks = _disc_masks(ws, names, [(40 + 5 * i, 30 + 3 * i) for i in range(len(names))], 12)
    import_colmap(ws / "sparse" / "0", ws / "images", tmp_path / "out", ImportOptions(masks=str(masks)), progress=False)
    record = json.loads((tmp_path / "out" / "import.json").read_text())
    assert record["options"]["masks"] == str(masks)
    for key, row in record["views"].items():
        np.testing.assert_array_equal(read_mask(tmp_path / "out" / "masks" / f"{key}.png"),
                                      read_mask(masks / f"{row['name']}.png"))
    gone = masks / f"{names[3]}.png"
    gone.rename(tmp_path / "kept.png")
    with pytest.raises(SceneError, match=f"{gone.name}: missing mask"):
        import_colmap(ws / "sparse" / "0", ws / "images", tmp_path / "out2", ImportOptions(masks=str(masks)),
                      progress=False)
    write_masks(masks, {names[3]: np.zeros((64, 160), bool)})
    with pytest.raises(SceneError, match=f"{gone.name}: mask is 160 wide by 64 high, its image 160 by 128"):
        import_colmap(ws / "sparse" / "0", ws / "images", tmp_path / "out2", ImportOptions(masks=str(masks)),
                      progress=False)
    assert not (tmp_path / "out2").exists() and not list(tmp_path.glob(".out2.*"))
    with pytest.raises(OptionsError, match="masks: not a folder"):
        ImportOptions(masks=str(tmp_path / "nowhere")).validate()


def test_masks_of_distorted_cameras_are_undistorted_with_the_images(tmp_path, synth_scene):
    """A disc around where a surface point lies in each distorted image comes out as a disc around
    where the undistorted pinhole camera sees that point."""
    from supermvs_deploy.geometry import depth_to_points

    scene, ws = _workspace(tmp_path, synth_scene, model="SIMPLE_RADIAL", extra=[0.05])
    rec = pycolmap.Reconstruction(str(ws / "sparse" / "0"))
    names, centres, world = [], [], {}
    for im in rec.images.values():
        view = next(v for v in scene.views.values() if v.image_path.name == im.name)
        depth = read_pfm(synth_scene / "depth_gt" / f"{view.id:08d}.pfm")
        r, c = np.argwhere(depth[95:110, 20:40] > 0)[0] + (95, 20)  # towards a corner, where the distortion shows
        x = depth_to_points(depth, view.camera.intrinsic, view.camera.extrinsic)[r, c]
        uv = rec.cameras[im.camera_id].img_from_cam(pycolmap.Rigid3d(view.camera.extrinsic[:3]) * x) - 0.5
        names.append(im.name), centres.append(uv), world.__setitem__(im.name, x)
    masks = _disc_masks(ws, names, centres, 6)
    report = import_colmap(ws / "sparse" / "0", ws / "images", tmp_path / "out", ImportOptions(masks=str(masks)),
                           progress=False)
    assert report.undistorted
    out = read_scene(tmp_path / "out")
    record = json.loads((tmp_path / "out" / "import.json").read_text())
    for vid, view in out.views.items():
        mask = read_mask(tmp_path / "out" / "masks" / f"{vid:08d}.png")
        uv, _ = project_points(world[record["views"][f"{vid:08d}"]["name"]][None], view.camera.intrinsic,
                               view.camera.extrinsic)
        rows, cols = np.nonzero(mask)
        assert mask.shape == read_image(view.image_path).shape[:2]
        assert abs(cols.mean() - uv[0, 0]) < 0.75 and abs(rows.mean() - uv[0, 1]) < 0.75
        assert 0.8 * np.pi * 36 < mask.sum() < 1.25 * np.pi * 36


def test_view_with_too_few_points_is_left_out_by_name(tmp_path, synth_scene):
    scene = read_scene(synth_scene)
    pts = surface_points(scene)
    far = scene.views[scene.ids[-1]].camera
    # keep only points the last camera does not see, plus three it does
    uv, z = project_points(pts, far.intrinsic, far.extrinsic)
    seen = (z > 0) & (uv[:, 0] > -1) & (uv[:, 0] < 161) & (uv[:, 1] > -1) & (uv[:, 1] < 129)
    pts = np.concatenate([pts[~seen], pts[seen][:3]])
    _, ws = _workspace(tmp_path, synth_scene, points=pts)
    warnings = []
    report = import_colmap(ws / "sparse" / "0", ws / "images", tmp_path / "out", progress=False,
                           warn=warnings.append)
    name = scene.views[scene.ids[-1]].image_path.name
    assert list(report.skipped) == [name] and report.views == len(scene.ids) - 1
    assert len(warnings) == 1 and name in warnings[0]
    assert len(read_scene(tmp_path / "out").ids) == len(scene.ids) - 1


def test_bad_input_is_one_line_and_writes_nothing(tmp_path, synth_scene):
    _, ws = _workspace(tmp_path, synth_scene)
    out = tmp_path / "out"
    gone = sorted((ws / "images").iterdir())[2]
    gone.unlink()
    with pytest.raises(SceneError, match=f"{gone.name}: missing image of model image"):
        import_colmap(ws / "sparse" / "0", ws / "images", out, progress=False)
    assert not out.exists()
    shutil.copy(synth_scene / "images" / gone.name, gone)
    points = ws / "sparse" / "0" / "points3D.bin"
    points.write_bytes(points.read_bytes()[:-5])
    with pytest.raises(FormatError, match="points3D.bin: truncated"):
        import_colmap(ws / "sparse" / "0", ws / "images", out, progress=False)
    assert not out.exists() and not list(tmp_path.glob(".out.*"))
    (tmp_path / "mine").mkdir()
    (tmp_path / "mine" / "notes.txt").write_text("keep me")
    with pytest.raises(SceneError, match="mine: exists and was not written by this step"):
        import_colmap(ws / "sparse" / "0", ws / "images", tmp_path / "mine", progress=False)
    assert (tmp_path / "mine" / "notes.txt").read_text() == "keep me"
    with pytest.raises(SceneError, match="no COLMAP model here"):
        locate_model(ws / "images")
    shutil.move(ws / "images", tmp_path / "photos")  # an sfm workspace: sfm.json names the photos
    for record, fault in (("[1]", "not a JSON object"), ("{1", "unreadable"), ('{"photos": 3}', "names no photos")):
        (ws / "sfm.json").write_text(record)
        with pytest.raises(SceneError, match=fault) as err:
            locate_model(ws)
        assert str(err.value).startswith(str(ws / "sfm.json"))
    (ws / "sfm.json").write_text(json.dumps({"photos": str(tmp_path / "photos")}))
    assert locate_model(ws) == (ws / "sparse" / "0", tmp_path / "photos")
    with pytest.raises(OptionsError, match="depth_percentiles"):
        ImportOptions(depth_percentiles=(50, 10)).validate()
    for margin in (-0.1, float("nan"), float("inf")):  # inf wrote cams no run could read
        with pytest.raises(OptionsError, match="depth_margin: must be 0 or more and finite"):
            ImportOptions(depth_margin=margin).validate()


def test_the_model_is_found_however_the_workspace_is_given(tmp_path, synth_scene, monkeypatch):
    from supermvs_deploy.reconstruct import detect_input

    scene, ws = _workspace(tmp_path, synth_scene)
    (ws / "sparse" / "0").rename(ws / "sparse" / "1")  # only the mapper's second model is left
    two = scene.ids[:2]
    smaller = pycolmap_model([scene.views[v].camera for v in two], [scene.views[v].image_path.name for v in two],
                             surface_points(scene), [(128, 160)] * 2)
    (ws / "sparse" / "12").mkdir()
    smaller.write_binary(str(ws / "sparse" / "12"))
    for given in (ws, ws / "sparse"):
        assert locate_model(given) == (ws / "sparse" / "1", ws / "images")  # of several, the one with the most images
    assert detect_input(ws) == ("colmap", ws)  # not a folder of photos for SfM
    monkeypatch.chdir(ws.parent)  # as spelled: import.json keeps it, and a record of another spelling is redone
    assert locate_model("ws") == (Path("ws/sparse/1"), Path("ws/images"))
    monkeypatch.chdir(ws / "sparse" / "1")
    assert locate_model(".") == (Path("."), ws / "images")
    monkeypatch.chdir(ws / "sparse")
    assert locate_model("1") == (Path("1"), ws / "images")


def test_depths_to_range():
    z = np.linspace(10, 20, 1001)
    lo, hi = depths_to_range(z, (1, 99), 0.1)
    assert lo == pytest.approx(10.1 - 0.98) and hi == pytest.approx(19.9 + 0.98)
    np.testing.assert_allclose(depths_to_range(z * 1000, (1, 99), 0.1), (lo * 1000, hi * 1000))  # no units
    lo, hi = depths_to_range(np.full(50, 4.0), (1, 99), 0.1)  # a flat wall still gets a range
    assert 0 < lo < 4.0 < hi


def test_view_scores_follow_mvsnet():
    centers = np.array([[0.0, 0, 0], [1.0, 0, 0], [0, 2.0, 0]])
    xyz = np.array([[0.5, 0, 10.0], [0.0, 1.0, 10.0]])
    # point 0 seen by views 0, 1; point 1 by all three
    scores = tracks_to_view_scores(centers, xyz, np.array([0, 0, 1, 1, 1]), np.array([0, 1, 0, 1, 2]))

    def w(a, b, p):
        ra, rb = centers[a] - p, centers[b] - p
        theta = math.degrees(math.acos(ra @ rb / np.linalg.norm(ra) / np.linalg.norm(rb)))
        sigma = 1.0 if theta <= 5 else 10.0
        return math.exp(-((theta - 5) ** 2) / (2 * sigma**2))

    assert scores[0, 1] == pytest.approx(w(0, 1, xyz[0]) + w(0, 1, xyz[1]))
    assert scores[1, 2] == pytest.approx(w(1, 2, xyz[1])) and scores[2, 1] == scores[1, 2]
    assert np.all(np.diag(scores) == 0)
    pairs = scores_to_pairs(scores, 1)
    assert len(pairs[0]) == 1 and pairs[0][0][0] == int(np.argmax(scores[0]))

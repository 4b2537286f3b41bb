"""The run report: its pieces as arrays, the page's content, and the page in a real headless Chromium."""

import json
import os
import shutil
import warnings
from pathlib import Path

import numpy as np
import pytest

from helpers import asym_camera
from supermvs_deploy.errors import OptionsError, SceneError
from supermvs_deploy.formats import read_json_object, read_pfm, write_pfm
from supermvs_deploy.fusion import PLY_RECORD, fuse
from supermvs_deploy.report import (FAILED_SHOWN, ReportOptions, build_report, camera_frusta, confidence_to_rgb,
                                    depth_to_rgb, subsample_cloud)

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")


@pytest.fixture(scope="module")
def run_with_cloud(synth_scene, tmp_path_factory):
    """A run folder made from the synthetic scene's ground truth (0.3 % noise, confidence falling with it), fused."""
    run = tmp_path_factory.mktemp("report") / "run"
    shutil.copytree(synth_scene, run, ignore=shutil.ignore_patterns("gt.ply", "depth_gt"))
    rng = np.random.default_rng(0)
    (run / "depth").mkdir()
    (run / "confidence").mkdir()
    for p in sorted((synth_scene / "depth_gt").glob("*.pfm")):
        gt = read_pfm(p)
        noise = np.abs(rng.normal(0, 0.003, gt.shape))
        write_pfm(run / "depth" / p.name, np.where(gt > 0, gt * (1 + noise), 0).astype(np.float32))
        write_pfm(run / "confidence" / p.name, np.exp(-noise / 0.003).astype(np.float32))
    (run / "run.json").write_text(json.dumps({"model": {"name": "test", "checkpoint_sha256": "ab" * 32,
                                                        "precision": "fp32"}, "provider": "numpy",
                                              "median_total_seconds_per_view": 1.5, "peak_rss_mb": 100.0,
                                              "views": {"processed": [0, 1, 2, 3, 4, 5]}}))
    points = fuse(run, run / "fused.ply").points
    return run, points


def test_colour_maps_and_frusta():
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # NaN depth cast to uint8 warned before
        rgb = depth_to_rgb(np.array([[0.0, 1.0, 2.0, np.nan]]), 1.0, 2.0)
    assert rgb.shape == (1, 4, 3) and rgb.dtype == np.uint8 and (rgb[0, 0] == 64).all() and (rgb[0, 3] == 64).all()
    assert rgb[0, 1, 2] > rgb[0, 1, 0] and rgb[0, 2, 0] > rgb[0, 2, 2]  # near blue, far red
    conf = confidence_to_rgb(np.array([[0.0, 1.0, np.nan]]))
    assert conf[0, 1].sum() > conf[0, 0].sum() and (conf[0, 2] == conf[0, 0]).all()
    cam = asym_camera(48, 64)
    seg = camera_frusta([cam], [(48, 64)], 2.0)
    assert seg.shape == (16, 3)
    np.testing.assert_allclose(seg[0], cam.center, atol=1e-5)
    # the far corners lie 2 units deep and project to the image's corners
    corner = seg[1].astype(np.float64)
    xc = cam.extrinsic[:3, :3] @ corner + cam.extrinsic[:3, 3]
    uv = cam.intrinsic @ xc
    assert abs(xc[2] - 2.0) < 1e-4 and np.allclose(uv[:2] / uv[2], [-0.5, -0.5], atol=1e-3)


def test_subsample_and_options():
    cloud = {"points": np.arange(30, dtype=np.float32).reshape(10, 3), "colors": np.zeros((10, 3), np.uint8)}
    assert subsample_cloud(cloud, 20) is cloud
    small = subsample_cloud(cloud, 4)
    assert len(small["points"]) == len(small["colors"]) == 4
    assert np.all(np.diff(small["points"][:, 0]) > 0)  # order kept
    with pytest.raises(OptionsError, match="max_points"):
        ReportOptions(max_points=0).validate()
    with pytest.raises(OptionsError, match="thumb_width"):
        ReportOptions(thumb_width=2).validate()


def test_page_holds_every_view_figures_and_a_bounded_cloud(run_with_cloud, synth_scene, tmp_path):
    run, points = run_with_cloud
    info = build_report(run, tmp_path / "r.html", scene_dir=synth_scene, options=ReportOptions(max_points=5000))
    page = (tmp_path / "r.html").read_text()
    assert info.views == 6 and page.count("<figure>") == 6
    assert info.points_total == points and info.points_shown == 5000
    assert "sparsification curve" in page and "error histogram" in page and " mm" in page
    assert "http://" not in page.replace("http://www.w3.org", "") and "https://" not in page  # nothing fetched
    # a confidence that falls with the error ranks it: the page's sparsification figure says so
    assert "sparsification (mean of the 50 % most confident" in page
    few = build_report(run, tmp_path / "few.html", options=ReportOptions(max_points=5000, max_views=3))
    page_few = (tmp_path / "few.html").read_text()  # a gallery of 3, evenly spread; every camera in the viewer
    assert few.views == 6 and page_few.count("<figure>") == 3 and "Views (3 of 6, evenly spread" in page_few
    assert [f"view 0000000{v}:" in page_few for v in range(6)] == [True, False, True, False, False, True]
    assert json.loads(page_few.split("<script id='cloud-data' type='application/json'>")[1].split("</script>")[0]
                      )["frusta"] == json.loads(page.split("<script id='cloud-data' type='application/json'>")[1]
                                                .split("</script>")[0])["frusta"]
    bigger = build_report(run, tmp_path / "b.html", options=ReportOptions(max_points=50000))
    assert bigger.bytes > info.bytes and not list(tmp_path.glob(".*"))
    bare = tmp_path / "bare"  # depth maps without confidence: scored, no sparsification to show
    shutil.copytree(run, bare, ignore=shutil.ignore_patterns("confidence"))
    build_report(bare, tmp_path / "n.html", scene_dir=synth_scene)
    page = (tmp_path / "n.html").read_text()
    assert "error histogram" in page and "- (no confidence maps)" in page


def test_a_run_folder_named_in_bytes_that_are_not_utf8(run_with_cloud, tmp_path):
    """Linux paths are bytes: the page names the folder by them (shown with a replacement character),
    where encoding it stopped the report."""
    run = tmp_path / os.fsdecode(b"r\xe9")
    shutil.copytree(run_with_cloud[0], run)
    info = build_report(run, run / "r.html")
    page = (run / "r.html").read_bytes()
    assert info.bytes == len(page) and b"r\xe9" in page and page.endswith(b"</html>\n")


def test_a_file_named_confidence_is_no_run_without_confidence(run_with_cloud, tmp_path):
    run = tmp_path / "run"
    shutil.copytree(run_with_cloud[0], run)
    shutil.rmtree(run / "confidence")
    (run / "confidence").write_text("")
    with pytest.raises(SceneError, match="confidence: not a folder"):
        build_report(run, tmp_path / "r.html")
    assert not (tmp_path / "r.html").exists()


def test_missing_run_json_is_one_error(tmp_path):
    (tmp_path / "depth").mkdir()
    with pytest.raises(SceneError, match="run.json: missing file"):
        build_report(tmp_path, tmp_path / "r.html")
    (tmp_path / "run.json").write_text("[]")
    with pytest.raises(SceneError, match=r"run.json: not a JSON object \(a list\)"):
        build_report(tmp_path, tmp_path / "r.html")
    assert not (tmp_path / "r.html").exists()


def test_a_run_record_of_other_types_and_a_bad_map(run_with_cloud, tmp_path):
    run = tmp_path / "run"
    shutil.copytree(run_with_cloud[0], run)
    (run / "run.json").write_text(json.dumps({"model": "demo", "median_total_seconds_per_view": "fast",
                                              "median_seconds_per_view": [1], "views": {"processed": 3}}))
    raw = (run / "fused.ply").read_bytes()  # and a cloud whose confidence is NaN: shown as 0, without a warning
    body = raw.index(b"end_header\n") + len(b"end_header\n")
    rec = np.frombuffer(raw[body:], PLY_RECORD).copy()
    rec["quality"][::2] = np.nan
    (run / "fused.ply").write_bytes(raw[:body] + rec.tobytes())
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        build_report(run, tmp_path / "r.html")  # shown as they are, not a traceback
    page = (tmp_path / "r.html").read_text()
    assert "<td>fast</td>" in page and "<td>? / 0 / 0</td>" in page
    write_pfm(run / "depth" / "00000001.pfm", np.ones((4, 5, 3), np.float32))
    with pytest.raises(SceneError, match="depth/00000001.pfm: depth map must have one channel"):
        build_report(run, tmp_path / "r2.html")
    write_pfm(run / "depth" / "00000001.pfm", read_pfm(run_with_cloud[0] / "depth" / "00000001.pfm"))
    write_pfm(run / "confidence" / "00000001.pfm", np.ones((4, 5), np.float32))
    with pytest.raises(SceneError, match=r"confidence/00000001.pfm: size \(4, 5\) differs"):
        build_report(run, tmp_path / "r2.html")
    assert not (tmp_path / "r2.html").exists()


def test_failed_views_and_figures_without_a_value(run_with_cloud, tmp_path):
    """The summary names each failed view and its fault (the gallery has only views with maps); a
    figure of null or NaN shows as "-"."""
    run = tmp_path / "run"
    shutil.copytree(run_with_cloud[0], run)
    failed = {str(v): f"images/{v:08d}.png: unreadable image" for v in range(6, 6 + FAILED_SHOWN + 2)}
    (run / "run.json").write_text(json.dumps({"wall_seconds": None, "peak_rss_mb": float("nan"),
                                              "median_total_seconds_per_view": 1.25,
                                              "views": {"processed": list(range(6)), "failed": failed}}))
    build_report(run, tmp_path / "r.html")
    page = (tmp_path / "r.html").read_text()
    assert "<th>wall seconds</th><td>-</td>" in page and "<th>peak memory, MB</th><td>-</td>" in page
    assert "<td>6 / 0 / 22</td>" in page and "<td>1.250</td>" in page
    assert "<th>  failed: view 6</th><td>images/00000006.png: unreadable image</td>" in page
    assert f"failed: view {6 + FAILED_SHOWN - 1}<" in page and f"failed: view {6 + FAILED_SHOWN}<" not in page
    assert "2 more views (run.json names them)" in page


def test_the_scene_given_or_recorded(run_with_cloud, synth_scene, tmp_path):
    """A mistyped --scene is refused (it read as a scene without ground truth, and every length as
    "scene units"); one without depth_gt/ is said to give no figures; without --scene the units are
    those of the scene the run's maps.json records."""
    run, _ = run_with_cloud
    with pytest.raises(SceneError, match="nowhere: no such folder"):
        build_report(run, tmp_path / "r.html", scene_dir=tmp_path / "nowhere")
    assert not (tmp_path / "r.html").exists()
    bare_scene = tmp_path / "scene"
    shutil.copytree(synth_scene, bare_scene, ignore=shutil.ignore_patterns("depth_gt"))
    from click.testing import CliRunner

    from supermvs_cli.main import cli

    res = CliRunner().invoke(cli, ["report", str(run), "--scene", str(bare_scene), "--out", str(tmp_path / "r.html")])
    assert res.exit_code == 0 and f"note: {bare_scene} has no depth_gt/ folder" in res.output
    units = read_json_object(synth_scene / "scene.json")["units"]
    recorded = tmp_path / "recorded"
    shutil.copytree(run, recorded)
    build_report(recorded, tmp_path / "plain.html")
    (recorded / "maps.json").write_text(json.dumps({"made_with": {"scene": str(synth_scene), "model": {}},
                                                    "overwriting": False}))
    build_report(recorded, tmp_path / "units.html")
    assert "scene units</span>" in (tmp_path / "plain.html").read_text()
    page = (tmp_path / "units.html").read_text()
    assert "scene units</span>" not in page and f" {units}</span>" in page


def _with_points(src, dst, change):
    """``src``'s PLY written to ``dst`` with its points passed through ``change`` (a function of the
    ``(N, 3)`` array that returns the new one)."""
    raw = src.read_bytes()
    body = raw.index(b"end_header\n") + len(b"end_header\n")
    rec = np.frombuffer(raw[body:], PLY_RECORD).copy()
    xyz = change(np.stack([rec["x"], rec["y"], rec["z"]], 1).astype(np.float64))
    rec["x"], rec["y"], rec["z"] = xyz.T
    dst.write_bytes(raw[:body] + rec.tobytes())
    return dst


def test_clouds_that_are_not_the_runs_or_have_outliers(run_with_cloud, tmp_path):
    run = run_with_cloud[0]

    def nan_rows(xyz):
        xyz[::10] = np.nan
        return xyz
    # NaN points were left out without a word (the page counted only the rest)
    with pytest.raises(SceneError, match="nan.ply: point cloud holds NaN or infinite coordinates"):
        build_report(run, tmp_path / "r.html", cloud_path=_with_points(run / "fused.ply", tmp_path / "nan.ply", nan_rows))
    # another scene's cloud (here this one moved far off): reconstruct's layout finds fused.ply beside the run
    with pytest.raises(SceneError, match=r"other.ply: 100 % of its points lie on no depth map of the run"):
        build_report(run, tmp_path / "r.html", cloud_path=_with_points(
            run / "fused.ply", tmp_path / "other.ply", lambda xyz: xyz + 20 * np.ptp(xyz, axis=0)))
    assert not (tmp_path / "r.html").exists()
    ws = tmp_path / "ws"  # the same found beside the run (reconstruct's layout): left out with a line, not fatal
    shutil.copytree(run, ws / "run", ignore=shutil.ignore_patterns("fused.ply"))
    shutil.copyfile(tmp_path / "other.ply", ws / "fused.ply")
    said = []
    info = build_report(ws / "run", tmp_path / "ws.html", warn=said.append)
    assert info.points_total == 0 and len(said) == 1 and "fused.ply: 100 % of its points" in said[0]
    assert "not shown" in (tmp_path / "ws.html").read_text()
    for name, bad in (("nan.ply", None), ("cut.ply", b"ply\nformat binary_little_endian 1.0\nelement vertex 9\n")):
        (ws / "fused.ply").write_bytes((tmp_path / name).read_bytes() if bad is None else bad)  # found, not showable
        said = []
        info = build_report(ws / "run", tmp_path / "ws.html", warn=said.append)
        assert info.points_total == 0 and len(said) == 1 and said[0].startswith(f"{ws / 'fused.ply'}: "), said

    def one_far(xyz):
        xyz[0] = 1e7
        return xyz
    # one far point stretched the quantisation box until the cloud collapsed into a few positions
    far = build_report(run, tmp_path / "far.html", cloud_path=_with_points(run / "fused.ply", tmp_path / "far.ply", one_far))
    own = build_report(run, tmp_path / "own.html")
    assert far.points_total == own.points_total and far.points_shown < own.points_shown
    assert "far from the rest left out" in (tmp_path / "far.html").read_text()
    span = lambda page: json.loads(page.split('"span": ')[1].split("]")[0] + "]")  # noqa: E731
    assert max(span((tmp_path / "far.html").read_text())) < 2 * max(span((tmp_path / "own.html").read_text()))


@pytest.fixture(scope="module")
def browser():
    if CHROMIUM is None:
        pytest.skip("no Chromium here (Debian: apt-get install chromium; make test installs it when run as root)")
    sync_api = pytest.importorskip("playwright.sync_api", reason="playwright is in the 'test' extra")
    with sync_api.sync_playwright() as p:
        # WebGL without a GPU needs SwiftShader; the network flags keep Chromium from calling home.
        b = p.chromium.launch(executable_path=CHROMIUM, args=[
            "--no-sandbox", "--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--disable-background-networking",
            "--disable-component-update", "--disable-sync", "--no-first-run"])
        yield b
        b.close()


def open_page(browser, path: Path):
    """Open ``path`` offline; returns the page, its console errors and the requests that left file://."""
    ctx = browser.new_context(viewport={"width": 1200, "height": 900})
    page = ctx.new_page()
    errors, remote = [], []
    page.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
    page.on("pageerror", lambda e: errors.append(str(e)))
    page.on("request", lambda r: remote.append(r.url) if not r.url.startswith(("file:", "data:")) else None)
    page.goto(path.resolve().as_uri())
    page.wait_for_function("window.supermvsReport && window.supermvsReport.ready", timeout=60_000)
    return page, errors, remote


def canvas_pixels(page) -> np.ndarray:
    import cv2

    png = page.locator("#viewer canvas").screenshot()
    return cv2.imdecode(np.frombuffer(png, np.uint8), cv2.IMREAD_COLOR)


def test_page_in_headless_chromium(browser, run_with_cloud, synth_scene, tmp_path):
    run, points = run_with_cloud
    build_report(run, tmp_path / "r.html", scene_dir=synth_scene, options=ReportOptions(max_points=20000))
    page, errors, remote = open_page(browser, tmp_path / "r.html")
    assert errors == [] and remote == []
    state = page.evaluate("window.supermvsReport")
    assert state["points"] == 20000 and state["total"] == points and state["cameras"] == 6
    # every gallery image decoded
    sizes = page.evaluate("[...document.images].map(i => i.complete ? i.naturalWidth : 0)")
    assert len(sizes) >= 6 * 3 and min(sizes) > 0
    drawn = canvas_pixels(page)
    assert drawn.std() > 10  # not a blank canvas
    lit = (np.abs(drawn.astype(int) - [17, 17, 17]).sum(axis=2) > 30).mean()
    assert lit > 0.01
    # colour by confidence changes the picture; hiding the cameras removes their lines
    page.select_option("#mode", "confidence")
    assert np.abs(canvas_pixels(page).astype(int) - drawn).mean() > 1
    page.select_option("#mode", "rgb")
    page.uncheck("#frusta")
    assert not np.array_equal(canvas_pixels(page), drawn)
    assert errors == []


def test_without_webgl_the_viewer_says_so(browser, run_with_cloud, tmp_path):
    build_report(run_with_cloud[0], tmp_path / "r.html")
    ctx = browser.new_context()
    ctx.add_init_script("HTMLCanvasElement.prototype.getContext = () => null;")  # as a browser with WebGL off
    page = ctx.new_page()
    page.goto((tmp_path / "r.html").resolve().as_uri())
    page.wait_for_selector("#viewer.no-webgl", timeout=60_000)
    assert page.inner_text("#viewer").startswith("The 3D viewer needs WebGL")
    assert page.evaluate("[...document.images].every(i => i.complete && i.naturalWidth > 0)")  # the rest shows
    ctx.close()


def test_an_empty_cloud_still_opens(browser, run_with_cloud, tmp_path):
    run, _ = run_with_cloud
    from supermvs_deploy.formats import write_ply

    write_ply(tmp_path / "empty.ply", np.zeros((0, 3)), colors=np.zeros((0, 3), np.uint8))
    build_report(run, tmp_path / "r.html", cloud_path=tmp_path / "empty.ply")
    page, errors, _ = open_page(browser, tmp_path / "r.html")
    assert errors == [] and page.evaluate("window.supermvsReport.points") == 0

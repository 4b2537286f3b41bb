"""Synthetic MVSNet-layout scenes with exact ground truth, rendered by Open3D ray casting.

A scene is a textured ground slab with several objects (spheres, boxes, cylinders, cones,
tori) standing on it, seen by a ring of cameras like DTU's (rows of cameras 8 degrees apart in
azimuth at rising elevations, all looking at the middle). Textures live in world space
(value noise of three octaves times a per-object colour) and are lit by a fixed light
(Lambertian), so every view sees the same surface colours: multi-view consistent.

``style="varied"`` (training data that generalises) draws, per scene, a uniform backdrop
(black, grey or white, with no geometry, so no ground truth: DTU-like background), and per object a
material: photographic texture (``textures``: image files, mapped in world space by the axis
the surface faces, so still multi-view consistent), the value noise above, or one flat colour
(textureless); some objects get a specular highlight (Blinn-Phong, view-dependent, so not
multi-view consistent, as real gloss is not). ``style="classic"`` is the original generator,
draw for draw.

Conventions as in :mod:`supermvs_deploy.scene`: world-to-camera extrinsics, pixel centres
at integer coordinates, depth as camera z. Lengths are in millimetres times ``scale``
(``scale=1`` gives a DTU-sized scene in mm, ``scale=0.001`` the same scene in metres).

Outputs: ``images/``, ``cams/``, ``pair.txt`` (sources ranked by usable overlap and
baseline, MVSNet's view-selection score), ``depth_gt/*.pfm`` (exact z depth, 0 where the
ray hits nothing), ``gt.ply`` (coloured points sampled on the surface seen by at
least three cameras: the part a multi-view method is asked to reconstruct) and ``scene.json`` (the options that made it).
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, replace
from functools import lru_cache
from pathlib import Path

import numpy as np

from ._open3d import require_open3d
from .errors import OptionsError
from .formats import atomic_dir, check_replaceable, check_writable, write_json_atomic, write_pfm, write_ply
from .geometry import depth_to_points, project_points, sample_bilinear
from .scene import Camera, write_cam, write_image, write_pair

# The scene is laid out in millimetres, then multiplied by SynthOptions.scale.
GROUND_HALF = 260.0
RING_RADIUS = (600.0, 700.0)
ELEVATIONS_DEG = (38.0, 48.0, 58.0)
AZIMUTH_STEP_DEG = 8.0
ROW_LENGTH = 7
NOISE_CELLS = (3.0, 9.0, 27.0)
NOISE_WEIGHTS = (0.45, 0.35, 0.20)
BACKGROUND = 0.04
STYLES = ("classic", "varied")
TEXTURE_MAX_SIDE = 512  # photographic textures are downscaled to this (memory, and texel sizes stay sane)


OWNER = ("generator", "supermvs_deploy.synth")  # in scene.json: a folder this module wrote (and may replace)
NAMED_SCALES = {1.0: "mm", 0.1: "cm", 0.001: "m"}  # scene.json's units for --scale (scene units per mm)
MAX_VIEWS = 500
MAX_SIDE = 4096
MAX_OBJECTS = 100
MIN_GT_SPACING = 0.05  # gt.ply's samples grow with 1 / spacing^2: 36x the default's at this bound


def scale_to_units(scale: float) -> str:
    """scene.json's ``units`` for ``scale`` scene units per mm: a named unit, else the unit's length
    ("0.001 mm" at 1000 units per mm)."""
    return NAMED_SCALES.get(scale, f"{1 / scale:g} mm")


@dataclass
class SynthOptions:
    """Options of :func:`synthesize`; ``validate()`` names the first bad field."""

    views: int = 10
    height: int = 512
    width: int = 640
    seed: int = 0
    scale: float = 1.0
    objects: int = 6
    gt_spacing: float = 0.3  # mm before scaling: spacing of gt.ply's surface samples
    gt_min_views: int | None = None  # gt.ply keeps surface seen by this many cameras (None: 3, a reference and
                                     # two sources, or every view of a smaller scene)
    max_sources: int = 10
    azimuth_step: float = AZIMUTH_STEP_DEG  # degrees between neighbouring cameras of a row
    style: str = "classic"
    textures: tuple = ()     # image files for style="varied" photographic textures

    def validate(self):
        # The upper bounds keep a typing slip from rendering for hours or filling memory
        # (20000x20000 took 6 GB before failing).
        if not 2 <= self.views <= MAX_VIEWS:
            raise OptionsError(f"views: from 2 to {MAX_VIEWS}, got {self.views}")
        if self.seed < 0:  # numpy's generators take none
            raise OptionsError(f"seed: must be >= 0, got {self.seed}")
        if not (16 <= self.height <= MAX_SIDE and 16 <= self.width <= MAX_SIDE):
            raise OptionsError(f"size: from 16x16 to {MAX_SIDE}x{MAX_SIDE}, got {self.height}x{self.width}")
        if not (self.scale > 0 and math.isfinite(self.scale)):
            raise OptionsError(f"scale: must be positive, got {self.scale}")
        if not 0 <= self.objects <= MAX_OBJECTS:
            raise OptionsError(f"objects: from 0 to {MAX_OBJECTS}, got {self.objects}")
        if not self.gt_spacing >= MIN_GT_SPACING:
            raise OptionsError(f"gt_spacing: at least {MIN_GT_SPACING} (mm before scaling), got {self.gt_spacing}")
        if not 0 < self.azimuth_step <= 60:
            raise OptionsError(f"azimuth_step: must be in (0, 60] degrees, got {self.azimuth_step}")
        if self.gt_min_views is not None and not 1 <= self.gt_min_views <= self.views:
            raise OptionsError(f"gt_min_views: must be from 1 to the scene's {self.views} views, got {self.gt_min_views}")
        if self.max_sources < 1:
            raise OptionsError(f"max_sources: must be >= 1, got {self.max_sources}")
        if self.style not in STYLES:
            raise OptionsError(f"style: expected one of {STYLES}, got {self.style!r}")
        return self


class _Texture:
    """World-space albedo: value noise of a few octaves, tinted per object (classic); with
    :meth:`vary`, per-object photographic or flat materials and specular gloss too."""

    def __init__(self, rng, lo: np.ndarray, hi: np.ndarray, n_objects: int):
        self.octaves = []
        for cell in NOISE_CELLS:
            shape = np.ceil((hi - lo) / cell).astype(int) + 2
            self.octaves.append((cell, rng.random(shape, dtype=np.float32)))
        self.lo = lo
        self.tints = rng.uniform(0.35, 1.0, size=(n_objects, 3)).astype(np.float32)
        self.tints[0] = rng.uniform(0.6, 0.9, size=3)  # ground
        n = n_objects
        self.material = np.zeros(n, np.int8)     # 0 noise, 1 photo, 2 flat
        self.photo = np.zeros(n, np.int64)
        self.texel = np.ones(n)                  # mm per photo pixel
        self.offset = np.zeros((n, 2))
        self.gloss = np.zeros(n)                 # specular strength
        self.shininess = np.full(n, 30.0)
        self.photos: list[np.ndarray] = []

    def vary(self, rng, photos: list[np.ndarray]):
        n = len(self.tints)
        self.photos = photos
        p = [0.35, 0.45, 0.2] if photos else [0.75, 0.0, 0.25]
        self.material = rng.choice(3, size=n, p=p).astype(np.int8)
        if self.material[0] == 2 and rng.random() < 0.6:  # a flat ground only now and then
            self.material[0] = 1 if photos else 0
        self.photo = rng.integers(max(len(photos), 1), size=n)
        self.texel = rng.uniform(0.25, 1.2, size=n)
        self.offset = rng.uniform(0, 4000, size=(n, 2))
        self.gloss = np.where(rng.random(n) < 0.35, rng.uniform(0.1, 0.6, size=n), 0.0)
        self.shininess = rng.uniform(10, 80, size=n)

    def albedo(self, points_mm: np.ndarray, ids: np.ndarray, normals: np.ndarray | None = None) -> np.ndarray:
        from scipy.ndimage import map_coordinates

        value = np.zeros(len(points_mm), np.float32)
        for (cell, grid), w in zip(self.octaves, NOISE_WEIGHTS):
            coords = ((points_mm - self.lo) / cell).T
            value += w * map_coordinates(grid, coords, order=1, mode="nearest")
        # Stretch the noise's contrast so matching has something to hold on to.
        value = np.clip((value - 0.5) * 2.2 + 0.5, 0.0, 1.0)
        out = self.tints[ids] * (0.15 + 0.85 * value[:, None])
        mat = self.material[ids]
        out[mat == 2] = self.tints[ids[mat == 2]] * 0.8
        if normals is not None and (mat == 1).any():
            sel = np.flatnonzero(mat == 1)
            out[sel] = self._photo_albedo(points_mm[sel], ids[sel], normals[sel])
        return out

    def _photo_albedo(self, points_mm, ids, normals):
        """Photo colour at world points: projected along the axis the surface faces most."""
        from scipy.ndimage import map_coordinates

        axis = np.abs(normals).argmax(1)
        # The two world coordinates across that axis, in photo pixels.
        first = np.where(axis == 0, 1, 0)
        second = np.where(axis == 2, 1, 2)
        rows = np.arange(len(points_mm))
        a = points_mm[rows, first] / self.texel[ids] + self.offset[ids, 0]
        b = points_mm[rows, second] / self.texel[ids] + self.offset[ids, 1]
        out = np.empty((len(points_mm), 3), np.float32)
        for k in np.unique(self.photo[ids]):
            sel = self.photo[ids] == k
            img = self.photos[k]
            for c in range(3):
                out[sel, c] = map_coordinates(img[..., c], [b[sel], a[sel]], order=1, mode="grid-wrap")
        return out

    def specular(self, ids, normals, light, view_dirs) -> np.ndarray:
        """Blinn-Phong highlight ``(M,)`` for unit ``view_dirs`` pointing from the surface to the camera."""
        half = light[None, :] + view_dirs
        half /= np.maximum(np.linalg.norm(half, axis=1, keepdims=True), 1e-12)
        cos = np.abs(np.sum(normals * half, 1))
        return (self.gloss[ids] * cos ** self.shininess[ids]).astype(np.float32)


@lru_cache(maxsize=2)
def load_textures(paths: tuple) -> list[np.ndarray]:
    """Photographic textures: float32 RGB ``(h, w, 3)`` in [0, 1], longest side at most TEXTURE_MAX_SIDE
    (cached: a training stream renders many scenes from the same files)."""
    import cv2

    from .scene import read_image

    out = []
    for p in paths:
        img = read_image(p)
        f = TEXTURE_MAX_SIDE / max(img.shape[:2])
        if f < 1:
            img = cv2.resize(img, None, fx=f, fy=f, interpolation=cv2.INTER_AREA)
        out.append(np.ascontiguousarray(img, dtype=np.float32))
    return out


def look_at(center: np.ndarray, target: np.ndarray) -> np.ndarray:
    z = target - center
    z /= np.linalg.norm(z)
    x = np.cross(z, [0.0, 0.0, 1.0])
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    e = np.eye(4)
    e[:3, :3] = np.stack([x, y, z])
    e[:3, 3] = -e[:3, :3] @ center
    return e


def _make_meshes(o3d, rng, n_objects: int):
    """Ground slab and objects, in millimetres; returns legacy triangle meshes."""
    ground = o3d.geometry.TriangleMesh.create_box(2 * GROUND_HALF, 2 * GROUND_HALF, 20.0)
    ground.translate((-GROUND_HALF, -GROUND_HALF, -20.0))
    meshes = [ground]
    kinds = ["sphere", "box", "cylinder", "cone", "torus"]
    for i in range(n_objects):
        kind = kinds[(i + rng.integers(len(kinds))) % len(kinds)]
        if kind == "sphere":
            m = o3d.geometry.TriangleMesh.create_sphere(rng.uniform(25, 60), resolution=48)
        elif kind == "box":
            m = o3d.geometry.TriangleMesh.create_box(*rng.uniform(30, 100, size=3))
        elif kind == "cylinder":
            m = o3d.geometry.TriangleMesh.create_cylinder(rng.uniform(15, 45), rng.uniform(40, 120), resolution=48)
        elif kind == "cone":
            m = o3d.geometry.TriangleMesh.create_cone(rng.uniform(25, 60), rng.uniform(50, 140), resolution=48)
        else:
            m = o3d.geometry.TriangleMesh.create_torus(rng.uniform(30, 60), rng.uniform(8, 20), 48, 24)
        axis_angle = rng.normal(size=3)
        axis_angle *= rng.uniform(0, math.pi) / np.linalg.norm(axis_angle)
        m.rotate(o3d.geometry.get_rotation_matrix_from_axis_angle(axis_angle), center=(0, 0, 0))
        bb = m.get_axis_aligned_bounding_box()
        rad = rng.uniform(0, GROUND_HALF * 0.7)
        ang = rng.uniform(0, 2 * math.pi)
        lift = rng.uniform(0, 15) if rng.random() < 0.2 else 0.0  # a few float a little
        m.translate((rad * math.cos(ang) - bb.get_center()[0], rad * math.sin(ang) - bb.get_center()[1],
                     lift - bb.min_bound[2]))
        m.compute_triangle_normals()
        meshes.append(m)
    return meshes


def _cameras(rng, opts: SynthOptions) -> list[Camera]:
    cams = []
    az0 = rng.uniform(0, 2 * math.pi)
    focal = opts.width * rng.uniform(1.2, 1.45)
    per_row = max(ROW_LENGTH, math.ceil(opts.views / len(ELEVATIONS_DEG)))
    for i in range(opts.views):
        # Rows of cameras like DTU's: neighbours in a row are one azimuth step apart,
        # rows run in alternating directions so the next row starts above the last camera.
        row, col = divmod(i, per_row)
        row %= len(ELEVATIONS_DEG)
        col = col if row % 2 == 0 else per_row - 1 - col
        az = az0 + math.radians(opts.azimuth_step) * col + rng.normal(0, 0.01)
        el = math.radians(ELEVATIONS_DEG[row] + rng.normal(0, 1.5))
        r = rng.uniform(*RING_RADIUS)
        center = r * np.array([math.cos(el) * math.cos(az), math.cos(el) * math.sin(az), math.sin(el)])
        target = np.array([0.0, 0.0, 30.0]) + rng.normal(0, 10, size=3)
        e = look_at(center, target)
        # Asymmetric intrinsics (fx != fy, principal point off centre) so swapped axes show.
        k = np.array([[focal, 0.0, opts.width / 2 + 0.013 * opts.width],
                      [0.0, focal * 1.012, opts.height / 2 - 0.017 * opts.height],
                      [0.0, 0.0, 1.0]])
        cams.append(Camera(extrinsic=e, intrinsic=k, depth_min=1.0, depth_max=2.0))
    return cams


def cast_view(o3d, raycaster, cam: Camera, height: int, width: int):
    """Cast one ray per pixel of ``cam`` (millimetres); returns depth (H, W) in mm, hit points, geometry ids, normals."""
    v, u = np.mgrid[0:height, 0:width]
    pix = np.stack([u.ravel(), v.ravel(), np.ones(u.size)], axis=1).astype(np.float64)
    r = cam.extrinsic[:3, :3]
    dirs = pix @ np.linalg.inv(cam.intrinsic).T @ r  # camera z = 1, so t_hit is depth
    origin = np.broadcast_to(cam.center, dirs.shape)
    rays = np.concatenate([origin, dirs], axis=1).astype(np.float32)
    hit = raycaster.cast_rays(o3d.core.Tensor(rays))
    t = hit["t_hit"].numpy().astype(np.float64)
    valid = np.isfinite(t)
    depth = np.where(valid, t, 0.0).reshape(height, width)
    points = cam.center + dirs * np.where(valid, t, 0.0)[:, None]
    return depth, points, valid, hit["geometry_ids"].numpy().astype(np.int64), hit["primitive_normals"].numpy()


def _shade(albedo: np.ndarray, normals: np.ndarray, light: np.ndarray) -> np.ndarray:
    lambert = np.abs(normals @ light)  # closed meshes: the visible side faces the light or not alike
    return albedo * (0.35 + 0.65 * lambert[:, None])


def view_selection(depths, cams, max_sources: int, stride: int = 4) -> dict[int, list[tuple[int, float]]]:
    """MVSNet's score: over co-visible reference pixels, sum of a baseline-angle weight (peak at 5 deg)."""
    pairs = {}
    for r, (dr, cr) in enumerate(zip(depths, cams)):
        sub = dr[::stride, ::stride]
        pts = depth_to_points(dr, cr.intrinsic, cr.extrinsic)[::stride, ::stride][sub > 0]
        if len(pts) == 0:
            pairs[r] = []
            continue
        scores = []
        for s, (ds, cs) in enumerate(zip(depths, cams)):
            if s == r:
                continue
            uv, z = project_points(pts, cs.intrinsic, cs.extrinsic)
            h, w = ds.shape
            ui, vi = np.round(uv[:, 0]), np.round(uv[:, 1])
            inside = (ui >= 0) & (ui < w) & (vi >= 0) & (vi < h)
            covis = np.zeros(len(pts), bool)
            idx = np.flatnonzero(inside)
            d_seen = ds[vi[idx].astype(int), ui[idx].astype(int)]
            covis[idx] = np.abs(d_seen - z[idx]) <= 0.01 * z[idx]
            if not covis.any():
                continue
            a = cr.center - pts[covis]
            b = cs.center - pts[covis]
            cosang = np.sum(a * b, 1) / (np.linalg.norm(a, axis=1) * np.linalg.norm(b, axis=1))
            theta = np.degrees(np.arccos(np.clip(cosang, -1, 1)))
            sigma = np.where(theta <= 5.0, 1.0, 10.0)
            weight = np.exp(-((theta - 5.0) ** 2) / (2 * sigma**2))
            scores.append((s, 1000.0 * float(weight.sum()) / len(pts)))
        scores.sort(key=lambda x: -x[1])
        pairs[r] = [(s, round(sc, 3)) for s, sc in scores[:max_sources] if sc > 0]
    return pairs


def sample_triangles(mesh, spacing: float, rng):
    """Uniform random points on a mesh's surface (about one per spacing^2), with face normals."""
    v = np.asarray(mesh.vertices)
    f = np.asarray(mesh.triangles)
    a, b, c = v[f[:, 0]], v[f[:, 1]], v[f[:, 2]]
    cross = np.cross(b - a, c - a)
    area = 0.5 * np.linalg.norm(cross, axis=1)
    n = int(area.sum() / spacing**2)
    tri = rng.choice(len(f), size=n, p=area / area.sum())
    r1, r2 = rng.random(n), rng.random(n)
    flip = r1 + r2 > 1
    r1[flip], r2[flip] = 1 - r1[flip], 1 - r2[flip]
    pts = a[tri] + r1[:, None] * (b - a)[tri] + r2[:, None] * (c - a)[tri]
    normals = cross[tri] / np.maximum(2 * area[tri], 1e-12)[:, None]
    return pts, normals


def surface_samples(meshes, colour, cams, depths, spacing: float, min_views: int, rng):
    """Points on the meshes seen (inside the image, not occluded) by at least ``min_views`` cameras,
    and their colours ``colour(points (M, 3), mesh ids (M,), normals (M, 3)) -> (M, 3)``."""
    pts_all, col_all = [], []
    for gid, m in enumerate(meshes):
        pts, nrm = sample_triangles(m, spacing, rng)
        seen = np.zeros(len(pts), np.int32)
        for cam, dep in zip(cams, depths):
            todo = np.flatnonzero(seen < min_views)
            uv, z = project_points(pts[todo], cam.intrinsic, cam.extrinsic)
            h, w = dep.shape
            ok = (uv[:, 0] >= 0) & (uv[:, 0] <= w - 1) & (uv[:, 1] >= 0) & (uv[:, 1] <= h - 1)
            # Bilinear depth is exact on planes; at silhouettes it mixes depths and rejects the point.
            d_seen = sample_bilinear(dep, uv[ok, 0], uv[ok, 1])
            vis = np.abs(d_seen - z[ok]) <= 0.005 * z[ok]
            seen[todo[ok][vis]] += 1
        keep = seen >= min_views
        col_all.append(colour(pts[keep], np.full(int(keep.sum()), gid), nrm[keep]))
        pts_all.append(pts[keep])
    return np.concatenate(pts_all), np.concatenate(col_all)


@dataclass
class RenderedScene:
    """A rendered scene in memory: per view an RGB image (H, W, 3) in [0, 1], a camera and
    exact depth (H, W), all in scene units; plus pair.txt's ranking."""

    images: list
    cameras: list
    depths: list
    pairs: dict
    _surface: tuple  # what gt.ply needs: meshes, colour(points, ids, normals), cameras and depths in mm, rng


def render(opts: SynthOptions | None = None, progress: bool = False) -> RenderedScene:
    """Render a synthetic scene (see the module docstring) without writing anything."""
    opts = (opts or SynthOptions()).validate()
    o3d = require_open3d()
    from tqdm import tqdm

    rng = np.random.default_rng(opts.seed)
    meshes = _make_meshes(o3d, rng, opts.objects)
    cams = _cameras(rng, opts)
    raycaster = o3d.t.geometry.RaycastingScene()
    for m in meshes:
        raycaster.add_triangles(o3d.t.geometry.TriangleMesh.from_legacy(m))
    lo = np.array([-GROUND_HALF - 50, -GROUND_HALF - 50, -30.0])
    hi = np.array([GROUND_HALF + 50, GROUND_HALF + 50, 300.0])
    texture = _Texture(rng, lo, hi, len(meshes))
    light = np.array([0.4, -0.3, 1.0]) + rng.normal(0, 0.2, size=3)
    light /= np.linalg.norm(light)
    background = np.full(3, BACKGROUND, np.float32)
    varied = opts.style == "varied"
    if varied:  # its own stream, so the classic scene of a seed stays what it was
        vrng = np.random.default_rng([opts.seed, 1])
        texture.vary(vrng, load_textures(tuple(map(str, opts.textures))))
        level = vrng.choice([vrng.uniform(0.0, 0.08), vrng.uniform(0.3, 0.6), vrng.uniform(0.85, 1.0)])
        background = np.clip(level * vrng.uniform(0.92, 1.08, size=3), 0, 1).astype(np.float32)

    images, depths = [], []
    for cam in tqdm(cams, desc="render", unit="view", disable=not progress):
        depth, points, valid, ids, normals = cast_view(o3d, raycaster, cam, opts.height, opts.width)
        img = np.empty((opts.height * opts.width, 3), np.float32)
        img[:] = background
        pv, iv, nv = points[valid], ids[valid], normals[valid]
        img[valid] = _shade(texture.albedo(pv, iv, nv if varied else None), nv, light)
        if varied:
            to_cam = cam.center - pv
            to_cam /= np.maximum(np.linalg.norm(to_cam, axis=1, keepdims=True), 1e-12)
            img[valid] = np.clip(img[valid] + texture.specular(iv, nv, light, to_cam)[:, None], 0, 1)
        images.append(img.reshape(opts.height, opts.width, 3))
        depths.append(depth)

    def colour(points, ids, normals):
        return _shade(texture.albedo(points, ids, normals), normals, light)

    s = opts.scale
    scaled_cams = []
    for cam, depth in zip(cams, depths):
        valid = depth[depth > 0]
        lo_d, hi_d = (valid.min(), valid.max()) if valid.size else (RING_RADIUS[0] * 0.5, RING_RADIUS[1] * 1.5)
        e = cam.extrinsic.copy()
        e[:3, 3] *= s
        scaled_cams.append(Camera(extrinsic=e, intrinsic=cam.intrinsic, depth_min=float(lo_d * 0.92 * s),
                                  depth_max=float(hi_d * 1.06 * s), depth_num=192))
    return RenderedScene(images=images, cameras=scaled_cams, depths=[(d * s).astype(np.float32) for d in depths],
                         pairs=view_selection(depths, cams, opts.max_sources),
                         _surface=(meshes, colour, cams, depths, rng))


def write_scene(out_dir, scene: RenderedScene, gt_points, gt_colors, meta: dict) -> Path:
    """Write a rendered scene in the layout of the module docstring: ``gt.ply`` from ``gt_points``
    ``(M, 3)`` (scene units) and ``gt_colors`` ``(M, 3)``, ``scene.json`` from ``meta``. Whole or
    not at all: into a temporary folder that then takes the place of ``out_dir``, which must be
    empty, missing or an earlier scene of the same generator (its ``scene.json`` names it)."""
    out = Path(out_dir)
    with atomic_dir(out, "scene.json", ("generator", meta["generator"])) as tmp:  # replaces its generator's scenes only
        for i, (img, cam, depth) in enumerate(zip(scene.images, scene.cameras, scene.depths)):
            write_image(tmp / "images" / f"{i:08d}.png", img)
            write_cam(tmp / "cams" / f"{i:08d}_cam.txt", cam)
            write_pfm(tmp / "depth_gt" / f"{i:08d}.pfm", depth)
        write_pair(tmp / "pair.txt", scene.pairs)
        write_ply(tmp / "gt.ply", gt_points, colors=gt_colors)
        write_json_atomic(tmp / "scene.json", meta)
    return out


def synthesize(out_dir, opts: SynthOptions | None = None, progress: bool = False) -> Path:
    """Render a synthetic scene and write it into ``out_dir`` (see the module docstring)."""
    opts = (opts or SynthOptions()).validate()
    if opts.gt_min_views is None:  # resolved, so scene.json records what gt.ply was made with
        opts = replace(opts, gt_min_views=min(3, opts.views))
    check_replaceable(out_dir, "scene.json", OWNER)  # before the rendering, not after it
    check_writable(out_dir, whole=True)
    scene = render(opts, progress=progress)
    meshes, colour, cams_mm, depths_mm, rng = scene._surface
    pts, cols = surface_samples(meshes, colour, cams_mm, depths_mm, opts.gt_spacing, opts.gt_min_views, rng)
    meta = {OWNER[0]: OWNER[1], "options": {**asdict(opts), "textures": [str(t) for t in opts.textures]},
            "units": scale_to_units(opts.scale), "gt_points": int(len(pts))}
    return write_scene(out_dir, scene, pts * opts.scale, cols, meta)

"""Evaluation scenes from a second synthetic generator, unlike the one the bundled model trained on.

    python tools/relief_scenes.py --out relief3 --seed 3 [--views 5 --size 512x640]

Training only ever saw :mod:`supermvs_deploy.synth` (a ring of cameras round primitives on a
slab, value-noise and photographic textures, one light). These scenes share none of its choices,
so how the model does on them says whether it learned stereo matching or that generator:

- **geometry**: a relief wall (a height field of bumps, ridges and terraces) with superquadrics
  (boxy to star-like) standing out of it towards the cameras;
- **cameras**: a forward-facing grid (a photographer stepping sideways and up, not a ring),
  60-90 mm apart at 650-850 mm, each with its own jittered aim and focal length (asymmetric
  intrinsics: fx != fy, principal point off centre);
- **materials**: colour regions of a 3D Voronoi partition times Fourier noise (random plane waves,
  periods 2.5-60 mm), some objects with weak contrast;
- **light**: ambient plus two coloured directional lights with cast shadows (ray cast to each
  light, so shadows are multi-view consistent); 2x2 rays a pixel averaged (less aliasing of the
  finest waves, as a lens blurs); per view a small exposure change and sensor noise (not
  consistent, as in photographs).

Millimetres, like DTU; writes the same layout as ``supermvs synth`` (``images/``, ``cams/``,
``pair.txt``, ``depth_gt/``, ``gt.ply``, ``scene.json``), so ``supermvs-infer``, ``supermvs
eval-depth``, ``supermvs-fuse`` and ``supermvs-eval`` run on it unchanged. Conventions as in
:mod:`supermvs_deploy.scene`: world-to-camera extrinsics, pixel centres at integer
coordinates, depth as camera z. Evaluation data only: never in the training mix.
"""

from __future__ import annotations

import argparse
import math
import sys
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

WALL_HALF = (450.0, 360.0)   # mm, half width (x) and half height (z) of the relief wall
CAMERA_DISTANCE = (650.0, 850.0)
CAMERA_STEP = (60.0, 90.0)   # mm between neighbouring cameras of the grid
WAVE_PERIODS = (2.5, 60.0)   # mm, Fourier noise
WAVES = 24
VORONOI_CELLS = 40
AMBIENT = 0.3
SUPERSAMPLE = 2               # colour rays per pixel along each axis


@dataclass
class ReliefOptions:
    """Options of :func:`relief_scene`; ``validate()`` names the first bad field."""

    views: int = 5
    height: int = 512
    width: int = 640
    seed: int = 0
    objects: int = 5
    noise: float = 0.01        # sensor noise, standard deviation in [0, 1] intensity
    gt_spacing: float = 0.3    # mm between gt.ply's surface samples
    gt_min_views: int = 3
    max_sources: int = 10

    def validate(self):
        from supermvs_deploy.errors import OptionsError

        if self.views < 2:
            raise OptionsError(f"views: need at least 2, got {self.views}")
        if self.seed < 0:
            raise OptionsError(f"seed: must be >= 0, got {self.seed}")
        if self.height < 16 or self.width < 16:
            raise OptionsError(f"size: at least 16x16, got {self.height}x{self.width}")
        if self.objects < 0:
            raise OptionsError(f"objects: must be >= 0, got {self.objects}")
        if not 0 <= self.noise < 0.5:
            raise OptionsError(f"noise: must be in [0, 0.5), got {self.noise}")
        if not self.gt_spacing > 0:
            raise OptionsError(f"gt_spacing: must be positive, got {self.gt_spacing}")
        if self.gt_min_views < 1 or self.max_sources < 1:
            raise OptionsError("gt_min_views and max_sources: must be >= 1")
        return self


def wall_mesh(o3d, rng, cells: int = 240):
    """The relief: ``y = h(x, z)`` over the wall's rectangle (towards the cameras is -y), bumps,
    ridges and two terraces with steep (not vertical) risers."""
    xs = np.linspace(-WALL_HALF[0], WALL_HALF[0], cells + 1)
    zs = np.linspace(-WALL_HALF[1], WALL_HALF[1], int(cells * WALL_HALF[1] / WALL_HALF[0]) + 1)
    x, z = np.meshgrid(xs, zs)
    y = np.zeros_like(x)
    for _ in range(12):  # bumps and dents
        cx, cz = rng.uniform(-WALL_HALF[0], WALL_HALF[0]), rng.uniform(-WALL_HALF[1], WALL_HALF[1])
        r = rng.uniform(30, 140)
        y -= rng.uniform(-40, 60) * np.exp(-((x - cx) ** 2 + (z - cz) ** 2) / (2 * r * r))
    for _ in range(3):   # ridges along random directions
        a = rng.uniform(0, math.pi)
        d = x * math.cos(a) + z * math.sin(a) - rng.uniform(-200, 200)
        y -= rng.uniform(10, 30) * np.exp(-(d / rng.uniform(8, 25)) ** 2)
    for _ in range(2):   # terraces
        a = rng.uniform(0, 2 * math.pi)
        d = x * math.cos(a) + z * math.sin(a) - rng.uniform(-150, 150)
        y -= rng.uniform(20, 50) / (1 + np.exp(-d / rng.uniform(3, 8)))
    verts = np.stack([x, y, z], -1).reshape(-1, 3)
    nz, nx = x.shape
    i = np.arange((nz - 1) * (nx - 1))
    r, c = divmod(i, nx - 1)
    a = r * nx + c
    tris = np.concatenate([np.stack([a, a + nx, a + 1], 1), np.stack([a + 1, a + nx, a + nx + 1], 1)])
    return o3d.geometry.TriangleMesh(o3d.utility.Vector3dVector(verts), o3d.utility.Vector3iVector(tris))


def superquadric_mesh(o3d, size, e1: float, e2: float, n: int = 64):
    """A closed superquadric of half-axes ``size`` (3,): exponents below 1 are boxy, near 1 round,
    above 1 pinched (star-like)."""
    def spow(v, e):
        return np.sign(v) * np.abs(v) ** e

    eta = np.linspace(-math.pi / 2, math.pi / 2, n + 1)
    omega = np.linspace(-math.pi, math.pi, 2 * n, endpoint=False)
    et, om = np.meshgrid(eta, omega, indexing="ij")
    verts = np.stack([size[0] * spow(np.cos(et), e1) * spow(np.cos(om), e2),
                      size[1] * spow(np.cos(et), e1) * spow(np.sin(om), e2),
                      size[2] * spow(np.sin(et), e1)], -1).reshape(-1, 3)
    m = 2 * n
    tris = []
    for r in range(n):
        for c in range(m):
            a, b = r * m + c, r * m + (c + 1) % m
            tris += [(a, b, a + m), (b, b + m, a + m)]
    mesh = o3d.geometry.TriangleMesh(o3d.utility.Vector3dVector(verts), o3d.utility.Vector3iVector(np.array(tris)))
    mesh.remove_degenerate_triangles()
    return mesh


def object_meshes(o3d, rng, count: int):
    """Superquadrics standing 40-250 mm out of the wall, rotated at random."""
    out = []
    for _ in range(count):
        size = rng.uniform(25, 80, size=3)
        mesh = superquadric_mesh(o3d, size, rng.choice([rng.uniform(0.2, 0.6), rng.uniform(0.8, 1.2),
                                                          rng.uniform(1.5, 2.5)]), rng.uniform(0.2, 2.0))
        axis = rng.normal(size=3)
        mesh.rotate(o3d.geometry.get_rotation_matrix_from_axis_angle(axis / np.linalg.norm(axis) *
                                                                     rng.uniform(0, math.pi)), center=(0, 0, 0))
        mesh.translate((rng.uniform(-220, 220), -rng.uniform(40, 250), rng.uniform(-170, 170)))
        out.append(mesh)
    return out


def grid_cameras(rng, opts: ReliefOptions):
    """A forward-facing grid of cameras in front of the wall (mm), looking along +y."""
    from supermvs_deploy.scene import Camera
    from supermvs_deploy.synth import look_at

    cols = math.ceil(math.sqrt(opts.views * 1.5))
    step = rng.uniform(*CAMERA_STEP)
    dist = rng.uniform(*CAMERA_DISTANCE)
    focal = opts.width * rng.uniform(1.0, 1.3)
    cams = []
    for i in range(opts.views):
        row, col = divmod(i, cols)
        rows = math.ceil(opts.views / cols)
        centre = np.array([(col - (cols - 1) / 2) * step, -dist, ((rows - 1) / 2 - row) * step])
        centre += rng.normal(0, 4, size=3)
        aim = np.array([0.0, -60.0, 0.0]) + rng.normal(0, 25, size=3)
        f = focal * rng.uniform(0.97, 1.03)
        k = np.array([[f, 0.0, opts.width * rng.uniform(0.46, 0.54)],
                      [0.0, f * rng.uniform(0.99, 1.02), opts.height * rng.uniform(0.46, 0.54)],
                      [0.0, 0.0, 1.0]])
        cams.append(Camera(extrinsic=look_at(centre, aim), intrinsic=k, depth_min=1.0, depth_max=2.0))
    return cams


class Materials:
    """World-space albedo: 3D Voronoi colour regions times Fourier noise, per-mesh contrast."""

    def __init__(self, rng, n_meshes: int):
        from scipy.spatial import cKDTree

        lo = np.array([-WALL_HALF[0], -300.0, -WALL_HALF[1]])
        hi = np.array([WALL_HALF[0], 80.0, WALL_HALF[1]])
        self.cells = cKDTree(rng.uniform(lo, hi, size=(VORONOI_CELLS, 3)))
        self.palette = rng.uniform(0.15, 0.95, size=(VORONOI_CELLS, 3)).astype(np.float32)
        direction = rng.normal(size=(WAVES, 3))
        direction /= np.linalg.norm(direction, axis=1, keepdims=True)
        period = np.exp(rng.uniform(*np.log(WAVE_PERIODS), size=WAVES))
        self.freq = direction / period[:, None] * 2 * math.pi
        self.phase = rng.uniform(0, 2 * math.pi, size=WAVES)
        self.amp = period ** 0.5 / np.sum(period ** 0.5)   # coarser waves stronger, as in photographs
        # a quarter of the objects weakly textured; the wall always well textured
        self.contrast = np.where(rng.random(n_meshes) < 0.25, rng.uniform(0.1, 0.25, size=n_meshes), 1.0)
        self.contrast[0] = 1.0

    def albedo(self, points, ids):
        """points ``(M, 3)`` mm, mesh ids ``(M,)`` -> RGB ``(M, 3)`` in [0, 1]."""
        _, cell = self.cells.query(points)
        wave = (np.cos(points @ self.freq.T + self.phase) * self.amp).sum(1)   # standard deviation about 0.16
        value = np.clip(0.5 + 1.6 * wave * self.contrast[ids], 0.0, 1.0)
        return self.palette[cell] * (0.25 + 0.75 * value[:, None])


class Lights:
    """Ambient plus two coloured directional lights from the cameras' side, with cast shadows."""

    def __init__(self, rng):
        d = np.stack([[rng.uniform(-0.8, 0.8), -1.0, rng.uniform(0.2, 0.9)],
                      [rng.uniform(-0.8, 0.8), -1.0, rng.uniform(-0.6, 0.3)]])
        self.directions = d / np.linalg.norm(d, axis=1, keepdims=True)   # towards the lights
        self.colours = np.stack([rng.uniform(0.8, 1.0, size=3), rng.uniform(0.3, 0.5, size=3)])

    def shade(self, o3d, raycaster, albedo, points, normals, viewer):
        """Lit colour of surface points seen from ``viewer`` (a point on the visible side)."""
        n = normals * np.sign(np.sum(normals * (viewer - points), 1, keepdims=True) + 1e-12)
        light = np.full((len(points), 3), AMBIENT, np.float32)
        for d, c in zip(self.directions, self.colours):
            lambert = np.clip(n @ d, 0, None)
            rays = np.concatenate([points + 0.05 * n, np.broadcast_to(d, points.shape)], 1).astype(np.float32)
            lit = ~np.isfinite(raycaster.cast_rays(o3d.core.Tensor(rays))["t_hit"].numpy())
            light += (0.7 * lambert * lit)[:, None] * c
        return np.clip(albedo * light, 0, 1)


def supersampled(intrinsic: np.ndarray, s: int) -> np.ndarray:
    """Intrinsics ``(3, 3)`` of an image ``s`` times as fine whose ``s x s`` pixel blocks tile the
    original pixels: with pixel centres at integers, fine pixel ``s u + i`` (``0 <= i < s``) looks
    at ``u + (i - (s - 1) / 2) / s``, so ``u' = s u + (s - 1) / 2``."""
    out = np.diag([s, s, 1.0]) @ intrinsic
    out[:2, 2] += (s - 1) / 2
    return out


def render_relief(opts: ReliefOptions | None = None, progress: bool = False):
    """Render a relief scene (see the module docstring) without writing anything: a
    :class:`supermvs_deploy.synth.RenderedScene`."""
    from tqdm import tqdm

    from supermvs_deploy._open3d import require_open3d
    from supermvs_deploy.scene import Camera
    from supermvs_deploy.synth import RenderedScene, cast_view, view_selection

    opts = (opts or ReliefOptions()).validate()
    o3d = require_open3d()
    rng = np.random.default_rng([opts.seed, 0x7e11ef])
    meshes = [wall_mesh(o3d, rng)] + object_meshes(o3d, rng, opts.objects)
    for m in meshes:
        m.compute_triangle_normals()
    cams = grid_cameras(rng, opts)
    materials, lights = Materials(rng, len(meshes)), Lights(rng)
    raycaster = o3d.t.geometry.RaycastingScene()
    for m in meshes:
        raycaster.add_triangles(o3d.t.geometry.TriangleMesh.from_legacy(m))

    images, depths = [], []
    s = SUPERSAMPLE
    for cam in tqdm(cams, desc="render", unit="view", disable=not progress):
        depths.append(cast_view(o3d, raycaster, cam, opts.height, opts.width)[0])
        # colour from s x s rays a pixel, averaged (a lens's blur: no aliasing of the finest waves)
        fine = Camera(extrinsic=cam.extrinsic, intrinsic=supersampled(cam.intrinsic, s), depth_min=1.0, depth_max=2.0)
        _, points, valid, ids, normals = cast_view(o3d, raycaster, fine, s * opts.height, s * opts.width)
        img = np.zeros((s * s * opts.height * opts.width, 3), np.float32)
        pv, iv = points[valid], ids[valid]
        img[valid] = lights.shade(o3d, raycaster, materials.albedo(pv, iv), pv, normals[valid], cam.center)
        img = img.reshape(opts.height, s, opts.width, s, 3).mean((1, 3))
        img = img * rng.uniform(0.93, 1.07) + rng.normal(0, opts.noise, size=img.shape)
        images.append(np.clip(img, 0, 1).astype(np.float32))

    cameras = []
    for cam, depth in zip(cams, depths):
        seen = depth[depth > 0]
        cameras.append(Camera(extrinsic=cam.extrinsic, intrinsic=cam.intrinsic, depth_min=float(seen.min() * 0.9),
                              depth_max=float(seen.max() * 1.1), depth_num=192))
    middle = np.mean([c.center for c in cams], 0)

    def colour(pts, ids, nrm):
        return lights.shade(o3d, raycaster, materials.albedo(pts, ids), pts, nrm, middle)

    return RenderedScene(images=images, cameras=cameras, depths=[d.astype(np.float32) for d in depths],
                         pairs=view_selection(depths, cams, opts.max_sources), _surface=(meshes, colour, cams, depths, rng))


def relief_scene(out_dir, opts: ReliefOptions | None = None, progress: bool = False) -> Path:
    """Render a relief scene and write it into ``out_dir`` in ``supermvs synth``'s layout."""
    from supermvs_deploy.synth import surface_samples, write_scene

    opts = (opts or ReliefOptions()).validate()
    scene = render_relief(opts, progress)
    pts, cols = surface_samples(*scene._surface[:4], opts.gt_spacing, opts.gt_min_views, scene._surface[4])
    meta = {"generator": "tools/relief_scenes.py", "options": asdict(opts), "units": "mm", "gt_points": int(len(pts))}
    return write_scene(out_dir, scene, pts, cols, meta)


def main(argv=None) -> int:
    from supermvs_deploy.errors import SupermvsError

    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", type=Path, required=True)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--views", type=int, default=ReliefOptions.views)
    ap.add_argument("--size", default="512x640", help="HxW")
    ap.add_argument("--objects", type=int, default=ReliefOptions.objects)
    args = ap.parse_args(argv)
    try:
        h, w = (int(x) for x in args.size.lower().split("x"))
    except ValueError:
        sys.exit(f"--size: expected HxW (e.g. 512x640), got {args.size!r}")
    try:
        out = relief_scene(args.out, ReliefOptions(views=args.views, height=h, width=w, seed=args.seed,
                                                   objects=args.objects), progress=True)
    except SupermvsError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    print(f"wrote {out} ({args.views} views, {h}x{w}, seed {args.seed})")
    return 0


if __name__ == "__main__":
    sys.exit(main())

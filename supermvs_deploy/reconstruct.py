"""Reconstruct: a folder of photos, a COLMAP workspace or an MVSNet scene to a fused point cloud.

Runs what the input needs, each step by its own module: ``sfm`` (photos only), ``import``
(photos or a COLMAP model), ``infer``, ``fuse`` and, when asked, ``export`` (a COLMAP dense
workspace). The workspace ``WS``::

    WS/sfm/          COLMAP workspace of the photos (sfm.json)
    WS/scene/        MVSNet-layout scene (import.json)
    WS/run/          depth and confidence maps (run.json)
    WS/fused.ply     the cloud (fuse.json)
    WS/dense/        COLMAP dense workspace, with ``colmap_dense`` (export.json)
    WS/report.html   the run's page: summary, gallery, 3D viewer (made again when a step ran)
    WS/summary.json  photos registered, views, depth maps, points, seconds per step

Each step is skipped when its record (the file in brackets, written last) shows it finished
from the same input and options; a step that runs makes every later step run again. Inference
resumes view by view after an interruption. An MVSNet scene is read where it is. Object masks
(``masks``, COLMAP's layout for photos and COLMAP input) go to structure from motion (no features
outside them) and the import, and from the scene it writes to inference; an MVSNet scene's masks
go to inference as they are.

Conventions as in :mod:`supermvs_deploy.scene`; units are the input's (COLMAP's are arbitrary).
"""

from __future__ import annotations

import json
import time
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path

from .colmap_export import ExportOptions, check_export_names, export_colmap, scene_names
from .colmap_import import ImportOptions, find_model, import_colmap, input_stamps, locate_model
from .errors import OptionsError, SceneError
from .formats import check_made_here, ply_is_whole, read_json_object, write_json_atomic
from .fusion import FuseOptions, check_min_views, fuse
from .infer import (InferOptions, consensus_is_whole, infer_scene, made_with, read_made_with, stale_maps,
                    view_is_finished)
from .report import build_report, report_is_whole
from .scene import read_scene
from .sfm import PHOTO_EXTENSIONS, SfmOptions, advice, list_photos, photo_stamps, run_sfm
from .support_plane import plane_text

# Photos of any size reach the network at most at 864x1152: 3x faster than DTU's 1152x1600 here
# (measured on 1600x1200 photos: 6.4 s against 19.4 s a view, this machine shared with a training run).
DEFAULT_MAX_SIZE = (864, 1152)
STEPS = ("sfm", "import", "infer", "fuse", "export", "report")


@dataclass
class ReconstructOptions:
    """One options object per step; ``validate()`` validates them all."""

    sfm: SfmOptions = field(default_factory=SfmOptions)
    colmap_import: ImportOptions = field(default_factory=ImportOptions)
    infer: InferOptions = field(default_factory=lambda: InferOptions(max_size=DEFAULT_MAX_SIZE))
    fuse: FuseOptions = field(default_factory=FuseOptions)
    colmap_dense: bool = False
    export: ExportOptions = field(default_factory=ExportOptions)
    # Object masks: COLMAP's layout (NAME.png) for photos and COLMAP input, which the import turns
    # into the scene's masks/; an MVSNet scene's own layout (NNNNNNNN.png) otherwise.
    masks: str | None = None
    images: str | None = None  # a COLMAP model's images, where they are not in images/ beside it

    def validate(self) -> "ReconstructOptions":
        for step in (self.sfm, self.colmap_import, self.infer, self.fuse, self.export):
            step.validate()
        if self.images is not None and not Path(self.images).is_dir():
            raise OptionsError(f"images: not a folder: {self.images}")
        if self.masks is not None and not Path(self.masks).is_dir():
            raise OptionsError(f"masks: not a folder: {self.masks}")
        if self.sfm.masks is not None or self.colmap_import.masks is not None or self.infer.masks is not None:
            raise OptionsError("masks: give them as ReconstructOptions.masks, which routes them to the steps")
        return self


@dataclass
class ReconstructSummary:
    workspace: Path
    input: Path
    kind: str                                      # photos, colmap or mvsnet
    photos: int | None = None
    matcher: str | None = None
    registered: int | None = None
    unregistered: list = field(default_factory=list)
    views: int = 0
    depth_maps: int = 0
    points: int = 0
    support_plane: dict | None = None              # fusion's record of it, with FuseOptions.support_plane
    steps: dict = field(default_factory=dict)      # step -> {"status": ran|done before, "seconds": when it ran}
    fused: Path | None = None
    report: Path | None = None

    def to_dict(self) -> dict:
        return {k: (str(v) if isinstance(v, Path) else v) for k, v in asdict(self).items()}


def detect_input(path, images=None) -> tuple[str, Path]:
    """``("mvsnet", scene)``, ``("colmap", workspace)`` or ``("photos", folder)`` for ``path``
    (``images``: a COLMAP model's images folder, refused for other input)."""
    path = Path(path)
    if not path.is_dir():
        raise SceneError(path, "no such folder")
    if (path / "cams").is_dir() and (path / "pair.txt").is_file():
        kind = "mvsnet"
    elif find_model(path) is not None:
        kind = "colmap"
        locate_model(path, images)  # a broken model or one without its images stops here, naming the file
    else:
        kind = "photos"
    if images is not None and kind != "colmap":
        raise OptionsError(f"images: only for a COLMAP model, which {path} is not")
    if kind != "photos":
        return kind, path
    for folder in (path, path / "images"):
        if folder.is_dir() and list_photos(folder):
            return "photos", folder
    raise SceneError(path, f"not a folder of photos ({', '.join(PHOTO_EXTENSIONS)}), a COLMAP workspace (sparse/) "
                           "or an MVSNet scene (images/, cams/, pair.txt)")


def _plain(obj) -> dict:
    """Options as JSON gives them back (tuples become lists), for comparing with a record."""
    return json.loads(json.dumps(asdict(obj), default=str))


# Fields whose records predate them were made as with these values, not their defaults
PREDATED = {"consensus_refine": 0.0}  # fusion refined nothing before it had the option


def _same_options(recorded, obj) -> bool:
    """Whether a record's options are ``obj``'s; a field the record predates counts as its default
    (or as its ``PREDATED`` value)."""
    if not isinstance(recorded, dict):
        return False
    plain = _plain(type(obj)())
    return {**plain, **{k: v for k, v in PREDATED.items() if k in plain}, **recorded} == _plain(obj)


def _maps_record(run_dir: Path) -> dict:
    """The run folder's ``maps.json`` (:func:`~supermvs_deploy.infer.read_made_with`), ``{}`` where there
    is none, ``{"unreadable": True}`` where it cannot be read (if inference runs, it redoes every map)."""
    try:
        return read_made_with(run_dir) or {}
    except SceneError:
        return {"unreadable": True}


def _record(path: Path) -> dict | None:
    """A step's record, None where it is missing, unreadable or not a JSON object (the step runs again)."""
    try:
        return read_json_object(path)
    except SceneError:
        return None


def _sfm_summary(rec: dict | None):
    """``(registered count, unregistered names, matcher)`` from an ``sfm.json`` record, None where
    a field is missing or of another type (the step runs again)."""
    if not rec:
        return None
    reg, unreg, matcher = rec.get("registered"), rec.get("unregistered"), rec.get("matcher")
    copies = rec.get("copies") or {}
    if not (isinstance(reg, list) and isinstance(unreg, list) and isinstance(matcher, str) and isinstance(copies, dict)):
        return None
    return len(reg), [n for n in unreg if n not in copies], matcher  # copies: left out on purpose, named by sfm


WORKSPACE_ENTRIES = {"sfm", "scene", "run", "dense", "fused.ply", "fuse.json", "report.html", "summary.json"}


def check_workspace(workspace) -> None:
    """Refuse (one line) a ``workspace`` that holds files and nothing of a workspace (the photos' own
    folder, a folder of the user's): its steps would write among them. A workspace keeps what the
    user adds to it (an evaluation's JSON, another report)."""
    ws = Path(workspace)
    if ws.exists() and not ws.is_dir():
        raise SceneError(ws, "is a file, not a folder")
    check_made_here(ws, WORKSPACE_ENTRIES, "a reconstruct workspace")


def _same_photos(rec: dict, photos: Path, masks=None) -> bool:
    """Whether ``sfm.json``'s record holds the photos (and masks) the folder holds now: none added,
    removed or replaced under its own name (a record from before it kept their sizes and times
    compares names only)."""
    names = list_photos(photos)
    if "inputs" in rec:
        return rec["inputs"] == photo_stamps(photos, names, masks)
    return sorted([*rec.get("registered", []), *rec.get("unregistered", [])]) == names


def _same_folder(recorded, folder: Path) -> bool:
    """Whether a record's folder is ``folder``, however either is spelled."""
    return isinstance(recorded, str) and Path(recorded).resolve() == folder.resolve()


def _same_inputs(rec: dict, model_dir: Path, images_dir: Path, masks=None) -> bool:
    """Whether ``import.json``'s model files, images and ``masks`` are as they are now (a record from
    before it kept them counts as the same: its scene is not redone for that alone)."""
    if "inputs" not in rec:
        return True
    images = rec["inputs"].get("images") if isinstance(rec["inputs"], dict) else None
    if not isinstance(images, list):
        return False
    names = [s[0] for s in images if isinstance(s, list) and s and isinstance(s[0], str)]
    return rec["inputs"] == input_stamps(model_dir, images_dir, names, masks)


def reconstruct(input_path, workspace, opts: ReconstructOptions | None = None, open_backend=None,
                model_name: str = "", progress: bool = True, warn=print) -> ReconstructSummary:
    """Run the steps ``input_path`` needs into ``workspace``; see the module docstring.

    ``open_backend()`` returns ``(backend, model info)`` for :func:`infer_scene`; it is called only
    when inference runs. ``model_name`` identifies the model, so a changed model reruns inference.
    A workspace this call made is removed again if a fault leaves it empty.
    """
    check_workspace(workspace)
    made = not Path(workspace).exists()
    try:
        return _run_steps(input_path, workspace, opts, open_backend, model_name, progress, warn)
    except BaseException:
        if made and Path(workspace).is_dir() and not any(Path(workspace).iterdir()):
            Path(workspace).rmdir()
        raise


def _run_steps(input_path, workspace, opts, open_backend, model_name, progress, warn) -> ReconstructSummary:
    opts = (opts or ReconstructOptions()).validate()
    kind, source = detect_input(input_path, opts.images)
    ws = Path(workspace)
    summary = ReconstructSummary(workspace=ws, input=Path(input_path), kind=kind, fused=ws / "fused.ply")
    ran = False  # once a step runs, every later step runs too
    before = (_record(ws / "summary.json") or {}).get("steps")
    before = before if isinstance(before, dict) else {}

    def step(name, done: bool, work):
        nonlocal ran
        if done and not ran:
            last = before.get(name)
            summary.steps[name] = {"status": "done before",
                                   "seconds": last.get("seconds") if isinstance(last, dict) else None}
            return None
        t0 = time.perf_counter()
        out = work()
        summary.steps[name] = {"status": "ran", "seconds": round(time.perf_counter() - t0, 2)}
        ran = True
        return out

    if kind == "photos":
        if opts.colmap_dense:  # found now, not after SfM, inference and fusion
            photos = dict(enumerate(list_photos(source)))
            check_export_names(source, photos, photos)
        sfm_dir = ws / "sfm"
        if opts.masks is not None:  # no features, so no matches, on the background
            opts = replace(opts, sfm=replace(opts.sfm, masks=opts.masks))
        rec = _record(sfm_dir / "sfm.json")
        step("sfm", bool(rec) and rec.get("photos") == str(source.resolve())
             and _same_options(rec.get("options"), opts.sfm) and _sfm_summary(rec) is not None
             and _same_photos(rec, source, opts.sfm.masks),
             lambda: run_sfm(source, sfm_dir, opts.sfm, progress=progress, warn=warn))
        summary.photos = len(list_photos(source))
        summary.registered, summary.unregistered, summary.matcher = _sfm_summary(_record(sfm_dir / "sfm.json"))
        source = sfm_dir
    if kind in ("photos", "colmap"):
        model_dir, images_dir = locate_model(source, opts.images)
        scene_dir = ws / "scene"
        if opts.masks is not None:
            opts = replace(opts, colmap_import=replace(opts.colmap_import, masks=opts.masks),
                           infer=replace(opts.infer, masks=str(scene_dir / "masks")))
        rec = _record(scene_dir / "import.json")
        step("import", bool(rec) and _same_folder(rec.get("model"), model_dir)
             and _same_folder(rec.get("images"), images_dir) and _same_options(rec.get("options"), opts.colmap_import)
             and _same_inputs(rec, model_dir, images_dir, opts.colmap_import.masks),
             lambda: import_colmap(model_dir, images_dir, scene_dir, opts.colmap_import, progress=progress, warn=warn))
        if opts.colmap_dense:  # a COLMAP workspace's names: before inference
            names = scene_names(scene_dir)
            check_export_names(scene_dir / "import.json", names, names)
    else:
        scene_dir = source
        if opts.masks is not None:
            opts = replace(opts, infer=replace(opts.infer, masks=opts.masks))

    run_dir = ws / "run"
    scene = read_scene(scene_dir, depth_line=opts.infer.depth_line, warn=lambda m: None)  # infer says it
    summary.views = len(scene.ids)
    check_min_views({v: scene.pairs.get(v, []) for v in scene.ids}, opts.fuse, scene_dir / "pair.txt")  # before inference
    rec = _record(run_dir / "run.json")
    recorded = rec["options"] if rec and isinstance(rec.get("options"), dict) else {}
    model = rec.get("model") if rec else None
    # the consensus options change depth/ only: the step then runs again, the network's maps kept
    same = isinstance(model, dict) and model.get("id") == model_name and _same_options(
        {**recorded, "overwrite": opts.infer.overwrite, "consensus": _plain(opts.infer.consensus)}, opts.infer)
    maps = _maps_record(run_dir)
    finished = same and _same_options({**recorded, "overwrite": opts.infer.overwrite}, opts.infer) and \
        not maps.get("overwriting") and all(view_is_finished(run_dir, vid) for vid in scene.ids) and \
        consensus_is_whole(run_dir, scene.ids, opts.infer)  # not a pass of other options killed since

    def infer():
        backend, info = open_backend()
        # A new scene or other options make every old depth map stale, and so does maps.json (an
        # interrupted run has no run.json; maps made before the source ranking count whole here, as
        # no plan says which the ranking changes); otherwise finished views are kept.
        stale = bool(rec) and not same or maps.get("unreadable") or \
            stale_maps(run_dir, made_with(scene_dir, opts.infer, {**info, "id": model_name})) is not None
        infer_opts = replace(opts.infer, overwrite=opts.infer.overwrite or ran or stale)
        return infer_scene(scene_dir, run_dir, backend, infer_opts, model_info={**info, "id": model_name},
                           progress=progress, warn=warn)

    step("infer", finished, infer)
    summary.depth_maps = len(scene.ids) if summary.steps["infer"]["status"] == "done before" else \
        sum(view_is_finished(run_dir, vid) for vid in scene.ids)  # each view's files read once, not twice

    rec = _record(ws / "fuse.json")

    def fuse_cloud():
        (ws / "fuse.json").unlink(missing_ok=True)  # killed while fusing: no record of the cloud before
        return fuse(run_dir, summary.fused, opts.fuse, progress=progress, log=warn)

    fused = step("fuse", bool(rec) and ply_is_whole(summary.fused) and _same_options(rec.get("options"), opts.fuse)
                 and isinstance(rec.get("points"), int), fuse_cloud)  # a record short of its count: fused anew
    if fused is not None:
        write_json_atomic(ws / "fuse.json", {"options": _plain(opts.fuse), "points": fused.points,
                                               "seconds": fused.seconds, "support_plane": fused.support_plane})
    rec = _record(ws / "fuse.json")
    summary.points, summary.support_plane = rec["points"], rec.get("support_plane")

    if opts.colmap_dense:
        rec = _record(ws / "dense" / "export.json")
        step("export", bool(rec) and _same_options(rec.get("options"), opts.export),
             lambda: export_colmap(run_dir, ws / "dense", opts.export, names=scene_names(scene_dir), progress=progress))
    summary.report = ws / "report.html"
    step("report", report_is_whole(summary.report),
         lambda: build_report(run_dir, summary.report, scene_dir=scene_dir, cloud_path=summary.fused))
    write_json_atomic(ws / "summary.json", summary.to_dict())
    return summary


def format_summary(summary: ReconstructSummary) -> str:
    """The summary as a small table of steps, then the counts."""
    rows = [f"{'step':<8} {'status':<12} {'seconds':>8}"]
    total = 0.0
    for name in STEPS:
        if name in summary.steps:
            status, seconds = summary.steps[name]["status"], summary.steps[name]["seconds"]
            total += seconds if status == "ran" else 0.0
            shown = "-" if seconds is None else f"{seconds:.1f}" if status == "ran" else f"({seconds:.1f})"
            rows.append(f"{name:<8} {status:<12} {shown:>8}")
    rows.append(f"{'total':<8} {'this run':<12} {total:>8.1f}")
    counts = []
    if summary.photos is not None:
        counts.append(f"photos {summary.photos}, registered {summary.registered} "
                      f"({summary.registered / max(summary.photos, 1):.0%})")
    counts.append(f"views {summary.views}, depth maps {summary.depth_maps}, points {summary.points:,}")
    rows.append("; ".join(counts))
    if summary.support_plane is not None:
        rows.append(f"support plane: {plane_text(summary.support_plane)}")
    if summary.unregistered:
        rows.append("not registered: " + ", ".join(summary.unregistered[:20])
                    + (" ..." if len(summary.unregistered) > 20 else "") + f"; {advice(summary.matcher)}")
    rows.append(f"wrote {summary.fused}" + (f" and {summary.report}" if summary.report else ""))
    return "\n".join(rows)

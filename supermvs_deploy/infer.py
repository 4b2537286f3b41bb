"""Inference over a scene: scene folder in, run folder out.

Writes ``OUT/network_depth/NNNNNNNN.pfm`` (the network's depth map), ``OUT/confidence/NNNNNNNN.pfm``,
``OUT/cams/NNNNNNNN_cam.txt`` (the camera of the processed image), ``OUT/images/NNNNNNNN.png`` (the
image as the network saw it), ``OUT/preview/NNNNNNNN.png`` (colour-mapped network depth and
confidence side by side), ``OUT/pair.txt`` and ``OUT/run.json`` (model, provider, median seconds per
view of each engine call, peak memory, the feature cache's hits and the estimated seconds per view
without it, the consensus pass's seconds). When every map was tried (:func:`finish_maps`), ``OUT/depth/NNNNNNNN.pfm`` gets
each view's map after the multi-view consensus with its sources' maps, in rounds
(:mod:`~supermvs_deploy.consensus`, :func:`write_consensus`, recorded in ``OUT/consensus.json``):
the depth maps to use; fusion reads the network's (see :func:`~supermvs_deploy.fusion.maps_to_fuse`).

Each reference's sources are the pair list's, those that image the scene at more than
``source_scale`` times (or 1 / ``source_scale``) the reference's scale moved after the others
(:func:`~supermvs_deploy.view_selection.rank_by_scale`); ``OUT/pair.txt`` holds the lists in the
order used. Each view's feature maps are computed once and reused by every depth map that uses the view
(:class:`supermvs_deploy.runner.FeatureCache`, bounded by ``feature_cache_mb``); references are
taken in an order where consecutive depth maps share views (:func:`reference_order`). While a
depth map is computed, background threads read the next map's new images and write the last one's files.

Conventions as in :mod:`supermvs_deploy.scene` and :mod:`supermvs_deploy.prepare`. Every
file is written to a temporary name and renamed, and a view's depth map is written last,
so a view counts as finished when its network depth map and every other file of it are whole
(:func:`map_is_finished`): a resumed run skips finished views unless ``overwrite``, which
redoes every map (and removes those of views it cannot redo). A folder made before the consensus
(the network's maps in ``depth/``) is resumed after moving them (:func:`move_network_maps`).
``OUT/maps.json`` says what the maps were made with (the scene, the model's checkpoint and
configuration, and the options that change a map: :func:`made_with`), written just before the
first map: a resumed run with anything else stops before any work, and so does one after an
interrupted ``overwrite`` (the folder may then hold maps of both kinds). A run holds ``OUT/run.lock`` (:func:`~supermvs_deploy.formats.folder_lock`):
a second run into the same folder stops with one line, and the holder first deletes the
temporaries a killed run left. A view whose image cannot be read is skipped with a warning
(also as a source of others); the run then ends with :class:`InferError` after writing
everything else.

With ``masks`` (a folder of ``NNNNNNNN.png`` object masks, one per view and of its image's size,
object wherever a channel is above 0: :func:`~supermvs_deploy.scene.read_mask`) each depth map and
confidence map is 0 outside its view's mask, resampled to the processed size as the image is
(nearest); the network still sees whole images, and a missing or mis-sized mask stops the run
before any work. Fusion then gives the background no points.
"""

from __future__ import annotations

import hashlib
import json
import math
import statistics
import time
from collections import OrderedDict
from concurrent.futures import ThreadPoolExecutor
from dataclasses import asdict, dataclass, field
from functools import partial
from pathlib import Path

import numpy as np

from .consensus import ConsensusOptions, depth_to_consensus
from .errors import ModelContractError, OptionsError, SceneError, SupermvsError
from .formats import (check_made_here, check_not_an_input, check_writable, finished_files, folder_lock, pfm_is_whole,
                      read_json_object, read_text, remove_stale_temporaries, write_json_atomic, write_pfm)
from .fusion import NETWORK_DEPTH_DIR, FuseOptions, RunMaps
from .memory import peak_rss_mb
from .prepare import network_size, prepare_view, prepared_camera, stage_projections
from .runner import FUSED, FeatureCache, engine_reason, run_cascade, run_chain
from .scene import (DEPTH_LINE_MODES, cam_is_whole, png_is_whole, principal_point_outside, read_image, read_mask,
                    read_mask_sized, read_pair, read_scene, write_cam, write_image, write_pair)
from .view_selection import DEFAULT_SCALE_LIMIT, rank_by_scale


class InferError(SupermvsError):
    """Some views could not be processed (the others were written)."""


@dataclass
class InferOptions:
    views: int = 5                       # all views per reference, the reference included
    max_size: tuple[int, int] | None = None
    overwrite: bool = False
    depth_line: str = "interval"
    feature_cache_mb: int = 1024         # feature maps kept for reuse (about 110 MB a view at 1152x1600)
    masks: str | None = None             # folder of object masks: depth and confidence 0 outside them
    source_scale: float = DEFAULT_SCALE_LIMIT  # sources beyond this scale change go last (view_selection); 0: as listed
    consensus: ConsensusOptions = field(default_factory=ConsensusOptions)  # depth/ from the network's maps

    def validate(self) -> "InferOptions":
        if self.views < 2:
            raise OptionsError(f"views: need the reference and at least one source, got {self.views}")
        if self.max_size is not None and (self.max_size[0] < 64 or self.max_size[1] < 64):
            raise OptionsError(f"max_size: at least 64x64, got {self.max_size[0]}x{self.max_size[1]}")
        if self.depth_line not in DEPTH_LINE_MODES:
            raise OptionsError(f"depth_line: expected one of {DEPTH_LINE_MODES}, got {self.depth_line!r}")
        if self.feature_cache_mb < 0:
            raise OptionsError(f"feature_cache_mb: must be >= 0, got {self.feature_cache_mb}")
        if self.masks is not None and not Path(self.masks).is_dir():
            raise OptionsError(f"masks: not a folder: {self.masks}")
        if not (self.source_scale == 0 or (math.isfinite(self.source_scale) and self.source_scale > 1)):
            raise OptionsError(f"source_scale: 0 (the pair list's order) or a factor above 1, got {self.source_scale}")
        self.consensus.validate()
        return self

    def mask_file(self, vid: int) -> Path:
        return Path(self.masks) / f"{vid:08d}.png"


@dataclass
class InferReport:
    processed: list = field(default_factory=list)
    skipped_existing: list = field(default_factory=list)
    failed: dict = field(default_factory=dict)
    timings: dict = field(default_factory=dict)   # engine call (chain, or each piece) -> median seconds per view
    sizes: dict = field(default_factory=dict)


def depth_preview(depth: np.ndarray, conf: np.ndarray, dmin: float, dmax: float) -> np.ndarray:
    """``(H, 2W, 3)`` uint8 RGB: turbo-coloured depth over [dmin, dmax] (black where 0), then confidence."""
    import cv2

    d = np.clip((depth - dmin) / max(dmax - dmin, 1e-12), 0, 1)
    dc = cv2.applyColorMap((d * 255).astype(np.uint8), cv2.COLORMAP_TURBO)
    dc[depth <= 0] = 0
    cc = cv2.applyColorMap((np.clip(conf, 0, 1) * 255).astype(np.uint8), cv2.COLORMAP_VIRIDIS)
    return cv2.cvtColor(np.hstack([dc, cc]), cv2.COLOR_BGR2RGB)


def map_views(vid: int, pairs: dict, views: int) -> list[int]:
    """The views of reference ``vid``'s depth map: itself, then its first ``views - 1`` sources, or
    all it has where it has fewer. The anchors pad a short list by repeating the best source; that
    counts it twice in the variance, and measured worse (hololens-000 with three sources a view:
    1.505 % of the range padded to five views against 1.427 % with the four it has)."""
    return [vid, *[s for s, _ in pairs.get(vid, [])][: views - 1]]


def reference_order(ids: list[int], pairs: dict, views: int, sizes: dict | None = None) -> list[int]:
    """``ids`` in an order where consecutive depth maps share views, so cached features get reused.

    Maps with the most views come first, then those with fewer, and maps of one size together
    (``sizes``: reference -> processed size): an engine compiled for one number of views and size
    recompiles when either changes, so once per pair, not per map. Within each group, the next
    reference is, among the views the last few maps used, the one whose own map shares most with
    them (smallest id on ties), else the smallest id left.
    """
    groups: dict[tuple, list[int]] = {}
    for r in ids:
        groups.setdefault((len(map_views(r, pairs, views)), tuple((sizes or {}).get(r, ()))), []).append(r)
    return [r for key in sorted(groups, key=lambda k: (-k[0], k[1])) for r in _neighbour_order(groups[key], pairs, views)]


def _neighbour_order(ids: list[int], pairs: dict, views: int) -> list[int]:
    """``ids`` with each next reference among the views the last few maps used (see :func:`reference_order`)."""
    def used(r):
        return set(map_views(r, pairs, views))

    left, order, recent = set(ids), [], []
    while left:
        near = set().union(*recent) & left if recent else set()
        if near:
            pool = set().union(*recent)
            nxt = min(near, key=lambda r: (-len(used(r) & pool), r))
        else:
            nxt = min(left)
        order.append(nxt)
        left.discard(nxt)
        recent = (recent + [used(nxt)])[-4:]
    return order


def _write_view(out: Path, name: str, image, cam, depth, conf):
    write_image(out / "images" / f"{name}.png", image)
    write_cam(out / "cams" / f"{name}_cam.txt", cam)
    write_pfm(out / "confidence" / f"{name}.pfm", conf)
    write_image(out / "preview" / f"{name}.png", depth_preview(depth, conf, cam.depth_min, cam.depth_max))
    write_pfm(out / NETWORK_DEPTH_DIR / f"{name}.pfm", depth)  # last: with it whole the view is finished


def unfinished_file(out: Path, vid: int) -> Path | None:
    """The first of view ``vid``'s files in ``out`` (those :func:`_write_view` writes) that is missing
    or not whole, or None: after a crash the disk may hold a renamed file without all its data
    (nothing is synced), and a run resumed from it would keep it for good."""
    name = f"{vid:08d}"
    checks = [(out / kind / f"{name}.pfm", pfm_is_whole) for kind in (NETWORK_DEPTH_DIR, "confidence")]
    checks += [(out / kind / f"{name}.png", png_is_whole) for kind in ("images", "preview")]
    checks.append((out / "cams" / f"{name}_cam.txt", cam_is_whole))
    return next((path for path, whole in checks if not whole(path)), None)


def map_is_finished(out: Path, vid: int) -> bool:
    """Whether all of view ``vid``'s files in ``out`` are there and whole (:func:`unfinished_file`):
    a resumed run keeps it."""
    return unfinished_file(out, vid) is None


def maps_are_whole(out: Path, vid: int) -> bool:
    """Whether view ``vid``'s network depth and confidence maps in ``out`` are whole: what the
    consensus reads of a view."""
    return all(pfm_is_whole(out / kind / f"{vid:08d}.pfm") for kind in (NETWORK_DEPTH_DIR, "confidence"))


def view_is_finished(out: Path, vid: int) -> bool:
    """:func:`map_is_finished`, and the consensus map in ``depth/`` is whole too (the last pass of a run)."""
    return map_is_finished(out, vid) and pfm_is_whole(out / "depth" / f"{vid:08d}.pfm")


def move_network_maps(out: Path):
    """A run folder from before the consensus held the network's maps in ``depth/``: move them to
    ``NETWORK_DEPTH_DIR`` (one rename), where this toolkit resumes from them. A folder whose
    ``maps.json`` names the layout is left alone (its ``depth/`` holds consensus maps)."""
    try:
        record = read_made_with(out)
    except SceneError:  # damaged: check_made_with says so, or an --overwrite run redoes every map
        return
    if (record is not None and "network_maps" in record["made_with"]) or (out / NETWORK_DEPTH_DIR).exists():
        return
    if finished_files(out / "depth", "*.pfm"):
        (out / "depth").rename(out / NETWORK_DEPTH_DIR)


def consensus_sources(vid: int, pairs: dict, opts: InferOptions) -> list[int]:
    """The views whose maps correct reference ``vid``'s in each consensus round
    (:mod:`~supermvs_deploy.consensus`): its own map's sources, or the pair list's first
    ``opts.consensus.sources``."""
    n = opts.consensus.sources
    return map_views(vid, pairs, opts.views)[1:] if n is None else [s for s, _ in pairs.get(vid, [])][:n]


CONSENSUS_RECORD = "consensus.json"
CONSENSUS_SCRATCH = "consensus_rounds"  # the maps of the rounds before the last, during the pass


def consensus_maps(out: str | Path, vids: list[int], sources: dict, copts: ConsensusOptions,
                   threads: int | None = None, progress: bool = False, *, read: str, write: str,
                   desc: str) -> list[int]:
    """Writes ``out/write`` of each view of ``vids``: its map in ``out/read`` after one round of the
    consensus of ``copts`` with the maps there of ``sources[vid]`` (all present). Run locally or as a
    cluster's task (a re-run writes the same maps). Returns ``vids``."""
    from tqdm import tqdm

    out = Path(out)
    (out / write).mkdir(parents=True, exist_ok=True)
    most = max((len(sources[v]) for v in vids), default=0)
    maps = RunMaps(out, FuseOptions(depth_dir=read), cache_size=most + 4)  # views in order: few reads
    for vid in tqdm(vids, desc=desc, unit="view", disable=not progress or not vids):
        depth = depth_to_consensus(maps.maps(vid), [maps.maps(s) for s in sources[vid]], copts.max_diff,
                                   copts.window, threads)
        write_pfm(out / write / f"{vid:08d}.pfm", depth)
    return vids


def reach(vids, sources: dict, hops: int) -> set[int]:
    """``vids`` and the views up to ``hops`` steps of ``sources`` away from them."""
    seen = set(vids)
    for _ in range(hops):
        seen |= {s for v in seen for s in sources[v]}
    return seen


def recorded_consensus(out: Path, opts: InferOptions) -> dict | None:
    """``consensus.json``'s ``made_from`` (view -> what its map was made from) where the last pass had
    ``opts``' options; None where it had others or the record is missing or not ours (damaged)."""
    try:
        record = read_json_object(out / CONSENSUS_RECORD)
    except SceneError:
        return None
    if record.get("options") == asdict(opts.consensus) and isinstance(record.get("made_from"), dict):
        return record["made_from"]
    return None


def current_consensus(out: Path) -> set[int]:
    """The views whose consensus map in ``out/depth`` is of the network maps there now, whatever the
    pass's options: listed in ``consensus.json`` and written after the network map of every view it
    draws on (a run of other settings killed before its pass leaves older ones, listed)."""
    try:
        made_from = read_json_object(out / CONSENSUS_RECORD).get("made_from")
    except SceneError:
        return set()
    network = {}  # each network map stat'ed once: a view's map draws on tens of them

    def written(u) -> int:
        if u not in network:
            network[u] = (out / NETWORK_DEPTH_DIR / f"{u:08d}.pfm").stat().st_mtime_ns
        return network[u]

    current = set()
    for key, entry in made_from.items() if isinstance(made_from, dict) else ():
        try:
            made = (out / "depth" / f"{int(key):08d}.pfm").stat().st_mtime_ns
            if all(written(int(u)) <= made for u in entry["draws_on"]):
                current.add(int(key))
        except (OSError, ValueError, TypeError, KeyError):  # gone, or not a record of ours
            continue
    return current


def consensus_is_whole(out: Path, vids, opts: InferOptions) -> bool:
    """Whether ``out``'s last consensus pass had ``opts``' options and ended with a map of each of
    ``vids`` (a pass killed part way leaves them out of its record)."""
    made_from = recorded_consensus(out, opts)
    return made_from is not None and all(str(v) in made_from for v in vids)


def write_consensus(out: Path, pairs: dict, opts: InferOptions, progress: bool = False, make=None) -> float:
    """``depth/`` of every view of ``pairs`` with a finished network map: the consensus of its network
    map with its sources' (those with finished maps), ``opts.consensus.rounds`` times; a copy of the
    network's maps with ``opts.consensus.sources`` 0. A view's consensus map is kept where
    ``consensus.json`` says it was made with these options from the same network maps (sizes and
    modification times) of the views it draws on (itself and those up to ``rounds`` steps of sources
    away) and the same sources of those it draws on through (a SHA-256 of them all); the record is
    rewritten without the views about to be redone before any is, so a killed pass resumes without
    trusting a map of other settings. The rounds before the last write to ``CONSENSUS_SCRATCH/roundN/``, only for the views
    the next round needs, and the folder goes when the pass ends. A consensus map whose network map is
    gone (an ``overwrite`` run removed it) goes too; one of a view left out of ``pairs`` this time (its
    image unreadable) stays. ``make(jobs, sources, copts, read=, write=, desc=)`` writes the maps of the
    views ``jobs`` from folder ``read`` to ``write``, ``desc`` naming its progress bar (default
    :func:`consensus_maps` here; a cluster's tasks).
    Returns the seconds it took."""
    import shutil

    t0 = time.perf_counter()
    done = [v for v in sorted(pairs) if maps_are_whole(out, v)]
    finished = set(done)
    sources = {v: [s for s in consensus_sources(v, pairs, opts) if s in finished] for v in done}
    rounds = opts.consensus.rounds if any(sources.values()) else 1  # without sources a round is a copy
    stats = {v: (out / NETWORK_DEPTH_DIR / f"{v:08d}.pfm").stat() for v in done}  # each map once, not per use

    def stamp(v):  # what the consensus map of v is made from: a digest, as the views grow with the rounds
        draws_on = sorted(reach([v], sources, rounds))
        made = json.dumps([{u: sources[u] for u in sorted(reach([v], sources, rounds - 1))},
                           [[u, stats[u].st_size, stats[u].st_mtime_ns] for u in draws_on]])
        return {"sources": sources[v], "draws_on": draws_on, "sha256": hashlib.sha256(made.encode()).hexdigest()}

    made_from = recorded_consensus(out, opts) or {}  # other options, or no record of ours: every map made again
    now = {v: stamp(v) for v in done}
    kept = {str(v): now[v] for v in done
            if made_from.get(str(v)) == now[v] and pfm_is_whole(out / "depth" / f"{v:08d}.pfm")}
    jobs = [v for v in done if str(v) not in kept]

    def record(entries):
        write_json_atomic(out / CONSENSUS_RECORD,
                          {"options": asdict(opts.consensus), "made_from": entries, "redone": len(jobs)}, indent=1)

    record(kept)
    scratch = out / CONSENSUS_SCRATCH
    shutil.rmtree(scratch, ignore_errors=True)  # a killed pass's: never trusted
    if jobs:
        make = make or partial(consensus_maps, out, progress=progress)
        read = NETWORK_DEPTH_DIR
        for r in range(1, rounds + 1):  # round r: the views the rounds after it need
            vids = sorted(reach(jobs, sources, rounds - r))
            write = "depth" if r == rounds else f"{CONSENSUS_SCRATCH}/round{r}"
            make(vids, {v: sources[v] for v in vids}, opts.consensus, read=read, write=write,
                 desc=f"consensus {r}/{rounds}")
            read = write
        shutil.rmtree(scratch, ignore_errors=True)
    for p in finished_files(out / "depth", "*.pfm"):  # a view whose network map went (overwrite)
        if not (p.stem.isdigit() and (int(p.stem) in finished or maps_are_whole(out, int(p.stem)))):
            p.unlink()
    record({str(v): now[v] for v in done})
    return time.perf_counter() - t0


MADE_WITH = "maps.json"


def made_with(scene_dir, opts: InferOptions, model_info: dict | None) -> dict:
    """What decides a run's depth maps: the scene, the model (checkpoint hash and configuration) and
    the options that change a map. Not the engine or its precision (bf16 and fp32 maps differ by
    about 1e-3 of the range, and a cluster may mix machines of both kinds), nor the feature cache."""
    model = model_info or {}
    return {"scene": str(Path(scene_dir).resolve()),
            "model": {"checkpoint_sha256": model.get("checkpoint_sha256"), "config": model.get("config")},
            "views": opts.views, "max_size": list(opts.max_size) if opts.max_size else None,
            "depth_line": opts.depth_line, "masks": opts.masks and str(Path(opts.masks).resolve()),
            "sources": "unpadded",  # see map_views; records without it are from toolkits that padded
            "source_scale": opts.source_scale,  # records without it: the pair list's order (see stale_maps)
            "network_maps": NETWORK_DEPTH_DIR}  # records without it: the network's maps in depth/ (move_network_maps)


def _differences(before: dict, now: dict) -> list[str]:
    out = []
    for key in now:
        if key not in before or before[key] == now[key]:  # a field the record predates: not known to differ
            continue
        if key == "model":
            was, new = before[key] or {}, now[key]
            if was.get("checkpoint_sha256") != new["checkpoint_sha256"]:
                out.append(f"model checkpoint {str(was.get('checkpoint_sha256'))[:12]} -> "
                           f"{str(new['checkpoint_sha256'])[:12]}")
            else:
                out.append("model configuration")
        else:
            out.append(f"{key} {before[key]} -> {now[key]}")
    return out


def read_made_with(out: Path) -> dict | None:
    """``out``'s ``maps.json`` (``{"made_with": ..., "overwriting": bool}``), None where there is none."""
    path = out / MADE_WITH
    if not path.is_file():
        return None
    try:
        rec = json.loads(read_text(path))
        made, model = rec["made_with"], rec["made_with"]["model"]
        if not (isinstance(made, dict) and isinstance(model, dict) and isinstance(rec["overwriting"], bool)):
            raise ValueError("made_with, its model or overwriting of the wrong type")
        return rec
    except (OSError, ValueError, KeyError, TypeError) as exc:
        raise SceneError(path, f"unreadable ({exc!r}); pass --overwrite to redo the maps") from None


def stale_maps(out: Path, record: dict, reranked: set[int] | None = None) -> str | None:
    """Why ``out``'s finished depth maps cannot be kept for a run with ``record`` (:func:`made_with`):
    made with other settings, or an ``overwrite`` run was interrupted (the folder may hold maps of
    both kinds). None when they can: no finished map, or no ``maps.json`` (a folder from before it
    existed, resumed as it always was) unless the source ranking changes a finished map's views.
    ``reranked``: the references the ranking gives other views (:func:`reranked_views`); None where
    not known, so that every finished map made before the ranking counts."""
    before = read_made_with(out)
    finished = finished_files(out / NETWORK_DEPTH_DIR, "*.pfm")
    if not finished:
        return None
    ids = {int(p.stem) for p in finished if p.stem.isdigit()}
    changed = []
    if before is not None:
        if before["overwriting"]:
            return "an --overwrite run into it was interrupted, so it may hold maps made both ways"
        changed = _differences(before["made_with"], record)
        if "sources" not in before["made_with"] and _padded(out, before["made_with"].get("views"), ids):
            changed.append("short source lists padded -> unpadded")
    if (before is None or "source_scale" not in before["made_with"]) and record["source_scale"]:
        n = len(ids if reranked is None else ids & reranked)
        if n:
            changed.append(f"pair.txt's order -> this run ranks them by scale, giving {n} finished maps other "
                           "views; --source-scale 0 keeps the order")
    return f"its finished depth maps were made with other settings ({'; '.join(changed)})" if changed else None


def _padded(out: Path, views, finished: set[int]) -> bool:
    """Whether a ``finished`` map in ``out`` had fewer sources in the run's ``pair.txt`` than
    ``views - 1`` (a toolkit before :func:`map_views` stopped padding made it with a repeated source)."""
    try:
        pairs = read_pair(out / "pair.txt", warn=lambda m: None)
    except SceneError:
        return True  # cannot tell: do not keep them silently
    return isinstance(views, int) and any(0 < len(pairs.get(v, [])) < views - 1 for v in finished)


def reranked_views(listed: dict, ranked: dict, views: int) -> set[int]:
    """The references whose map gets another set of views from ``ranked`` than from ``listed``."""
    return {v for v in ranked if set(map_views(v, listed, views)) != set(map_views(v, ranked, views))}


def check_made_with(out: Path, record: dict, overwrite: bool, reranked: set[int] | None = None) -> bool:
    """Stop (one line) a resumed run whose finished maps :func:`stale_maps` says cannot be kept.
    Returns whether the run replaces finished maps (``overwrite`` with maps there), so that
    ``maps.json`` flags the folder until it is done: killed half-way it holds maps of two runs,
    whatever made the caller overwrite (a rerun import leaves every setting here the same)."""
    if overwrite:
        return bool(finished_files(out / NETWORK_DEPTH_DIR, "*.pfm"))
    why = stale_maps(out, record, reranked)
    if why is not None:
        # "output folder" first: a bare folder name before the colon would read as an option's field
        raise OptionsError(f"output folder {out}: {why}; pass --overwrite to redo them, or choose another output folder")
    return False


def write_made_with(out: Path, record: dict, overwriting: bool):
    """``maps.json``; ``overwriting`` while an ``overwrite`` run replaces maps made otherwise."""
    write_json_atomic(out / MADE_WITH, {"made_with": record, "overwriting": overwriting})


@dataclass
class ScenePlan:
    """What a run of a scene has to do: each readable view's processed size, the pairs among
    readable views, and the references still to compute (in :func:`reference_order`)."""

    scene: object
    targets: dict
    pairs: dict
    todo: list
    skipped_existing: list
    failed: dict
    made_with: dict = field(default_factory=dict)  # maps.json's record (made_with()); workers' plans have none
    mixing: bool = False  # an overwrite run replacing finished maps: maps.json flags it meanwhile

    def record_maps(self, out: Path):
        """Just before the first map: write ``maps.json`` (see :func:`check_made_with`); an overwrite
        run redoes every map or removes it, so views it cannot redo keep no map of the last run."""
        if self.mixing:
            for vid in self.failed:
                for sub in (NETWORK_DEPTH_DIR, "depth", "confidence"):
                    (out / sub / f"{vid:08d}.pfm").unlink(missing_ok=True)
        write_made_with(out, self.made_with, overwriting=self.mixing and bool(self.todo))


RUN_FOLDERS = (NETWORK_DEPTH_DIR, "depth", "confidence", "cams", "images", "preview", CONSENSUS_SCRATCH)
# what a run writes and a scene has not (a run before maps.json wrote images/ and cams/ first, then confidence/)
RUN_SIGNS = ("maps.json", "run.json", "run.lock", NETWORK_DEPTH_DIR, "depth", "confidence", "preview")


def check_run_folder(scene_dir, out: Path):
    """Refuse (:class:`SceneError`) an output folder that is the scene or another scene (a run writes
    ``images/``, ``cams/`` and ``pair.txt`` of the processed views, which would replace the scene's own;
    a scene: ``images/`` and ``cams/`` and none of ``RUN_SIGNS``), lies among the scene's own files,
    holds other files and nothing of a run, has a file where a run writes a folder (``RUN_FOLDERS``),
    or cannot be written."""
    if out.exists() and out.resolve() == Path(scene_dir).resolve():
        raise SceneError(out, "is the scene itself: a run writes its own images/, cams/ and pair.txt; "
                              "choose another output")
    scene = Path(scene_dir)
    check_not_an_input(out, [scene / d for d in ("images", "cams", "pair.txt", "depth_gt", "masks")], "inference")
    if ((out / "images").is_dir() and (out / "cams").is_dir()
            and not any((out / name).exists() for name in RUN_SIGNS)):
        raise SceneError(out, "holds a scene (images/, cams/) and nothing of a run: choose another output")
    check_made_here(out, (*RUN_SIGNS, "pair.txt"), "a run")  # pair.txt: a run killed before its first map
    for d in RUN_FOLDERS:  # found only when the first file is written there, after the network's work
        if (out / d).exists() and not (out / d).is_dir():
            raise SceneError(out / d, "is a file where the run writes a folder; choose another output")
    check_writable(out)  # before the model loads (a folder under /proc, or read-only)


def plan_scene(scene_dir, out_dir, opts: InferOptions, warn=print, model_info: dict | None = None) -> ScenePlan:
    """Read and check the scene (and the masks of the views to do) and the maps already there
    (:func:`check_made_with`), decide sizes and the references left to do (finished ones are
    skipped unless ``opts.overwrite``); writes the run's ``pair.txt``."""
    out = Path(out_dir)
    record = made_with(scene_dir, opts, model_info)
    scene = read_scene(scene_dir, depth_line=opts.depth_line, warn=warn)  # a bad cam or pair stops here, before any work
    move_network_maps(out)
    sizes, failed = {}, {}

    def size_of(vid):
        try:
            return read_image(scene.views[vid].image_path).shape[:2]
        except SceneError as exc:
            return exc

    with ThreadPoolExecutor(max_workers=2) as pool:  # decoding releases the GIL: both cores read
        for vid, size in zip(scene.ids, pool.map(size_of, scene.ids)):
            if isinstance(size, SceneError):
                failed[vid] = str(size)
                warn(f"warning: skipping view {vid}: {size}")
            else:
                odd = principal_point_outside(scene.views[vid].camera, size)
                if odd:
                    warn(f"warning: {scene.root / 'cams' / f'{vid:08d}_cam.txt'}: {odd}")
                sizes[vid] = size
    targets = {}
    for vid in sizes:
        try:
            targets[vid] = network_size(*sizes[vid], opts.max_size)
        except OptionsError as exc:  # too small to process: name the image
            raise SceneError(scene.views[vid].image_path, str(exc)) from None
    pairs = {vid: [(s, sc) for s, sc in scene.pairs.get(vid, []) if s in sizes] for vid in sizes}
    ranked = rank_by_scale(pairs, lambda v, ref: prepared_camera(scene.views[v].camera, sizes[v], targets[ref]),
                           opts.source_scale)
    mixing = check_made_with(out, record, opts.overwrite, reranked_views(pairs, ranked, opts.views))
    pairs = ranked
    todo, skipped = [], []
    for vid in sorted(sizes):
        unfinished = None if opts.overwrite else unfinished_file(out, vid)
        if not opts.overwrite and unfinished is None:
            skipped.append(vid)
        elif not pairs[vid]:
            why = "no readable source view" if scene.pairs.get(vid) else "no source view listed"
            failed[vid] = f"view {vid} has {why} in pair.txt"
            warn(f"warning: skipping view {vid}: {why} in pair.txt")
        else:
            if unfinished is not None and (out / NETWORK_DEPTH_DIR / f"{vid:08d}.pfm").exists():
                warn(f"warning: {unfinished} is missing or not whole; computing view {vid} again")
            todo.append(vid)
    if failed and not todo and not skipped:  # before pair.txt: a folder this run made is removed again
        more = f" (and {len(failed) - 1} more views)" if len(failed) > 1 else ""
        raise InferError(f"no view can be processed: {failed[min(failed)]}{more}")
    if opts.masks is not None:
        with ThreadPoolExecutor(max_workers=2) as pool:
            masks = pool.map(lambda v: read_mask_sized(opts.mask_file(v), *sizes[v]), todo)
            empty = [str(opts.mask_file(v)) for v, mask in zip(todo, masks) if not mask.any()]
        if empty:  # an inverted or blank export of a masking tool, most likely
            warn(f"warning: {len(empty)} mask(s) hold no object pixel, so their views get no depth: "
                 f"{', '.join(empty[:3])}{' ...' if len(empty) > 3 else ''}")
    # the views fusion and the consensus can use: none that failed, as a reference or a source
    write_pair(out / "pair.txt",
               {v: [(s, sc) for s, sc in p if s not in failed] for v, p in pairs.items() if v not in failed})
    return ScenePlan(scene, targets, pairs, reference_order(todo, pairs, opts.views, targets), skipped, failed, record,
                     mixing)


class DepthMapper:
    """Depth maps of a plan's references on one backend: prepared views and (on the chain path)
    feature maps are kept for the next references (:class:`~supermvs_deploy.runner.FeatureCache`)."""

    def __init__(self, plan: ScenePlan, backend, opts: InferOptions):
        self.plan, self.backend, self.opts = plan, backend, opts
        self.views: OrderedDict = OrderedDict()
        self._loading: dict = {}  # (view, size) -> future of _load, from prefetch
        self._buffers: dict = {}  # the engines' stacked inputs, refilled for every map
        # Features reused across maps where the engine runs them as a graph of their own; OpenVINO
        # runs them inside one graph with the cascade, which costs less than reuse saves (runner).
        self.features = (FeatureCache(backend, opts.feature_cache_mb * 2**20)
                         if getattr(backend, "prefers_chain", True) and FUSED not in getattr(backend, "models", {})
                         else None)

    def _buffer(self, key, shape) -> np.ndarray:
        """A float32 input buffer named ``key``, allocated once per shape and refilled for every map."""
        if key not in self._buffers or self._buffers[key].shape != shape:
            self._buffers[key] = np.empty(shape, np.float32)
        return self._buffers[key]

    def _load(self, vid, size):
        view = self.plan.scene.views[vid]
        image, cam = prepare_view(read_image(view.image_path), view.camera, size)
        # Planar once per view: transposing the stacked views for every map cost 0.5 s a map at 1152x1600.
        return np.ascontiguousarray(image.transpose(2, 0, 1)), cam

    def inputs(self, vid: int) -> tuple[list[int], tuple[int, int]]:
        """The views of reference ``vid``'s depth map (:func:`map_views`) and their processed size."""
        return map_views(vid, self.plan.pairs, self.opts.views), self.plan.targets[vid]

    def prefetch(self, vid: int, reader):
        """Start preparing, on the ``reader`` executor, the views of ``vid``'s map that are not kept
        (image decoding then overlaps the engine's work on the current map), and keep those that are.
        Prefetched views wait outside the kept ones' bound: at most one map's worth."""
        ids, size = self.inputs(vid)
        for key in ((i, size) for i in ids):
            if key in self.views:
                self.views.move_to_end(key)  # not evicted by this map's new views before the next uses it
            elif key not in self._loading:
                self._loading[key] = reader.submit(self._load, *key)

    def drop_prefetched(self):
        """Forget prefetches not taken (a run that stopped early); a mapper kept for later runs
        would otherwise hand out their results, or their errors, then."""
        self._loading.clear()

    def prepared(self, vid, size):
        """``(image (3, H, W) float32, camera)`` of a view at the network size, kept for the next maps."""
        key = (vid, size)
        if key not in self.views:
            job = self._loading.pop(key, None)
            self.views[key] = job.result() if job is not None else self._load(vid, size)
            while len(self.views) > self.opts.views + 4:
                self.views.popitem(last=False)
        self.views.move_to_end(key)
        return self.views[key]

    def map(self, vid: int, next_vid: int | None = None, reader=None):
        """``(image, camera, depth, confidence, timings)`` of reference ``vid`` as processed; with
        ``next_vid`` and a ``reader`` executor, that map's views are prefetched while this one runs."""
        ids, size = self.inputs(vid)
        views = [self.prepared(i, size) for i in ids]
        if next_vid is not None and reader is not None:
            self.prefetch(next_vid, reader)
        images = self._buffer("images", (len(views), *views[0][0].shape))
        for j, (img, _) in enumerate(views):
            np.copyto(images[j], img)
        ref_img, ref_cam = views[0][0].transpose(1, 2, 0), views[0][1]
        proj, kinv = stage_projections(ref_cam, [cam for _, cam in views[1:]])
        depth_range = [ref_cam.depth_min, ref_cam.depth_max]
        timings: dict = {}
        try:
            if self.features is not None:
                timings["features"] = 0.0  # all hits: no feature net this map
                feats = [self.features.get((i, size), images[j: j + 1], timings) for j, i in enumerate(ids)]
                stacked = [self._buffer(("features", k), (len(feats), *f.shape[1:])) for k, f in enumerate(feats[0])]
                depth, conf = run_cascade(self.backend, feats, images[:1], proj, kinv, depth_range, timings,
                                          buffers=stacked)
            else:
                depth, conf = run_chain(self.backend, images, proj, kinv, depth_range, timings)
        except (SupermvsError, MemoryError):
            raise
        except Exception as exc:  # an engine's own failure (ONNX Runtime's are no RuntimeError), e.g. damaged weights
            model = getattr(self.backend, "folder", None) or getattr(self.backend, "source", None) or "the model"
            raise ModelContractError(f"{model}: {getattr(self.backend, 'provider', 'the engine')} failed on view {vid} "
                                     f"({type(exc).__name__}: {engine_reason(exc)})") from None
        return ref_img, ref_cam, depth, conf, timings

    def masked(self, vid: int, depth: np.ndarray, conf: np.ndarray):
        """``(depth, confidence)`` of reference ``vid``, 0 outside its object mask where the run has
        masks (the mask resampled to the processed size as the image was)."""
        if self.opts.masks is None:
            return depth, conf
        mask, _ = prepare_view(read_mask(self.opts.mask_file(vid)).view(np.uint8), self.plan.scene.views[vid].camera,
                               depth.shape, nearest=True)
        return tuple(np.where(mask > 0, m, np.float32(0)) for m in (depth, conf))


def map_and_write(mapper: DepthMapper, refs, out: Path, per_piece: dict, on_done=lambda vid: None) -> list:
    """Compute and write the depth maps of ``refs``; the next map's images are read and files are
    written by background threads while a map is computed. Adds each map's engine seconds to
    ``per_piece``; returns the refs done."""
    done = []

    def write(vid, ref_img, ref_cam, depth, conf):  # on the writer thread: the mask's decoding overlaps the engine
        _write_view(out, f"{vid:08d}", ref_img, ref_cam, *mapper.masked(vid, depth, conf))

    def finish(v, job):
        job.result()
        done.append(v)
        on_done(v)

    with ThreadPoolExecutor(max_workers=1) as writer, ThreadPoolExecutor(max_workers=1) as reader:
        pending = []
        try:
            for vid, next_vid in zip(refs, [*refs[1:], None]):
                ref_img, ref_cam, depth, conf, timings = mapper.map(vid, next_vid, reader)
                for piece, sec in timings.items():
                    per_piece.setdefault(piece, []).append(sec)
                pending.append((vid, writer.submit(write, vid, ref_img, ref_cam, depth, conf)))
                while len(pending) > 1:  # at most one map being written while the next is computed
                    finish(*pending.pop(0))
            for v, job in pending:
                finish(v, job)
        finally:
            mapper.drop_prefetched()
    return done


# run.json's figures of the maps themselves and of the engine that made them (the rest is of the run that wrote it)
MAP_FIGURES = ("size", "median_seconds_per_view", "median_total_seconds_per_view", "feature_cache",
               "estimated_seconds_per_view_without_reuse", "provider", "engine_compile", "peak_rss_mb")


def write_run_json(out: Path, plan: ScenePlan, processed: list, per_piece: dict, cache_stats: dict | None,
                   opts: InferOptions, model_info: dict | None, provider: str, wall: float, extra: dict | None = None):
    """``run.json``: model, provider, options, views done, median seconds per view of each engine call, the
    feature cache's figures and the estimated seconds per view without it, wall time, peak memory."""
    timings = {k: statistics.median(v) for k, v in per_piece.items()}
    views_per_map = statistics.mean([len(map_views(v, plan.pairs, opts.views)) for v in processed] or [opts.views])
    run = {"model": model_info or {}, "provider": provider, "options": asdict(opts),
           "views": {"processed": processed, "skipped_existing": plan.skipped_existing,
                     "failed": {str(k): v for k, v in plan.failed.items()}},
           "size": sorted({tuple(plan.targets[v]) for v in processed}),
           "median_seconds_per_view": {k: round(v, 4) for k, v in timings.items()},
           "median_total_seconds_per_view": round(sum(timings.values()), 4),
           "feature_cache": cache_stats,
           # Without reuse every map would run the feature net on all its views.
           "estimated_seconds_per_view_without_reuse": (
               round(sum(timings.values()) - timings.get("features", 0.0)
                     + views_per_map * cache_stats["seconds_per_view"], 4) if cache_stats else None),
           "wall_seconds": round(wall, 3), "peak_rss_mb": round(peak_rss_mb(), 1), **(extra or {})}
    if not processed:  # a resumed run with no map to make keeps the figures of the run that made them
        try:
            before = read_json_object(out / "run.json")
        except SceneError:
            before = {}
        run.update({k: before[k] for k in MAP_FIGURES if before.get(k) is not None})
    write_json_atomic(out / "run.json", run, default=list)
    return timings


def finish_maps(out: Path, plan: ScenePlan, opts: InferOptions, progress: bool = False, make=None) -> float:
    """Once every reference was tried: ``maps.json`` settled (an ``overwrite`` run's maps are all of one
    kind now, whatever happens to the consensus pass), then :func:`write_consensus` (``make``: see
    there); its seconds."""
    write_made_with(out, plan.made_with, overwriting=False)
    return write_consensus(out, plan.pairs, opts, progress, make)


def infer_scene(scene_dir, out_dir, backend, opts: InferOptions | None = None, model_info: dict | None = None,
                progress: bool = True, warn=print) -> InferReport:
    """Run ``backend`` (see :mod:`supermvs_deploy.runner`) over every view of a scene."""
    from tqdm import tqdm

    opts = (opts or InferOptions()).validate()
    out = Path(out_dir)
    read_scene(scene_dir, depth_line=opts.depth_line, warn=lambda m: None)  # a bad cam or pair: nothing written
    check_run_folder(scene_dir, out)
    with folder_lock(out, "supermvs-infer"):
        remove_stale_temporaries(out)
        plan = plan_scene(scene_dir, out, opts, warn, model_info)  # what is finished, now that no one else writes here
        mapper = DepthMapper(plan, backend, opts)
        plan.record_maps(out)
        per_piece: dict[str, list] = {}
        t0 = time.perf_counter()
        with tqdm(total=len(plan.todo), desc="infer", unit="view", disable=not progress) as bar:
            processed = map_and_write(mapper, plan.todo, out, per_piece, on_done=lambda v: bar.update())
        consensus_s = finish_maps(out, plan, opts, progress)
        cache_stats = mapper.features.stats() if mapper.features is not None else None
        # OpenVINO's compiles (or loads from its cache) happen in the first map of each number of views.
        compile_info = ({"cache_dir": backend.cache_dir and str(backend.cache_dir), "graphs": backend.compiled}
                        if hasattr(backend, "compiled") else None)
        timings = write_run_json(out, plan, processed, per_piece, cache_stats, opts, model_info,
                                 getattr(backend, "provider", "?"), time.perf_counter() - t0,
                                 extra={"engine_compile": compile_info, "consensus_seconds": round(consensus_s, 3)})
    report = InferReport(processed=processed, skipped_existing=plan.skipped_existing, failed=plan.failed,
                         timings=timings, sizes={v: list(plan.targets[v]) for v in processed})
    if report.failed:
        raise InferError(f"{len(report.failed)} view(s) skipped ({', '.join(map(str, sorted(report.failed)))}); "
                         f"the other {len(report.processed) + len(report.skipped_existing)} are in {out}")
    return report

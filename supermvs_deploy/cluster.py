"""Cluster: a scene's depth maps on a Ray cluster (``supermvs-infer --cluster``).

The driver plans the run as a local run does (:func:`~supermvs_deploy.infer.plan_scene`: sizes,
pairs, the references left to do, in an order where neighbours share views) and cuts that order
into groups of ``group_size`` consecutive references, so that a group's depth maps share their
views' features. Ray actors (one per ``worker_cpus`` CPUs of each node) each hold a compiled
engine and a feature cache, and take groups as they become free (an ``ActorPool``). Each actor
writes its depth maps into the output folder, a path every node sees, with the same atomic writes
and the same rule as a local run (a view is finished when its depth map exists; a group retried
after a failure skips what is already there). A worker that dies is restarted by Ray and its
group retried, on any node (``MAP_RETRIES`` times a group: one that kills every worker it is given,
say for want of memory, stops the run in one line instead of looping); the driver shows one
progress bar for the run and writes ``run.json``.
When every map is done, the views' consensus maps (:mod:`~supermvs_deploy.consensus`) are made by
Ray tasks too (:class:`RayConsensus`).

The model is an export folder that every node can read at the same path (a ``.pt`` checkpoint is
exported first, on the driver). Nothing else is shipped: each node needs ``supermvs-deploy`` (and
``ray``) installed; see README, "Inference on a cluster".
"""

from __future__ import annotations

import os
import time
from dataclasses import dataclass, replace
from pathlib import Path

from .errors import DependencyError, OptionsError, SupermvsError

CONSENSUS_RETRIES = 3  # a consensus task whose worker dies is run again this often, then the run stops
MAP_RETRIES = 3        # and a group of depth maps
WORKER_START_S = 60    # workers not started by then (their CPUs held by other jobs) are not waited for


@dataclass
class ClusterOptions:
    """Options of :func:`infer_on_ray`; ``validate()`` names the first bad field."""

    address: str = "auto"          # ray://HOST:PORT (Ray Client), HOST:PORT or auto (a cluster this machine is in)
    worker_cpus: int = 2           # CPUs each worker reserves (its engine's threads)
    workers: int | None = None     # None: as many as the cluster's CPUs allow
    group_size: int = 8            # consecutive references per task (they share their views' features)

    def validate(self) -> "ClusterOptions":
        if not self.address:
            raise OptionsError("address: give ray://HOST:PORT, HOST:PORT or auto")
        if self.worker_cpus < 1:
            raise OptionsError(f"worker_cpus: must be at least 1, got {self.worker_cpus}")
        if self.workers is not None and self.workers < 1:
            raise OptionsError(f"workers: must be at least 1, got {self.workers}")
        if self.group_size < 1:
            raise OptionsError(f"group_size: must be at least 1, got {self.group_size}")
        return self


def groups_of(order: list[int], size: int) -> list[list[int]]:
    """``order`` cut into consecutive groups of at most ``size``."""
    return [order[i: i + size] for i in range(0, len(order), size)]


class DepthWorker:
    """What one Ray actor runs: an engine on the export folder, and the maps of the groups it is given."""

    def __init__(self, model_folder: str, engine: str, precision: str, threads: int):
        from .runner import open_engine

        # An error raised here reaches the driver as Ray's ActorDiedError, our line lost in its
        # text: kept, and raised by the first task, whose error Ray hands over as it is.
        self.backend, self.fault = None, None
        try:
            self.backend = open_engine(model_folder, engine=engine, precision=precision, threads=threads)
        except SupermvsError as exc:
            self.fault = exc
        self.mappers: dict = {}

    def pid(self) -> int:
        return os.getpid()

    def run(self, scene_dir: str, out_dir: str, targets: dict, pairs: dict, opts, refs: list[int]) -> dict:
        from .infer import DepthMapper, ScenePlan, map_and_write, map_is_finished
        from .scene import read_scene

        if self.fault is not None:
            raise self.fault
        key = (scene_dir, out_dir)
        if key not in self.mappers:  # one per scene, so its caches carry over from group to group
            scene = read_scene(scene_dir, depth_line=opts.depth_line, warn=lambda m: None)
            self.mappers[key] = DepthMapper(ScenePlan(scene, targets, pairs, [], [], {}), self.backend, opts)
        mapper = self.mappers[key]
        out = Path(out_dir)
        todo = [v for v in refs if opts.overwrite or not map_is_finished(out, v)]
        per_piece: dict = {}
        done = map_and_write(mapper, todo, out, per_piece)
        stats = mapper.features.stats() if mapper.features is not None else None
        return {"refs": refs, "done": done, "per_piece": per_piece, "cache": stats, "pid": os.getpid()}


def cache_totals(stats: list[dict]) -> dict | None:
    """The feature caches of several workers as one (:meth:`FeatureCache.stats` fields)."""
    if not stats:
        return None
    hits, misses = sum(s["hits"] for s in stats), sum(s["misses"] for s in stats)
    seconds = sum(s["seconds_per_view"] * s["misses"] for s in stats)
    return {"hits": hits, "misses": misses, "hit_rate": round(hits / max(hits + misses, 1), 4),
            "seconds_per_view": round(seconds / misses, 4) if misses else 0.0, "max_mb": stats[0]["max_mb"],
            "workers": len(stats)}


def connect(address: str):
    """``ray`` connected to the cluster at ``address`` (``ray://`` through Ray Client)."""
    # Ray tries a head that does not answer 20 times, about 40 s each (13 min for a mistyped port
    # when a token is set); 3 tries unless the user sets it. Read when ray is first imported.
    os.environ.setdefault("RAY_NUM_REDIS_GET_RETRIES", "3")
    try:
        import ray
    except ImportError:
        raise DependencyError("--cluster needs ray, which is in the 'ray' extra: pip install "
                              "'supermvs-deploy[ray]'") from None
    if not ray.is_initialized():
        try:
            ray.init(address=address, logging_level="ERROR", log_to_driver=False)
        except (ConnectionError, RuntimeError, ValueError) as exc:
            reason = " ".join(ln.strip() for ln in str(exc).splitlines() if ln.strip()) or type(exc).__name__
            raise DependencyError(f"--cluster {address}: cannot connect to a Ray cluster ({reason})") from None
    return ray


def worker_slots(ray, worker_cpus: int) -> tuple[int, int]:
    """How many workers of ``worker_cpus`` CPUs the cluster's live nodes hold, each on one node (an
    actor's CPUs are one node's), and the most CPUs one node has."""
    cpus = [int(n.get("Resources", {}).get("CPU", 0)) for n in ray.nodes() if n.get("Alive")]
    return sum(c // worker_cpus for c in cpus), max(cpus, default=0)


def started_workers(ray, actors: list, warn) -> list:
    """Those of ``actors`` that have started (engine loaded) within ``WORKER_START_S``, or the first
    to start after it; the others are stopped. A worker that cannot be placed (its CPUs held by
    another job) would otherwise hold the groups handed to it until they are freed."""
    probes = {a.pid.remote(): a for a in actors}
    ready, _ = ray.wait(list(probes), num_returns=len(probes), timeout=WORKER_START_S)
    if not ready:
        warn(f"no Ray worker has started in {WORKER_START_S} s (the cluster's CPUs are taken?): waiting")
        ready, _ = ray.wait(list(probes), num_returns=1)
    started = [probes[r] for r in ready]
    for a in actors:
        if a not in started:
            ray.kill(a)
    return started


class RayConsensus:
    """A ``make`` for :func:`~supermvs_deploy.infer.write_consensus`: the views' consensus maps as Ray
    tasks of ``group_size`` consecutive views each, ``worker_cpus`` CPUs a task (on a two-core driver
    the pass takes about 0.3 s a view at 1152x1600, as long as a dozen two-CPU workers take per map:
    it would double such a run). A task whose worker dies is retried (``CONSENSUS_RETRIES`` times);
    a retried task writes the same maps. A task that fails stops the others and the run, in one line
    (:func:`task_error`). ``tasks``: how many it started."""

    def __init__(self, ray, out: Path, copts: ClusterOptions, progress: bool):
        from .infer import consensus_maps

        self.ray, self.out, self.copts, self.progress = ray, out, copts, progress
        self.task = ray.remote(num_cpus=copts.worker_cpus, max_retries=CONSENSUS_RETRIES)(consensus_maps)
        self.tasks = 0

    def __call__(self, jobs: list[int], sources: dict, consensus, read: str, write: str, desc: str):
        from tqdm import tqdm

        ray, copts = self.ray, self.copts
        pending = [self.task.remote(str(self.out.resolve()), group, {v: sources[v] for v in group}, consensus,
                                    copts.worker_cpus, read=read, write=write, desc=desc)
                   for group in groups_of(jobs, copts.group_size)]
        self.tasks += len(pending)
        with tqdm(total=len(jobs), desc=f"{desc} on Ray", unit="view", disable=not self.progress) as bar:
            try:
                while pending:
                    ready, pending = ray.wait(pending, num_returns=1)
                    bar.update(len(ray.get(ready[0])))
            except ray.exceptions.RayError as exc:
                for ref in pending:  # no task writes on after the run has stopped
                    ray.cancel(ref, force=True)
                raise task_error(ray, exc, "a consensus task") from None


def task_error(ray, exc, what: str) -> SupermvsError:
    """The one-line error for a failed Ray task: the toolkit's own error the task raised (Ray wraps it
    with the remote traceback), else what Ray says in its first line."""
    from .infer import InferError

    if isinstance(exc, ray.exceptions.RayTaskError) and isinstance(exc.cause, SupermvsError):
        return exc.cause
    first = next((ln.strip() for ln in str(exc).splitlines() if ln.strip()), type(exc).__name__)
    return InferError(f"{what} failed on the cluster ({type(exc).__name__}: {first[:200]})")


def infer_on_ray(scene_dir, out_dir, model_folder, opts, copts: ClusterOptions, engine: str = "auto",
                 precision: str = "auto", model_info: dict | None = None, progress: bool = True, warn=print):
    """Depth maps of every view of a scene, computed by Ray actors; returns an
    :class:`~supermvs_deploy.infer.InferReport` like :func:`~supermvs_deploy.infer.infer_scene`."""
    from .formats import folder_lock, remove_stale_temporaries
    from .infer import check_run_folder
    from .scene import read_scene

    opts = opts.validate()
    copts = copts.validate()
    out = Path(out_dir)
    read_scene(scene_dir, depth_line=opts.depth_line, warn=lambda m: None)  # a bad cam or pair: nothing written
    check_run_folder(scene_dir, out)
    ray = connect(copts.address)  # before the run folder is made: a cluster not reached writes nothing
    slots, most = worker_slots(ray, copts.worker_cpus)
    if not slots:  # its workers could never be placed: the run would wait for ever
        raise OptionsError(f"--worker-cpus {copts.worker_cpus}: no node of the cluster has that many CPUs "
                           f"(the most on one node: {most})")
    if copts.workers is not None and copts.workers > slots:
        warn(f"--cluster-workers {copts.workers}: the cluster's nodes have room for {slots} workers of "
             f"{copts.worker_cpus} CPUs; running {slots}")
    with folder_lock(out, "supermvs-infer"):  # the driver holds it for all its workers
        remove_stale_temporaries(out)
        return _run_on_ray(ray, scene_dir, out, model_folder, opts, copts, min(copts.workers or slots, slots), engine,
                           precision, model_info, progress, warn)


def _run_on_ray(ray, scene_dir, out: Path, model_folder, opts, copts, count: int, engine, precision, model_info,
                progress, warn):
    from tqdm import tqdm

    from .infer import InferError, InferReport, finish_maps, plan_scene, write_run_json
    from .runner import choose_engine, resolve_precision

    plan = plan_scene(scene_dir, out, opts, warn, model_info)
    from ray.util import ActorPool

    groups = groups_of(plan.todo, copts.group_size)
    count = max(1, min(count, len(groups)))
    engine = choose_engine(engine, "cpu")
    precision = resolve_precision(precision, engine, "cpu")
    # Restarted when its process dies, and its task retried: a lost worker costs its group, not the run;
    # bounded, as a worker that dies loading the model (or a group each try) would loop for ever.
    worker = ray.remote(num_cpus=copts.worker_cpus, max_restarts=MAP_RETRIES * len(groups),
                        max_task_retries=MAP_RETRIES)(DepthWorker)
    actors = [worker.remote(str(Path(model_folder).resolve()), engine, precision, copts.worker_cpus)
              for _ in range(count)]
    plan.record_maps(out)  # connected: the maps are about to change
    # Workers start in the head's folder, not the driver's: every path they get is absolute.
    masks = opts.masks and str(Path(opts.masks).resolve())
    args = (str(Path(scene_dir).resolve()), str(out.resolve()), plan.targets, plan.pairs, replace(opts, masks=masks))
    per_piece: dict = {}
    processed, last_cache = [], {}
    t0 = time.perf_counter()
    try:
        actors = started_workers(ray, actors, warn)
        pool, count = ActorPool(actors), len(actors)
        with tqdm(total=len(plan.todo), desc=f"infer on {count} Ray worker{'s' if count > 1 else ''}", unit="view",
                  disable=not progress) as bar:
            for res in pool.map_unordered(lambda a, refs: a.run.remote(*args, refs), groups):
                for piece, secs in res["per_piece"].items():
                    per_piece.setdefault(piece, []).extend(secs)
                processed += res["refs"]
                if res["cache"] is not None:
                    last_cache[res["pid"]] = res["cache"]  # a worker's figures so far: its last report has them all
                bar.update(len(res["refs"]))
    except ray.exceptions.RayError as exc:
        # the other groups' results are the stopped run's: Ray would print each as "unhandled" after our line
        os.environ["RAY_IGNORE_UNHANDLED_ERRORS"] = "1"
        raise task_error(ray, exc, "a group of depth maps") from None
    finally:
        for a in actors:
            ray.kill(a)
    consensus = RayConsensus(ray, out, copts, progress)
    consensus_s = finish_maps(out, plan, opts, progress, consensus)
    timings = write_run_json(out, plan, sorted(processed), per_piece, cache_totals(list(last_cache.values())), opts,
                             model_info, f"{count} Ray worker{'s' if count > 1 else ''}, {engine} CPU ({precision})",
                             time.perf_counter() - t0,
                             extra={"cluster": {"address": copts.address, "workers": count, "groups": len(groups),
                                                "group_size": copts.group_size, "worker_cpus": copts.worker_cpus,
                                                "consensus_tasks": consensus.tasks},
                                    "consensus_seconds": round(consensus_s, 3)})
    report = InferReport(processed=sorted(processed), skipped_existing=plan.skipped_existing, failed=plan.failed,
                         timings=timings, sizes={v: list(plan.targets[v]) for v in processed})
    if report.failed:
        raise InferError(f"{len(report.failed)} view(s) skipped ({', '.join(map(str, sorted(report.failed)))}); "
                         f"the other {len(report.processed) + len(report.skipped_existing)} are in {out}")
    return report

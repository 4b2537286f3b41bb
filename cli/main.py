"""The ``supermvs`` command group and the ``supermvs-*`` entry points.

Commands parse arguments, build the step's options dataclass and call the library. Heavy
imports happen inside the commands. Any :class:`SupermvsError` (and plain I/O errors)
ends as one line on stderr with exit status 1, never a traceback.
"""

from __future__ import annotations

import os
import sys

import click

from supermvs_deploy.errors import EXPORT_EXTRA, SupermvsError

# A damaged image is reported in one line by our readers; OpenCV's own log lines (a truncated PNG
# gives two) would come before it. Read by OpenCV when first used, so before any command runs.
os.environ.setdefault("OPENCV_LOG_LEVEL", "SILENT")


def _size(value: str | None, option: str = "--size") -> tuple[int, int] | None:
    """Parse ``HxW`` given to ``option``."""
    if value is None:
        return None
    try:
        h, w = (int(x) for x in value.lower().split("x"))
    except ValueError:
        raise click.BadParameter(f"expected HxW (e.g. 512x640), got {value!r}", param_hint=option) from None
    return h, w


EXPORT_MODULES = ("torch", "onnx")  # the `export` extra: export, checkpoints, training, --backend torch


def one_line_usage(ctx, exc: click.UsageError) -> click.UsageError:
    """The usage error as one line naming the command (click's own prints the usage, a hint and a blank line
    before it); exit status 2 as click's."""
    return click.UsageError(f"{ctx.command_path}: {exc.format_message()} (see {ctx.command_path} --help)")


# click 8.2+: no arguments where some are needed shows the help, through a UsageError of its own
_HELP_ERRORS = getattr(click.exceptions, "NoArgsIsHelpError", ())


class OneLineUsage:
    """Usage errors as one line, whether met parsing the arguments or in the command (exit 2)."""

    def make_context(self, info_name, args, parent=None, **extra):
        try:
            return super().make_context(info_name, args, parent=parent, **extra)
        except _HELP_ERRORS:
            raise
        except click.UsageError as exc:
            # no context exists yet: the command's path is its parent's and its own name
            path = f"{parent.command_path} {info_name}" if parent else info_name
            raise one_line_usage(click.Context(self, info_name=path), exc) from None

    def invoke(self, ctx):
        try:
            return super().invoke(ctx)
        except _HELP_ERRORS:
            raise
        except click.UsageError as exc:
            if exc.ctx is None:  # already one line (a subcommand's)
                raise
            raise one_line_usage(ctx, exc) from None


def _as_typed(ctx, exc) -> str:
    """An options dataclass's fault names its field (``max_size: ...``); where the command has an option
    of that name, the user reads the flag they typed (``--max-size: ...``)."""
    from supermvs_deploy.errors import OptionsError

    text = str(exc)
    field, sep, rest = text.partition(": ")
    if isinstance(exc, OptionsError) and sep:
        for param in ctx.command.params:
            if isinstance(param, click.Option) and param.name == field:
                return f"{max(param.opts, key=len)}: {rest}"
    return text


# What a command interrupted by Ctrl-C keeps for the same command to take up (click then prints "Aborted!")
RESUMES = {"infer": "its finished depth maps are kept", "sfm": "its features and matches are kept",
           "reconstruct": "its finished steps and depth maps are kept"}


class OneLineErrors(OneLineUsage, click.Command):
    """A click command whose usage and library errors print as one line (exit 2 and 1); so does a missing
    extra."""

    def invoke(self, ctx):
        try:
            return super().invoke(ctx)
        except KeyboardInterrupt:
            if ctx.command.name in RESUMES:
                click.echo(f"\ninterrupted: {RESUMES[ctx.command.name]}; the same command again takes up where "
                           "it stopped", err=True)
            raise
        except SupermvsError as exc:
            raise click.ClickException(_as_typed(ctx, exc)) from None
        except ModuleNotFoundError as exc:
            if (exc.name or "").split(".")[0] not in EXPORT_MODULES:
                raise
            raise click.ClickException(f"{ctx.command_path}: needs {exc.name.split('.')[0]}, which is in the "
                                       f"'export' extra: {EXPORT_EXTRA}") from None
        except OSError as exc:
            where = f"{exc.filename}: " if getattr(exc, "filename", None) else ""
            raise click.ClickException(f"{where}{exc.strerror or exc}") from None


class Group(OneLineUsage, click.Group):
    command_class = OneLineErrors


@click.group(cls=Group, context_settings={"help_option_names": ["-h", "--help"]})
@click.version_option(package_name="supermvs-deploy")
def cli():
    """SuperMVS deployment toolkit: synthetic scenes, export, inference, fusion, evaluation."""


@cli.command("doctor")
@click.option("--json", "as_json", is_flag=True, help="Print the report as JSON.")
def doctor_cmd(as_json):
    """What this installation has (engines, CPU features, CUDA) and what supermvs-infer would run here."""
    from supermvs_deploy.doctor import format_report, report
    from supermvs_deploy.formats import json_text

    rep = report()
    click.echo(json_text(rep).rstrip() if as_json else format_report(rep))
    if rep["problems"]:  # a broken install fails a script's check, not only a reader's eye
        raise SystemExit(1)


@cli.command("synth")
@click.option("--out", "out", required=True, type=click.Path(file_okay=False), help="Scene folder to write.")
@click.option("--views", default=10, show_default=True, help="Number of cameras on the ring.")
@click.option("--size", default="512x640", show_default=True, help="Image size HxW.")
@click.option("--seed", default=0, type=click.IntRange(min=0), show_default=True,
              help="Random seed (the scene is deterministic per seed).")
@click.option("--scale", default=1.0, show_default=True,
              help="Scene units per millimetre: 1 gives millimetres (DTU-like), 0.001 metres.")
@click.option("--objects", default=6, show_default=True, help="Objects on the ground slab.")
@click.option("--gt-spacing", default=0.3, show_default=True,
              help="Spacing of gt.ply's surface samples, in millimetres (before --scale).")
@click.option("--gt-min-views", type=int, default=None,
              help="gt.ply keeps the surface seen by at least this many cameras (default 3, or all views if fewer).")
def synth_cmd(out, views, size, seed, scale, objects, gt_spacing, gt_min_views):
    """Render a synthetic MVSNet-layout scene with exact ground-truth depth and surface."""
    from supermvs_deploy.synth import SynthOptions, synthesize

    h, w = _size(size)
    opts = SynthOptions(views=views, height=h, width=w, seed=seed, scale=scale, objects=objects,
                        gt_spacing=gt_spacing, gt_min_views=gt_min_views)
    path = synthesize(out, opts, progress=True)
    click.echo(f"wrote {path} ({views} views, {h}x{w}, seed {seed})")


@cli.command("init-checkpoint")
@click.option("--out", "out", required=True, type=click.Path(dir_okay=False), help="Checkpoint file to write.")
@click.option("--seed", default=0, type=click.IntRange(min=0), show_default=True,
              help="Random seed of the initialisation.")
@click.option("--uniform", is_flag=True, help="The all-uniform ablation (no SampleNet).")
def init_checkpoint_cmd(out, seed, uniform):
    """Write a randomly initialised checkpoint (BatchNorm statistics calibrated)."""
    from supermvs_export.checkpoint import init_model, save_checkpoint

    model = init_model(seed=seed, uniform=uniform)
    save_checkpoint(out, model, meta={"kind": "random-init", "seed": seed})
    click.echo(f"wrote {out} ({'uniform' if uniform else 'non-uniform'} sampling, seed {seed}, "
               f"{sum(p.numel() for p in model.parameters()):,} parameters)")


MAX_INFO_VIEWS = 64  # model-info's count runs one 128x128 pass over this many views at most


@cli.command("model-info")
@click.argument("checkpoint", type=click.Path(dir_okay=False))
@click.option("--size", default="512x640", show_default=True, help="Input size HxW for the FLOP count.")
@click.option("--views", default=5, show_default=True, help="Views, the reference included.")
def model_info_cmd(checkpoint, size, views):
    """Print a checkpoint's configuration, parameter count and per-stage FLOPs."""
    from supermvs_deploy.formats import json_text
    from supermvs_deploy.prepare import check_network_size
    from supermvs_export.checkpoint import CONFIG_ASSUMED, forward_faults, load_model
    from supermvs_export.profile import scaled_flops

    h, w = _size(size)
    check_network_size(h, w)  # before anything is printed: a bad size is the only line
    if not 2 <= views <= MAX_INFO_VIEWS:
        raise click.UsageError(f"--views: from 2 (the reference and a source) to {MAX_INFO_VIEWS}, got {views}")
    model, meta = load_model(checkpoint)
    if meta.get("config_assumed"):
        click.echo(f"warning: {checkpoint} {CONFIG_ASSUMED}", err=True)
    with forward_faults(checkpoint):  # before anything is printed
        report = scaled_flops(model, h, w, views)  # a forward pass at 128x128, whatever the size asked
    click.echo(json_text({"config": model.cfg.to_dict(), "meta": meta}).rstrip())
    click.echo(f"parameters: {report['parameters']:,}")
    for name, row in report["pieces"].items():
        click.echo(f"  {name:<12} {row['parameters']:>10,} params  {row['gflops']:8.2f} GFLOPs")
    click.echo(f"  {'total':<12} {'':>10}          {report['gflops']:8.2f} GFLOPs at {h}x{w}, {views} views")


SUPPORT_PLANE_HELP = ("The plane an object stands on (a table), and what lies beyond it: cut away where the "
                      "cameras ring one object (auto), always looked for (drop) or kept (keep).")


def _given(*names: str) -> list[str]:
    """The options among ``names`` (parameter names) that the command line gave, as flags."""
    ctx = click.get_current_context()
    return [f"--{n.replace('_', '-')}" for n in names
            if ctx.get_parameter_source(n) is click.core.ParameterSource.COMMANDLINE]


def _support_plane(mode: str, distance: float | None = None):
    """``--support-plane`` and ``--plane-distance`` as FuseOptions.support_plane."""
    from supermvs_deploy.support_plane import PlaneOptions

    if mode == "keep":
        if distance is not None:
            raise click.UsageError("--plane-distance: not with --support-plane keep")
        return None
    when = "auto" if mode == "auto" else "always"
    return PlaneOptions(when=when) if distance is None else PlaneOptions(when=when, distance=distance)


@cli.command("fuse")
@click.option("--input", "run_dir", required=True, type=click.Path(file_okay=False),
              help="Run folder (network_depth/ or depth/, confidence/, cams/, images/, pair.txt).")
@click.option("--out", "out", required=True, type=click.Path(dir_okay=False), help="PLY file to write.")
@click.option("--conf", default=0.5, show_default=True, help="Photometric mask: keep confidence above this.")
@click.option("--min-views", default=3, show_default=True, help="Views that must agree, the reference included.")
@click.option("--pixel-thresh", default=1.0, show_default=True, help="Re-projection error limit (pixels).")
@click.option("--depth-thresh", default=0.01, show_default=True, help="Relative depth difference limit.")
@click.option("--method", type=click.Choice(["filter", "dynamic"]), default="filter", show_default=True)
@click.option("--voxel", type=float, default=None,
              help="Voxel size (scene units): one point a voxel, the mean of its points (position, colour, quality).")
@click.option("--outlier-std", type=float, default=None,
              help="Statistical outlier removal (std ratio over 20 neighbours), via Open3D.")
@click.option("--num-sources", default=10, show_default=True, help="Sources per view from pair.txt.")
@click.option("--depth-dir", default=None,
              help="Depth folder inside the run folder (default: network_depth, the network's own maps, where the "
                   "run has it, else depth; depth_gt for a synthetic scene's ground truth).")
@click.option("--consensus-refine", type=float, default=None,
              help="Fusing the network's maps, each pixel takes its consensus map's depth (depth/) where that lies "
                   "within this share of the network's (default 0.0025; 0: the network's maps alone).")
@click.option("--masks", "mask_dir", type=click.Path(file_okay=False), default=None,
              help="Write each view's final mask as PNG here (the folder is replaced whole once the cloud is written).")
@click.option("--depth-line", type=click.Choice(["interval", "minmax"]), default="interval", show_default=True,
              help="How to read the cam files' depth line.")
@click.option("--workers", type=int, default=None,
              help="Processes checking views in parallel (default: one per core).")
@click.option("--support-plane", type=click.Choice(["auto", "drop", "keep"]), default="auto", show_default=True,
              help=SUPPORT_PLANE_HELP)
@click.option("--plane-distance", type=float, default=None,
              help="The plane's thickness as a share of the median camera-to-point distance (default 0.005).")
@click.option("--normals", is_flag=True,
              help="A normal per point, facing its camera (Poisson meshing needs them; the file 60 % larger).")
def fuse_cmd(run_dir, out, conf, min_views, pixel_thresh, depth_thresh, method, voxel, outlier_std, num_sources,
             depth_dir, consensus_refine, mask_dir, depth_line, workers, support_plane, plane_distance, normals):
    """Fuse the depth maps of a run folder into one coloured point cloud (binary PLY)."""
    from supermvs_deploy.fusion import CONSENSUS_REFINE, FuseOptions, fuse
    from supermvs_deploy.support_plane import plane_text

    if method == "dynamic":  # its levels set their own views and limits: these would be ignored
        given = _given("min_views", "pixel_thresh", "depth_thresh")
        if given:
            raise click.UsageError(f"{', '.join(given)}: only with --method filter (dynamic's levels i = 2..10 "
                                   "ask i sources within i/4 px and i/1300 of the depth)")
    plane = _support_plane(support_plane, plane_distance)
    opts = FuseOptions(conf=conf, min_views=min_views, pixel_thresh=pixel_thresh, depth_thresh=depth_thresh,
                       method=method, voxel=voxel, outlier_std=outlier_std, num_sources=num_sources,
                       depth_dir=depth_dir, mask_dir=mask_dir, depth_line=depth_line, workers=workers,
                       support_plane=plane, normals=normals,
                       consensus_refine=CONSENSUS_REFINE if consensus_refine is None else consensus_refine)
    report = fuse(run_dir, out, opts, progress=True, log=lambda m: click.echo(m, err=True))
    times = ", ".join(f"{k} {v:.2f} s" for k, v in report.seconds.items())
    click.echo(f"wrote {out}: {report.points:,} points from {len(report.per_view)} views ({times})")
    if not report.points:  # nothing to evaluate or look at: say which filters took it all
        click.echo(f"warning: no point passed fusion's filters (--conf {conf}, --min-views {min_views} within "
                   f"--pixel-thresh {pixel_thresh} and --depth-thresh {depth_thresh}, the masks, cuts and outlier "
                   "removal asked for); a model with random weights gives none", err=True)
    if report.support_plane is not None:
        click.echo(f"support plane: {plane_text(report.support_plane)}")


@cli.command("eval")
@click.argument("pred", type=click.Path(dir_okay=False))
@click.argument("gt", type=click.Path(dir_okay=False), required=False)
@click.option("--tau", type=float, default=None,
              help="F-score distance (scene units); default 0.1 % of the ground truth's extent.")
@click.option("--max-dist", type=float, default=None, help="Outlier cut-off for the means; default 20 tau.")
@click.option("--down-sample", type=float, default=None, help="Thin both clouds to one point per voxel of this size.")
@click.option("--json", "json_path", type=click.Path(dir_okay=False), default=None, help="Write the figures as JSON.")
@click.option("--dtu-root", type=click.Path(file_okay=False), default=None,
              help="DTU evaluation folder (Points/stl, ObsMask): use DTU's protocol.")
@click.option("--scan", type=int, default=None, help="DTU scan number (with --dtu-root).")
def eval_cmd(pred, gt, tau, max_dist, down_sample, json_path, dtu_root, scan):
    """Evaluate a point cloud: accuracy, completeness, overall, precision, recall, F-score."""
    from supermvs_deploy.evaluate import EvalOptions, evaluate_clouds, evaluate_dtu, format_cloud_metrics
    from supermvs_deploy.formats import check_output_file, write_json_atomic

    check_output_file(json_path, reads=(pred, gt, dtu_root), reader="supermvs-eval")
    if scan is not None and dtu_root is None:
        raise click.UsageError("--scan: only with --dtu-root")
    if dtu_root is not None:
        if scan is None:
            raise click.UsageError("--dtu-root needs --scan")
        res = evaluate_dtu(pred, dtu_root, scan, down_sample=down_sample or 0.2, max_dist=max_dist or 20.0,
                           tau=tau or 1.0, progress=True)
    else:
        if gt is None:
            raise click.UsageError("give the ground-truth PLY (or --dtu-root and --scan)")
        res = evaluate_clouds(pred, gt, EvalOptions(tau=tau, max_dist=max_dist, down_sample=down_sample), progress=True)
    click.echo(format_cloud_metrics(res))
    if json_path:
        write_json_atomic(json_path, res)


@cli.command("eval-depth")
@click.argument("run_dir", type=click.Path(file_okay=False))
@click.argument("scene_dir", type=click.Path(file_okay=False))
@click.option("--conf", default=0.5, show_default=True, help="Confidence threshold for the 'confident' row.")
@click.option("--json", "json_path", type=click.Path(dir_okay=False), default=None,
              help="Also write the figures as JSON here (views_without_map among them).")
@click.option("--depth-dir", default="depth", show_default=True,
              help="The run's maps to score: depth (after the consensus) or network_depth (the network's own).")
def eval_depth_cmd(run_dir, scene_dir, conf, json_path, depth_dir):
    """Depth maps of a run against a scene's depth_gt/ (as shares of each view's depth range)."""
    from pathlib import Path

    from supermvs_deploy.demo import depth_errors, format_depth_errors
    from supermvs_deploy.formats import check_output_file, write_json_atomic

    check_output_file(json_path, reader="eval-depth", reads=[Path(run_dir) / d for d in (depth_dir, "confidence", "cams")]
                      + [Path(scene_dir) / d for d in ("depth_gt", "cams", "images")])
    res = depth_errors(run_dir, scene_dir, conf_thresh=conf, depth_dir=depth_dir)
    click.echo(format_depth_errors(res, conf))
    if json_path:
        write_json_atomic(json_path, res)


@cli.command("export")
@click.argument("checkpoint", type=click.Path(dir_okay=False))
@click.option("--out", "out", type=click.Path(file_okay=False), default=None,
              help="Folder to write (default: next to the checkpoint, NAME-onnx/).")
@click.option("--opset", default=17, show_default=True, help="ONNX opset (GridSample needs 16 or more).")
@click.option("--sampler", type=click.Choice(["native", "gather"]), default="native", show_default=True,
              help="Warping: ONNX GridSample, or gather-based bilinear sampling.")
def export_cmd(checkpoint, out, opset, sampler):
    """Export a checkpoint to one ONNX graph per piece and one for the whole chain, plus manifest.json,
    checked against PyTorch."""
    from pathlib import Path

    from supermvs_export.onnx_export import export_model

    out = Path(out) if out else Path(checkpoint).with_name(Path(checkpoint).stem + "-onnx")
    manifest = export_model(checkpoint, out, opset=opset, sampler=sampler, log=lambda m: click.echo(m, err=True))
    worst = max(e for g in manifest["graphs"].values() for p in g["parity"].values() for e in p.values())
    click.echo(f"wrote {out}: {len(manifest['graphs'])} graphs, opset {opset}, {sampler} sampler, "
               f"worst parity vs PyTorch {worst:.1e} (normalised)")


def _source_scale(given):
    """--source-scale as given, else the toolkit's default (imported here: numpy is not loaded for --help)."""
    from supermvs_deploy.view_selection import DEFAULT_SCALE_LIMIT

    return DEFAULT_SCALE_LIMIT if given is None else given


VIEWS_HELP = "Views per depth map, the reference included (fewer where a view has fewer sources)."
CONSENSUS_HELP = ("Each depth map in depth/ is the median of the network's map (kept in network_depth/) and "
                  "its sources' maps seen from it, where they lie within 10 % of it, then the "
                  "--consensus-window median: the pair list's first N (default 6), none with 0 (depth/ "
                  "is then the network's maps as they are).")
CONSENSUS_ROUNDS_HELP = "Consensus passes, each on the maps of the one before (default 2)."
CONSENSUS_WINDOW_HELP = ("Each consensus pass ends with a spatial median over this many pixels square: odd, 1 (none) "
                         "to 15, default 11. 3 and 5: the plain median where all of the window has depth; wider: "
                         "then the median of the 5x5 median and the window's pixels at offsets -r, -r+2, ..., r "
                         "within 10 % of it, so that thin structures and depth edges survive.")


def _consensus(sources: int | None, rounds: int | None, window: int | None):
    """``--consensus-sources``, ``--consensus-rounds`` and ``--consensus-window`` as ConsensusOptions
    (unset: its defaults)."""
    from supermvs_deploy.consensus import ConsensusOptions

    given = {k: v for k, v in (("sources", sources), ("rounds", rounds), ("window", window)) if v is not None}
    return ConsensusOptions(**given)
SOURCE_SCALE_HELP = ("Sources that image the scene at more than this factor of the view's own scale (either way) "
                     "go after the others in its pair list; 0 keeps pair.txt's order. Default: 1.25.")


@cli.command("infer")
@click.option("--scene", "scene_dir", required=True, type=click.Path(file_okay=False), help="MVSNet-layout scene.")
@click.option("--out", "out", required=True, type=click.Path(file_okay=False), help="Run folder to write.")
@click.option("--model", "model", default=None,
              help="Exported folder or .pt checkpoint (default: the bundled demo model).")
@click.option("--views", default=5, show_default=True, help=VIEWS_HELP)
@click.option("--max-size", default=None, help="Largest processed size HxW (images are never upscaled).")
@click.option("--device", type=click.Choice(["cpu", "cuda"]), default="cpu", show_default=True)
@click.option("--backend", type=click.Choice(["onnx", "torch"]), default="onnx", show_default=True,
              help="onnx: the exported graphs (no PyTorch; see --engine); torch: the PyTorch reference.")
@click.option("--overwrite", is_flag=True, help="Recompute views that are already finished.")
@click.option("--sampler", type=click.Choice(["native", "gather"]), default="native", show_default=True,
              help="Warping sampler when a .pt checkpoint is exported on the fly.")
@click.option("--threads", type=int, default=None, help="Threads per graph (default: all cores).")
@click.option("--depth-line", type=click.Choice(["interval", "minmax"]), default="interval", show_default=True,
              help="Cam files' depth line: 'min interval [num [max]]' or 'min max'.")
@click.option("--engine", type=click.Choice(["auto", "onnxruntime", "openvino"]), default="auto", show_default=True,
              help="Runtime for the ONNX graphs; auto: OpenVINO on the CPU if installed, else ONNX Runtime.")
@click.option("--precision", type=click.Choice(["auto", "fp32", "bf16", "fp16"]), default="auto", show_default=True,
              help="Inference precision. auto: bf16 where OpenVINO runs it natively (feature net and 3D U-Nets "
                   "in bf16, warping, SampleNet and regression in fp32; as accurate as fp32 on the held-out "
                   "scenes), else fp32. Explicit bf16 (torch autocast on the CPU) and fp16 (torch on CUDA) "
                   "are also offered for --backend torch; auto is fp32 there.")
@click.option("--feature-cache-mb", default=1024, show_default=True,
              help="Memory for feature maps kept for reuse across depth maps (about 110 MB a view at 1152x1600); "
                   "0 recomputes every view's features for every map.")
@click.option("--masks", default=None,
              help="Folder of object masks, NNNNNNNN.png per view at its image's size (object > 0, as DTU's): "
                   "depth and confidence are 0 outside them, so fusion leaves the background out.")
@click.option("--source-scale", type=float, default=None, help=SOURCE_SCALE_HELP)
@click.option("--consensus-sources", type=int, default=None, help=CONSENSUS_HELP)
@click.option("--consensus-rounds", type=int, default=None, help=CONSENSUS_ROUNDS_HELP)
@click.option("--consensus-window", type=int, default=None, help=CONSENSUS_WINDOW_HELP)
@click.option("--cluster", default=None,
              help="Run on a Ray cluster: ray://HOST:PORT (Ray Client), HOST:PORT of its head, or auto (a cluster this "
                   "machine belongs to). The scene, the model, --masks and --out must be paths every node sees.")
@click.option("--cluster-workers", type=click.IntRange(min=1), default=None,
              help="Ray workers (default: as many as the cluster's CPUs allow at --worker-cpus each).")
@click.option("--worker-cpus", type=click.IntRange(min=1), default=2, show_default=True,
              help="CPUs each Ray worker reserves for its engine (and each consensus task).")
@click.option("--group-size", type=click.IntRange(min=1), default=8, show_default=True,
              help="Consecutive references per Ray task (they share their views' features); views per consensus task.")
def infer_cmd(scene_dir, out, model, views, max_size, device, backend, overwrite, sampler, threads, depth_line,
              engine, precision, feature_cache_mb, masks, source_scale, consensus_sources, consensus_rounds,
              consensus_window, cluster, cluster_workers, worker_cpus, group_size):
    """Depth and confidence maps for every view of a scene."""
    from pathlib import Path

    from supermvs_deploy.infer import InferOptions, check_run_folder, infer_scene
    from supermvs_deploy.scene import read_scene

    from .models import model_folder, model_path, open_backend

    opts = InferOptions(views=views, max_size=_size(max_size, "--max-size"), overwrite=overwrite, depth_line=depth_line,
                        feature_cache_mb=feature_cache_mb, masks=masks, source_scale=_source_scale(source_scale),
                        consensus=_consensus(consensus_sources, consensus_rounds, consensus_window)).validate()
    if cluster is None:
        # a cluster option without --cluster would be ignored: the user most likely forgot --cluster
        given = _given("cluster_workers", "worker_cpus", "group_size")
        if given:
            raise click.UsageError(f"{', '.join(given)}: only with --cluster")
    # nor would these: the user meant something else
    if backend == "torch" and engine != "auto":
        raise click.UsageError("--engine: only with --backend onnx (--backend torch runs the checkpoint in PyTorch)")
    if sampler != "native" and (backend == "torch" or not model_path(model).is_file()):
        raise click.UsageError("--sampler gather: only where a .pt --model is exported on the fly for --backend onnx "
                               "(an export folder keeps the sampler supermvs-export --sampler gave it)")
    read_scene(scene_dir, depth_line=depth_line, warn=lambda m: None)  # a bad scene: one line, before the model loads
    check_run_folder(scene_dir, Path(out))  # so is an output that cannot be a run folder
    if cluster is not None:
        from supermvs_deploy.cluster import ClusterOptions, infer_on_ray

        if not cluster.strip():  # an unset shell variable: not a local run without a word
            raise click.UsageError("--cluster: an empty address (ray://HOST:PORT, HOST:PORT or auto)")
        if backend != "onnx" or device != "cpu":
            raise click.UsageError("--cluster runs the exported graphs on the workers' CPUs (--backend onnx --device cpu)")
        if threads is not None:
            raise click.UsageError("--threads: not with --cluster (each worker runs --worker-cpus threads)")
        copts = ClusterOptions(address=cluster, worker_cpus=worker_cpus, workers=cluster_workers,
                               group_size=group_size).validate()
        folder, info = model_folder(model, sampler, log=lambda m: click.echo(m, err=True))
        if model_path(model).is_file():  # exported into this machine's cache, which other nodes do not see
            click.echo(f"note: the workers read the model exported on this machine, {folder}: on a cluster of several "
                       "machines export it into a folder every node sees (supermvs-export CHECKPOINT --out DIR) and "
                       "pass --model DIR", err=True)
        report = infer_on_ray(scene_dir, out, folder, opts, copts, engine=engine, precision=precision, model_info=info,
                              warn=lambda m: click.echo(m, err=True))
        click.echo(f"wrote {out}: {len(report.processed)} views ({len(report.skipped_existing)} already done) on "
                   f"{cluster}, {sum(report.timings.values()):.2f} s per view per worker")
        return
    runner, info = open_backend(model, backend=backend, device=device, sampler=sampler, threads=threads,
                                engine=engine, precision=precision, log=lambda m: click.echo(m, err=True))
    click.echo(f"model {info['name']} on {runner.provider}", err=True)
    report = infer_scene(scene_dir, out, runner, opts, model_info=info, warn=lambda m: click.echo(m, err=True))
    total = sum(report.timings.values())
    click.echo(f"wrote {out}: {len(report.processed)} views ({len(report.skipped_existing)} already done)"
               + (f", {total:.2f} s per view on {runner.provider}" if report.processed else ""))


def _sfm_options(max_image_size, max_features, matcher, video, camera_mode, guided_matching, threads, masks=None):
    from supermvs_deploy.sfm import SfmOptions

    from .models import check_threads

    check_threads(threads)  # before SfM runs (reconstruct's inference would refuse it only after)
    return SfmOptions(max_image_size=max_image_size, max_features=max_features,
                      matcher="sequential" if video else matcher, camera_mode=camera_mode,
                      guided_matching=guided_matching, threads=threads or -1, masks=masks).validate()


def _sfm_flags(fn):
    """The structure-from-motion options, shared by sfm and reconstruct."""
    flags = [
        click.option("--max-image-size", default=1200, show_default=True,
                     help="Long side SIFT sees, in pixels (photos are never upscaled)."),
        click.option("--max-features", default=4096, show_default=True, help="SIFT features per photo."),
        click.option("--matcher", type=click.Choice(["auto", "exhaustive", "sequential"]), default="auto",
                     show_default=True, help="auto: exhaustive up to 60 photos, sequential beyond."),
        click.option("--video", is_flag=True, help="Frames of a video, in name order: sequential matching."),
        click.option("--camera-mode", type=click.Choice(["auto", "single", "per-image"]), default="auto",
                     show_default=True, help="auto: one shared camera when all photos have one size and EXIF focal."),
        click.option("--guided-matching", is_flag=True, help="Guided matching (more matches, slower)."),
    ]
    for flag in reversed(flags):
        fn = flag(fn)
    return fn


@cli.command("sfm")
@click.argument("photos", type=click.Path(file_okay=False))
@click.option("--out", "out", required=True, type=click.Path(file_okay=False), help="COLMAP workspace to write.")
@_sfm_flags
@click.option("--masks", default=None, type=click.Path(file_okay=False),
              help="Object masks NAME.png for each photo NAME (COLMAP's layout; object > 0): no features outside.")
@click.option("--threads", type=int, default=None, help="CPU threads (default: all cores).")
def sfm_cmd(photos, out, max_image_size, max_features, matcher, video, camera_mode, guided_matching, masks, threads):
    """Structure from motion on the CPU (COLMAP through pycolmap, the 'colmap' extra): a folder of photos
    to a COLMAP workspace (database.db, sparse/0, sfm.json)."""
    from supermvs_deploy.sfm import run_sfm

    opts = _sfm_options(max_image_size, max_features, matcher, video, camera_mode, guided_matching, threads, masks)
    report = run_sfm(photos, out, opts, warn=lambda m: click.echo(m, err=True))
    times = ", ".join(f"{k} {v:.1f} s" for k, v in report.seconds.items())
    click.echo(f"wrote {out}: {len(report.registered)} of {len(report.photos)} photos registered "
               f"({report.matcher} matching), {report.points:,} points, mean reprojection "
               f"{report.mean_reprojection_px:.2f} px ({times})")


@cli.command("reconstruct")
@click.argument("input_path", type=click.Path(file_okay=False))
@click.option("--out", "out", required=True, type=click.Path(file_okay=False), help="Workspace to write.")
@click.option("--model", "model", default=None,
              help="Exported folder or .pt checkpoint (default: the bundled demo model).")
@click.option("--views", default=5, show_default=True, help=VIEWS_HELP)
@click.option("--max-size", default="864x1152", show_default=True,
              help="Largest size HxW the network sees (images are never upscaled; 1152x1600 is DTU's, 3x slower).")
@click.option("--source-scale", type=float, default=None, help=SOURCE_SCALE_HELP)
@click.option("--consensus-sources", type=int, default=None, help=CONSENSUS_HELP)
@click.option("--consensus-rounds", type=int, default=None, help=CONSENSUS_ROUNDS_HELP)
@click.option("--consensus-window", type=int, default=None, help=CONSENSUS_WINDOW_HELP)
@_sfm_flags
@click.option("--conf", default=0.5, show_default=True, help="Fusion: keep confidence above this.")
@click.option("--min-views", default=3, show_default=True, help="Fusion: views that must agree, the reference included.")
@click.option("--support-plane", type=click.Choice(["auto", "drop", "keep"]), default="auto", show_default=True,
              help=f"Fusion (as supermvs-fuse's). {SUPPORT_PLANE_HELP}")
@click.option("--normals", is_flag=True, help="Fusion: a normal per point, facing its camera (for Poisson meshing).")
@click.option("--colmap-dense", is_flag=True, help="Also write WS/dense, a COLMAP dense workspace of the depth maps.")
@click.option("--masks", default=None,
              help="Object masks, so the background gets no points: NAME.png for each photo or COLMAP image NAME "
                   "(COLMAP's mask_path layout), NNNNNNNN.png per view for an MVSNet scene; object > 0.")
@click.option("--images", default=None, type=click.Path(file_okay=False),
              help="A COLMAP model's images, where they are not in images/ beside it.")
@click.option("--engine", type=click.Choice(["auto", "onnxruntime", "openvino"]), default="auto", show_default=True)
@click.option("--precision", type=click.Choice(["auto", "fp32", "bf16"]), default="auto", show_default=True)
@click.option("--device", type=click.Choice(["cpu", "cuda"]), default="cpu", show_default=True)
@click.option("--threads", type=int, default=None, help="CPU threads (default: all cores).")
def reconstruct_cmd(input_path, out, model, views, max_size, source_scale, consensus_sources, consensus_rounds,
                    consensus_window, max_image_size, max_features, matcher, video, camera_mode, guided_matching, conf,
                    min_views, support_plane, normals, colmap_dense, masks, images, engine, precision, device, threads):
    """A folder of photos, a COLMAP workspace or an MVSNet scene to WS/fused.ply: runs what is needed
    (sfm, import, infer, fuse), each step skipped when it is already done, and prints a summary."""
    from pathlib import Path

    from supermvs_deploy.fusion import FuseOptions
    from supermvs_deploy.infer import InferOptions
    from supermvs_deploy.reconstruct import ReconstructOptions, format_summary, reconstruct

    from supermvs_deploy.runner import check_engine

    from .models import model_path, open_backend

    opts = ReconstructOptions(
        sfm=_sfm_options(max_image_size, max_features, matcher, video, camera_mode, guided_matching, threads),
        infer=InferOptions(views=views, max_size=_size(max_size, "--max-size"), source_scale=_source_scale(source_scale),
                           consensus=_consensus(consensus_sources, consensus_rounds, consensus_window)),
        fuse=FuseOptions(conf=conf, min_views=min_views, support_plane=_support_plane(support_plane), normals=normals),
        colmap_dense=colmap_dense, masks=masks, images=images).validate()

    def backend():
        runner, info = open_backend(model, device=device, engine=engine, precision=precision, threads=threads,
                                    log=lambda m: click.echo(m, err=True))
        click.echo(f"model {info['name']} on {runner.provider}", err=True)
        return runner, info

    # the model is opened when inference starts: what would refuse it then is checked before SfM runs
    model_name = str(model_path(model))
    check_engine(engine, device, precision)
    summary = reconstruct(input_path, out, opts, open_backend=backend, model_name=model_name,
                          warn=lambda m: click.echo(m, err=True))
    click.echo(format_summary(summary))


@cli.command("import-colmap")
@click.argument("model", type=click.Path(file_okay=False))
@click.option("--out", "out", required=True, type=click.Path(file_okay=False), help="MVSNet-layout scene to write.")
@click.option("--images", default=None, type=click.Path(file_okay=False),
              help="The model's images (default: images/ of the workspace, or the photo folder sfm recorded).")
@click.option("--min-points", default=10, show_default=True, help="Observed 3D points a view needs for its depth range.")
@click.option("--depth-margin", default=0.1, show_default=True,
              help="Share of the points' depth span (1st to 99th percentile) added below and above.")
@click.option("--max-sources", default=10, show_default=True, help="Sources per view in pair.txt.")
@click.option("--masks", default=None,
              help="Object masks in COLMAP's mask_path layout (NAME.png for image NAME, object > 0): written as "
                   "the scene's masks/ (undistorted with the images), for supermvs-infer --masks.")
def import_colmap_cmd(model, out, images, min_points, depth_margin, max_sources, masks):
    """A COLMAP sparse model (binary or text; a model folder or a workspace) and its images to an
    MVSNet-layout scene. Distorted cameras are undistorted first (needs the 'colmap' extra)."""
    from supermvs_deploy.colmap_import import ImportOptions, import_colmap, locate_model

    opts = ImportOptions(min_points=min_points, depth_margin=depth_margin, max_sources=max_sources,
                         masks=masks).validate()
    model_dir, images_dir = locate_model(model, images)
    report = import_colmap(model_dir, images_dir, out, opts, warn=lambda m: click.echo(m, err=True))
    click.echo(f"wrote {out}: {report.views} views from {model_dir}"
               f"{' (undistorted)' if report.undistorted else ''}, {len(report.skipped)} left out; "
               f"{report.points:,} points, median reprojection {report.median_reprojection_px:.2f} px, "
               f"worst view's share of points inside its depth range {report.min_share_in_range:.1%} "
               f"({report.seconds:.1f} s)")


@cli.command("export-colmap")
@click.argument("run_dir", type=click.Path(file_okay=False))
@click.option("--out", "out", required=True, type=click.Path(file_okay=False),
              help="COLMAP dense workspace to write (images/, sparse/, stereo/).")
@click.option("--scene", "scene_dir", default=None, type=click.Path(file_okay=False),
              help="The scene the run came from: an imported scene's COLMAP image names are kept.")
@click.option("--min-confidence", default=0.5, show_default=True,
              help="Depths of lower confidence are left out (COLMAP's fusion has no photometric filter).")
@click.option("--input-type", type=click.Choice(["geometric", "photometric"]), default="geometric",
              show_default=True, help="The map suffix, as COLMAP's stereo_fusion --input_type reads it.")
@click.option("--text", is_flag=True, help="Write the sparse model as .txt instead of .bin.")
def export_colmap_cmd(run_dir, out, scene_dir, min_confidence, input_type, text):
    """Depth maps of a run (and normals from them) to an undistorted COLMAP dense workspace, where
    COLMAP's own fusion and meshing continue (colmap stereo_fusion --workspace_path OUT)."""
    from supermvs_deploy.colmap_export import ExportOptions, export_colmap, scene_names

    opts = ExportOptions(min_confidence=min_confidence, input_type=input_type, binary=not text).validate()
    report = export_colmap(run_dir, out, opts, names=scene_names(scene_dir, run_dir) if scene_dir else None)
    click.echo(f"wrote {out}: {report.views} depth and normal maps ({report.pixels:,} depths), "
               f"{report.points:,} sparse points ({report.seconds:.1f} s)")
    if report.skewed:
        where, px = max(report.skewed, key=lambda row: row[1])
        click.echo(f"warning: {len(report.skewed)} view(s) have skew in their intrinsics, which COLMAP's PINHOLE "
                   f"cameras lack: dropped, moving pixels by up to {px:.2f} px (the most in {where})", err=True)


@cli.command("report")
@click.argument("run_dir", type=click.Path(file_okay=False))
@click.option("--out", "out", default=None, type=click.Path(dir_okay=False),
              help="HTML page to write (default: RUN/report.html).")
@click.option("--scene", "scene_dir", default=None, type=click.Path(file_okay=False),
              help="The run's scene: its units, and error figures when it has depth_gt/.")
@click.option("--cloud", "cloud", default=None, type=click.Path(dir_okay=False),
              help="Fused PLY to show (default: fused.ply in RUN or beside it).")
@click.option("--eval", "eval_json", default=None, type=click.Path(dir_okay=False),
              help="supermvs-eval --json output to show.")
@click.option("--max-points", default=300_000, show_default=True, help="Points the viewer gets (random subset).")
@click.option("--max-views", default=200, show_default=True,
              help="Views in the gallery (evenly spread; about 60 kB of page each); the viewer shows every camera.")
def report_cmd(run_dir, out, scene_dir, cloud, eval_json, max_points, max_views):
    """One self-contained HTML page of a run: summary, gallery, error figures, a 3D viewer of the cloud."""
    from pathlib import Path

    from supermvs_deploy.formats import check_not_an_input, read_json_object
    from supermvs_deploy.report import ReportOptions, build_report

    out = out or str(Path(run_dir) / "report.html")
    if scene_dir is not None and Path(scene_dir).is_dir() and not (Path(scene_dir) / "depth_gt").is_dir():
        click.echo(f"note: {scene_dir} has no depth_gt/ folder, so the page has no figures against ground truth",
                   err=True)
    check_not_an_input(out, (eval_json,), "the report")  # the run's own inputs and the probe: build_report
    cloud_eval = read_json_object(eval_json) if eval_json else None
    info = build_report(run_dir, out, scene_dir=scene_dir, cloud_path=cloud, cloud_eval=cloud_eval,
                        options=ReportOptions(max_points=max_points, max_views=max_views), progress=True)
    click.echo(f"wrote {info.path}: {info.views} views, {info.points_shown:,} of {info.points_total:,} points, "
               f"{info.bytes / 1e6:.1f} MB")


@cli.command("demo")
@click.option("--out", "out", default="demo_out", show_default=True, type=click.Path(file_okay=False))
@click.option("--model", "model", default=None, help="Model to run (default: the bundled demo model).")
@click.option("--size", default="512x640", show_default=True, help="Scene size HxW (multiples of 64).")
@click.option("--views", default=5, show_default=True, help=VIEWS_HELP)
@click.option("--seed", default=0, type=click.IntRange(min=0), show_default=True, help="Which held-out scene.")
@click.option("--gt-spacing", default=0.3, show_default=True,
              help="Spacing of the ground-truth cloud's samples, in millimetres: coarser makes a quicker demo "
                   "(at --size 192x256, 2 takes 12 s instead of 30) and its accuracy and completeness coarser.")
def demo_cmd(out, model, size, views, seed, gt_spacing):
    """Reconstruct a held-out synthetic scene end to end and print how well it went."""
    from supermvs_deploy.demo import format_summary, run_demo
    from supermvs_deploy.prepare import check_network_size

    from .models import bundled_model, open_backend

    h, w = _size(size)
    check_network_size(h, w)
    engine = info = None
    if model is None:
        try:
            model = bundled_model()
        except SupermvsError as exc:
            click.echo(f"note: {exc}", err=True)
    if model is not None:
        engine, info = open_backend(model, log=lambda m: click.echo(m, err=True))
    summary = run_demo(out, engine, info, size=(h, w), views=views, seed=seed, gt_spacing=gt_spacing,
                       log=lambda m: click.echo(m, err=True))
    click.echo(format_summary(summary))


@cli.command("bench")
@click.option("--preset", type=click.Choice(["dtu", "tnt", "train", "views", "scaling"]), default=None)
@click.option("--size", default=None, help="Input size HxW, multiples of 64 (default 512x640 without a preset).")
@click.option("--views", type=int, default=None, help="Views, the reference included (default 5).")
@click.option("--backends", default=None,
              help="Comma list of onnx (auto engine), onnxruntime, openvino, torch "
                   "(default: onnx,torch; onnx alone where PyTorch is not installed).")
@click.option("--device", type=click.Choice(["cpu", "cuda"]), default="cpu", show_default=True)
@click.option("--precision", type=click.Choice(["auto", "fp32", "bf16", "fp16"]), default="auto", show_default=True,
              help="As for infer: auto is what infer runs (bf16 for OpenVINO where native, else fp32).")
@click.option("--model", "model", default=None,
              help="Checkpoint or export folder (default: a random-init checkpoint, fine for runtime and memory).")
@click.option("--repeat", type=click.IntRange(min=1), default=3, show_default=True, help="Timed runs after one warm-up.")
@click.option("--json", "json_path", type=click.Path(dir_okay=False), default=None)
@click.option("--markdown", "md_path", type=click.Path(dir_okay=False), default=None)
@click.option("--plot", "plot_path", type=click.Path(dir_okay=False), default=None,
              help="PNG chart: per-piece runtime per backend, peak memory per configuration.")
def bench_cmd(preset, size, views, backends, device, precision, model, repeat, json_path, md_path, plot_path):
    """Runtime per piece and peak memory, each configuration in its own process."""
    import importlib.util
    import os
    from pathlib import Path

    from supermvs_deploy.bench import (check_backends, cpu_name, matmul_gflops, parse_configs, plot, run_configs,
                                       to_markdown)
    from supermvs_deploy.errors import SceneError
    from supermvs_deploy.formats import check_output_file, write_json_atomic, write_text_atomic

    from .models import cache_root, export_cached

    configs = parse_configs(preset, _size(size), views)
    check_output_file(json_path, md_path, plot_path)
    has_torch = importlib.util.find_spec("torch") is not None
    if backends is None:
        backends = "onnx,torch" if has_torch else "onnx"
        if not has_torch:
            click.echo(f"PyTorch is not installed: benchmarking the ONNX engines only ({EXPORT_EXTRA} adds it)",
                       err=True)
    names = check_backends([b.strip() for b in backends.split(",") if b.strip()])  # before any export
    if model is not None and not Path(model).exists():
        raise SceneError(model, "no such checkpoint or export folder")
    # what a child would fail on, a line each, before any work
    from supermvs_deploy.manifest import read_manifest
    from supermvs_deploy.runner import check_engine

    for b in names:
        if b != "torch":
            check_engine(b if b in ("onnxruntime", "openvino") else "auto", device, precision)
    if model is not None and Path(model).is_dir():
        read_manifest(model)
    if "torch" in names and not has_torch:
        raise click.ClickException(f"--backends torch: needs PyTorch, which is in the 'export' extra: {EXPORT_EXTRA}")
    if "torch" in names:
        from .models import check_torch_precision

        check_torch_precision(precision, device)
    if model is None and not has_torch and "torch" not in names:
        from .models import bundled_model

        model = bundled_model()  # a random-init checkpoint needs PyTorch to make; the bundled graphs do not
        click.echo(f"note: without PyTorch no random-init checkpoint can be made: measuring the bundled model, "
                   f"{model} (its configuration, not ModelConfig()'s)", err=True)
    if model is None:
        from supermvs_export.checkpoint import init_model, save_checkpoint

        from .models import check_cache_writable

        model = cache_root().parent / "random-init-seed0.pt"
        if not model.is_file():
            check_cache_writable(model)
            save_checkpoint(model, init_model(seed=0), meta={"kind": "random-init", "seed": 0})
    model = Path(model)
    if model.is_file() and any(b != "torch" for b in names):
        export_cached(model, "native", log=lambda m: click.echo(m, err=True))  # not inside a timed child
    throughput = matmul_gflops() if device == "cpu" else {}
    flops = {}
    try:
        from supermvs_export.checkpoint import forward_faults, load_model
        from supermvs_export.profile import conv_gflops

        weights = model if model.is_file() else model / "model.pt"
        net = load_model(weights)[0]
        with forward_faults(weights):
            flops = {f"{h}x{w}x{v}": conv_gflops(net, h, w, v) for h, w, v in configs}
    except ImportError:
        click.echo("PyTorch is not installed: no FLOP counts", err=True)
    except SupermvsError as exc:
        click.echo(f"no FLOP counts: {exc}", err=True)
    results = run_configs(configs, names, str(model), device, precision, repeat,
                          progress=lambda m: click.echo(m, err=True))
    machine = f"{cpu_name()}, {len(os.sched_getaffinity(0))} cores"
    md = to_markdown(results, machine, throughput, flops)
    click.echo(md)
    if json_path:
        write_json_atomic(json_path, {"machine": machine, "matmul_gflops": throughput,
                                       "conv_gflops": flops, "results": results})
    if md_path:
        write_text_atomic(md_path, md)
    if plot_path:
        precisions = "/".join(sorted({r["precision"] for r in results}))  # what auto resolved to
        plot(results, plot_path, title=f"{machine}; {precisions}; weights: {results[0].get('weights', '?')}")


def _printable_streams():
    """Paths are bytes on Linux, and one that is not UTF-8 (Python holds it as lone surrogates) would
    stop a strict UTF-8 terminal's ``print`` after the work is done: such characters print escaped."""
    for stream in (sys.stdout, sys.stderr):
        if hasattr(stream, "reconfigure"):
            stream.reconfigure(errors="backslashreplace")


def _standalone(name):
    """An entry point running one subcommand as its own program (supermvs-fuse, ...)."""
    def run():
        _printable_streams()
        cmd = cli.commands[name]
        cmd(prog_name=f"supermvs-{name}", help_option_names=["-h", "--help"])  # as under supermvs
    return run


export_main = _standalone("export")
infer_main = _standalone("infer")
fuse_main = _standalone("fuse")
eval_main = _standalone("eval")
bench_main = _standalone("bench")


def main():
    _printable_streams()
    cli(prog_name="supermvs")


if __name__ == "__main__":
    sys.exit(main())

"""The ``supermvs`` command group and the ``supermvs-*`` entry points.

Commands parse arguments, build the step's options dataclass and call the library. Heavy
imports happen inside the commands. Any :class:`SupermvsError` (and plain I/O errors)
ends as one line on stderr with exit status 1, never a traceback.
"""

from __future__ import annotations

import sys

import click

from supermvs_deploy.errors import OptionsError, SupermvsError


def _size(value: str | None) -> tuple[int, int] | None:
    """Parse ``HxW``."""
    if value is None:
        return None
    try:
        h, w = (int(x) for x in value.lower().split("x"))
    except ValueError:
        raise click.BadParameter(f"expected HxW (e.g. 512x640), got {value!r}") from None
    return h, w


class OneLineErrors(click.Command):
    """A click command whose library errors print as one line, exit 1."""

    def invoke(self, ctx):
        try:
            return super().invoke(ctx)
        except SupermvsError as exc:
            raise click.ClickException(str(exc)) from None
        except OSError as exc:
            where = f"{exc.filename}: " if getattr(exc, "filename", None) else ""
            raise click.ClickException(f"{where}{exc.strerror or exc}") from None


class Group(click.Group):
    command_class = OneLineErrors


@click.group(cls=Group, context_settings={"help_option_names": ["-h", "--help"]})
@click.version_option(package_name="supermvs-deploy")
def cli():
    """SuperMVS deployment toolkit: synthetic scenes, export, inference, fusion, evaluation."""


@cli.command("synth")
@click.option("--out", "out", required=True, type=click.Path(file_okay=False), help="Scene folder to write.")
@click.option("--views", default=10, show_default=True, help="Number of cameras on the ring.")
@click.option("--size", default="512x640", show_default=True, help="Image size HxW.")
@click.option("--seed", default=0, show_default=True, help="Random seed (the scene is deterministic per seed).")
@click.option("--scale", default=1.0, show_default=True,
              help="Scene units per millimetre: 1 gives millimetres (DTU-like), 0.001 metres.")
@click.option("--objects", default=6, show_default=True, help="Objects on the ground slab.")
@click.option("--gt-spacing", default=0.4, show_default=True,
              help="Spacing of gt.ply's surface samples, in millimetres (before --scale).")
def synth_cmd(out, views, size, seed, scale, objects, gt_spacing):
    """Render a synthetic MVSNet-layout scene with exact ground-truth depth and surface."""
    from supermvs_deploy.synth import SynthOptions, synthesize

    h, w = _size(size)
    opts = SynthOptions(views=views, height=h, width=w, seed=seed, scale=scale, objects=objects,
                        gt_spacing=gt_spacing)
    path = synthesize(out, opts, progress=True)
    click.echo(f"wrote {path} ({views} views, {h}x{w}, seed {seed})")


@cli.command("init-checkpoint")
@click.option("--out", "out", required=True, type=click.Path(dir_okay=False), help="Checkpoint file to write.")
@click.option("--seed", default=0, show_default=True, help="Random seed of the initialisation.")
@click.option("--uniform", is_flag=True, help="The all-uniform ablation (no SampleNet).")
def init_checkpoint_cmd(out, seed, uniform):
    """Write a randomly initialised checkpoint (BatchNorm statistics calibrated)."""
    from supermvs_export.checkpoint import init_model, save_checkpoint

    model = init_model(seed=seed, uniform=uniform)
    save_checkpoint(out, model, meta={"kind": "random-init", "seed": seed})
    click.echo(f"wrote {out} ({'uniform' if uniform else 'non-uniform'} sampling, seed {seed}, "
               f"{sum(p.numel() for p in model.parameters()):,} parameters)")


@cli.command("model-info")
@click.argument("checkpoint", type=click.Path(dir_okay=False))
@click.option("--size", default="512x640", show_default=True, help="Input size HxW for the FLOP count.")
@click.option("--views", default=5, show_default=True, help="Views, the reference included.")
def model_info_cmd(checkpoint, size, views):
    """Print a checkpoint's configuration, parameter count and per-stage FLOPs."""
    import json

    from supermvs_export.checkpoint import load_model
    from supermvs_export.profile import count_flops

    model, meta = load_model(checkpoint)
    h, w = _size(size)
    click.echo(json.dumps({"config": model.cfg.to_dict(), "meta": meta}, indent=2))
    report = count_flops(model, h, w, views)
    click.echo(f"parameters: {report['parameters']:,}")
    for name, row in report["pieces"].items():
        click.echo(f"  {name:<12} {row['parameters']:>10,} params  {row['gflops']:8.2f} GFLOPs")
    click.echo(f"  {'total':<12} {'':>10}          {report['gflops']:8.2f} GFLOPs at {h}x{w}, {views} views")


def main():
    cli(prog_name="supermvs")


if __name__ == "__main__":
    sys.exit(main())

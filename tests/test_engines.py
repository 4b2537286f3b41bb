import hashlib
import os
import time
from pathlib import Path

import numpy as np
import pytest

from supermvs_deploy.errors import DependencyError
from supermvs_deploy.runner import FUSED, OnnxBackend, OpenVinoBackend, open_engine, run_chain
from supermvs_deploy.prepare import synthetic_rig


def test_openvino_reads_the_same_graphs_with_fp32_parity(exported):
    inputs = synthetic_rig(4, 128, 256, seed=4)
    a, ca = run_chain(OnnxBackend(exported), *inputs)
    ov = OpenVinoBackend(exported)
    b, cb = run_chain(ov, *inputs)
    err = np.abs(a - b) / (inputs[3][1] - inputs[3][0])
    assert err.mean() < 1e-5 and np.percentile(err, 99) < 1e-4
    assert ((ca > 0.5) == (cb > 0.5)).mean() > 0.999
    assert "OpenVINO" in ov.provider


def test_auto_picks_openvino_on_cpu(exported):
    assert isinstance(open_engine(exported), OpenVinoBackend)
    assert isinstance(open_engine(exported, engine="onnxruntime"), OnnxBackend)


def test_unsupported_precision_is_refused(exported):
    with pytest.raises(DependencyError, match="fp32 only"):
        open_engine(exported, engine="onnxruntime", precision="bf16")
    with pytest.raises(DependencyError, match="not offered"):
        open_engine(exported, engine="openvino", precision="fp16")


def test_openvino_bf16_runs(exported):
    d, c = run_chain(OpenVinoBackend(exported, precision="bf16"), *synthetic_rig(3, 128, 192))
    assert d.shape == (128, 192) and np.isfinite(d).all()


def _read_chain(folder, rig, name="chain"):
    """The chain (or features) graph as OpenVINO reads it, reshaped to the inputs of ``rig``."""
    import openvino as ov

    from supermvs_deploy.config import STAGE_SCALES, ModelConfig

    images, proj, kinv, depth_range = rig
    n, _, h, w = images.shape
    shapes = {f"features{k + 1}": [n, c, h // s, w // s]
              for k, (c, s) in enumerate(zip(ModelConfig().feature_channels, STAGE_SCALES))}
    shapes.update(image=[1, 3, h, w], proj=list(proj.shape), kinv=list(kinv.shape), depth_range=[2])
    model = ov.Core().read_model(str(folder / f"{name}.onnx"))
    model.reshape({"images": [1, 3, h, w]} if name == "features" else shapes)
    return model


def test_source_sums_are_unrolled_once_per_chunk(exported):
    from supermvs_deploy.config import STAGE_SCALES, ModelConfig
    from supermvs_deploy.runner import _unroll_source_sums
    from supermvs_export.cost_volume import planes_per_chunk

    model = _read_chain(exported, synthetic_rig(4, 128, 192))
    cfg = ModelConfig()
    chunks = sum(-(-d // planes_per_chunk(c, s)) for d, c, s in zip(cfg.planes, cfg.feature_channels, STAGE_SCALES))
    assert _unroll_source_sums(model) == 2 * chunks  # the sum and the sum of squares of each chunk
    assert not [op for op in model.get_ordered_ops() if op.get_type_name() == "ReduceSum"
                and op.input_value(0).get_partial_shape().rank.get_length() == 6]


def test_bf16_covers_the_feature_net_and_unets_only(exported):
    import openvino as ov

    from supermvs_deploy.manifest import read_manifest
    from supermvs_deploy.runner import _reduce_precision

    rig = synthetic_rig(3, 128, 192)
    scopes = read_manifest(exported)["reduced_precision_scopes"]
    types = {}
    for name in ("features", "chain"):
        model = _read_chain(exported, rig, name)
        assert _reduce_precision(model, scopes) > 0
        for op in model.get_ordered_ops():
            if op.get_type_name() in ("Convolution", "ConvolutionBackpropData", "GridSample", "Softmax"):
                if name == "features" and op.get_friendly_name().startswith("features"):
                    continue  # the 1x1 output heads take the outputs' names, outside the scope: fp32, cheap
                scope = "features" if name == "features" else op.get_friendly_name().split("/")[1]
                types.setdefault((op.get_type_name(), scope), set()).add(op.get_output_element_type(0))
    for (kind, scope), seen in types.items():
        low = kind.startswith("Convolution") and scope in ("features", "stage1", "stage2", "stage3", "stage4")
        assert seen == {ov.Type.bf16 if low else ov.Type.f32}, (kind, scope, seen)
    assert ("GridSample", "stage4") in types and ("Convolution", "samplenet4") in types
    assert [p.get_element_type() for p in model.outputs] == [ov.Type.f32, ov.Type.f32]
    # what the CPU plugin then executes: the U-Nets' convolutions in bf16 where it runs bf16 natively
    from supermvs_deploy.runner import cpu_runs_bf16

    runtime = ov.Core().compile_model(model, "CPU", {"INFERENCE_PRECISION_HINT": "f32"}).get_runtime_model()
    ran = {op.get_rt_info()["runtimePrecision"].astype(str) for op in runtime.get_ops()
           if op.get_rt_info()["layerType"].astype(str) == "Convolution"
           and "/stage4/stage/reg/conv0" in op.get_rt_info()["originalLayersNames"].astype(str)}
    assert ran == {"bf16" if cpu_runs_bf16() else "f32"}, ran


def test_bf16_matches_fp32_on_the_trained_model(synth_scene):
    from supermvs_deploy.formats import read_pfm
    from supermvs_deploy.prepare import prepare_view, stage_projections
    from supermvs_deploy.scene import read_image, read_scene

    from supermvs_cli.models import bundled_model

    scene = read_scene(synth_scene)
    ids = [0] + scene.sources(0, 3)
    views = [prepare_view(read_image(scene.views[i].image_path), scene.views[i].camera, (128, 128)) for i in ids]
    images = np.stack([img for img, _ in views]).transpose(0, 3, 1, 2)
    proj, kinv = stage_projections(views[0][1], [cam for _, cam in views[1:]])
    rng = [views[0][1].depth_min, views[0][1].depth_max]
    gt, _ = prepare_view(read_pfm(Path(synth_scene) / "depth_gt" / "00000000.pfm"), scene.views[0].camera, (128, 128),
                         nearest=True)
    d32, c32 = run_chain(OpenVinoBackend(bundled_model(), precision="fp32"), images, proj, kinv, rng)
    bf16 = OpenVinoBackend(bundled_model(), precision="bf16")
    span = rng[1] - rng[0]
    for whole in (True, False):  # the chain graph, and the pieces (where region outputs are graph outputs)
        d16, c16 = run_chain(bf16, images, proj, kinv, rng, whole=whole)
        diff = np.abs(d16 - d32) / span
        # bf16 moves the depth a little everywhere, and where stage 1's probability is split between
        # two surfaces it can pick the other peak (the regression window): the weights bundled
        # later on 2026-12-15 gave mean 2.6e-3 of the range and 99th percentile 3.0e-2 here, 4.0e-3
        # and 5.5e-2 on hololens-000, whose median error was 1.534 % in bf16 and 1.541 % in fp32
        assert diff.mean() < 4e-3 and np.percentile(diff, 99) < 4.5e-2, (whole, diff.mean(), np.percentile(diff, 99))
        # confident or not alike on nearly every pixel (those weights at full size: 99.35 % of
        # hololens-000's pixels)
        assert ((c16 > 0.5) == (c32 > 0.5)).mean() > 0.98
        # ... and is as accurate: its median error against the exact depth is within 10 % of fp32's
        m = gt > 0
        e16, e32 = np.median(np.abs(d16 - gt)[m]) / span, np.median(np.abs(d32 - gt)[m]) / span
        assert e16 <= 1.1 * e32 + 1e-4, (whole, e16, e32)


def test_auto_precision_is_bf16_only_where_openvino_runs_it(exported):
    from supermvs_deploy.runner import cpu_runs_bf16, resolve_precision

    assert resolve_precision("auto", "openvino") == ("bf16" if cpu_runs_bf16() else "fp32")
    assert resolve_precision("auto", "onnxruntime") == "fp32"
    assert resolve_precision("auto", "torch") == "fp32"
    assert resolve_precision("fp32", "openvino") == "fp32"
    assert open_engine(exported, engine="onnxruntime").precision == "fp32"
    # the defaults: the engine is chosen first, then its precision
    assert open_engine(exported).precision == ("bf16" if cpu_runs_bf16() else "fp32")


def from_cache(backend) -> list:
    """Whether each graph the backend compiled came from its compile cache."""
    return [info["from_cache"] for info in backend.compiled.values()]


def test_compiled_graphs_are_kept_across_runs(exported, tmp_path):
    rig = synthetic_rig(3, 128, 128, seed=5)
    first = OpenVinoBackend(exported, cache_dir=tmp_path)
    d1, c1 = run_chain(first, *rig)
    assert from_cache(first) == [False]
    assert list(tmp_path.glob("*.blob"))
    again = OpenVinoBackend(exported, cache_dir=tmp_path)
    d2, c2 = run_chain(again, *rig)
    assert from_cache(again) == [True]
    assert np.array_equal(d1, d2) and np.array_equal(c1, c2)
    # Another size is another entry, compiled once.
    other = OpenVinoBackend(exported, cache_dir=tmp_path)
    run_chain(other, *synthetic_rig(3, 128, 192, seed=5))
    assert from_cache(other) == [False]


def test_the_compile_cache_keeps_the_most_recently_used_within_its_bound(exported, tmp_path, monkeypatch):
    import supermvs_deploy.runner as runner

    rig = synthetic_rig(3, 128, 128, seed=7)

    def entries_after(threads):  # the thread count is a compile option: one entry each
        before = set(tmp_path.glob("*.blob"))
        backend = OpenVinoBackend(exported, cache_dir=tmp_path, threads=threads)
        run_chain(backend, *rig)
        return set(tmp_path.glob("*.blob")) - before, backend

    (a,), _ = entries_after(1)
    (b,), _ = entries_after(2)
    monkeypatch.setattr(runner, "ENGINE_CACHE_BYTES", a.stat().st_size * 5 // 2)  # room for two
    assert entries_after(1)[1].compiled[FUSED]["from_cache"]  # a is used again: b is now the oldest
    stale = tmp_path / ".x.abc.tmp.blob"  # a killed writer's temporary
    stale.write_bytes(b"x")
    os.utime(stale, (time.time() - 7200,) * 2)
    (c,), _ = entries_after(None)
    assert set(tmp_path.glob("*.blob")) == {a, c}  # b went; so did the old temporary (a dot-file)
    assert not stale.exists()


def test_a_damaged_cache_entry_costs_a_compile_not_a_wrong_result(exported, tmp_path):
    rig = synthetic_rig(3, 128, 128, seed=6)
    d1, c1 = run_chain(OpenVinoBackend(exported, cache_dir=tmp_path), *rig)
    (entry,) = tmp_path.glob("*.blob")
    garbage = b"not a compiled model" * 100
    for content in (entry.read_bytes()[:1000],  # a write cut short
                    hashlib.sha256(garbage).digest() + garbage):  # intact, but OpenVINO cannot import it
        entry.write_bytes(content)
        damaged = OpenVinoBackend(exported, cache_dir=tmp_path)
        d2, c2 = run_chain(damaged, *rig)
        assert from_cache(damaged) == [False]
        assert np.array_equal(d1, d2) and np.array_equal(c1, c2)
        again = OpenVinoBackend(exported, cache_dir=tmp_path)  # the entry was written anew
        run_chain(again, *rig)
        assert from_cache(again) == [True]


def test_engine_cache_dir_follows_the_environment(monkeypatch, tmp_path):
    from supermvs_deploy.runner import engine_cache_dir

    monkeypatch.setenv("SUPERMVS_CACHE", str(tmp_path / "mine"))
    assert engine_cache_dir() == tmp_path / "mine" / "openvino" and (tmp_path / "mine" / "openvino").is_dir()
    monkeypatch.delenv("SUPERMVS_CACHE")
    monkeypatch.setenv("HOME", str(tmp_path / "home"))
    assert engine_cache_dir() == tmp_path / "home" / ".cache" / "supermvs" / "openvino"
    (tmp_path / "a-file").write_text("")
    monkeypatch.setenv("SUPERMVS_CACHE", str(tmp_path / "a-file"))
    assert engine_cache_dir() is None  # cannot be made: compile every run rather than fail

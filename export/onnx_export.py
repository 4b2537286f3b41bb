"""Per-piece ONNX export with a self-check against PyTorch.

``export_model(checkpoint, out_dir)`` writes one graph per piece and one for the whole chain
(see :mod:`supermvs_export.graphs`), stamps each graph's contract (names, symbolic axes) on it,
runs ``onnx.checker``, then compares ONNX Runtime with PyTorch piece by piece on input
shapes other than the traced one (sizes, view counts). Every failure is collected and
reported at once; a failed check fails the export, and nothing is left at ``out_dir``. The
measured parity goes into ``manifest.json``.

Tolerances (per output): depth and hypotheses 1e-4 of the depth range; confidence and sample
cost 1e-3 absolute (probabilities whose worst pixel amplifies rounding; see TOLERANCE); features
1e-4 of their largest magnitude. Pieces are checked on
their largest error. The whole ``chain`` is checked on the 99.5th percentile: four stages
compound float rounding, and at a few pixels it flips a discrete choice (the confidence window's
plane index, a floor; a regression window's peak; a SampleNet placement), which moves those
pixels' outputs by far more than rounding (trained demo weights: 1.5e-4 of the range and 1.1e-3
of confidence), hence 1e-3 and 1e-2 there. One flip at a stage-1 pixel reaches every later stage
through the upsampling: 88 full-resolution pixels (0.18 % of a 192x256 check) moved by up to
6e-2 of confidence for one trained model, whose 99.5th percentile stayed at 6e-5. A wiring fault
moves most pixels (a test swaps the chain's sources), so the 99.5th percentile still catches
it while one or two flips pass.
"""

from __future__ import annotations

import shutil
import warnings
from pathlib import Path

import numpy as np
import torch

from supermvs_deploy.errors import ModelContractError, OptionsError
from supermvs_deploy.formats import atomic_dir, check_replaceable, check_writable, json_text
from supermvs_deploy.manifest import FORMAT, VERSION, contracts, sha256
from supermvs_deploy.prepare import synthetic_rig
from supermvs_deploy.runner import run_chain

from .checkpoint import CONFIG_ASSUMED, forward_faults, load_model
from .graphs import REDUCED_PRECISION_SCOPES, graph_modules
from .torch_backend import TorchBackend

DEFAULT_OPSET = 17
MIN_OPSET = {"native": 16, "gather": 13}  # ONNX GridSample is opset 16's; gather measured down to 13
MAX_OPSET = 20                           # the newest torch.onnx's TorchScript exporter writes
TRACE_SHAPE = (128, 192, 3)                   # H, W, views used for tracing
CHECK_SHAPES = ((192, 256, 4), (128, 320, 2))  # other shapes the export is checked on
# Max errors. The probabilities (confidence, sample cost) get 1e-3: their worst pixel amplifies
# rounding (the trained demo's stage 4 at 192x256: sample cost 1.4e-4 and confidence 1.5e-4 from ONNX
# Runtime against PyTorch, depth 5e-6 of the range, once the warping merely reordered its products).
TOLERANCE = {"depth": 1e-4, "hypotheses": 1e-4, "confidence": 1e-3, "sample_cost": 1e-3, "features": 1e-4}
CHAIN_TOLERANCE = {"depth": 1e-3, "confidence": 1e-2}  # on CHAIN_QUANTILE, see above
CHAIN_QUANTILE = 0.995


class _Recorder:
    """Wraps a backend; keeps every piece's inputs and outputs as numpy."""

    def __init__(self, backend):
        self.backend = backend
        self.config = backend.config
        self.inputs, self.outputs = {}, {}

    def put(self, array):
        return self.backend.put(array)

    def to_numpy(self, value):
        return self.backend.to_numpy(value)

    def run(self, name, inputs):
        out = self.backend.run(name, inputs)
        self.inputs[name] = {k: self.backend.to_numpy(v) for k, v in inputs.items()}
        self.outputs[name] = {k: self.backend.to_numpy(v) for k, v in out.items()}
        return out


def _record_chain(recorder: _Recorder, rig):
    """Run the pieces one by one on ``rig`` (images, proj, kinv, depth_range) through ``recorder``,
    and record the whole chain's inputs and outputs as those of the ``chain`` graph."""
    depth, conf = run_chain(recorder, *rig, whole=False)
    images, proj, kinv, depth_range = (np.asarray(x, dtype=np.float32) for x in rig)
    recorder.inputs["chain"] = {**recorder.outputs["features"], "image": images[:1], "proj": proj, "kinv": kinv,
                                "depth_range": depth_range}
    recorder.outputs["chain"] = {"depth": depth[None], "confidence": conf[None]}


def _restore_unused_inputs(model_proto, contract):
    """Put back contract inputs the exporter dropped because the graph never reads them (the
    all-uniform model's hypothesis pieces ignore the sample cost and the image), so every model
    keeps one signature per piece."""
    import onnx

    have = {v.name: v for v in model_proto.graph.input}
    if all(name in have for name, _ in contract["inputs"]):
        return
    inputs = [have.get(name) or onnx.helper.make_tensor_value_info(name, onnx.TensorProto.FLOAT, shape)
              for name, shape in contract["inputs"]]
    del model_proto.graph.input[:]
    model_proto.graph.input.extend(inputs)


def _stamp(model_proto, contract):
    """Name every axis as the contract does (symbolic names, fixed sizes)."""
    for kind, values in (("inputs", model_proto.graph.input), ("outputs", model_proto.graph.output)):
        for value, (name, shape) in zip(values, contract[kind]):
            if value.name != name:
                raise ModelContractError(f"exported {kind} {value.name!r}, contract says {name!r}")
            dims = value.type.tensor_type.shape.dim
            if len(dims) != len(shape):
                raise ModelContractError(f"{name}: exported rank {len(dims)}, contract says {len(shape)}")
            for dim, want in zip(dims, shape):
                if isinstance(want, str):
                    dim.ClearField("dim_value")
                    dim.dim_param = want
                else:
                    dim.ClearField("dim_param")
                    dim.dim_value = want


def _parity(name, got: dict, want: dict, depth_span: float) -> dict:
    """Max error (``chain``: its CHAIN_QUANTILE) per output, normalised as TOLERANCE says."""
    errs = {}
    for key, ref in want.items():
        diff = np.abs(got[key] - ref)
        diff = float(np.quantile(diff, CHAIN_QUANTILE) if name == "chain" else diff.max()) if ref.size else 0.0
        if key.startswith("features"):
            errs[key] = diff / (float(np.abs(ref).max()) + 1e-12)
        elif key in ("depth", "hypotheses"):
            errs[key] = diff / depth_span
        else:
            errs[key] = diff
    return errs


OWNER = ("format", FORMAT)  # in manifest.json: an export folder, which a new export may replace


def export_model(checkpoint, out_dir, opset: int = DEFAULT_OPSET, sampler: str = "native", log=print) -> dict:
    """Export ``checkpoint`` to ``out_dir``; returns the manifest. Raises on any failed check."""
    import onnx
    import onnxruntime as ort

    out_dir = Path(out_dir)
    check_writable(out_dir, whole=True)  # before the work: a file where a folder of the path should be, or no write access
    check_replaceable(out_dir, "manifest.json", OWNER)  # and a user's unrelated folder, refused, not replaced
    if sampler not in MIN_OPSET:
        raise OptionsError(f"sampler: expected one of {', '.join(MIN_OPSET)}, got {sampler!r}")
    if not MIN_OPSET[sampler] <= opset <= MAX_OPSET:
        raise OptionsError(f"opset: {opset} is not supported with the {sampler} sampler "
                           f"(from {MIN_OPSET[sampler]} to {MAX_OPSET})")
    model, meta = load_model(checkpoint, sampler=sampler)
    if meta.get("config_assumed"):
        log(f"warning: {checkpoint} {CONFIG_ASSUMED}")
    cfg = model.cfg
    spec = contracts(cfg)
    mods = graph_modules(model)
    backend = TorchBackend(model)
    trace = _Recorder(backend)
    with forward_faults(checkpoint):
        _record_chain(trace, synthetic_rig(TRACE_SHAPE[2], TRACE_SHAPE[0], TRACE_SHAPE[1]))

    with atomic_dir(out_dir, "manifest.json", OWNER) as tmp:
        graphs = {}
        for name, mod in mods.items():
            ins = [n for n, _ in spec[name]["inputs"]]
            outs = [n for n, _ in spec[name]["outputs"]]
            args = tuple(torch.from_numpy(np.ascontiguousarray(trace.inputs[name][n])) for n in ins)
            dyn = {n: {i: d for i, d in enumerate(s) if isinstance(d, str)}
                   for n, s in spec[name]["inputs"] + spec[name]["outputs"]}
            path = tmp / f"{name}.onnx"
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                torch.onnx.export(mod, args, str(path), dynamo=False, opset_version=opset, input_names=ins,
                                  output_names=outs, dynamic_axes={k: v for k, v in dyn.items() if v},
                                  do_constant_folding=True)
            proto = onnx.load(str(path))
            _restore_unused_inputs(proto, spec[name])
            _stamp(proto, spec[name])
            onnx.checker.check_model(proto, full_check=True)
            onnx.save(proto, str(path))
            graphs[name] = {"file": path.name, "inputs": [{"name": n, "shape": s} for n, s in spec[name]["inputs"]],
                            "outputs": [{"name": n, "shape": s} for n, s in spec[name]["outputs"]],
                            "tolerance": {o: CHAIN_TOLERANCE[o] if name == "chain" else
                                          TOLERANCE["features" if o.startswith("features") else o] for o in outs},
                            "parity": {}}
            if name == "chain":
                graphs[name]["parity_quantile"] = CHAIN_QUANTILE  # its parity is this quantile, not the worst pixel
            log(f"exported {name}")

        so = ort.SessionOptions()
        so.graph_optimization_level = ort.GraphOptimizationLevel.ORT_ENABLE_ALL
        sessions = {n: ort.InferenceSession(str(tmp / g["file"]), so, providers=["CPUExecutionProvider"])
                    for n, g in graphs.items()}
        failures = []
        for h, w, views in CHECK_SHAPES:
            ref = _Recorder(backend)
            inputs = synthetic_rig(views, h, w, seed=1)
            with forward_faults(checkpoint):
                _record_chain(ref, inputs)
            span = float(inputs[3][1] - inputs[3][0])
            for name, sess in sessions.items():
                feed = {k: np.ascontiguousarray(v, dtype=np.float32) for k, v in ref.inputs[name].items()}
                try:
                    got = dict(zip([o.name for o in sess.get_outputs()], sess.run(None, feed)))
                except Exception as exc:  # an ORT failure on this shape is a failed check, reported with the rest
                    failures.append(f"{name} at {h}x{w}, {views} views: ONNX Runtime failed: {str(exc)[:160]}")
                    continue
                for key, want in ref.outputs[name].items():
                    if got[key].shape != want.shape:
                        failures.append(f"{name}.{key} at {h}x{w}, {views} views: shape {got[key].shape} != {want.shape}")
                errs = _parity(name, got, ref.outputs[name], span)
                graphs[name]["parity"][f"{h}x{w}x{views}"] = errs
                for key, err in errs.items():
                    if not err <= graphs[name]["tolerance"][key]:
                        failures.append(f"{name}.{key} at {h}x{w}, {views} views: error {err:.2e} "
                                        f"> {graphs[name]['tolerance'][key]:.0e}")
        if failures:
            raise ModelContractError("export check failed: " + "; ".join(failures))
        for g in graphs.values():
            g["sha256"] = sha256(tmp / g["file"])
        shutil.copyfile(checkpoint, tmp / "model.pt")
        manifest = {"format": FORMAT, "version": VERSION, "config": cfg.to_dict(), "opset": opset, "sampler": sampler,
                    "checkpoint_sha256": sha256(checkpoint), "checkpoint_meta": meta,
                    "reduced_precision_scopes": REDUCED_PRECISION_SCOPES,
                    "trace_shape": list(TRACE_SHAPE), "check_shapes": [list(s) for s in CHECK_SHAPES],
                    "graphs": graphs}
        (tmp / "manifest.json").write_text(json_text(manifest))  # strict: the meta may hold NaN figures
    return manifest

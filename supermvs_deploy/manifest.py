"""Graph contracts and the export manifest.

Each exported piece has a contract: input and output names, element type and shape, with
symbolic axes (``N`` views in all, ``V = N - 1`` sources, ``H``/``W`` the input size and
``H8``... for each stage's size) and fixed ones (channels, planes). The exporter writes the
contracts into ``manifest.json`` and stamps them on the graphs; the runner checks them when it
loads a graph (as COLMAP's ``CheckModelContract`` does), together with each file's sha256.

``manifest.json``: ``format``, ``version``, ``config`` (the model configuration), ``opset``,
``sampler``, ``checkpoint_sha256``, ``reduced_precision_scopes`` (the node-name scopes an engine may
run in bf16: the feature net and the 3D U-Nets), ``graphs`` (per piece: ``file``, ``sha256``,
``inputs``, ``outputs``, ``tolerance``, ``parity``).

A model folder is untrusted input: a graph's ``file`` must be a plain name inside the folder,
and a graph that refers to external tensor data (which the exporter never writes) is refused
before an engine could follow its path out of the folder.
"""

from __future__ import annotations

import hashlib
import json
from pathlib import Path

from .config import STAGE_SCALES, ModelConfig
from .errors import ModelContractError
from .formats import read_text

FORMAT = "supermvs-onnx"
# 2: the whole-chain graph; 3: reduced_precision_scopes, element-wise warping; 4: cascade confidence,
# the chain starts from the feature maps (features reused across depth maps)
VERSION = 4
STAGE_DIMS = {8: ("H8", "W8"), 4: ("H4", "W4"), 2: ("H2", "W2"), 1: ("H", "W")}


def piece_names(cfg: ModelConfig) -> list[str]:
    """The pieces in chain order (the graphs other than ``chain``)."""
    names = ["features", "stage1"]
    for k in range(2, cfg.stages + 1):
        names += [f"samplenet{k}", f"stage{k}"]
    return names


def graph_names(cfg: ModelConfig) -> list[str]:
    """Every exported graph: the pieces, then the whole chain."""
    return piece_names(cfg) + ["chain"]


def contracts(cfg: ModelConfig) -> dict[str, dict]:
    """``{piece: {"inputs": [(name, shape)], "outputs": [(name, shape)]}}``, every tensor float32."""
    out = {"features": {"inputs": [("images", ["N", 3, "H", "W"])],
                        "outputs": [(f"features{k + 1}", ["N", cfg.feature_channels[k], *STAGE_DIMS[s]])
                                    for k, s in enumerate(STAGE_SCALES)]}}
    for k, s in enumerate(STAGE_SCALES):
        h, w = STAGE_DIMS[s]
        ins = [("features", ["N", cfg.feature_channels[k], h, w]), ("proj", ["V", 4, 4]), ("kinv", [3, 3])]
        if k > 0:
            ph, pw = STAGE_DIMS[STAGE_SCALES[k - 1]]
            ins += [("hypotheses", [1, cfg.planes[k], h, w]), ("previous_confidence", [1, ph, pw])]
        ins.append(("depth_range", [2]))
        out[f"stage{k + 1}"] = {"inputs": ins, "outputs": [("depth", [1, h, w]), ("confidence", [1, h, w]),
                                                          ("sample_cost", [1, cfg.planes[k], h, w])]}
        if k > 0:
            ph, pw = STAGE_DIMS[STAGE_SCALES[k - 1]]
            out[f"samplenet{k + 1}"] = {
                "inputs": [("sample_cost", [1, cfg.planes[k - 1], ph, pw]), ("depth", [1, ph, pw]),
                           ("image", [1, 3, "H", "W"]), ("depth_range", [2])],
                "outputs": [("hypotheses", [1, cfg.planes[k], h, w])]}
    out["chain"] = {"inputs": out["features"]["outputs"] + [("image", [1, 3, "H", "W"]),
                                                            ("proj", [cfg.stages, "V", 4, 4]),
                                                            ("kinv", [cfg.stages, 3, 3]), ("depth_range", [2])],
                    "outputs": [("depth", [1, "H", "W"]), ("confidence", [1, "H", "W"])]}
    return {name: out[name] for name in graph_names(cfg)}


def sha256(path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


# An ONNX TensorProto's external data is a list of StringStringEntryProto {key: "location", value: path}:
# field 1 (key) as bytes 0x0a 0x08 "location", then field 2 (value), 0x12 and a varint length.
_EXTERNAL_KEY = b"\x0a\x08location\x12"


def external_data_locations(raw: bytes) -> list[str]:
    """The external-data paths an ONNX file's bytes name (a scan of the protobuf; [] for ours)."""
    out, i = [], raw.find(_EXTERNAL_KEY)
    while i >= 0:
        j, n, shift = i + len(_EXTERNAL_KEY), 0, 0
        while j < len(raw) and shift < 64:
            byte = raw[j]
            j += 1
            n |= (byte & 0x7F) << shift
            shift += 7
            if byte < 0x80:
                break
        out.append(raw[j:j + n].decode("utf-8", errors="replace"))
        i = raw.find(_EXTERNAL_KEY, j)
    return out


def read_manifest(folder) -> dict:
    """Read and check ``manifest.json`` of an export folder (structure, config, files, checksums)."""
    folder = Path(folder)
    path = folder / "manifest.json"
    try:
        data = json.loads(read_text(path))
    except FileNotFoundError:
        raise ModelContractError(f"{path}: missing manifest (is this an exported model folder?)") from None
    except (OSError, ValueError) as exc:
        raise ModelContractError(f"{path}: unreadable manifest: {exc}") from None
    except RecursionError:  # a few kB of nested brackets
        raise ModelContractError(f"{path}: unreadable manifest: nested too deeply") from None
    if not isinstance(data, dict) or data.get("format") != FORMAT:
        raise ModelContractError(f"{path}: not a supermvs ONNX manifest")
    if data.get("version") != VERSION:
        raise ModelContractError(f"{path}: manifest version {data.get('version')!r}, this toolkit reads {VERSION}")
    try:
        cfg = ModelConfig.from_dict(data.get("config"))
    except Exception as exc:  # OptionsError and malformed values alike: one line naming the file
        raise ModelContractError(f"{path}: bad model configuration: {exc}") from None
    scopes = data.get("reduced_precision_scopes")
    if not isinstance(scopes, list) or not all(isinstance(x, str) and x for x in scopes):
        raise ModelContractError(f"{path}: reduced_precision_scopes must be a list of node-name scopes")
    graphs = data.get("graphs")
    expected = contracts(cfg)
    if not isinstance(graphs, dict) or set(graphs) != set(expected):
        raise ModelContractError(f"{path}: graphs must be exactly {', '.join(expected)}")
    faults = []
    for name, entry in graphs.items():
        fname = entry.get("file") if isinstance(entry, dict) else None
        if not isinstance(fname, str) or not fname or Path(fname).name != fname or fname in (".", ".."):
            faults.append(f"{name}: file {fname!r} is not a plain file name inside the model folder")
            continue
        file = folder / fname
        if file.is_symlink() and folder.resolve() not in file.resolve().parents:
            faults.append(f"{name}: {fname} is a symbolic link out of the model folder")
            continue
        if not file.is_file():
            faults.append(f"{name}: {'missing file' if not file.exists() else 'not a regular file:'} {file.name}")
            continue
        raw = file.read_bytes()  # read once: hashed and scanned from the same bytes
        external = external_data_locations(raw)
        if hashlib.sha256(raw).hexdigest() != entry.get("sha256"):
            faults.append(f"{name}: {file.name} does not match its sha256 (tampered or corrupt)")
        elif external:
            faults.append(f"{name}: {file.name} refers to external data {external[:3]} "
                          "(the exporter never writes any): refused")
        for kind in ("inputs", "outputs"):
            tensors = entry.get(kind, [])
            if not (isinstance(tensors, list) and all(isinstance(t, dict) for t in tensors)):
                faults.append(f"{name}: {kind} is not a list of tensors")
                continue
            declared = [(t.get("name"), t.get("shape")) for t in tensors]
            if declared != [(n, s) for n, s in expected[name][kind]]:
                faults.append(f"{name}: {kind} {declared} differ from the contract")
    if faults:
        raise ModelContractError(f"{path}: " + "; ".join(faults))
    data["config_obj"] = cfg
    return data


def check_contract(name: str, inputs: list, outputs: list, contract: dict, path) -> None:
    """Compare a loaded graph's ``inputs``/``outputs`` — lists of ``(name, element type, shape)``
    with ``"float"`` for float32 and ``None`` or a string for a dynamic axis — with a piece's contract."""
    faults = []
    for kind, got in (("inputs", inputs), ("outputs", outputs)):
        want = contract[kind]
        if [g[0] for g in got] != [n for n, _ in want]:
            faults.append(f"{kind} named {[g[0] for g in got]}, expected {[n for n, _ in want]}")
            continue
        for (gname, gtype, gshape), (_, wshape) in zip(got, want):
            if gtype != "float":
                faults.append(f"{gname} is {gtype}, expected float32")
            if len(gshape) != len(wshape):
                faults.append(f"{gname} has rank {len(gshape)}, expected {len(wshape)}")
                continue
            for gd, wd in zip(gshape, wshape):
                if isinstance(wd, int) and gd is not None and gd != wd:  # None: the runtime cannot tell
                    faults.append(f"{gname} shape {gshape}, expected {wshape}")
                    break
                if isinstance(wd, str) and isinstance(gd, int):
                    faults.append(f"{gname} axis {wd} is fixed to {gd}, expected dynamic")
                    break
    if faults:
        raise ModelContractError(f"{path}: graph {name} breaks its contract: " + "; ".join(faults))

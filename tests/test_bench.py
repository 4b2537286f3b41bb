import json
import subprocess
import sys

import pytest

from supermvs_deploy.bench import PRESETS, parse_configs, to_markdown
from supermvs_deploy.errors import OptionsError
from supermvs_deploy.runner import cpu_runs_bf16


def test_presets_and_sizes():
    assert parse_configs("dtu", None, None) == [(1152, 1600, 5)]
    assert parse_configs("views", None, None) == [(1152, 1600, n) for n in (5, 6, 7)]
    assert parse_configs(None, (256, 320), 3) == [(256, 320, 3)]
    assert [c[:2] for c in PRESETS["scaling"]][0] == (256, 320)
    with pytest.raises(OptionsError, match="both sides must be positive multiples of 64"):
        parse_configs(None, (250, 320), 3)
    assert parse_configs(None, None, None) == [(512, 640, 5)]
    for views in (0, 1, -1):  # 0 ran N=5, 1 failed in the engine, -1 was a traceback
        with pytest.raises(OptionsError, match=f"views: at least 2 .* got {views}"):
            parse_configs(None, (256, 320), views)
    with pytest.raises(OptionsError, match="preset: give either"):
        parse_configs("dtu", None, 0)


def test_bench_refuses_option_values_in_one_line_before_any_work(tmp_path):
    (tmp_path / "f").write_text("x")
    for args, fault in ((["--views", "0"], "Error: --views: at least 2"),  # the flag, not the field
                        (["--repeat", "0"], "Invalid value for '--repeat'"),
                        (["--markdown", str(tmp_path / "f" / "b.md")], "is a file, not a folder"),
                        (["--backends", "onx"], "Error: --backends: expected some of onnx"),  # before an export
                        (["--model", str(tmp_path / "nope")], f"Error: {tmp_path / 'nope'}: no such checkpoint"),
                        (["--model", str(tmp_path)], f"Error: {tmp_path / 'manifest.json'}: missing manifest"),
                        (["--precision", "fp16"], "precision fp16"),  # these failed in a child
                        (["--plot", str(tmp_path / "." / "b.json")], "given for two outputs")):
        proc = subprocess.run([sys.executable, "-m", "supermvs_cli.main", "bench", "--size", "128x192",
                               "--backends", "onnx", *args, "--json", str(tmp_path / "b.json")],
                              capture_output=True, text=True)
        assert proc.returncode in (1, 2) and fault in proc.stderr and "Traceback" not in proc.stderr, proc.stderr
    assert [p.name for p in tmp_path.iterdir()] == ["f"]


def test_bench_writes_runtime_and_memory_per_backend(exported, tmp_path):
    out = tmp_path / "b.json"
    proc = subprocess.run([sys.executable, "-m", "supermvs_cli.main", "bench", "--size", "128x192", "--views", "3",
                           "--backends", "onnx,torch", "--model", str(exported), "--repeat", "1", "--json", str(out),
                           "--markdown", str(tmp_path / "b.md"), "--plot", str(tmp_path / "b.png")],
                          capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    data = json.loads(out.read_text())
    assert [(r["backend"], r["mode"]) for r in data["results"]] == [("onnx", "chain"), ("onnx", "pieces"),
                                                                    ("torch", "pieces")]
    for r in data["results"]:
        want = ({"features+chain"} if r["mode"] == "chain" else  # OpenVINO: one graph, images to depth
                {"features", "stage1", "samplenet2", "stage2", "samplenet3", "stage3", "samplenet4", "stage4"})
        assert set(r["seconds"]) == want | {"total"}
        assert r["seconds"]["total"]["median"] > 0 and r["peak_rss_mb"] > 50
    assert len({r["peak_rss_mb"] for r in data["results"]}) == 3  # separate processes
    # bf16 only where OpenVINO runs it natively (elsewhere it would quietly measure fp32 again)
    assert set(data["matmul_gflops"]) == ({"fp32", "bf16"} if cpu_runs_bf16() else {"fp32"})
    assert all(v > 1 for v in data["matmul_gflops"].values())
    assert data["conv_gflops"]["128x192x3"]["stage4"] > 0
    md = (tmp_path / "b.md").read_text()
    assert "CasMVSNet (paper)" in md and "| torch |" in md and "GFLOP/s" in md
    assert "random-init" in to_markdown(data["results"], "x")
    assert (tmp_path / "b.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_conv_flops_scale_exactly_with_pixels(random_checkpoint):
    from supermvs_export.checkpoint import load_model
    from supermvs_export.profile import conv_gflops, count_flops

    model = load_model(random_checkpoint)[0]
    direct = count_flops(model, 192, 320, 3)["pieces"]
    scaled = conv_gflops(model, 192, 320, 3)
    for piece, v in direct.items():
        assert abs(scaled[piece] - v["gflops"]) <= 1e-9 * max(1.0, v["gflops"]), piece

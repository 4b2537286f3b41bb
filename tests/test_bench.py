import json
import subprocess
import sys

import pytest

from supermvs_deploy.bench import PRESETS, parse_configs, to_markdown
from supermvs_deploy.errors import OptionsError


def test_presets_and_sizes():
    assert parse_configs("dtu", None, None) == [(1152, 1600, 5)]
    assert parse_configs("views", None, None) == [(1152, 1600, n) for n in (5, 6, 7)]
    assert parse_configs(None, (256, 320), 3) == [(256, 320, 3)]
    assert [c[:2] for c in PRESETS["scaling"]][0] == (256, 320)
    with pytest.raises(OptionsError, match="multiple of 64"):
        parse_configs(None, (250, 320), 3)


def test_bench_writes_runtime_and_memory_per_backend(exported, tmp_path):
    out = tmp_path / "b.json"
    proc = subprocess.run([sys.executable, "-m", "supermvs_cli.main", "bench", "--size", "128x192", "--views", "3",
                           "--backends", "onnx,torch", "--model", str(exported), "--repeat", "1", "--json", str(out),
                           "--markdown", str(tmp_path / "b.md")], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    data = json.loads(out.read_text())
    assert [r["backend"] for r in data["results"]] == ["onnx", "torch"]
    for r in data["results"]:
        assert set(r["seconds"]) == {"features", "stage1", "samplenet2", "stage2", "samplenet3", "stage3",
                                     "samplenet4", "stage4", "total"}
        assert r["seconds"]["total"]["median"] > 0 and r["peak_rss_mb"] > 50
    assert data["results"][0]["peak_rss_mb"] != data["results"][1]["peak_rss_mb"]  # separate processes
    md = (tmp_path / "b.md").read_text()
    assert "CasMVSNet (paper)" in md and "| torch |" in md
    assert "random-init" in to_markdown(data["results"], "x")

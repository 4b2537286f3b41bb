import subprocess
import sys

from click.testing import CliRunner

from supermvs_cli.main import cli


def test_synth_command(tmp_path):
    res = CliRunner().invoke(cli, ["synth", "--out", str(tmp_path / "s"), "--views", "3", "--size", "32x48",
                                   "--seed", "2", "--gt-spacing", "4"])
    assert res.exit_code == 0, res.output
    assert (tmp_path / "s" / "pair.txt").is_file() and len(list((tmp_path / "s" / "depth_gt").iterdir())) == 3


def test_bad_option_is_one_line(tmp_path):
    proc = subprocess.run([sys.executable, "-m", "supermvs_cli.main", "synth", "--out", str(tmp_path / "s"),
                           "--views", "1"], capture_output=True, text=True)
    assert proc.returncode != 0
    assert proc.stderr.strip().count("\n") == 0 and "views" in proc.stderr and "Traceback" not in proc.stderr
    assert not (tmp_path / "s").exists()


def test_checkpoints_export_once_into_a_cache_keyed_by_the_exporter(random_checkpoint, tmp_path, monkeypatch):
    import supermvs_cli.models as models

    monkeypatch.setenv("SUPERMVS_CACHE", str(tmp_path))
    logs = []
    first = models.export_cached(random_checkpoint, "native", log=logs.append)
    assert (first / "manifest.json").is_file()
    assert models.export_cached(random_checkpoint, "native", log=logs.append) == first
    assert len([m for m in logs if m.startswith("exporting")]) == 1
    monkeypatch.setattr(models, "exporter_digest", lambda: "changed0")  # a new exporter: exported again
    second = models.export_cached(random_checkpoint, "native", log=logs.append)
    assert second != first and (second / "manifest.json").is_file()
    assert len([m for m in logs if m.startswith("exporting")]) == 2

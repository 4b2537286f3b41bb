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

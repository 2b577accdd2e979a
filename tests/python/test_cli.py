"""The `nico` command: version, help, strict JSON output, run records, --config files and nico rerun."""

import subprocess
import sys
from pathlib import Path

import nico
from cli_output import json_line
from nico.core import strict_json

NICO = str(Path(sys.executable).parent / "nico")


def run(*args, timeout: float = 120):
    return subprocess.run([NICO, *args], capture_output=True, text=True, timeout=timeout)


def test_version_matches_the_package_and_the_core():
    from nico import _core

    out = run("--version")
    assert out.returncode == 0
    assert out.stdout.strip() == f"nico {nico.__version__}"
    assert _core.__version__ == nico.__version__


def test_help_lists_the_commands():
    out = run("--help")
    assert out.returncode == 0
    for command in ("check", "lcm-check", "calibrate", "calibrate-cameras"):
        assert command in out.stdout


def test_unknown_command_fails_clearly():
    out = run("no-such-command")
    assert out.returncode != 0
    assert "no-such-command" in out.stderr


def test_scene_path_names_the_scenes_there_are():
    import pytest

    with pytest.raises(FileNotFoundError, match="reach"):
        nico.scene_path("no_such_scene")


def test_every_quick_command_prints_strict_json_and_records_its_run(tmp_path):
    """The commands no other test drives with --json: their last line parses strictly (null, never NaN), and
    each run folder holds the command's whole configuration and its metrics."""
    small = ["--samples", "60", "--perception", "analytic"]
    commands = {
        "babble": ["babble", "--samples", "8", "--perception", "analytic"],
        "reach": ["reach", *small, "--no-neck", "--targets", "3", "--pointing-targets", "2"],
        "point": ["point", *small, "--targets", "2"],
        "attention": ["attention", "--seeds", "1", "--image-poses", "0"],
    }
    for name, args in commands.items():
        out = run(*args, "--out", str(tmp_path / name), "--json", timeout=300)
        assert out.returncode == 0, (name, out.stderr[-2000:])
        metrics = json_line(out.stdout)
        assert metrics["output"] == str(tmp_path / name)
        recorded = strict_json.loads((tmp_path / name / "config.json").read_text())
        assert recorded["command"] == name
        assert strict_json.loads((tmp_path / name / "metrics.json").read_text())
    out = run("check", "--json", timeout=300)
    assert json_line(out.stdout)["ok"] is True


def test_a_toml_config_is_overridden_by_the_options_given(tmp_path):
    (tmp_path / "babble.toml").write_text('samples = 6\nperception = "analytic"\nseed = 4\n')
    out = run(
        "babble", "--config", str(tmp_path / "babble.toml"), "--seed", "5", "--out", str(tmp_path / "b")
    )
    assert out.returncode == 0, out.stderr
    config = strict_json.loads((tmp_path / "b" / "config.json").read_text())["config"]
    assert (config["samples"], config["perception"], config["seed"]) == (6, "analytic", 5)
    assert config["width"] == 320  # neither in the file nor given: the dataclass default


def test_a_bad_config_file_is_a_clear_error(tmp_path):
    (tmp_path / "bad.toml").write_text('samples = "many"\nbogus = 1\n')
    out = run("babble", "--config", str(tmp_path / "bad.toml"))
    assert out.returncode == 2 and "unknown setting bogus" in out.stderr
    (tmp_path / "bad.toml").write_text('samples = "many"\n')
    out = run("babble", "--config", str(tmp_path / "bad.toml"))
    assert out.returncode == 2 and "samples" in out.stderr and "integer" in out.stderr
    (tmp_path / "bad.toml").write_text("samples = [\n")
    assert run("babble", "--config", str(tmp_path / "bad.toml")).returncode == 2


def test_an_unknown_ball_method_is_a_clear_error(tmp_path):
    for command in ("babble", "reach", "point", "develop"):
        out = run(command, "--ball-method", "hough", "--out", str(tmp_path / command))
        assert out.returncode == 2, (command, out.stderr[-2000:])
        assert "centroid" in out.stderr and "outline" in out.stderr and "hough" in out.stderr, command


def test_rerun_reproduces_a_quick_run_and_reports_a_changed_one(tmp_path):
    first = tmp_path / "first"
    assert run("babble", "--samples", "8", "--perception", "analytic", "--out", str(first)).returncode == 0
    out = run("rerun", str(first), "--out", str(tmp_path / "again"), "--json")
    assert out.returncode == 0, out.stderr
    result = json_line(out.stdout)
    assert result["reproduced"] and result["differences"] == []
    # a run whose recorded metrics do not follow from its configuration is caught
    metrics = strict_json.loads((first / "metrics.json").read_text())
    strict_json.write(metrics | {"samples": 9}, first / "metrics.json")
    out = run("rerun", str(first), "--out", str(tmp_path / "third"), "--json")
    assert out.returncode == 1 and json_line(out.stdout)["differences"] == ["samples: 9 -> 8"]
    assert run("rerun", str(tmp_path / "no-such-run")).returncode == 2

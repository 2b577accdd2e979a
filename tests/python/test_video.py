"""The clips of --video: a clip only observes the robot, so every number is the same with and without it, and
each clip decodes to the frames its videos.json lists. (nico develop's clips in the browser: test_develop.)"""

import dataclasses
import json
import subprocess

import imageio_ffmpeg
import numpy as np
import pytest
from cli_output import nico_command
from nico.experiments import videos
from nico.robot.video import FPS
from nico.skills.babbling import BabbleConfig, Babbler, simulated_robot


def decoded_frames(path) -> int:
    frames, _ = imageio_ffmpeg.count_frames_and_secs(str(path))
    return frames


def test_filming_babbling_changes_none_of_its_samples(tmp_path):
    config = BabbleConfig(
        samples=6, seed=3
    )  # rendered perception: the clip renders beside the robot's cameras
    plain = Babbler(config).run()
    robot = simulated_robot(config)
    babbler = Babbler(config, robot)
    with videos.Videos(tmp_path).clip("babbling", robot) as clip:
        filmed = babbler.run()
    assert robot.tick_hooks == []  # the clip let go of the robot
    for field in dataclasses.fields(plain):
        a, b = getattr(plain, field.name), getattr(filmed, field.name)
        if isinstance(a, np.ndarray):
            np.testing.assert_array_equal(a, b, err_msg=field.name)
        else:
            assert a == b, field.name
    [listed] = videos.read_manifest(tmp_path)
    assert listed.file == "babbling.mp4" and listed.caption == videos.CLIPS["babbling"][1]
    assert 10 < clip.frames == listed.frames == decoded_frames(tmp_path / "babbling.mp4")
    assert listed.seconds == pytest.approx(clip.frames / FPS)


def point(*args: str, cwd) -> dict:
    out = subprocess.run(nico_command("point", *args), capture_output=True, text=True, cwd=cwd, timeout=600)
    assert out.returncode == 0, out.stderr[-2000:]
    return json.loads((cwd / "run" / "metrics.json").read_text())


def test_nico_point_measures_the_same_with_and_without_video(tmp_path):
    small = ("--samples", "60", "--perception", "analytic", "--targets", "2", "--out")
    (tmp_path / "plain").mkdir()
    (tmp_path / "filmed").mkdir()
    plain = point(*small, "run", cwd=tmp_path / "plain")
    filmed = point(*small, "run", "--video", cwd=tmp_path / "filmed")
    assert plain.pop("wall_s") > 0 and filmed.pop("wall_s") > 0  # the only number that may differ
    assert plain == filmed
    assert not (tmp_path / "plain" / "run" / videos.MANIFEST).exists()
    [listed] = videos.read_manifest(tmp_path / "filmed" / "run")
    assert listed.file == "pointing.mp4"
    assert 20 < listed.frames == decoded_frames(tmp_path / "filmed" / "run" / "pointing.mp4")

"""`nico view`: without a display it says so, suggests a video and fails; what the viewer would show is the
core simulator's state."""

import numpy as np
import pytest
from nico import scene_path
from nico.body.kinematics import HAND_SITE
from nico.cli.app import app
from nico.skills.babbling import BabbleConfig, ready_robot
from nico.tools import engines, live_view
from typer.testing import CliRunner


@pytest.mark.parametrize("display", [None, ":no-such-display"])
def test_without_a_display_nico_view_says_so_suggests_a_video_and_fails(monkeypatch, display):
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    if display is None:
        monkeypatch.delenv("DISPLAY", raising=False)
    else:
        monkeypatch.setenv("DISPLAY", display)
    result = CliRunner().invoke(app, ["view", "--seconds", "1"])
    assert result.exit_code == 1
    assert "no display" in result.output if display is None else "cannot open a window" in result.output
    assert "--video" in result.output


def test_the_viewers_copy_places_the_hand_and_the_target_where_the_core_has_them():
    robot = ready_robot(BabbleConfig(seed=1))
    model, data = engines.load_pypi(scene_path("reach"))
    mirror = live_view.Mirror(robot, model, data)
    robot.sim.scene.set_position("target", np.array([0.3, -0.1, 0.9]))
    hands = []

    def compare():
        mirror()
        hands.append((data.site(HAND_SITE).xpos.copy(), np.asarray(robot.sim.truth.site_position(HAND_SITE))))

    postures = live_view.babble(robot, compare, lambda: True, seed=1, seconds=1.5)
    assert postures >= 1 and len(hands) >= 10
    assert max(np.linalg.norm(a - b) for a, b in hands) < 1e-9
    assert np.ptp([b for _, b in hands], axis=0).max() > 0.01  # the hand moved
    assert np.allclose(data.body("target").xpos, [0.3, -0.1, 0.9])

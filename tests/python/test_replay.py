"""A run's LCM log replays: a lock-step run (the simulated robot in process, nico-reach --lockstep as a
process, over udpm in a private network namespace) is recorded, and `nico replay` plays it with Debian's
lcm-logplayer into a fresh nico-reach, which sends the recorded commands again, one for one. So does a
recording of RobotReacher's reaches, whose reach node runs in process on the robot's bus."""

import shlex
from pathlib import Path

import numpy as np
import pytest
from lcm_processes import BIN, in_namespace, last_json, needs_namespace, run_probe, train_arm_model
from nico import Rbfn
from nico.body.kinematics import ArmKinematics
from nico.core import vision
from nico.robot import transport
from nico.skills.babbling import BabbleConfig, ready_robot
from nico.skills.reach_args import nico_reach_args
from nico.skills.reaching import itga_protocols as reaching
from nico.skills.robot_reacher import RobotReacher, target_positions
from nico.tools.replay import PLAYER, recorded_commands

pytestmark = [
    needs_namespace,
    pytest.mark.skipif(not Path(PLAYER).is_file(), reason="Debian's lcm-logplayer is not installed"),
]


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("replay")
    model = train_arm_model(ArmKinematics(), tmp / "arm.rbfn")
    return run_probe("replay_probe.py", tmp, model, timeout=180), model, tmp


def nico_replay(log: str, reach_args: str, out: Path):
    script = f"exec '{BIN / 'nico'}' replay '{log}' --reach-args \"{reach_args}\" --json --out '{out}'\n"
    return in_namespace(script, timeout=120)


def test_lcm_logplayer_replays_a_recorded_run_into_nico_reach_with_the_recorded_commands(run):
    recorded, model, tmp = run
    assert recorded["commands"] > 5 and recorded["live"]["stale_messages"] == 0  # the reach moved
    result = nico_replay(recorded["log"], f"--model {model}", tmp / "same")
    assert result.returncode == 0, result.stdout + result.stderr
    replayed = last_json(result.stdout)
    assert replayed["identical"] and replayed["max_difference_rad"] == 0.0
    assert replayed["commands_replayed"] == replayed["commands_recorded"] == recorded["commands"]


def test_a_replay_with_other_options_is_told_apart(run):
    recorded, model, tmp = run
    result = nico_replay(recorded["log"], f"--model {model} --step-size 4", tmp / "other")
    assert result.returncode == 1, result.stdout + result.stderr
    replayed = last_json(result.stdout)
    assert (
        not replayed["identical"] and replayed["first_difference"] == 0 and replayed["max_difference_rad"] > 0
    )


@pytest.fixture(scope="module")
def reaches(tmp_path_factory):
    """Three reaches of a RobotReacher on a lock-step robot, the second after a head turn, recorded from the
    robot's power-on; the log, nico-reach's options for them, and their results."""
    tmp = tmp_path_factory.mktemp("reaches")
    model = train_arm_model(ArmKinematics(), tmp / "arm.rbfn")
    arm = ArmKinematics()
    rig = vision.peripheral_rig_from_model(320, 240)
    _, postures = reaching.visible_targets(arm, rig, 3, np.random.default_rng(5), border_margin_px=30.0)
    log = tmp / "reaches.lcmlog"
    with transport.recording(log):
        reacher = RobotReacher(ready_robot(BabbleConfig(perception="analytic")), Rbfn.load(str(model)))
        targets, turns = target_positions(arm, postures), [None, {"neck_pan": -8.0}, None]
        results = [reacher.reach(t, turn) for t, turn in zip(targets, turns, strict=True)]
    return log, shlex.join(nico_reach_args(reacher, str(model))), results, tmp


def test_a_recording_of_robot_reacher_reaches_replays_into_nico_reach_with_their_commands(reaches):
    log, reach_args, results, tmp = reaches
    assert all(r["seen"] and r["state"] == "CONVERGED" for r in results)
    assert results[1]["head_rotation_deg"] > 5.0  # the gyro's samples of the head turn reached the node
    result = nico_replay(str(log), reach_args, tmp / "replayed")
    assert result.returncode == 0, result.stdout + result.stderr
    replayed = last_json(result.stdout)
    assert replayed["identical"] and replayed["max_difference_rad"] == 0.0
    assert replayed["commands_replayed"] == replayed["commands_recorded"] == len(recorded_commands(log)) > 10

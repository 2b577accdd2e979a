"""A run's LCM log replays: a lock-step run (the simulated robot in process, nico-reach --lockstep as a
process, over udpm in a private network namespace) is recorded, and `nico replay` plays it with Debian's
lcm-logplayer into a fresh nico-reach, which sends the recorded commands again, one for one."""

from pathlib import Path

import pytest
from lcm_processes import BIN, in_namespace, last_json, needs_namespace, run_probe, train_arm_model
from nico.body.kinematics import ArmKinematics
from nico.tools.replay import PLAYER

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

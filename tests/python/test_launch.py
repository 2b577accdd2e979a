"""`nico launch`: nico-sim and nico-reach as processes over real LCM in a private network namespace, watched.
A node that dies ends the launch naming it; Ctrl-C stops every node cleanly; none is left behind, even when
the launcher itself is killed."""

import json
from pathlib import Path

import pytest
from lcm_processes import BIN, URL, in_namespace, needs_namespace, train_arm_model
from nico.body.kinematics import ArmKinematics
from nico.robot.launcher import NodeSpec

NICO = BIN / "nico"
pytestmark = needs_namespace


@pytest.fixture(scope="module")
def model(tmp_path_factory):
    return train_arm_model(ArmKinematics(), tmp_path_factory.mktemp("launch") / "arm.rbfn")


def node_pattern(binary: str, first_argument: str) -> str:
    """pgrep's pattern for the node's own command line, not the script's that names it."""
    return f"^{BIN / binary} {first_argument}"


def launch_script(out: Path, model: Path, marker: int, then: str) -> str:
    """Starts the launch in the background, waits until both nodes run, runs ``then``, reports."""
    sim, reach = node_pattern("nico-sim", f"--seed {marker}"), node_pattern("nico-reach", f"--model {model}")
    return f"""set +e
'{NICO}' launch --out '{out}' --lcm-url '{URL}' --json \\
  sim="{BIN / "nico-sim"} --seed {marker} --quiet" reach="{BIN / "nico-reach"} --model {model} --quiet" \\
  > '{out}.json' 2> '{out}.err' &
LAUNCHER=$!
for i in $(seq 100); do pgrep -f '{reach}' > /dev/null && break; sleep 0.1; done
sleep 1.5
{then}
wait $LAUNCHER; echo "launcher=$?"
sleep 0.5
if pgrep -f '{sim}|{reach}' > /dev/null; then echo "left=yes"; else echo "left=no"; fi
"""


def outcome(out: Path) -> dict:
    return json.loads(Path(f"{out}.json").read_text().strip().splitlines()[-1])


def test_a_node_that_dies_ends_the_launch_naming_it_and_leaves_no_process(model, tmp_path):
    out = tmp_path / "killed"
    kill = f"pkill -9 -f '{node_pattern('nico-reach', f'--model {model}')}'"
    result = in_namespace(launch_script(out, model, 770011, kill))
    assert "launcher=1" in result.stdout and "left=no" in result.stdout, result.stdout + result.stderr
    ended = outcome(out)
    assert ended["died"] and ended["node"] == "reach" and ended["exit_codes"] == {"sim": 0, "reach": -9}
    assert "node 'reach' killed by SIGKILL" in Path(f"{out}.err").read_text()


def test_ctrl_c_stops_every_node_cleanly(model, tmp_path):
    out = tmp_path / "interrupted"
    result = in_namespace(launch_script(out, model, 770012, "kill -INT $LAUNCHER"))
    assert "launcher=130" in result.stdout and "left=no" in result.stdout, result.stdout + result.stderr
    ended = outcome(out)
    assert ended["ended_by"] == "SIGINT" and ended["exit_codes"] == {"sim": 0, "reach": 0}


def test_a_killed_launcher_takes_its_nodes_with_it(model, tmp_path):
    out = tmp_path / "launcher_killed"
    result = in_namespace(launch_script(out, model, 770013, "kill -9 $LAUNCHER"))
    assert "launcher=137" in result.stdout and "left=no" in result.stdout, result.stdout + result.stderr


def test_a_node_is_name_equals_command():
    assert NodeSpec.parse("sim=nico-sim --speed 2") == NodeSpec("sim", ("nico-sim", "--speed", "2"))
    for bad in ("nico-sim", "=nico-sim", "sim="):
        with pytest.raises(ValueError, match="NAME=COMMAND"):
            NodeSpec.parse(bad)

"""The robot's stages give the same results lock-step in one process and with their nodes as processes over
real LCM on a real-time clock (private network namespace): the reach stage with nico-sim and nico-reach,
target by target; the point stage's points; a joint-attention session with nico-sim and the head-pose node,
episode by episode and answer by answer. A node that dies ends the run, named, with no process left behind."""

import numpy as np
import pytest
from lcm_processes import needs_namespace, run_probe, train_arm_model
from nico.body.kinematics import ArmKinematics

TARGETS = EPISODES = 20
#: nico-sim's --speed: twice real time leaves every tick 50 ms for its messages (a 640×480 pair's render
#: stops the clock)
SPEED = 2.0


def options(argv: list[str]) -> dict[str, str | None]:
    """A command line's options: each --name with the value after it (None for a flag)."""
    out, name = {}, None
    for arg in argv:
        if arg.startswith("--"):
            out[arg], name = None, arg
        elif name is not None:
            out[name], name = arg, None
    return out


@pytest.fixture(scope="module")
def model_file(tmp_path_factory):
    return train_arm_model(ArmKinematics(), tmp_path_factory.mktemp("parity") / "arm.rbfn")


@needs_namespace
def test_twenty_reaches_as_processes_land_within_half_a_millimetre_of_the_lock_step_ones(
    tmp_path, model_file
):
    result = run_probe("processes_probe.py", tmp_path, model_file, "reach", TARGETS, SPEED, timeout=400)
    here, there = result["in_process"], result["results"]
    # nico-reach ran the in-process reacher's controller; the eyes' geometry in the head, from the encoders'
    # angles there and from the simulator's here, agrees to their quantisation
    ran, asked = options(result["commands"]["reach"][1:]), options(result["reach_args"])
    eyes = [np.array(o.pop("--eye-in-imu").split(","), float) for o in (ran, asked)]
    np.testing.assert_allclose(eyes[0], eyes[1], atol=1e-3)
    assert {k: v for k, v in ran.items() if k in asked} == asked
    assert len(here) == len(there) == TARGETS and all(r["seen"] for r in here + there)
    errors = np.array([[a["error_mm"], b["error_mm"]] for a, b in zip(here, there, strict=True)])
    assert np.all(np.abs(errors[:, 0] - errors[:, 1]) <= 0.5), errors
    assert np.median(errors[:, 0]) < 2.0  # real reaches, not two runs failing alike
    sim, reach = result["nodes"]["sim"], result["nodes"]["reach"]
    # every command nico-reach sent, nico-sim obeyed; every pair asked for was rendered; nothing rejected
    assert reach["commands"] == sim["joint_commands"] > 0
    assert sim["image_requests"] > 2 * TARGETS and sim["rejected_image_requests"] == 0
    assert sim["invalid"] == sim["stale"] == reach["stale_messages"] == reach["invalid"] == 0
    assert result["exit_codes"] == {"sim": 0, "reach": 0} and result["left"] == []


@needs_namespace
def test_points_as_processes_end_along_the_lock_step_ones(tmp_path, model_file):
    result = run_probe("processes_probe.py", tmp_path, model_file, "point", 3, SPEED, timeout=300)
    here, there = result["in_process"], result
    assert here["targets"] == there["targets"] == 3
    np.testing.assert_allclose(there["angles_deg"], here["angles_deg"], atol=0.1)
    assert max(here["angles_deg"]) < 10.0  # pointing, not two runs failing alike
    assert result["nodes"]["reach"]["commands"] == result["nodes"]["sim"]["joint_commands"] > 0
    assert result["exit_codes"] == {"sim": 0, "reach": 0} and result["left"] == []


@needs_namespace
def test_a_joint_attention_session_as_processes_learns_and_answers_as_the_lock_step_one(tmp_path, model_file):
    result = run_probe("processes_probe.py", tmp_path, model_file, "attend", EPISODES, SPEED, timeout=600)
    here, there = result["in_process"], result
    assert len(here["episodes"]) + len(here["trials"]) == EPISODES
    # the same objects pointed at and looked at; frame by frame the head poses received at the same times,
    # alike to within the estimator's own error (0.4 deg mean at 320x240). On an idle machine they are the
    # same; with both cores busy besides, they differed by up to 0.3 deg: a command that lands a tick late
    # moves the camera a little.
    for a, b in zip(here["episodes"], there["episodes"], strict=True):
        assert a[:2] == b[:2]
        np.testing.assert_allclose(b[2], a[2], atol=1e-6)
        cosines = np.clip(np.sum(np.array(a[3]) * np.array(b[3]), axis=1), -1.0, 1.0)
        assert np.degrees(np.arccos(cosines)).max() < 0.5
    # the same objects recognised, and indicated by the answering points
    assert here["trials"] == there["trials"]
    for key in ("recognition_rate", "frames", "pointing_indicated_fraction", "objects_seen"):
        assert here["metrics"][key] == there["metrics"][key], key
    assert there["metrics"]["frames"] > 30 * EPISODES and there["metrics"]["head_pose_found_fraction"] == 1.0
    node = result["nodes"]["head_pose"]
    assert node["frames"] == there["metrics"]["frames"] and node["rejected"] == 0
    sim = result["nodes"]["sim"]
    assert sim["rejected_image_requests"] == sim["invalid"] == sim["stale"] == 0
    assert result["exit_codes"] == {"sim": 0, "head_pose": 0} and result["left"] == []


@needs_namespace
def test_a_node_that_dies_ends_the_run_naming_it_and_stops_the_others(tmp_path, model_file):
    result = run_probe("processes_probe.py", tmp_path, model_file, "kill", 3, SPEED, timeout=120)
    assert result["died"] is not None and "node 'reach' killed by SIGKILL" in result["died"], result
    assert result["left"] == []


@needs_namespace
def test_ctrl_c_stops_every_node_of_the_run(tmp_path, model_file):
    result = run_probe("processes_probe.py", tmp_path, model_file, "interrupt", 3, SPEED, timeout=120)
    assert result["interrupted"] and result["nodes"] == 2, result  # nico-sim and nico-reach ran
    assert result["alive"] == [] and result["left"] == []

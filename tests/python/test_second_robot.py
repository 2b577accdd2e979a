"""Nico's development on another robot, from its description alone: the Preschooler (models/preschooler),
whose joints, neck, wrist, cameras and proportions are not Nico's."""

import json
import shutil
import subprocess

import numpy as np
import pytest
from cli_output import json_line, nico_command
from nico._core import sim
from nico.core import robot_description
from nico.core.paths import models_dir
from nico.experiments.develop import ANY_ROBOT_STAGES
from nico.skills.babbling import BabbleDataset

PRESCHOOLER = models_dir() / "preschooler" / "robot.toml"


def nico(*args, cwd):
    return subprocess.run(nico_command(*args), capture_output=True, text=True, cwd=cwd)


def straight_arm_mm(body) -> float:
    """Shoulder centre to hand ball with every arm joint at zero [mm]."""
    world = sim.World(body.scene("reach"))
    q = world.joint_positions.copy()
    q[[world.joint_index(n) for n in body.arm_joints]] = 0.0
    world.joint_positions = q
    world.forward_kinematics()
    return 1000.0 * float(
        np.linalg.norm(world.site_position(body.hand_site) - world.site_position(body.shoulder_site))
    )


def test_its_description_names_none_of_nicos_parts():
    body = robot_description.load(str(PRESCHOOLER))
    assert body.name == "Preschooler"
    assert not set(body.named_joints()) & set(robot_description.NICO.named_joints())
    assert {body.hand_site, body.left_camera, body.gyro_sensor}.isdisjoint(
        {
            robot_description.NICO.hand_site,
            robot_description.NICO.left_camera,
            robot_description.NICO.gyro_sensor,
        }
    )
    simulated = sim.Simulator(body.scene("reach"))
    assert set(simulated.motors.joint_names) == set(body.named_joints())
    assert straight_arm_mm(body) > 1.3 * straight_arm_mm(robot_description.NICO)


def test_a_description_its_model_contradicts_is_refused_naming_what_is_missing(tmp_path):
    folder = tmp_path / "preschooler"
    shutil.copytree(PRESCHOOLER.parent, folder)
    shutil.copytree(models_dir() / "props", tmp_path / "props")
    text = (folder / "robot.toml").read_text()
    (folder / "robot.toml").write_text(
        text.replace('"wrist_deviate"]', '"wrist_twist"]').replace('"cam_right"', '"cam_middle"')
    )
    with pytest.raises(
        robot_description.DescriptionError, match="(?s)joint 'wrist_twist'.*camera 'cam_middle'"
    ):
        robot_description.load(str(folder / "robot.toml"))
    out = nico("develop", "--robot", str(folder / "robot.toml"), "--stages", "calibrate", cwd=tmp_path)
    assert out.returncode == 2 and "wrist_twist" in out.stderr, out.stderr[-1500:]
    out = nico("develop", "--robot", str(tmp_path / "none.toml"), cwd=tmp_path)
    assert out.returncode == 2 and "no such file" in out.stderr, out.stderr[-1500:]


def test_nicos_later_stages_are_refused_for_another_robot(tmp_path):
    out = nico("develop", "--robot", str(PRESCHOOLER), cwd=tmp_path)
    assert out.returncode == 2 and "run on Nico only" in out.stderr, out.stderr[-1500:]


def test_the_development_calibrates_babbles_learns_and_reaches_on_it(tmp_path):
    body = robot_description.load(str(PRESCHOOLER))
    folder = tmp_path / "run"
    stages = ",".join(ANY_ROBOT_STAGES)
    out = nico(
        "develop",
        "--robot",
        str(PRESCHOOLER),
        "--stages",
        stages,
        "--quick",
        "--no-video",
        "--out",
        str(folder),
        "--json",
        cwd=tmp_path,
    )
    assert out.returncode == 0, out.stderr[-2000:]
    stages = json_line(out.stdout)["stages"]
    assert set(stages) == set(ANY_ROBOT_STAGES)
    assert stages["calibrate"]["joints"] == len(body.named_joints())
    assert stages["calibrate"]["max_angle_error_counts"] < 2.0
    assert stages["cameras"]["reprojection_px"] < 0.5
    meta = json.loads((folder / "config.json").read_text())
    assert meta["used"]["robot"] == str(PRESCHOOLER)
    # its babbling moved its own arm: the forward model maps the Preschooler's joints
    dataset = BabbleDataset.load(folder / "babble" / "dataset.npz")
    assert dataset.theta_deg.shape == (150, len(body.arm_joints))
    assert dataset.config["arm_joints"] == list(body.arm_joints)
    # with the hand seen, the robot reaches within 1 % of its arm's length
    assert stages["reach"]["robot_reach_mean_error_mm"] < 0.01 * straight_arm_mm(body)

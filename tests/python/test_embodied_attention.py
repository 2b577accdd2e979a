"""Joint attention on the simulated robot (nico.skills.attention.embodied): motors, rendered objects and
faces."""

from __future__ import annotations

import json

import lcm
import numpy as np
import pytest
from caregivers import head_pointer
from cli_output import json_line
from nico.robot import transport
from nico.skills.attention import embodied as ea
from nico.skills.attention.caregiver import OBJECTS_MM, REFERENCE_POSE, SUBJECTS, Caregiver


@pytest.fixture(scope="module")
def model(tmp_path_factory):
    from nico.skills.babbling import BabbleConfig, Babbler
    from nico.skills.reaching import itga_protocols as reaching

    data = Babbler(BabbleConfig(samples=300, perception="analytic", seed=4)).run()
    path = tmp_path_factory.mktemp("attend") / "model.rbfn"
    reaching.train_forward_model(data.theta_deg, data.x_mm).net.save(str(path))
    return path


@pytest.fixture(scope="module")
def run(model):
    from nico.core.learning import Rbfn

    steps = []
    result = ea.session(Rbfn.load(str(model)), ["dan"], 8, 3, seed=2, progress=lambda *s: steps.append(s))
    return result, steps


def test_the_robot_locates_every_object_with_its_own_eyes_and_neck_model(model):
    from nico.core.learning import Rbfn

    robot = ea.EmbodiedRobot(Rbfn.load(str(model)))
    robot.look(ea.head_posture("look_table"), 1.5)
    seen = robot.locate_objects()
    assert sorted(seen) == sorted(OBJECTS_MM)
    errors = [np.linalg.norm(seen[n] - OBJECTS_MM[n]) for n in seen]
    # 35 mm cubes at 0.3-0.7 m, 640x480: the depth of a far cube is worth ~18 mm per pixel of disparity.
    assert max(errors) < 40.0


def test_the_robot_points_at_every_object_turning_its_trunk_and_keeps_its_caregiver_in_view(model):
    """The right arm cannot point far left alone: the trunk turns, the neck turns back. The point indicates
    the object meant; the foveal camera ends looking where it did (the frames of the movement, rendered at
    completion, see what a live render would), and the estimate stays as good as the estimator is."""
    from nico.core.learning import Rbfn
    from nico.skills.attention.head_pose import CAMERA, angle_deg

    robot = ea.EmbodiedRobot(Rbfn.load(str(model)))
    robot.look(ea.head_posture("look_table"), 1.5)
    seen = robot.locate_objects()
    robot.look(ea.head_posture("home"), 1.0)
    robot.camera.set_head(np.array([0.2, 0.1, -1.0]))
    before = np.asarray(robot.robot.sim.world.camera_pose(CAMERA))[:3, :3]
    turns = {}
    for name in OBJECTS_MM:
        record = robot.point(name, seen[name])
        turns[name] = record.waist_deg
        assert record.indicated == name, record  # the caregiver follows the arm to the object meant
        after = np.asarray(robot.robot.sim.world.camera_pose(CAMERA))[:3, :3]
        turn = np.degrees(np.arccos(np.clip((np.trace(before.T @ after) - 1) / 2, -1, 1)))
        assert turn < 0.5, name
        pose = robot.camera.estimate()
        # Seen from the turned trunk's viewpoint (a few cm aside) the estimate is off by about 1 deg.
        assert pose.found and angle_deg(np.asarray(pose.direction), robot.camera.true_direction()) < 2.0
        robot.retract()
    assert turns["RR"] > 15.0  # the far left one needs the trunk


def test_without_the_trunk_the_right_arm_cannot_point_at_the_far_left_object(model):
    from nico.core.learning import Rbfn

    robot = ea.EmbodiedRobot(Rbfn.load(str(model)), config=ea.EmbodiedConfig(trunk_turn=False))
    robot.look(ea.head_posture("look_table"), 1.5)
    record = robot.point("RR", robot.locate_objects()["RR"])
    assert record.waist_deg == 0.0 and record.angle_deg > 8.0


def test_a_session_learns_from_rendered_frames_and_reports_what_it_measured(run):
    result, steps = run
    m = result["metrics"]
    episodes = result["episodes"]
    assert len(episodes) == m["samples"] == 8 and m["trials"] == 3
    assert steps[-1] == ("evaluation", 3, 3) and ("learning", 8, 8) in steps
    # Every frame of the caregiver's head was rendered and estimated: the image estimator's error.
    assert m["frames"] > 8 * 40 and m["head_pose_found_fraction"] == 1.0
    assert (
        m["head_pose_error_deg"] < 1.0
    )  # 0.40 deg mean at 320x240 over random poses (nico.skills.attention.head_pose)
    assert m["objects_seen"] == 6 and m["object_error_mm_mean"] < 30.0
    # The points were made by the motors from the model's plan; most indicate the object meant.
    assert m["pointing_indicated_fraction"] >= 0.8 and 1.0 <= m["point_duration_mean_s"] <= 4.0
    assert 0.0 <= m["recognition_rate"] <= 1.0 and 0.0 <= m["pointed_rate"] <= 1.0
    for e in episodes:
        assert e.subject == "dan" and e.pointed_at in OBJECTS_MM
        dt = np.diff(e.times_s)
        assert np.allclose(dt, 0.1, atol=1e-6)  # one frame per 10 Hz tick, on the received completion's clock
        assert np.min(np.abs(e.times_s)) < 1e-6
        assert np.all(np.isfinite(e.head)) and np.allclose(np.linalg.norm(e.head, axis=1), 1.0)
    delays = [e.measured_delay_s(20) for e in episodes]
    assert np.isfinite(delays).sum() >= 6 and abs(m["delay_mean_s"] - np.nanmean(delays)) < 1e-9


def test_the_rendered_head_pose_follows_the_caregivers_response(run):
    """The estimated head turns away from the robot and back: its angle from the reference pose peaks where
    the true response does."""
    episodes = run[0]["episodes"]
    for e in episodes:
        away = np.degrees(np.arccos(np.clip(-e.head[:, 2], -1, 1)))
        # the least turn is toward B, whose pitch lies about 12 deg beyond dan's eye-only range: ~9 deg
        assert away.max() > 5.0 and away[-1] < 2.0
        peak = e.times_s[int(np.argmax(away))]
        assert -1.5 < peak < e.times_s[-1]


def _robot_and_caregiver(model) -> tuple[ea.EmbodiedRobot, Caregiver, np.random.Generator]:
    from nico.core.learning import Rbfn

    robot = ea.EmbodiedRobot(Rbfn.load(str(model)), seed=5)
    return robot, Caregiver(SUBJECTS["dan"], 5), np.random.default_rng(5)


def test_the_learner_takes_the_head_poses_and_pointing_events_it_receives_on_the_robots_bus(
    model, monkeypatch
):
    """Every rendered frame's estimate goes out on the robot's own bus as head_pose_t, stamped with the
    robot's clock, and every pointing event as pointing_event_t; the learner's episodes are made of what it
    received: the same as those made of the estimates and the robot's clock taken directly."""
    from nico.robot import pointing_events

    robot, caregiver, rng = _robot_and_caregiver(model)
    assert robot.robot.transport == "lcm-lockstep" and robot.events.bus is robot.robot.bus
    made: list[tuple[int, np.ndarray | None]] = []  # every frame's (stamp, estimate) as the node made it
    completions: list[int] = []  # the robot's clock at each completion
    frame, publish = robot.node.frame, robot.events.publish

    def framed(utime, camera_pose):
        pose = frame(utime, camera_pose)
        made.append((utime, np.asarray(pose.direction) if pose.found else None))
        return pose

    def published(event, *args):
        if event == pointing_events.COMPLETE:
            completions.append(robot.robot.utime)
        publish(event, *args)

    monkeypatch.setattr(robot.node, "frame", framed)
    monkeypatch.setattr(robot.events, "publish", published)
    held = REFERENCE_POSE  # the learner's input while no face has been found yet

    def sent(before: dict[str, int]) -> dict[str, int]:
        after = robot.robot.motors.message_counts
        return {c: after.get(c, 0) - before.get(c, 0) for c in ("NICO_HEAD_POSE", "NICO_POINTING")}

    for _ in range(3):
        made.clear()
        counts = dict(robot.robot.motors.message_counts)
        episode, _ = robot.learning_episode(caregiver, rng)
        # one head pose per frame rendered; the point's start, completion and retraction
        assert sent(counts) == {"NICO_HEAD_POSE": len(made), "NICO_POINTING": 3}
        head = []
        for _, estimate in made:
            held = held if estimate is None else estimate
            head.append(held)
        stamps = np.array([utime for utime, _ in made])
        np.testing.assert_array_equal(episode.times_s, (stamps - completions[-1]) / 1e6)
        np.testing.assert_array_equal(episode.head, head)
    made.clear()
    counts = dict(robot.robot.motors.message_counts)
    robot.test_episode(Caregiver(SUBJECTS["dan"], 6), np.random.default_rng(6))
    assert sent(counts) == {"NICO_HEAD_POSE": len(made), "NICO_POINTING": 0} and made


def test_with_the_direct_transport_the_learner_receives_on_a_bus_in_process_the_same_episodes(model):
    """No robot's bus: the head poses and the pointing events cross an in-process memq:// bus, and the
    episodes are those of the lock-step robot."""

    def episodes() -> tuple[ea.EmbodiedRobot, list]:
        robot, caregiver, rng = _robot_and_caregiver(model)
        return robot, [robot.learning_episode(caregiver, rng)[0] for _ in range(2)]

    with transport.using("direct"):
        robot, direct = episodes()
    assert robot.robot.bus is None and isinstance(robot.events.bus, lcm.LCM)
    for a, b in zip(direct, episodes()[1], strict=True):
        for field in ("times_s", "head", "eyes"):
            np.testing.assert_array_equal(getattr(a, field), getattr(b, field))
        assert (a.pointed_at, a.looked_at, a.true_delay_s) == (b.pointed_at, b.looked_at, b.true_delay_s)


@pytest.mark.slow
def test_the_same_subject_protocol_on_the_robot_learns_a_head_that_points(model, monkeypatch):
    """§6.3.2's same-subject protocol with every frame rendered: 100 samples, 20 trials, with a caregiver
    whose head makes the whole gaze shift and rests past the sampling moment (the robot's pipeline, not the
    population's eye-only ranges): at least the thesis's 95 %."""
    from nico.core.learning import Rbfn

    pointer = head_pointer()
    monkeypatch.setitem(SUBJECTS, "dan", pointer)
    m = ea.session(Rbfn.load(str(model)), ["dan"], 100, 20, seed=0)["metrics"]
    assert m["recognition_rate"] >= 0.95
    assert m["head_pose_error_deg"] <= 3.0
    assert m["collection_sim_minutes"] < 30.0


def test_nico_attend_runs_and_rejects_bad_options(model, tmp_path):
    from nico.cli.app import app
    from typer.testing import CliRunner

    runner = CliRunner()
    out = tmp_path / "attend"
    args = ["attend", "--model", str(model), "--train", "5", "--test", "1", "--out", str(out), "--json"]
    result = runner.invoke(app, args)
    assert result.exit_code == 0, result.output
    metrics = json_line(result.stdout)
    for key in ("recognition_rate", "pointed_rate", "samples", "delay_mean_s", "head_pose_error_deg"):
        assert key in metrics
    assert metrics["samples"] == 5 and metrics["protocol"] == "same"
    assert (out / "metrics.json").is_file() and (out / "head_velocity.png").is_file()
    config = json.loads((out / "config.json").read_text())
    assert config["subjects"] == ["dan"] and config["attention"]["sample_delay_s"] == 2.0
    bad = runner.invoke(app, ["attend", "--model", str(model), "--subject", "zed"])
    assert bad.exit_code != 0 and "--subject must be one of" in bad.output
    corrupt = tmp_path / "corrupt.rbfn"
    corrupt.write_bytes(b"not a model")
    bad = runner.invoke(app, ["attend", "--model", str(corrupt)])
    assert bad.exit_code != 0 and "--model" in bad.output


def test_the_protocols_pick_the_caregivers():
    from nico.cli.attend import _subjects

    names = list(SUBJECTS)
    assert _subjects("same", "eve") == (["eve"], ["eve"])
    assert _subjects("cross", names[-1]) == ([names[-1]], [names[0]])
    assert _subjects("mixed", "dan") == (names, names)


@pytest.fixture(scope="module")
def recordings(model):
    """Two head-pointing caregivers' sessions with the robot, as nico experiment attend records them."""
    from nico.skills.attention import robot_protocols

    with pytest.MonkeyPatch.context() as patch:
        for name in ("dan", "eve"):
            patch.setitem(SUBJECTS, name, head_pointer(name))
        sessions = robot_protocols.Sessions(str(model), ("dan", "eve"), seed=3)
        return [robot_protocols.merge(sessions.learning(i, 15), sessions.evaluation(i, 10)) for i in range(2)]


def test_the_robots_protocols_are_scored_from_its_recordings_on_disjoint_sets(recordings):
    """Same subject: the first 80 % of a caregiver's learning episodes against her first 20 % of evaluation
    episodes; across: all of them against the next caregiver's; mixed: every caregiver's last 20 % against
    the next 20 %. Every sample is a rendered frame's estimate; the head-pointers' gaze is learnt."""
    from nico.skills.attention import protocols as ja
    from nico.skills.attention import robot_protocols

    m, measured = robot_protocols.score(recordings)
    assert m["sizes"] == {"same_subject": [12, 2], "cross_subject": [15, 10], "mixed": [6, 4]}
    a = ja.AttentionConfig()
    for i, r in enumerate(recordings):
        assert r["subject"] == ["dan", "eve"][i] and len(r["episodes"]) == 15 and len(r["looked_at"]) == 10
        # every learning frame was rendered and estimated: the episodes' frames are among the estimates
        assert len(r["face_errors"]) + r["face_missed"] > sum(len(e.times_s) for e in r["episodes"])
        assert set(r["indicates"]) == set(OBJECTS_MM)
        same = ja.fit_learner(r["episodes"][:12], a).answer(r["inputs"][:2])
        assert m["per_subject"][r["subject"]]["same_subject"] == np.mean(np.array(same) == r["looked_at"][:2])
        other = recordings[1 - i]
        cross = ja.fit_learner(r["episodes"], a).answer(other["inputs"])
        rate = np.mean(np.array(cross) == other["looked_at"])
        assert m["per_subject"][r["subject"]]["cross_subject"] == rate
    mixed = measured["mixed"]
    assert mixed["looked_at"] == recordings[0]["looked_at"][2:4] + recordings[1]["looked_at"][2:4]
    assert m["mixed"]["mean"] == np.mean(np.array(mixed["answers"]) == mixed["looked_at"])
    # a head turned the whole way to a far object may hide a feature from the camera now and then
    assert m["head_pose_found_fraction"] > 0.99 and m["head_pose_error_deg"] < 1.0
    assert m["cross_subject"]["mean"] >= 0.8  # two caregivers whose heads make the whole gaze shift
    assert m["same_subject"]["runs"] == 2 and np.isfinite(m["same_subject"]["ci95"])

"""nico-reach, the 10 Hz reaching controller as an LCM node, against nico-sim in another process.

A forward model is trained in the test (OLS on 400 kinematic samples of the right arm in the reaching
scene, hand ball in the eye frame, the rest of the body at nico-sim's power-on posture); then, in a
private network namespace, nico-sim (calibrated) and nico-reach run in real time while a probe
publishes a reachable target, then a second one and a NaN target in the middle of that reach. The
simulator's truth is not on LCM: the assertions read NICO_REACH_STATUS and NICO_JOINT_COMMAND.
"""

import json
import math
import subprocess
import sys
import textwrap

import numpy as np
import pytest
from lcm_processes import (
    BIN,
    URL,
    in_namespace,
    joint_ranges,
    last_json,
    needs_namespace,
    run_probe,
    train_arm_model,
)
from nico import scene_path
from nico._core import sim
from nico.body.kinematics import ARM_JOINTS, ArmKinematics
from nico.core.control import ReachState
from nico.core.learning import Rbfn
from nico.skills.pointing import plan as pointing
from nico.skills.robot_reacher import pointing_controller

PROBE = textwrap.dedent(
    """
    import json, math, sys, time
    import lcm, nico_lcm
    from nico._core import runtime
    url, first, second = sys.argv[1], json.loads(sys.argv[2]), json.loads(sys.argv[3])
    lc = lcm.LCM(url)
    statuses, commands, stats, states = [], [], [], []
    lc.subscribe("NICO_REACH_STATUS", lambda c, d: statuses.append(nico_lcm.reach_status_t.decode(d)))
    lc.subscribe("NICO_JOINT_COMMAND", lambda c, d: commands.append(nico_lcm.joint_command_t.decode(d)))
    lc.subscribe("NICO_LOOP_STATS", lambda c, d: stats.append(nico_lcm.loop_stats_t.decode(d)))
    lc.subscribe("NICO_JOINT_STATE", lambda c, d: states.append(nico_lcm.joint_state_t.decode(d).calibrated))
    def target(position_m):
        msg = nico_lcm.point3_t()
        msg.utime, msg.frame, msg.valid = runtime.now_utime(), "left_eye", True
        msg.position, msg.sigma = position_m, [0.0, 0.0, 0.0]
        lc.publish("NICO_TARGET", msg.encode())
    def until(done, seconds, publish=None):
        end, next_publish = time.time() + seconds, 0.0
        while time.time() < end and not done():
            if publish is not None and time.time() >= next_publish:
                publish()
                next_publish = time.time() + 0.2
            lc.handle_timeout(20)
    until(lambda: any(states) and statuses, 20)  # the sim has calibrated, nico-reach ticks
    ready = bool(any(states) and statuses)
    until(lambda: statuses[-1].state == 3, 15, lambda: target(first))   # ARRIVED
    converged = statuses[-1]
    n = len(statuses)
    until(lambda: len(commands) > 0 and statuses[-1].state == 1 and len(statuses) > n + 2, 5,
          lambda: target(second))                                       # REACHING the second target
    reaching = statuses[-1].state
    until(lambda: statuses[-1].state == 4, 3, lambda: target([math.nan, 0.0, 0.0]))  # FAILED (rejected)
    rejected_at = statuses[-1].utime if statuses[-1].state == 4 else None
    until(lambda: False, 1.0, lambda: target([math.nan, 0.0, 0.0]))
    print(json.dumps({
        "ready": ready,
        "converged": {"state": converged.state, "distance": converged.distance, "steps": converged.steps,
                      "target": list(converged.target)},
        "reaching_second": reaching,
        "rejected": rejected_at is not None,
        "commands_after_reject": sum(c.utime >= rejected_at for c in commands) if rejected_at else -1,
        "states_after_reject": sorted({s.state for s in statuses if rejected_at and s.utime >= rejected_at}),
        "commands": [{"name": list(c.name), "position": list(c.position)} for c in commands],
        "finite": all(math.isfinite(p) for c in commands for p in c.position),
        "loop_stats": [s.node for s in stats],
    }))
    """
)


@pytest.fixture(scope="module")
def arm():
    """Exact kinematics with the body at nico-sim's power-on posture (the home keyframe)."""
    return ArmKinematics(keyframe="home")


@pytest.fixture(scope="module")
def model_file(arm, tmp_path_factory):
    return train_arm_model(arm, tmp_path_factory.mktemp("reach") / "arm.rbfn")


def test_help_names_every_option():
    out = subprocess.run([BIN / "nico-reach", "--help"], capture_output=True, text=True, timeout=10)
    assert out.returncode == 0
    for option in (
        "--model",
        "--joints",
        "--lcm-url",
        "--duration",
        "--quiet",
        "--json",
        "--stereo-rig",
        "--point",
        "--max-joint-step",
        "--confirm-arrival",
        "--head-compensation",
        "--fine-phase",
        "--fine-step-size",
        "--from-encoders",
        "--neck-joints",
        "--neck-reference",
        "--reanchor-deg",
    ):
        assert option in out.stdout
    assert "NICO_IMU" in out.stdout and "Eq. 5.4" in out.stdout  # the neck-gyro compensation


def test_bad_arguments_and_a_corrupt_model_fail_clearly(tmp_path, model_file):
    out = subprocess.run([BIN / "nico-reach", "--frobnicate"], capture_output=True, text=True, timeout=10)
    assert out.returncode == 2 and "--frobnicate" in out.stderr
    out = subprocess.run([BIN / "nico-reach"], capture_output=True, text=True, timeout=10)
    assert out.returncode == 2 and "--model" in out.stderr
    corrupt = tmp_path / "corrupt.rbfn"
    data = bytearray(model_file.read_bytes())
    data[-10] ^= 0xFF
    corrupt.write_bytes(bytes(data))
    for path in (corrupt, tmp_path / "missing.rbfn"):
        out = subprocess.run(
            [BIN / "nico-reach", "--model", path, "--duration", "0.2", "--lcm-url", "memq://"],
            capture_output=True,
            text=True,
            timeout=10,
        )
        assert out.returncode == 1 and path.name in out.stderr, out.stderr
    out = subprocess.run(
        [
            BIN / "nico-reach",
            "--model",
            model_file,
            "--joints",
            "right_shoulder_roll",
            "--lcm-url",
            "memq://",
        ],
        capture_output=True,
        text=True,
        timeout=10,
    )
    assert out.returncode == 1 and "6 -> 3" in out.stderr, out.stderr
    out = subprocess.run(
        [BIN / "nico-reach", "--model", model_file, "--max-joint-step", "-1", "--lcm-url", "memq://"],
        capture_output=True,
        text=True,
        timeout=10,
    )
    assert out.returncode != 0 and "max_joint_step" in out.stderr, out.stderr
    out = subprocess.run(
        [BIN / "nico-reach", "--model", model_file, "--fine-phase", "50", "--point", "--lcm-url", "memq://"],
        capture_output=True,
        text=True,
        timeout=10,
    )
    assert out.returncode == 1 and "--fine-phase and --point" in out.stderr, out.stderr


def test_runs_alone_and_reports_json(model_file):
    out = subprocess.run(
        [
            BIN / "nico-reach",
            "--model",
            model_file,
            "--duration",
            "0.5",
            "--lcm-url",
            "memq://",
            "--quiet",
            "--json",
        ],
        capture_output=True,
        text=True,
        timeout=10,
    )
    assert out.returncode == 0, out.stderr
    report = last_json(out.stdout)
    assert report["state"] == "IDLE" and report["commands"] == 0 and report["holding"]  # no joint state
    assert 3 <= report["ticks"] <= 7
    for key in (
        "tick_compute_p50_ms",
        "tick_compute_p99_ms",
        "loop_jitter_p99_ms",
        "deadline_misses",
        "stale_messages",
    ):
        assert key in report


@needs_namespace
def test_reaches_a_target_against_nico_sim_and_rejects_nan(tmp_path, arm, model_file):
    world = sim.World(str(scene_path("reach")))
    world.reset_to_keyframe("home")
    start = np.degrees([world.joint_positions[world.joint_index(n)] for n in ARM_JOINTS])
    first = arm(start + [15.0, 20.0, -15.0, 0.0, 0.0, 0.0]) / 1000.0
    second = arm(start + [-10.0, -15.0, 20.0, 0.0, 0.0, 0.0]) / 1000.0
    probe = tmp_path / "probe.py"
    probe.write_text(PROBE)
    out = in_namespace(
        f"""
{BIN / "nico-sim"} --lcm-url '{URL}' --calibrate --speed 5 --duration 40 --quiet &
sim=$!
{BIN / "nico-reach"} --lcm-url '{URL}' --model {model_file} --duration 40 --json > {tmp_path}/reach.out 2>&1 &
reach=$!
{sys.executable} {probe} '{URL}' '{json.dumps(first.tolist())}' '{json.dumps(second.tolist())}'
kill -INT $reach $sim
wait $reach
cat {tmp_path}/reach.out
""",
        timeout=90,
    )
    assert out.returncode == 0, out.stdout + out.stderr
    lines = out.stdout.strip().splitlines()
    result = json.loads(next(line for line in lines if line.startswith('{"ready"')))
    report = last_json(out.stdout)
    assert result["ready"], out.stdout
    converged = result["converged"]
    assert converged["state"] == 3, result  # ARRIVED
    assert converged["distance"] < 2e-3  # [m] predicted hand to target after the last step
    np.testing.assert_allclose(converged["target"], first, atol=1e-9)
    assert result["reaching_second"] == 1  # REACHING
    assert result["rejected"] and result["commands_after_reject"] == 0
    assert result["states_after_reject"] == [4]  # FAILED (rejected), and holding
    ranges = joint_ranges()
    assert result["commands"] and result["finite"]
    for command in result["commands"]:
        assert command["name"] == list(ARM_JOINTS)
        for name, position in zip(command["name"], command["position"], strict=True):
            low, high = ranges[name]
            assert low - 1e-9 <= position <= high + 1e-9, (name, position)
    assert "nico-reach" in result["loop_stats"]
    assert report["state"] == "REJECTED" and report["rejected_targets"] >= 1
    assert report["ticks"] > 0 and report["commands"] == len(result["commands"])
    assert math.isfinite(report["tick_compute_p99_ms"])
    # nico-sim's gyro reaches the controller; with the neck still nothing is integrated (were an encoder to
    # flicker, one 0.1 s report would add ~0.01 deg of the ADXRS150's noise: far below 0.05 deg)
    assert report["imus"] > 0 and report["ignored_imus"] == 0
    assert report["head_rotation_deg"] < 0.05


@needs_namespace
def test_point_takes_the_steps_of_nico_point(tmp_path, arm, model_file):
    """nico-reach --point, lock-step (each command echoed as the next joint state), against `nico point`'s
    controller (robot_reacher.pointing_controller) on the same model, start and out-of-reach targets: the
    same commands, bit for bit."""
    k = 180.0 / np.pi  # the node's degrees per radian: its unit round trips are replayed exactly
    ranges = joint_ranges()
    limits = np.array([ranges[n] for n in ARM_JOINTS]) * 180.0 / np.pi  # as nico-reach reads the joint table
    start_rad = limits.mean(axis=1) / k
    shoulder = arm.shoulder_mm()
    targets_m = []
    for dq in ([10.0, 20.0], [-10.0, 40.0]):
        q = np.concatenate([limits[:2].mean(axis=1) + dq, [5.0, 0.0, 0.0, 0.0]])  # a near-straight arm
        direction = arm(q) - shoulder
        targets_m.append(((shoulder + 500.0 * direction / np.linalg.norm(direction)) / 1000.0).tolist())
    args = (tmp_path, model_file, json.dumps(start_rad.tolist()), json.dumps(targets_m), "--point")
    result = run_probe("lockstep_probe.py", *args, timeout=90)
    net = Rbfn.load(model_file)
    for run, target_m in zip(result["runs"], targets_m, strict=True):
        assert run["steady"] and run["lockstep"], run
        assert run["state"] == 2  # POINTING: aligned, holding
        controller = pointing_controller(net, limits, pointing.shoulder_estimate(net))
        controller.set_target(np.asarray(target_m) * 1000.0)
        theta, expected = start_rad * k, []
        while (tick := controller.tick(theta)).moved:
            expected.append(tick.command / k)
            theta = tick.command  # θ~: nico-reach steps from its own commands, as nico point does
        assert controller.state == ReachState.POINTING and len(expected) > 5
        np.testing.assert_array_equal(np.array(run["commands"]), np.array(expected))

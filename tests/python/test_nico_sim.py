"""nico-sim, the simulated robot as an LCM node in real time, and calibration against it in
another process: publishes joint state, IMU and motor info; obeys commands that are fresh and
rejects (and counts) stale and out-of-order ones; LcmMotorDriver calibration over udpm in a
private network namespace gives the same references as in-process."""

import json
import subprocess
import sys
import textwrap

import pytest
from lcm_processes import BIN, URL, in_namespace, last_json, needs_namespace


def test_help_names_the_options():
    out = subprocess.run([BIN / "nico-sim", "--help"], capture_output=True, text=True, timeout=10)
    assert out.returncode == 0
    for option in (
        "--lcm-url",
        "--duration",
        "--seed",
        "--speed",
        "--stereo-rate",
        "--gyro-noise",
        "--watchdog",
        "--json",
    ):
        assert option in out.stdout
    out = subprocess.run([BIN / "nico-calibrate", "--help"], capture_output=True, text=True, timeout=10)
    assert out.returncode == 0 and "--in-process" in out.stdout


def test_bad_arguments_fail_clearly():
    out = subprocess.run([BIN / "nico-sim", "--frobnicate"], capture_output=True, text=True, timeout=10)
    assert out.returncode == 2 and "--frobnicate" in out.stderr
    for bad in (["--stereo-size", "123x45"], ["--stereo-size", "big"], ["--stereo-rate", "50"]):
        out = subprocess.run(
            [BIN / "nico-sim", *bad, "--duration", "1"], capture_output=True, text=True, timeout=10
        )
        assert out.returncode == 2 and "stereo" in out.stderr, bad
    out = subprocess.run(
        [BIN / "nico-sim", "--scene", "/nonexistent.xml", "--duration", "1"],
        capture_output=True,
        text=True,
        timeout=10,
    )
    assert out.returncode == 1 and "nonexistent" in out.stderr


PROBE = textwrap.dedent(
    """
    import json, sys, time
    import lcm, nico_lcm
    from nico._core import runtime
    lc = lcm.LCM(sys.argv[1])
    got = {"state": [], "imu": [], "info": []}
    lc.subscribe("NICO_JOINT_STATE", lambda c, d: got["state"].append(nico_lcm.joint_state_t.decode(d)))
    lc.subscribe("NICO_IMU", lambda c, d: got["imu"].append(nico_lcm.imu_t.decode(d)))
    lc.subscribe("NICO_MOTOR_INFO", lambda c, d: got["info"].append(nico_lcm.motor_info_t.decode(d)))
    def wait(seconds):
        end = time.time() + seconds
        while time.time() < end:
            lc.handle_timeout(20)
    wait(0.6)
    first = got["state"][-1]
    pan = first.name.index("neck_pan")
    start = first.encoder_counts[pan]
    def command(target, utime):
        msg = nico_lcm.motor_command_t()
        msg.utime, msg.num_joints, msg.name, msg.stop = utime, 1, ["neck_pan"], [False]
        msg.target_counts, msg.max_velocity, msg.max_effort = [target], [4000.0], [0.0]
        lc.publish("NICO_MOTOR_COMMAND", msg.encode())
    now = runtime.now_utime()
    command(start + 300, now)
    command(start - 3000, now - 1000)        # out of order: older than the one applied
    command(start - 3000, now - 2_000_000)   # stale: two seconds old
    scene = nico_lcm.scene_command_t()
    scene.utime, scene.body = runtime.now_utime(), "target"
    scene.position, scene.quaternion = [0.3, 0.0, 1.0], [1.0, 0.0, 0.0, 0.0]
    lc.publish("NICO_SCENE_COMMAND", scene.encode())
    wait(1.0)
    last = got["state"][-1]
    utimes = [s.utime for s in got["state"]]
    print(json.dumps({
        "joints": first.num_joints, "calibrated": bool(first.calibrated),
        "moved": last.encoder_counts[pan] - start,
        "states": len(got["state"]), "imus": len(got["imu"]), "infos": len(got["info"]),
        "monotonic": utimes == sorted(utimes), "cpu": got["info"][-1].counts_per_unit[pan],
    }))
    """
)


@needs_namespace
def test_nico_sim_publishes_obeys_fresh_commands_and_counts_stale_ones(tmp_path):
    probe = tmp_path / "probe.py"
    probe.write_text(PROBE)
    out = in_namespace(
        f"""
{BIN / "nico-sim"} --lcm-url '{URL}' --duration 3 > {tmp_path}/sim.out 2>&1 &
sim=$!
sleep 0.3
{sys.executable} {probe} '{URL}'
wait $sim
cat {tmp_path}/sim.out
""",
        timeout=60,
    )
    assert out.returncode == 0, out.stdout + out.stderr
    lines = out.stdout.strip().splitlines()
    probe_result = json.loads(next(line for line in lines if line.startswith("{")))
    assert probe_result["joints"] == 21 and probe_result["calibrated"] is False
    assert probe_result["moved"] == pytest.approx(300, abs=3)
    assert probe_result["states"] >= 12 and probe_result["imus"] >= 12 and probe_result["infos"] >= 1
    assert probe_result["monotonic"]
    report = lines[-1]
    assert "stale 1" in report and "out of order 1" in report, report
    assert "scene 1" in report and "motor 1" in report, report


@needs_namespace
def test_stops_on_sigterm():
    out = in_namespace(
        f"""
{BIN / "nico-sim"} --lcm-url '{URL}' --duration 30 &
sim=$!
sleep 0.5
kill -TERM $sim
wait $sim
echo "exit $?"
""",
        timeout=20,
    )
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip().splitlines()[-1] == "exit 0"
    assert "ticks" in out.stdout


@needs_namespace
def test_calibration_over_lcm_matches_in_process():
    seed = 9
    out = in_namespace(
        f"""
{BIN / "nico-sim"} --lcm-url '{URL}' --seed {seed} --speed 8 --duration 40 --quiet &
sim=$!
sleep 0.3
{BIN / "nico"} calibrate --lcm-url '{URL}' --json > /dev/stdout 2>/dev/null
{BIN / "nico-calibrate"} --lcm-url '{URL}' --json --no-publish 2>/dev/null
kill -INT $sim
wait $sim
""",
        timeout=120,
    )
    assert out.returncode == 0, out.stdout + out.stderr
    lines = [line for line in out.stdout.strip().splitlines() if line.startswith("{")]
    python_lcm, cpp_lcm = (json.loads(line) for line in lines[-2:])
    local = subprocess.run(
        [BIN / "nico-calibrate", "--in-process", "--seed", str(seed), "--json"],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert local.returncode == 0, local.stderr
    in_process = last_json(local.stdout)
    assert python_lcm["mode"] == "lcm" and in_process["mode"] == "in-process"
    assert len(in_process["joints"]) == 21
    for name, joint in in_process["joints"].items():
        assert abs(python_lcm["joints"][name]["reference_counts"] - joint["reference_counts"]) <= 1, name
        assert abs(cpp_lcm["joints"][name]["reference_counts"] - joint["reference_counts"]) <= 1, name


STEREO_PROBE = textwrap.dedent(
    """
    import json, sys, time
    import lcm, nico_lcm
    import numpy as np
    lc = lcm.LCM(sys.argv[1])
    pairs = []
    lc.subscribe("NICO_STEREO", lambda c, d: pairs.append(nico_lcm.stereo_image_t.decode(d)))
    end = time.time() + 2.5
    while time.time() < end:
        lc.handle_timeout(20)
    def image(msg):
        return np.frombuffer(msg.data, np.uint8).reshape(msg.height, msg.width, 3)
    last = pairs[-1]
    left, right = image(last.left), image(last.right)
    print(json.dumps({
        "pairs": len(pairs), "cameras": [last.left.camera_name, last.right.camera_name],
        "shape": list(left.shape), "format": last.left.pixel_format, "stride": last.left.row_stride,
        "same_stamp": last.left.utime == last.right.utime == last.utime,
        "differ": bool((left != right).any()), "spread": float(left.std()),
    }))
    """
)


@needs_namespace
def test_nico_sim_publishes_rendered_stereo_pairs_at_the_asked_rate(tmp_path):
    probe = tmp_path / "stereo_probe.py"
    probe.write_text(STEREO_PROBE)
    out = in_namespace(
        f"""
{BIN / "nico-sim"} --lcm-url '{URL}' --duration 3.5 --stereo-rate 2 --stereo-size 160x120 --quiet &
sim=$!
sleep 0.3
{sys.executable} {probe} '{URL}'
wait $sim
""",
        timeout=60,
    )
    assert out.returncode == 0, out.stdout + out.stderr
    result = last_json(out.stdout)
    assert 3 <= result["pairs"] <= 7  # 2 Hz for ~2.5 s
    assert result["cameras"] == ["left_eye_peripheral", "right_eye_peripheral"]
    assert result["shape"] == [120, 160, 3] and result["format"] == "rgb8" and result["stride"] == 480
    assert result["same_stamp"] and result["differ"]  # one instant, two viewpoints
    assert result["spread"] > 10  # a rendered scene, not a blank frame

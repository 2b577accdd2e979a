"""Reaching after a head turn with nico-reach against nico-sim, both real processes (lcm_processes.run_probe).

`python moved_head_probe.py TMP_DIR MODEL TARGETS TURNS [NICO_REACH_ARGS...]`: nico-sim calibrates and the
probe servos every joint to the babble keyframe, then starts nico-reach (the neck's first posture is its
reference). Per target (JSON list of world points, m) the probe turns the neck by its turn (JSON list of
{joint: deg}), sees the target in the turned eyes as the robot's body model places them (the joint state
through the scene's kinematics), publishes it, and waits until nico-reach arrives and the arm is still; the
hand is then placed the same way, and the neck turns back. It prints one JSON line: per target the final
error [mm], the end state and the arm posture.
"""

import json
import sys
from pathlib import Path

import nico_lcm
import numpy as np
from lcm_processes import Bus, Node, emit, joint_command, point
from nico import scene_path
from nico._core import sim
from nico.body.kinematics import ARM_JOINTS, HAND_SITE, eye_from_world, to_eye_mm

SPEED = 2.0  # nico-sim's speed-up over real time


class Body:
    """The scene's kinematics at the joint state's positions: where the robot believes its eyes and hand."""

    def __init__(self):
        self.world = sim.World(str(scene_path("reach")))
        self.world.reset_to_keyframe("babble")
        self.babble = dict(zip(self.world.joint_names, self.world.joint_positions, strict=True))

    def at(self, names, positions) -> "Body":
        q = self.world.joint_positions.copy()
        for name, position in zip(names, positions, strict=True):
            q[self.world.joint_index(name)] = position
        self.world.joint_positions = q
        self.world.forward_kinematics()
        return self


def main(tmp: Path, model: str, targets: list, turns: list, *args: str) -> None:
    b = Bus(NICO_JOINT_STATE=nico_lcm.joint_state_t, NICO_REACH_STATUS=nico_lcm.reach_status_t)
    states, statuses = b["NICO_JOINT_STATE"], b["NICO_REACH_STATUS"]
    body = Body()

    def still(seconds: float = 0.5) -> bool:
        """No joint moved more than 0.05° over the last `seconds` of simulated time."""
        recent = [s for s in states if s.utime >= states[-1].utime - seconds * 1e6 / SPEED]
        if len(recent) < 3:
            return False
        positions = np.array([s.position for s in recent])
        return bool(np.degrees(np.ptp(positions, axis=0)).max() < 0.05)

    held: dict[
        str, float
    ] = {}  # the joints the probe servos [rad], commanded all the time as a head node would

    def hold(*also) -> None:
        names = list(held)
        b.publish("NICO_JOINT_COMMAND", joint_command(names, [held[n] for n in names], velocity=0.5))
        for publish in also:
            publish()

    def servo(posture: dict, seconds: float) -> bool:
        """Holds the joints at the posture (rad) until every joint is still."""
        held.update(posture)
        states.clear()
        b.wait_until(lambda: len(states) > 10 and still(), seconds, hold, 0.05)
        return still()

    runs = []
    simulator = ("nico-sim", "--calibrate", "--gyro-ideal", "--speed", SPEED, "--duration", 120, "--quiet")
    with Node(*simulator, log=tmp / "sim.log"):
        b.wait_until(lambda: states and states[-1].calibrated, 30)
        ready = servo(body.babble, 30)
        neck = {n: body.babble[n] for n in ("neck_pitch", "neck_roll", "neck_pan", "head_pitch")}
        for name in ARM_JOINTS:  # nico-reach commands the arm from now on
            del held[name]
        reacher = ("nico-reach", "--model", model, "--duration", 100, "--quiet", *args)
        with Node(*reacher, log=tmp / "reach.log") as reach:
            b.wait_until(lambda: statuses and not statuses[-1].watchdog, 20, hold, 0.05)
            for target_m, turn in zip(targets, turns, strict=True):
                servo(neck | {n: neck[n] + np.radians(d) for n, d in turn.items()}, 20)
                believed = body.at(states[-1].name, states[-1].position).world
                seen = to_eye_mm(eye_from_world(believed), np.asarray(target_m)) / 1000.0
                statuses.clear()
                b.wait_until(
                    lambda: statuses and statuses[-1].state == nico_lcm.reach_status_t.ARRIVED,
                    30,
                    lambda s=seen: hold(lambda: b.publish("NICO_TARGET", point(s.tolist()))),
                    0.05,
                )
                end = statuses[-1].state if statuses else None
                states.clear()
                b.wait_until(lambda: len(states) > 10 and still(), 10, hold, 0.05)
                hand = np.asarray(
                    body.at(states[-1].name, states[-1].position).world.site_position(HAND_SITE)
                )
                arm = [states[-1].position[list(states[-1].name).index(n)] for n in ARM_JOINTS]
                runs.append(
                    {
                        "error_mm": float(np.linalg.norm(hand - np.asarray(target_m)) * 1000.0),
                        "state": end,
                        "arm_deg": np.degrees(arm).tolist(),
                    }
                )
                servo(neck, 20)
            report = reach.stop()
    emit({"ready": ready, "runs": runs, "report": report})


if __name__ == "__main__":
    main(Path(sys.argv[1]), sys.argv[2], json.loads(sys.argv[3]), json.loads(sys.argv[4]), *sys.argv[5:])

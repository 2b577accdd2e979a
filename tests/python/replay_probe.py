"""A lock-step run across processes, recorded (in a private network namespace: lcm_processes.run_probe).

`python replay_probe.py TMP_DIR MODEL` starts `nico-reach --lockstep --model MODEL` and puts the simulated
robot (LockstepDriver) on the same udpm bus, recording every message into TMP_DIR/run.lcmlog. It calibrates
the robot and sends a target; then, tick by tick, it publishes NICO_TICK, waits for nico-reach's status of the
tick, and steps the robot, which obeys nico-reach's commands. Prints one JSON line: the log and its commands.
"""

import sys
from pathlib import Path

import nico_lcm
from lcm_processes import URL, Bus, Node, emit, point
from nico._core import nodes
from nico.robot import encoder_calibration as calib
from nico.robot.handle import Robot
from nico.robot.message_bus import tick_message
from nico.tools.replay import recorded_commands

TICKS = 30


def main(tmp: Path, model: str) -> None:
    with Node("nico-reach", "--model", model, "--lockstep", log=tmp / "live.txt") as live:
        hello = Bus(NICO_REACH_STATUS=nico_lcm.reach_status_t)  # tick it until it answers: it has subscribed
        if not hello.wait_until(
            lambda: hello["NICO_REACH_STATUS"], 10, every=lambda: hello.publish("NICO_TICK", tick_message(0))
        ):
            raise SystemExit(f"nico-reach never answered a tick:\n{(tmp / 'live.txt').read_text()}")
        simulator = calib.simulator("reach", 0)
        log = nodes.EventLog(str(tmp / "run.lcmlog"))
        driver = nodes.LockstepDriver(simulator, url=URL, start_utime=1_000_000, log=log)
        robot = Robot(driver)
        robot.sim, robot.motors = simulator, driver
        robot.calibrate()
        statuses = []
        driver.bus.subscribe(
            "NICO_REACH_STATUS", lambda _, d: statuses.append(nico_lcm.reach_status_t.decode(d))
        )
        driver.bus.publish("NICO_TARGET", point([0.02, 0.05, 0.25], utime=driver.utime).encode())
        for _ in range(TICKS):
            now = driver.utime
            driver.bus.publish("NICO_TICK", tick_message(now))
            for _ in range(500):  # its status of this tick: the command, sent before it, has come too
                if statuses and statuses[-1].utime == now:
                    break
                driver.bus.handle(10)
            else:
                raise SystemExit(f"no status of tick {now} from nico-reach")
            robot.tick()
        driver.deliver()
        log.close()
        report = live.stop()
    emit(
        {
            "log": str(tmp / "run.lcmlog"),
            "commands": len(recorded_commands(tmp / "run.lcmlog")),
            "live": report,
        }
    )


if __name__ == "__main__":
    main(Path(sys.argv[1]), sys.argv[2])

"""Pointing events on an in-process LCM bus survive Python's garbage collector: a joint-attention session
makes one bus per run, many per experiment (a handler holding its owner made the collector crash the
binding)."""

import subprocess
import sys
import textwrap


def test_many_buses_come_and_go_under_the_garbage_collector():
    script = textwrap.dedent(
        """
        import gc
        import numpy as np
        from nico.robot.pointing_events import COMPLETE, PointingEvents
        for episode in range(2000):
            events = PointingEvents()
            events.publish(COMPLETE, episode, "M", np.zeros(3), 1.5)
            assert events.completion_s(episode) == 1.5
            if episode % 50 == 0:
                gc.collect()
        print("done")
        """
    )
    out = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0 and "done" in out.stdout, (out.returncode, out.stderr[-2000:])


def test_on_a_lock_step_robots_bus_the_events_and_head_poses_are_its_traffic():
    import numpy as np
    from nico.robot.handle import Robot
    from nico.robot.pointing_events import COMPLETE, START, PointingEvents
    from nico.skills.attention import head_pose_stream

    robot = Robot.simulated("reach", seed=0)
    bus = robot.motors.bus
    events, poses = PointingEvents(bus=bus), head_pose_stream.HeadPoseStream(bus)
    events.publish(START, 7, "obj_L", np.array([100.0, 0.0, 300.0]), 1.0)
    events.publish(COMPLETE, 7, "obj_L", np.array([100.0, 0.0, 300.0]), 2.5)
    head_pose_stream.publish(bus, 2_600_000, np.array([0.6, 0.0, -0.8]))
    head_pose_stream.publish(bus, 2_700_000, None)
    robot.tick()  # the robot's own traffic goes on beside them
    assert events.completion_s(7) == 2.5
    (t0, d0), (t1, d1) = poses.take()
    assert (t0, t1, d1) == (2_600_000, 2_700_000, None)
    np.testing.assert_array_equal(d0, [0.6, 0.0, -0.8])
    counts = robot.motors.message_counts
    assert counts["NICO_POINTING"] == 2 and counts["NICO_HEAD_POSE"] == 2
    poses.clear()
    assert poses.take() == []

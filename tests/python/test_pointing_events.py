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

"""The nico-reach options under which ``nico-reach --lockstep`` runs the controller of a RobotReacher's
reaches (what ``nico replay --reach-args`` needs to give a recording of them back command for command).
Numbers are written as repr gives them, which reads back to the same double."""

from __future__ import annotations

from collections.abc import Iterable

import numpy as np

from nico.core import control
from nico.skills.robot_reacher import RobotReacher

#: nico-reach's --head-compensation names.
SCHEMES = {
    control.HeadCompensation.OFF: "off",
    control.HeadCompensation.EVERY_TICK: "every-tick",
    control.HeadCompensation.TARGET_WHEN_SET: "target-when-set",
}


def _numbers(values: Iterable[float]) -> str:
    return ",".join(repr(float(v)) for v in values)


def nico_reach_args(reacher: RobotReacher, model_path: str) -> list[str]:
    """nico-reach's options for ``reacher``'s reaches under its current config, its forward model saved at
    ``model_path`` (Rbfn.save)."""
    c = reacher.config
    return [
        "--model",
        str(model_path),
        "--robot",
        reacher.body.path,
        "--step-size",
        repr(c.coarse_step),
        "--max-steps",
        str(c.max_ticks),
        "--fine-phase",
        repr(c.switch_mm),
        "--fine-step-size",
        repr(c.fine_step),
        "--fine-tolerance",
        repr(c.tolerance_mm),
        "--redistribute-at-limits",
        "--head-compensation",
        SCHEMES[c.head_compensation],
        "--eye-in-imu",
        _numbers(np.asarray(reacher.eye_in_imu).ravel()),
        "--neck-reference",
        _numbers(reacher.neck_reference_deg),
        "--restart-on-unseen-target",
    ]

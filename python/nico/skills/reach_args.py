"""The nico-reach options under which ``nico-reach --lockstep`` runs the controller of a RobotReacher's
reaches, or of its points: what ``nico replay --reach-args`` needs to give a recording of them back command
for command, and what a nico-reach of another process runs (RobotReacher.over_lcm). Numbers are written as
repr gives them, which reads back to the same double."""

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


def _common(reacher: RobotReacher, model_path: str) -> list[str]:
    return ["--model", str(model_path), "--robot", reacher.body.path, "--restart-on-unseen-target"]


def _head(reacher: RobotReacher) -> list[str]:
    return [
        "--eye-in-imu",
        _numbers(np.asarray(reacher.eye_in_imu).ravel()),
        "--neck-reference",
        _numbers(reacher.neck_reference_deg),
    ]


def nico_point_args(reacher: RobotReacher, model_path: str) -> list[str]:
    """nico-reach's options for ``reacher``'s points (robot_reacher.pointing_controller: aimed from the
    shoulder as f~ places it, ``--point``) under its current config, its forward model at ``model_path``."""
    c = reacher.config
    steps = ["--step-size", repr(c.coarse_step), "--max-steps", str(c.max_point_ticks)]
    return [*_common(reacher, model_path), "--point", *steps, *_head(reacher)]


def nico_reach_args(reacher: RobotReacher, model_path: str) -> list[str]:
    """nico-reach's options for ``reacher``'s reaches under its current config, its forward model saved at
    ``model_path`` (Rbfn.save)."""
    c = reacher.config
    return [
        *_common(reacher, model_path),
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
        *_head(reacher),
    ]

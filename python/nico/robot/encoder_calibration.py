"""Limiter calibration from Python. The algorithm is C++ (``nico._core.drivers.calibrate``, thesis
§3.1.3); this module composes it with a driver — the in-process simulator or LCM — and, for the
simulator, measures how repeatable it is over random power-on offsets against ground truth."""

from __future__ import annotations

import time
from collections.abc import Callable
from pathlib import Path

import numpy as np

from nico._core import drivers, sim
from nico.core.robot_description import NICO, RobotDescription
from nico.robot import transport


def joint_table(path: str | Path | None = None, robot: RobotDescription = NICO) -> drivers.JointTable:
    """The joint table `path`, else the robot's (its description's joint_table; Nico's by default)."""
    return drivers.JointTable.load_csv(str(path or robot.joint_table))


def safe_plan(table: drivers.JointTable, robot: RobotDescription = NICO) -> drivers.CalibrationPlan:
    """The robot's safe calibration order (its description's encoder_calibration) for `table`'s joints."""
    return drivers.CalibrationPlan.from_description(robot, table)


def calibration_options(**overrides) -> drivers.CalibrationOptions:
    """CalibrationOptions with some fields changed, e.g. ``calibration_options(speed=0.5)``."""
    options = drivers.CalibrationOptions()
    for name, value in overrides.items():
        if not hasattr(options, name):
            raise AttributeError(f"CalibrationOptions has no field '{name}'")
        setattr(options, name, value)
    return options


def simulator(
    scene: str = "reach", seed: int = 0, robot: RobotDescription = NICO, **overrides
) -> sim.Simulator:
    """A freshly powered-on simulated robot in one of `robot`'s scenes (a role: reach, calibration, ...);
    `overrides` set SimOptions fields (e.g. keyframe)."""
    options = sim.SimOptions()
    options.seed = seed
    for name, value in overrides.items():
        if not hasattr(options, name):
            raise AttributeError(f"SimOptions has no field '{name}'")
        setattr(options, name, value)
    return sim.Simulator(robot.scene(scene), options)


def calibrate(
    driver: drivers.MotorDriver,
    table: drivers.JointTable | None = None,
    options: drivers.CalibrationOptions | None = None,
    plan: drivers.CalibrationPlan | None = None,
    progress: Callable[[drivers.CalibrationProgress], None] | None = None,
    robot: RobotDescription = NICO,
) -> drivers.CalibrationResult:
    """The C++ calibration on any MotorDriver (raises a drivers.CalibrationError subclass, motors stopped), in
    `plan`'s order (default: the robot's ``safe_plan``)."""
    table = table or joint_table(robot=robot)
    plan = plan or safe_plan(table, robot)
    return drivers.calibrate(driver, table, plan, options or drivers.CalibrationOptions(), progress)


def joint_rows(result: drivers.CalibrationResult, table: drivers.JointTable) -> dict[str, dict]:
    """Per joint: what calibration measured, as plain values."""
    rows = {}
    for record in result.records:
        spec = table.at(record.name)
        rows[record.name] = {
            "limiter_side": "upper" if spec.limiter_side == drivers.LimiterSide.UPPER else "lower",
            "limiter_value": spec.limiter_value,
            "reference_counts": record.reference_counts,
            "zero_counts": result.joints[record.name].zero_counts,
            "counts_per_unit": record.counts_per_unit,
            "start_counts": record.start_counts,
            "travel": record.travel,
            "expected_travel": spec.range,
            "ticks": record.ticks,
        }
    return rows


def angle_errors_counts(simulated: sim.Simulator, calibration: drivers.CalibratedJoints) -> dict[str, float]:
    """Calibrated position minus true position of each calibrated joint, in encoder counts."""
    motors = simulated.motors
    truth = simulated.truth.joint_positions()
    errors = {}
    for j, name in enumerate(motors.joint_names):
        if name in calibration:
            joint = calibration[name]
            errors[name] = (joint.position(motors.read(j).counts) - truth[j]) * abs(joint.counts_per_unit)
    return errors


def run_trial(
    seed: int,
    scene: str = "reach",
    table: drivers.JointTable | None = None,
    options: drivers.CalibrationOptions | None = None,
    progress: Callable[[drivers.CalibrationProgress], None] | None = None,
) -> dict:
    """One power-on (offsets drawn from `seed`) and calibration over the default transport, checked against
    ground truth:
    each joint's reference in the motor's true frame (reference minus that power-on's offset)
    and its calibrated-position error [counts]."""
    table = table or joint_table()
    robot = simulator(scene, seed)
    result = calibrate(transport.motor_driver(robot), table, options, progress=progress)
    offsets = dict(zip(robot.motors.joint_names, robot.truth.encoder_offsets(), strict=True))
    errors = angle_errors_counts(robot, result.joints)
    rows = joint_rows(result, table)
    for name, row in rows.items():
        row["true_reference_counts"] = row["reference_counts"] - offsets[name]
        row["angle_error_counts"] = errors[name]
    return {"seed": seed, "ticks": result.ticks, "joints": rows}


def summarize_trials(trials: list[dict]) -> dict:
    """Per joint over trials: spread of the true-frame reference, worst angle error; and the maxima."""
    names = list(trials[0]["joints"])
    joints = {}
    for name in names:
        true_refs = [t["joints"][name]["true_reference_counts"] for t in trials]
        errors = [abs(t["joints"][name]["angle_error_counts"]) for t in trials]
        joints[name] = {
            **{k: v for k, v in trials[0]["joints"][name].items() if k not in ("angle_error_counts",)},
            "zero_spread_counts": int(max(true_refs) - min(true_refs)),
            "max_angle_error_counts": float(max(errors)),
        }
    return {
        "joints": joints,
        "trials": len(trials),
        "seeds": [t["seed"] for t in trials],
        "ticks_per_trial": float(np.mean([t["ticks"] for t in trials])),
        "max_zero_spread_counts": max(j["zero_spread_counts"] for j in joints.values()),
        "max_angle_error_counts": max(j["max_angle_error_counts"] for j in joints.values()),
    }


def run_trials(
    trials: int,
    seed: int = 0,
    scene: str = "reach",
    options: drivers.CalibrationOptions | None = None,
    show_progress: bool = False,
) -> dict:
    """`trials` calibrations from power-on seeds seed, seed+1, ...; the summary with wall time."""
    if trials < 1:
        raise ValueError("trials must be >= 1")
    table = joint_table()
    start = time.perf_counter()
    results = []
    if show_progress:
        from rich.console import Console
        from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

        columns = (TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn())
        with Progress(*columns, console=Console(stderr=True), transient=True) as bar:
            all_trials = bar.add_task("trials", total=trials)
            joints = bar.add_task("joints", total=len(table))
            for i in range(trials):
                bar.reset(joints, description=f"trial {i + 1} joints")

                def on_tick(p, task=joints):
                    bar.update(task, completed=p.joints_done)

                results.append(run_trial(seed + i, scene, table, options, on_tick))
                bar.advance(all_trials)
    else:
        results = [run_trial(seed + i, scene, table, options) for i in range(trials)]
    summary = summarize_trials(results)
    summary["seed"] = seed
    summary["scene"] = scene
    summary["wall_s"] = time.perf_counter() - start
    return summary

"""§5.1's neck-gyro compensation where it matters: reaching after the head has turned. The forward model is
learned with the head at the babble posture (rendered babbling, the knee margin). For each target the
robot's neck turns by an angle (pan and tilt, in a random direction per target) while the C++
ReachController integrates the head gyro; the robot then sees the target in its turned eyes and reaches on
the simulated robot, blind and with the §4.3 visual feedback. Arms: compensated (Eq. 5.4: the target and the
seen hand rotated into the model's frame), uncompensated (used as seen) and the head-fixed reference (no
turn). Only the rotation is compensated: the eyes sit off the neck's axes, so their translation stays as
error (Fig. 5.2)."""

from __future__ import annotations

import dataclasses

import numpy as np

from nico.body.frames import BodyFrames
from nico.body.kinematics import ArmKinematics, to_eye_mm
from nico.core import control, vision
from nico.core.learning import Rbfn
from nico.core.robot_description import NICO
from nico.experiments.figures import pyplot, save_figure
from nico.experiments.sweeps import run_tasks
from nico.experiments.thesis import Context, Outcome
from nico.experiments.thesis.reaching import babble_config
from nico.skills.babbling import BabbleConfig, ready_robot
from nico.skills.reaching import itga_protocols as reaching
from nico.skills.robot_reacher import RobotReachConfig, RobotReacher, target_positions

PAN, TILT = NICO.pan_joint, NICO.tilt_joint  #: the turn's joints
HEADLINE_DEG = 15.0  #: the turn angle of the headline metrics


@dataclasses.dataclass
class MovedHeadConfig:
    targets: int = 100
    angles_deg: tuple[float, ...] = (5.0, 10.0, 15.0, 20.0, 30.0)
    #: angles also reached with visual feedback (each such reach renders 640×480 pairs every tick)
    feedback_angles_deg: tuple[float, ...] = (HEADLINE_DEG,)
    border_margin_px: float = 30.0  #: the target's centre this far inside both 320×240 images, every head
    seed: int = 0
    workers: int = 2


def turn(angle_deg: float, direction_rad: float) -> dict[str, float]:
    """The neck turn [deg] of ``angle_deg`` in the pan-tilt direction ``direction_rad`` (0: pan only)."""
    return {PAN: angle_deg * np.cos(direction_rad), TILT: angle_deg * np.sin(direction_rad)}


class TurnedHead:
    """The model's head at the babble posture turned by a neck turn (evaluation geometry)."""

    def __init__(self):
        self.frames = BodyFrames("reach")
        self.frames.world.reset_to_keyframe(NICO.babble_keyframe)
        q = self.frames.world.joint_positions
        self.reference = {n: q[self.frames.world.joint_index(n)] for n in (PAN, TILT)}
        self.model_from_world = self.eye_from_world({})

    def eye_from_world(self, turn_deg: dict[str, float]) -> np.ndarray:
        names = list(self.reference)
        angles = [self.reference[n] + np.radians(turn_deg.get(n, 0.0)) for n in names]
        return self.frames.eye_from_world_at(names, angles)

    def eye_translation_mm(self, turn_deg: dict[str, float]) -> float:
        """How far the turn moves the eye frame's origin [mm]: what rotating by the gyro cannot undo."""
        turned = self.eye_from_world(turn_deg)
        origin_world = -np.linalg.solve(turned[:3, :3], turned[:3, 3])
        return float(np.linalg.norm(to_eye_mm(self.model_from_world, origin_world)))


def targets(config: MovedHeadConfig) -> tuple[np.ndarray, np.ndarray]:
    """World positions [m] of reachable targets and a turn direction per target [rad], each target seen by
    both cameras with the head at the babble posture and turned by every angle in that direction."""
    rng = np.random.default_rng(config.seed)
    arm = ArmKinematics()
    rig = vision.peripheral_rig_from_model(320)
    head = TurnedHead()
    options = vision.AnalyticOptions(quantise=False, border_margin_px=config.border_margin_px)

    def seen(world_m: np.ndarray, turn_deg: dict[str, float]) -> bool:
        x = to_eye_mm(head.eye_from_world(turn_deg), world_m)
        return vision.perceive_point(rig, x, options).visible

    chosen, directions = [], []
    for _ in range(2000 * config.targets):
        world_m = target_positions(arm, arm.random_posture_deg(rng)[None])[0]
        direction = rng.uniform(0.0, 2.0 * np.pi)
        if seen(world_m, {}) and all(seen(world_m, turn(a, direction)) for a in config.angles_deg):
            chosen.append(world_m)
            directions.append(direction)
            if len(chosen) == config.targets:
                return np.array(chosen), np.array(directions)
    raise RuntimeError(f"found only {len(chosen)} of {config.targets} targets seen at every head turn")


ARMS = {
    "compensated": control.HeadCompensation.EVERY_TICK,
    "uncompensated": control.HeadCompensation.OFF,
}


def reach_task(
    model_path: str,
    world_targets: np.ndarray,
    directions: np.ndarray,
    config: MovedHeadConfig,
    seed: int,
    camera_yaml: str | None,
) -> list[dict]:
    """One worker's share on its own calibrated robot: per target the head-fixed reference, then per angle
    both arms blind (and with feedback at the feedback angles). One row per reach."""
    robot = ready_robot(BabbleConfig(seed=seed, camera_yaml=camera_yaml))
    reacher = RobotReacher(robot, Rbfn.load(model_path), RobotReachConfig(camera_yaml=camera_yaml))
    base = reacher.config
    rows = []

    def reach(k: int, arm: str, angle: float, feedback: bool, direction: float) -> None:
        scheme = ARMS.get(arm, control.HeadCompensation.EVERY_TICK)
        reacher.config = dataclasses.replace(base, feedback=feedback, head_compensation=scheme)
        result = reacher.reach(world_targets[k], turn(angle, direction) if angle else None)
        rows.append({"target": k, "arm": arm, "angle_deg": angle, "feedback": feedback, **result})

    for k, direction in enumerate(directions):
        for feedback in (False, True):
            reach(k, "reference", 0.0, feedback, direction)
        for angle in config.angles_deg:
            for arm in ARMS:
                reach(k, arm, angle, False, direction)
                if angle in config.feedback_angles_deg:
                    reach(k, arm, angle, True, direction)
    return rows


def _errors(rows: list[dict], arm: str, feedback: bool, angle: float | None = None) -> np.ndarray:
    return np.array(
        [
            r["error_mm"]
            for r in rows
            if r["seen"] and r["arm"] == arm and r["feedback"] == feedback and angle in (None, r["angle_deg"])
        ]
    )


def _stats(errors: np.ndarray) -> dict:
    if errors.size == 0:
        return {"seen": 0, "mean_mm": None, "median_mm": None, "p95_mm": None}
    return {
        "seen": int(errors.size),
        "mean_mm": float(errors.mean()),
        "median_mm": float(np.median(errors)),
        "p95_mm": float(np.percentile(errors, 95)),
    }


def summary(rows: list[dict], config: MovedHeadConfig, directions: np.ndarray) -> dict:
    """Per mode (blind, feedback) and arm, the error statistics per angle; per angle the mean translation of
    the eyes over the targets' turn directions."""
    head = TurnedHead()
    out: dict = {
        "targets": config.targets,
        "angles_deg": list(config.angles_deg),
        "eye_translation_mm": {
            f"{a:g}": float(np.mean([head.eye_translation_mm(turn(a, d)) for d in directions]))
            for a in config.angles_deg
        },
    }
    for mode, feedback in (("blind", False), ("feedback", True)):
        angles = config.feedback_angles_deg if feedback else config.angles_deg
        by_angle = {arm: {f"{a:g}": _stats(_errors(rows, arm, feedback, a)) for a in angles} for arm in ARMS}
        by_angle["reference"] = _stats(_errors(rows, "reference", feedback))
        hand_seen = [r["feedback_ticks"] > 0 for r in rows if r["seen"] and r["feedback"] == feedback]
        out[mode] = by_angle | {"hand_seen_fraction": float(np.mean(hand_seen)) if hand_seen else None}
    rotations = [r["head_rotation_deg"] for r in rows if r["seen"] and r["arm"] == "compensated"]
    out["head_rotation_deg_mean"] = float(np.mean(rotations)) if rotations else None
    return out


def headline(s: dict) -> dict:
    """The metrics scripts and rows rely on (blind reaching at 15°, and with feedback)."""
    key = f"{HEADLINE_DEG:g}"
    blind, feedback = s["blind"], s["feedback"]
    out = {
        "moved_head_compensated_mean_mm": blind["compensated"][key]["mean_mm"],
        "moved_head_uncompensated_mean_mm": blind["uncompensated"][key]["mean_mm"],
        "moved_head_reference_mean_mm": blind["reference"]["mean_mm"],
        "moved_head_eye_translation_mm": s["eye_translation_mm"][key],
    }
    if key in feedback["compensated"]:
        out["moved_head_feedback_compensated_mean_mm"] = feedback["compensated"][key]["mean_mm"]
        out["moved_head_feedback_uncompensated_mean_mm"] = feedback["uncompensated"][key]["mean_mm"]
    out["moved_head_feedback_reference_mean_mm"] = feedback["reference"]["mean_mm"]
    c, u = out["moved_head_compensated_mean_mm"], out["moved_head_uncompensated_mean_mm"]
    out["moved_head_compensated_over_uncompensated"] = c / u if c is not None and u else None
    out["moved_head_compensated_below_uncompensated_every_angle"] = all(
        (blind["compensated"][a]["mean_mm"] or np.inf) < (blind["uncompensated"][a]["mean_mm"] or 0.0)
        for a in blind["compensated"]
    )
    return out


def figure(s: dict, path) -> object:
    """Mean error against the turn angle: both arms blind (solid) and with feedback (dashed), the
    head-fixed reference as horizontal lines."""
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    colours = {"compensated": "tab:blue", "uncompensated": "tab:red", "reference": "0.4"}
    for mode, style in (("blind", "-o"), ("feedback", "--s")):
        for arm in ARMS:
            points = [(float(a), v["mean_mm"]) for a, v in s[mode][arm].items() if v["mean_mm"] is not None]
            if points:
                ax.plot(*zip(*points, strict=True), style, color=colours[arm], label=f"{arm}, {mode}")
    translation = [(float(a), v) for a, v in s["eye_translation_mm"].items()]
    ax.plot(*zip(*translation, strict=True), ":", color="tab:blue", label="the eyes' translation")
    for mode, style in (("blind", "-o"), ("feedback", "--s")):
        ref = s[mode]["reference"]["mean_mm"]
        if ref is not None:
            ax.axhline(ref, ls=style[:-1], color=colours["reference"], lw=1, label=f"head fixed, {mode}")
    ax.set_xlabel("head turn before the reach [deg] (pan and tilt)")
    ax.set_ylabel("mean final error [mm]")
    ax.set_yscale("log")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8)
    ax.set_title("Reaching after the head turned: neck-gyro compensation (§5.1, Eq. 5.4)")
    return save_figure(fig, path)


def run(ctx: Context) -> Outcome:
    config = MovedHeadConfig(
        targets=10 if ctx.quick else 100,
        angles_deg=(5.0, 15.0, 30.0) if ctx.quick else MovedHeadConfig.angles_deg,
        seed=ctx.seed + 500,
    )
    ctx.status("moved_head: waiting for babbling (head fixed)")
    dataset = ctx.dataset(babble_config(ctx, False)).result()
    folder = ctx.folder("moved_head")
    model = reaching.train_forward_model(dataset.theta_deg, dataset.x_mm)
    model_path = folder / "forward_model.rbfn"
    model.net.save(str(model_path))
    world_targets, directions = targets(config)
    ctx.status(f"moved_head: {config.targets} targets × {len(config.angles_deg)} head turns on the robot")
    shares = np.array_split(np.arange(config.targets), config.workers)
    calls = [
        (reach_task, (str(model_path), world_targets[i], directions[i], config, config.seed + k, None))
        for k, i in enumerate(shares)
    ]
    rows = [
        r | {"target": int(i[r["target"]])}
        for i, share in zip(shares, run_tasks(ctx.executor, calls), strict=True)
        for r in share
    ]
    s = summary(rows, config, directions)
    metrics = headline(s) | {"summary": s, "config": dataclasses.asdict(config)}
    fig = figure(s, folder / "moved_head.png")
    key = f"{HEADLINE_DEG:g}"
    seen = s["blind"]["compensated"][key]["seen"]
    notes = {
        "moved_head.compensated": (
            f"{seen} of {config.targets} targets at a {HEADLINE_DEG:g}° turn; the gyro integrated "
            f"{s['head_rotation_deg_mean']:.1f}° mean head rotation; the eyes' translation stays as error"
        ),
        "moved_head.feedback": (
            f"the hand seen in the fine phase of {s['feedback']['hand_seen_fraction'] or 0:.0%} of the "
            "reaches with feedback"
        ),
    }
    return Outcome(metrics, notes, [fig])

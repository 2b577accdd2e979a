"""The reaching and pointing experiments on one babbling dataset: blind ITGA in its four
variants (Fig. 4.8), small steps (Fig. 4.10), the §4.3 two-resolution protocol with visual feedback,
the neck-babbled model (§5.1, Fig. 5.4) and pointing at out-of-reach targets (§5.2) — scored by the exact
kinematics, written to a folder with their configuration, metrics and figures.
"""

from __future__ import annotations

import dataclasses
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np

from nico.body.kinematics import ArmKinematics
from nico.core import control, model_selection, robot_description, vision
from nico.core.geometry import rotation_matrices
from nico.core.robot_description import RobotDescription
from nico.experiments import arm_visibility, pointing_step, seen_stop, straight_and_curved
from nico.experiments.figures import pyplot, save_figure
from nico.experiments.thesis_numbers import thesis
from nico.skills.babbling import BabbleDataset
from nico.skills.pointing import adult as adult_pointing
from nico.skills.pointing import plan as pointing_plan
from nico.skills.reaching import itga_protocols as reaching
from nico.skills.reaching import reachability


@dataclasses.dataclass
class ReachConfig:
    targets: int = 100  #: reachable targets per test
    pointing_targets: int = 20  #: out-of-reach targets
    seen_stop_targets: int = 10  #: of those, pointed at with both cameras rendered at every posture
    seed: int = 100  #: seeds the targets (apart from babbling's seed)
    spread: float = float(thesis("sec4_3_physical.spread"))
    step_size: float = 10.0  #: mm, blind ITGA (Fig. 4.8)
    small_step: float = 2.0  #: mm, ITGA(f, J~) of Fig. 4.10
    feedback_width: int = 640  #: resolution of the fine phase of §4.3
    feedback_tolerance: float = 0.0  #: mm; 0 = Table 4.1's stop (first step with alpha = 1)
    #: The step bound as a length of path, the same for every step size: 300 steps of 10 mm. (A 2 mm reach
    #: that J~'s error and two wrist limits sent 6.6 times the straight distance round stopped 44 mm short
    #: at 300 steps.)
    path_budget_mm: float = 3000.0
    robot: str = ""  #: the robot's description (robot.toml); "" = Nico's

    @property
    def description(self) -> RobotDescription:
        return robot_description.load(self.robot)

    def max_steps(self, step_size: float) -> int:
        return int(np.ceil(self.path_budget_mm / step_size))


def _summary(errors: np.ndarray) -> dict:
    return {
        "mean_mm": float(np.mean(errors)),
        "median_mm": float(np.median(errors)),
        "p90_mm": float(np.percentile(errors, 90)),
        "max_mm": float(np.max(errors)),
        "fraction_below_5mm": float(np.mean(errors < 5.0)),
    }


def reach_tests(
    model: reaching.ForwardModel, width: int, config: ReachConfig, say: Callable[[str], None] = lambda _: None
) -> tuple[dict, dict]:
    """Fig. 4.8 (the four variants), Fig. 4.10 (small steps) and the §4.3 protocol on reachable targets seen
    at the babbling resolution. Returns (tests, the first ten Cartesian paths per variant)."""
    robot = config.description
    arm = ArmKinematics(robot=robot)
    rig = vision.peripheral_rig_from_model(width, robot=robot)
    fine_rig = vision.peripheral_rig_from_model(config.feedback_width, robot=robot)
    targets, _ = reaching.visible_targets(arm, rig, config.targets, np.random.default_rng(config.seed))
    tests: dict[str, dict] = {}
    paths: dict[str, list] = {}
    for variant in reaching.ITGA_VARIANTS:
        say(f"ITGA({variant}) step {config.step_size:g} mm")
        steps = config.max_steps(config.step_size)
        results = [
            reaching.reach(model.net, arm, t, variant, config.step_size, max_steps=steps) for t in targets
        ]
        tests[f"{variant}_step{config.step_size:g}"] = {
            **_summary(reaching.final_errors(arm, results, targets)),
            "converged_fraction": float(np.mean([r.converged for r in results])),
            "mean_steps": float(np.mean([r.steps for r in results])),
        }
        paths[variant] = [np.asarray(r.positions) for r in results[:10]]
    say(f"ITGA(fJ~) step {config.small_step:g} mm")
    steps = config.max_steps(config.small_step)
    results = [reaching.reach(model.net, arm, t, "fJ~", config.small_step, max_steps=steps) for t in targets]
    tests[f"fJ~_step{config.small_step:g}"] = _summary(reaching.final_errors(arm, results, targets))
    say(f"§4.3 protocol, feedback at {config.feedback_width}")
    fine = [
        reaching.protocol_4_3(model.net, arm, t, fine_rig, tolerance=config.feedback_tolerance)[1]
        for t in targets
    ]
    tests["protocol_4_3_feedback"] = {
        **_summary(reaching.final_errors(arm, fine, targets)),
        "feedback_steps_fraction": float(np.mean([np.mean(r.perceived) if r.steps else 0.0 for r in fine])),
    }
    return tests, paths


def pointing_tests(model: reaching.ForwardModel, config: ReachConfig) -> tuple[dict, dict]:
    """§5.2: the final angle to the shoulder-target line at out-of-reach targets, blind and with feedback as
    Eq. 5.9 has it, and beyond the thesis both aimed at the line from the shoulder estimated from f̃
    ("blind_aimed", "feedback_aimed")."""
    arm = ArmKinematics()
    fine_rig = vision.peripheral_rig_from_model(config.feedback_width)
    far = pointing_plan.pointing_targets(
        arm, fine_rig, config.pointing_targets, np.random.default_rng(config.seed + 1)
    )
    shoulder = pointing_plan.shoulder_estimate(model.net)
    pointing, paths = {}, {}
    runs = (
        ("blind", None, False),
        ("feedback", reaching.analytic_feedback(arm, fine_rig), False),
        ("blind_aimed", None, True),
        ("feedback_aimed", reaching.analytic_feedback(arm, fine_rig), True),
    )
    for name, feedback, aim in runs:
        options = {"shoulder_estimate": shoulder} if aim else {}
        results = [
            pointing_plan.point_at(model.net, arm, t, feedback=feedback, aim=aim, **options) for t in far
        ]
        angles = [
            pointing_plan.pointing_angle_deg(arm, r.theta, t) for r, t in zip(results, far, strict=True)
        ]
        pointing[name] = {
            **_angle_summary(angles),
            "median_steps": float(np.median([r.steps for r in results])),
        }
        paths[name] = [(np.array([arm(q) for q in r.path]), t) for r, t in zip(results, far, strict=True)]
    adult = [
        adult_pointing.adult_point(model.net, model.net.jacobian, arm.mid_range_deg, t, arm.limits_deg)
        for t in far
    ]
    forearm = [  # the true lower arm: elbow -> hand ball against elbow -> target
        control.pointing_angle(arm.elbow_mm(a.theta), arm(a.theta), t)
        for a, t in zip(adult, far, strict=True)
    ]
    # evaluation only: how far the robot's estimate lies from its true shoulder
    pointing["shoulder_estimate_error_mm"] = float(np.linalg.norm(shoulder - arm.shoulder_mm()))
    pointing["adult"] = {
        **_angle_summary(forearm),
        "aligned": float(np.mean([a.aligned for a in adult])),
        "median_steps": float(np.median([a.steps for a in adult])),
        "median_elbow_deg": float(np.median([a.theta[adult_pointing.ELBOW_COLUMN] for a in adult])),
    }
    return pointing, paths


def _angle_summary(angles_deg) -> dict:
    angles = np.asarray(angles_deg)
    return {
        "mean_deg": float(angles.mean()),
        "max_deg": float(angles.max()),
        "fraction_within_3deg": float(np.mean(angles <= 3.0)),
    }


def run(
    dataset: BabbleDataset,
    config: ReachConfig,
    neck_dataset: BabbleDataset | None = None,
    progress: Callable[[str], None] | None = None,
) -> dict:
    """All tests on ``dataset`` (head fixed); the neck tests too when ``neck_dataset`` is given."""
    say = progress or (lambda _: None)
    start = time.perf_counter()
    width = int(dataset.config["width"])
    say("training the forward model (knee margin)")
    model = reaching.train_forward_model(dataset.theta_deg, dataset.x_mm, config.spread)
    tests, paths = reach_tests(model, width, config, say)
    say("blind ITGA with the cross-validated model")
    tests["cross_validated_model"] = cross_validated_blind(dataset, width, config)
    say("pointing at out-of-reach targets")
    tests["pointing"], pointing_paths = pointing_tests(model, config)
    say("Fig. 5.9: pointing's shoulder phase with the step size held and shortened")
    far = np.array([t for _, t in pointing_paths["blind"]])
    step_runs = pointing_step.run(model.net, ArmKinematics(), far)
    tests["pointing_step"] = step_runs["metrics"]
    say("§5.2: pointing stopped where the robot sees its lower arm aligned with the target")
    tests["seen_stop"] = seen_stop.run(model.net, far[: config.seen_stop_targets], width)["metrics"]
    say("Fig. 5.10: what the right camera sees of the arm while babbling")
    visibility = arm_visibility.run(dataset.theta_deg, width, config.seed + 5)
    tests["fig5_10"] = visibility["metrics"]
    say("reachable-or-not classifier")
    tests["reachability"] = reachability.evaluate(
        model.net,
        ArmKinematics(),
        vision.peripheral_rig_from_model(width),
        seed=config.seed + 3,
    )
    neck = None
    if neck_dataset is not None:
        say("neck-babbled model")
        rig = vision.peripheral_rig_from_model(width)
        neck = _neck_tests(neck_dataset, ArmKinematics(), rig, config, np.random.default_rng(config.seed + 2))
        tests["neck"] = neck["metrics"]
        say("Fig. 5.4: the head-fixed model's feedback reaches at the neck test's targets")
        neck["head_fixed"] = straight_and_curved.feedback_paths(
            model.net, ArmKinematics(), rig, neck["targets"]
        )
        tests["fig5_4"] = straight_and_curved.compare(neck["head_fixed"], neck["guided"])

    metrics = {
        **model_metrics(model, dataset),
        **headline_metrics(tests, config),
        "tests": tests,
        "wall_s": time.perf_counter() - start,
    }
    if neck is not None:
        metrics["neck_blind_mean_error_mm"] = neck["metrics"]["blind"]["mean_mm"]
        metrics["neck_feedback_curvature"] = neck["metrics"]["feedback_curvature_median"]
    return {
        "metrics": metrics,
        "model": model,
        "paths": paths,
        "neck": neck,
        "pointing_paths": pointing_paths,
        "pointing_step": step_runs,
        "fig5_10": visibility,
    }


def blind(net, width: int, config: ReachConfig) -> dict:
    """Blind ITGA(f~, J~) as in Fig. 4.8 on ``net``, at reach_tests' targets."""
    arm = ArmKinematics()
    rig = vision.peripheral_rig_from_model(width)
    targets, _ = reaching.visible_targets(arm, rig, config.targets, np.random.default_rng(config.seed))
    steps = config.max_steps(config.step_size)
    results = [reaching.reach(net, arm, t, "f~J~", config.step_size, max_steps=steps) for t in targets]
    return _summary(reaching.final_errors(arm, results, targets))


def knee_model_blind(dataset: BabbleDataset, width: int, config: ReachConfig) -> dict:
    """Blind ITGA(f~, J~) as in Fig. 4.8 on the knee-margin forward model of another babbling ``dataset``
    (e.g. one whose balls were located by another method), with that model's numbers."""
    model = reaching.train_forward_model(dataset.theta_deg, dataset.x_mm, config.spread)
    return {**blind(model.net, width, config), **model_metrics(model, dataset)}


def cross_validated_blind(dataset: BabbleDataset, width: int, config: ReachConfig) -> dict:
    """Beyond the thesis: blind ITGA(f~, J~) as in Fig. 4.8, on a forward model with every centre and its
    spread and ridge chosen by 5-fold cross-validation on the babbling samples (nico.core.model_selection)."""
    cv = model_selection.fit_cross_validated(dataset.theta_deg, dataset.x_mm)
    return {
        **blind(cv.net, width, config),
        "hidden_units": cv.net.num_centers,
        "spread": cv.spread,
        "ridge": cv.ridge,
        "cv_rmse_mm": cv.cv_rmse,
    }


def model_metrics(model: reaching.ForwardModel, dataset: BabbleDataset) -> dict:
    return {
        "samples": len(dataset),
        "hidden_units": model.net.num_centers,
        "margin_mm": model.margin_mm,
        "spread": model.spread,
        "training_rmse_mm": float(model.net.training_curve[-1]),
        "perception_mean_error_mm": float(dataset.perception_error_mm.mean()),
    }


def headline_metrics(tests: dict, config: ReachConfig) -> dict:
    """The headline numbers, by name, from the tests that ran."""
    out = {}
    blind = tests.get(f"f~J~_step{config.step_size:g}")
    if blind:
        out["blind_mean_error_mm"] = blind["mean_mm"]
        out["blind_fraction_below_5mm"] = blind["fraction_below_5mm"]
        out["fJ_step2_mean_error_mm"] = tests[f"fJ~_step{config.small_step:g}"]["mean_mm"]
        out["feedback_640_mean_error_mm"] = tests["protocol_4_3_feedback"]["mean_mm"]
    if "cross_validated_model" in tests:
        out["blind_cv_model_mean_error_mm"] = tests["cross_validated_model"]["mean_mm"]
    if "pointing" in tests:
        out["pointing_max_angle_deg"] = tests["pointing"]["blind"]["max_deg"]
        out["pointing_feedback_max_angle_deg"] = tests["pointing"]["feedback"]["max_deg"]
        out["pointing_fraction_within_3deg"] = tests["pointing"]["blind"]["fraction_within_3deg"]
        out["pointing_aimed_max_angle_deg"] = tests["pointing"]["blind_aimed"]["max_deg"]
        out["pointing_aimed_fraction_within_3deg"] = tests["pointing"]["blind_aimed"]["fraction_within_3deg"]
        out["adult_pointing_mean_forearm_angle_deg"] = tests["pointing"]["adult"]["mean_deg"]
        out["adult_pointing_median_steps"] = tests["pointing"]["adult"]["median_steps"]
    if "reachability" in tests:
        out["reachability_accuracy"] = tests["reachability"]["accuracy"]
    return out


def _neck_tests(
    dataset: BabbleDataset,
    arm: ArmKinematics,
    rig: vision.StereoRig,
    config: ReachConfig,
    rng: np.random.Generator,
) -> dict:
    """§5.1: f: θarm -> x' = R x (Eq. 5.4) learned with the neck moving; reaching with the head back at its
    start posture, blind and with visual feedback (Eq. 5.5, 1 mm steps as in Fig. 5.4)."""
    # the whole curve's margins: the ignored head translation keeps the training error above the usual ones
    model = reaching.train_forward_model(dataset.theta_deg, dataset.x_start_frame_mm, config.spread, None)
    targets, _ = reaching.visible_targets(arm, rig, config.targets, rng)
    blind = [reaching.reach(model.net, arm, t, "f~J~", config.step_size) for t in targets]
    guided = straight_and_curved.feedback_paths(model.net, arm, rig, targets)
    # The 9-input variant (θarm, θgyro) -> x in the current eye frame, compared by held-out RMSE.
    inputs9 = np.hstack([dataset.theta_deg, np.degrees(dataset.head_rotation)])
    half = len(dataset) // 2
    net6 = reaching.train_forward_model(
        dataset.theta_deg[:half], dataset.x_start_frame_mm[:half], config.spread, None
    )
    net9 = reaching.train_forward_model(inputs9[:half], dataset.x_mm[:half], config.spread, None)
    rmse6 = np.sqrt(
        np.mean(
            np.sum((net6.net.predict(dataset.theta_deg[half:]) - dataset.truth_start_frame_mm[half:]) ** 2, 1)
        )
    )
    rmse9 = np.sqrt(np.mean(np.sum((net9.net.predict(inputs9[half:]) - dataset.truth_mm[half:]) ** 2, 1)))
    return {
        "metrics": {
            "samples": len(dataset),
            "hidden_units": model.net.num_centers,
            "margin_mm": model.margin_mm,
            "blind": _summary(reaching.final_errors(arm, blind, targets)),
            "feedback": _summary(np.asarray(guided["errors_mm"])),
            "feedback_curvature_median": float(np.median(guided["curvature"])),
            # what the model learns against the truth, and the head's ignored translation's share of it
            "sample_error_mm_mean": _mean_distance(dataset.x_start_frame_mm, dataset.truth_start_frame_mm),
            "translation_error_mm_mean": _mean_distance(
                np.einsum("nij,nj->ni", rotation_matrices(dataset.true_head_rotation), dataset.truth_mm),
                dataset.truth_start_frame_mm,
            ),
            "gyro_rotation_error_deg_mean": float(
                np.degrees(np.linalg.norm(dataset.head_rotation - dataset.true_head_rotation, axis=1)).mean()
            ),
            "heldout_rmse_6input_mm": float(rmse6),
            "heldout_rmse_9input_mm": float(rmse9),
        },
        "guided": guided,
        "targets": targets,
    }


def _mean_distance(a: np.ndarray, b: np.ndarray) -> float:
    return float(np.linalg.norm(a - b, axis=1).mean())


def write(result: dict, folder: Path) -> dict[str, Path]:
    """The forward model and the figures in ``folder``."""
    folder.mkdir(parents=True, exist_ok=True)
    files = {"model": folder / "forward_model.rbfn"}
    result["model"].net.save(str(files["model"]))
    files.update(_figures(result, folder))
    return files


def knee_figure(model: reaching.ForwardModel, path: Path) -> Path:
    """Hidden-layer size versus margin with the two fitted lines and the chosen knee (Fig. 4.5/4.6)."""
    plt = pyplot()
    knee = model.knee
    reached = model.sizes >= 0
    margins, sizes = model.margins[reached], model.sizes[reached]
    fig, ax = plt.subplots(figsize=(5, 3.5))
    ax.plot(margins, sizes, "o", ms=3, label="OLS hidden units")
    split = margins[knee.split_index]
    for line, xs in ((knee.left, [margins[0], split]), (knee.right, [split, margins[-1]])):
        xs = np.array(xs)
        ax.plot(xs, line.slope * xs + line.intercept, "-")
    ax.axvline(knee.margin, color="k", ls="--", lw=1, label=f"knee {knee.margin:g} mm")
    ax.set(xlabel="margin [mm]", ylabel="hidden units", title="Knee heuristic (Fig. 4.5/4.6)")
    ax.legend()
    return save_figure(fig, path)


def errors_figure(tests: dict, path: Path) -> Path:
    """Mean and median final error of each reaching test."""
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(6, 3.5))
    names = [k for k in tests if k.startswith(("f~", "fJ", "protocol"))]
    ax.bar(range(len(names)), [tests[n]["mean_mm"] for n in names], label="mean")
    ax.plot(range(len(names)), [tests[n]["median_mm"] for n in names], "k_", ms=20, label="median")
    ax.axhline(5.0, color="r", ls=":", lw=1, label="5 mm")
    ax.set_xticks(range(len(names)), names, rotation=30, ha="right", fontsize=8)
    ax.set(ylabel="final error [mm]", title="Reaching error by ITGA variant (true arm)")
    ax.set_yscale("log")
    ax.legend(fontsize=8)
    return save_figure(fig, path)


def pointing_figure(paths: dict, shoulder: np.ndarray, path: Path) -> Path:
    """Figs. 5.8/5.9: the angle between the arm line and the shoulder-target line along every pointing
    movement, aimed and as Eq. 5.9 has it, and the first movement's hand path about that line."""
    plt = pyplot()
    fig, (ax_angle, ax_path) = plt.subplots(1, 2, figsize=(10, 3.8))
    styles = {"blind": ("0.55", "Eq. 5.9"), "blind_aimed": ("C0", "aimed at the shoulder f~ implies")}
    for name, (color, label) in styles.items():
        for i, (hand, target) in enumerate(paths[name]):
            angles = [control.pointing_angle(shoulder, h, target) for h in hand]
            ax_angle.plot(angles, color=color, lw=0.8, label=label if i == 0 else None)
        hand, target = paths[name][0]
        axis = (target - shoulder) / np.linalg.norm(target - shoulder)
        along = (hand - shoulder) @ axis
        across = np.linalg.norm((hand - shoulder) - np.outer(along, axis), axis=1)
        ax_path.plot(along, across, color=color, label=label)
        ax_path.plot(along[-1], across[-1], "o", color=color)
    ax_angle.axhline(3.0, color="r", ls=":", lw=1, label="3°")
    ax_angle.set(xlabel="step", ylabel="arm line to target line [deg]", title="Pointing (Figs. 5.8/5.9)")
    ax_angle.set_yscale("log")
    ax_angle.legend(fontsize=8)
    ax_path.axhline(0.0, color="k", lw=1, label="shoulder-target line")
    ax_path.set(
        xlabel="along the shoulder-target line [mm]",
        ylabel="hand's distance from it [mm]",
        title="The first target's hand path",
    )
    ax_path.legend(fontsize=8)
    return save_figure(fig, path)


def _figures(result: dict, folder: Path) -> dict[str, Path]:
    out = {
        "fig_knee": knee_figure(result["model"], folder / "knee.png"),
        "fig_errors": errors_figure(result["metrics"]["tests"], folder / "reach_errors.png"),
        "fig_pointing": pointing_figure(
            result["pointing_paths"], ArmKinematics().shoulder_mm(), folder / "pointing.png"
        ),
    }
    out["fig5_9"] = pointing_step.figure(result["pointing_step"], folder / "fig5_9.png")
    out["fig5_10"] = arm_visibility.figure(result["fig5_10"], folder / "fig5_10.png")
    neck = result["neck"]
    if neck is not None:
        i = straight_and_curved.representative(neck["head_fixed"], neck["guided"])
        out["fig5_4"] = straight_and_curved.figure(
            neck["head_fixed"], neck["guided"], ArmKinematics(), neck["targets"][i], i, folder / "fig5_4.png"
        )
    return out

"""§5.1, Figs. 5.3, 5.5 and 5.6: why the neck-babbled forward model bends the reaching path. Fig. 5.3 puts
the right eye camera's and the hand's positions at 1000 random arm and neck postures side by side (the
scene's exact kinematics, nothing rendered); the neck's normal range is the one at which their spreads'
ratio is the thesis's (``derive_neck_range``, BabbleConfig's default). Fig. 5.5 reaches with visual
feedback at 1 mm steps with two models babbled with the neck moving, within its normal range and within
each neck joint's range enlarged by 25 %; Fig. 5.6 reaches with the normal-range model at larger steps.
Babbling uses the analytic stereo perception (no rendering); reaches start at the mid-range posture and are
scored on the true hand path."""

from __future__ import annotations

import dataclasses

import numpy as np

from nico.body.kinematics import ARM_JOINTS, HAND_SITE, NECK_JOINTS, ArmKinematics
from nico.core import vision
from nico.core.paths import scene_path
from nico.core.robot_description import NICO
from nico.experiments.figures import pyplot, save_figure
from nico.experiments.path_shape import more_curved, paired_note, path_length_ratio
from nico.experiments.thesis import Context, Outcome, thesis
from nico.skills.babbling import BabbleConfig, BabbleDataset
from nico.skills.reaching import itga_protocols as reaching

EYE = NICO.right_camera  #: the camera of Fig. 5.3
POSTURES = 1000  #: Fig. 5.3's random postures
RATIO = float(thesis("sec5_1_neck.hand_vs_eye_position_sd_ratio_approx"))  #: Fig. 5.3's hand/eye spread ratio
DERIVATION_SEED = 53  #: the postures the neck range is derived at; Fig. 5.3's own are drawn anew
ENLARGEMENT = thesis("sec5_1_neck.fig5_5_neck_range_enlargement")
STEP_MM = float(thesis("sec5_1_neck.fig5_4_step_size_mm"))
LARGER_STEPS_MM = (5.0, 10.0)  #: Fig. 5.6's larger steps (the thesis gives no value)
MAX_STEPS = 1000


def _babble_config(ctx: Context, enlarged: bool) -> BabbleConfig:
    normal = BabbleConfig().neck_range
    return BabbleConfig(  # the same seed for both: the same arm postures, only the neck's range differs
        samples=150 if ctx.quick else 400,
        seed=ctx.seed + 1,
        perception="analytic",
        neck=True,
        neck_range=normal * (1.0 + ENLARGEMENT) if enlarged else normal,
    )


def prefetch(ctx: Context) -> None:
    ctx.dataset(_babble_config(ctx, False))
    ctx.dataset(_babble_config(ctx, True))


def eye_and_hand_positions(neck_range: float, count: int, rng: np.random.Generator) -> tuple:
    """Fig. 5.3: the right eye camera's and the hand ball's positions [mm] in the trunk-fixed world frame at
    ``count`` random postures: the arm uniform in its joint ranges, the neck as babbling draws it
    (uniform within ``neck_range`` of each joint's range about the babbling posture).
    Returns (eye, hand), each (count, 3)."""
    from nico._core import sim

    world = sim.World(str(scene_path("reach")))
    world.reset_to_keyframe(BabbleConfig().start_keyframe)
    start = world.joint_positions.copy()
    ranges = {j.name: (j.range_min, j.range_max) for j in world.joints}
    eye, hand = [], []
    for _ in range(count):
        q = start.copy()
        for name in ARM_JOINTS:
            q[world.joint_index(name)] = rng.uniform(*ranges[name])
        for name in NECK_JOINTS:
            low, high = ranges[name]
            half = 0.5 * neck_range * (high - low)
            centre = start[world.joint_index(name)]
            q[world.joint_index(name)] = np.clip(rng.uniform(centre - half, centre + half), low, high)
        world.joint_positions = q
        world.forward_kinematics()
        eye.append(np.asarray(world.camera_pose(EYE))[:3, 3] * 1000.0)
        hand.append(np.asarray(world.site_position(HAND_SITE)) * 1000.0)
    return np.array(eye), np.array(hand)


def spread_mm(points: np.ndarray) -> float:
    """The positions' standard deviation: the root-mean-square distance from their mean [mm]."""
    return float(np.sqrt(np.sum(np.var(points, axis=0))))


def hand_over_eye(neck_range: float, count: int, seed: int) -> float:
    """Fig. 5.3's measurement: the hand's over the eye's position spread at ``count`` postures drawn with
    ``seed``."""
    eye, hand = eye_and_hand_positions(neck_range, count, np.random.default_rng(seed))
    return spread_mm(hand) / spread_mm(eye)


def derive_neck_range(ratio: float = RATIO, count: int = POSTURES, seed: int = DERIVATION_SEED) -> float:
    """The neck range (share of each neck joint's range, as BabbleConfig.neck_range) at which Fig. 5.3's
    measurement gives ``ratio``, by bisection to 1e-4. Every range is measured at the same postures (one
    seed), so the ratio falls smoothly as the range widens: the hand does not move with the neck, the eye
    does."""
    low, high = 1e-3, 1.0
    if not hand_over_eye(high, count, seed) < ratio < hand_over_eye(low, count, seed):
        raise ValueError(f"no neck range in [{low:g}, {high:g}] gives a hand/eye spread ratio of {ratio:g}")
    while high - low > 1e-4:
        middle = 0.5 * (low + high)
        low, high = (middle, high) if hand_over_eye(middle, count, seed) > ratio else (low, middle)
    return 0.5 * (low + high)


def reach_task(dataset: BabbleDataset, targets: np.ndarray, step_mm: float) -> dict:
    """Learns f~: θarm -> x' (Eq. 5.4) from the neck babbling and reaches every target with visual feedback
    (Eq. 5.5) at ``step_mm``; returns each true hand path's curvature and final error, and the paths [mm]."""
    arm = ArmKinematics()
    rig = vision.peripheral_rig_from_model(int(dataset.config["width"]), int(dataset.config["height"]))
    model = reaching.train_forward_model(dataset.theta_deg, dataset.x_start_frame_mm, margins=None)
    feedback = reaching.analytic_feedback(arm, rig)
    results = [
        reaching.reach(model.net, arm, t, "f~J~", step_mm, feedback=feedback, max_steps=MAX_STEPS)
        for t in targets
    ]
    paths = [np.array([arm(arm.mid_range_deg), *(arm(th) for th in r.path)]) for r in results]
    return {
        "curvature": [reaching.path_curvature(p) for p in paths],
        "length_ratio": [path_length_ratio(p) for p in paths],
        "errors_mm": reaching.final_errors(arm, results, targets).tolist(),
        "converged": [bool(r.converged) for r in results],
        "paths": paths,
        "hidden_units": model.net.num_centers,
    }


def _summary(task: dict) -> dict:
    curvature, errors = np.asarray(task["curvature"]), np.asarray(task["errors_mm"])
    return {
        "curvature_median": float(np.median(curvature)),
        "curvature_mean": float(np.mean(curvature)),
        "length_ratio_median": float(np.median(task["length_ratio"])),
        "final_error_mean_mm": float(np.mean(errors)),
        "final_error_max_mm": float(np.max(errors)),
        "converged_fraction": float(np.mean(task["converged"])),
        "hidden_units": int(task["hidden_units"]),
    }


def scatter_figure(eye: np.ndarray, hand: np.ndarray, path) -> object:
    """Fig. 5.3: the eye camera (black) and the hand (grey) from above and from the side."""
    plt = pyplot()
    fig, axes = plt.subplots(1, 2, figsize=(9, 4.2))
    for ax, (i, j), view in zip(axes, ((0, 1), (0, 2)), ("from above", "from the side"), strict=True):
        ax.scatter(hand[:, i], hand[:, j], s=3, color="0.6", label="end effector (hand ball)")
        ax.scatter(eye[:, i], eye[:, j], s=3, color="k", label=f"right eye camera ({EYE})")
        ax.set(
            xlabel=f"{'xyz'[i]} [mm]", ylabel=f"{'xyz'[j]} [mm]", title=f"{len(eye)} random postures, {view}"
        )
        ax.set_aspect("equal", adjustable="datalim")
    axes[0].legend(fontsize=8, loc="best", markerscale=3)
    fig.suptitle("Fig. 5.3: arm and neck postures in the body-centred (trunk-fixed world) frame", fontsize=10)
    return save_figure(fig, path)


def _chord_plane(paths: list[np.ndarray]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The origin and axes of the plane through the first path's chord that shows the paths' largest
    deviation from it."""
    origin, chord = paths[0][0], paths[0][-1] - paths[0][0]
    along = chord / np.linalg.norm(chord)
    offsets = np.vstack(paths) - origin
    across = offsets - np.outer(offsets @ along, along)
    farthest = across[np.argmax(np.linalg.norm(across, axis=1))]
    norm = np.linalg.norm(farthest)
    side = farthest / norm if norm > 1e-9 else np.cross(along, [0.0, 1.0, 0.0])
    return origin, along, side / np.linalg.norm(side)


def paths_figure(paths: dict[str, np.ndarray], curvatures: dict[str, list], title: str, path) -> object:
    """One target's hand paths, projected on the plane of their chord and greatest deviation, beside the
    curvature distributions over all targets."""
    plt = pyplot()
    fig, (left, right) = plt.subplots(1, 2, figsize=(10, 4.2))
    origin, along, side = _chord_plane(list(paths.values()))
    for k, (label, p) in enumerate(paths.items()):
        d = p - origin
        left.plot(d @ along, d @ side, "-", color=f"C{k}", lw=1.2, label=f"{label} ({len(p) - 1} steps)")
    end = paths[next(iter(paths))][-1] - origin
    left.plot([0.0, end @ along], [0.0, end @ side], "k:", lw=1, label="straight line")
    left.plot([0.0], [0.0], "ko", ms=5, label="start")
    left.plot([end @ along], [end @ side], "k*", ms=10, label="end")
    left.set(xlabel="along start → end [mm]", ylabel="off the straight line [mm]", title="one target")
    left.legend(fontsize=8)
    values = list(curvatures.values())
    right.boxplot(values, showfliers=True)
    right.set_xticks(range(1, len(values) + 1), list(curvatures), fontsize=8)
    right.set_yscale("log")
    right.set(ylabel="path curvature (max deviation / chord)", title=f"all {len(values[0])} targets")
    fig.suptitle(title, fontsize=10)
    return save_figure(fig, path)


def _representative(a: dict, b: dict) -> int:
    """The target whose curvature difference b - a is the median one among those both reaches converged on
    (all targets if none)."""
    both = np.flatnonzero(np.asarray(a["converged"]) & np.asarray(b["converged"]))
    both = both if both.size else np.arange(len(a["converged"]))
    difference = np.asarray(b["curvature"])[both] - np.asarray(a["curvature"])[both]
    return int(both[np.argsort(difference)[len(difference) // 2]])


def run(ctx: Context) -> Outcome:
    prefetch(ctx)
    folder = ctx.folder("neck")
    rng = np.random.default_rng(ctx.seed + 300)
    normal_range = BabbleConfig().neck_range
    ctx.status("neck: deriving the neck range from Fig. 5.3's measurement")
    derived_range = derive_neck_range()
    eye, hand = eye_and_hand_positions(normal_range, POSTURES, rng)
    eye_full, hand_full = eye_and_hand_positions(1.0, POSTURES, rng)
    ratio, ratio_full = spread_mm(hand) / spread_mm(eye), spread_mm(hand_full) / spread_mm(eye_full)

    n = 10 if ctx.quick else 100
    arm = ArmKinematics()
    targets, _ = reaching.visible_targets(arm, vision.peripheral_rig_from_model(320, 240), n, rng)
    ctx.status(
        f"neck: waiting for neck babbling (normal range and enlarged by {ENLARGEMENT:.0%}), {n} targets"
    )
    datasets = {}
    for enlarged in (False, True):
        config = _babble_config(ctx, enlarged)
        datasets[enlarged] = ctx.dataset(config).result()
    runs = {("normal", STEP_MM): (False, STEP_MM), ("enlarged", STEP_MM): (True, STEP_MM)}
    runs |= {("normal", s): (False, s) for s in LARGER_STEPS_MM}
    futures = {k: ctx.executor.submit(reach_task, datasets[e], targets, s) for k, (e, s) in runs.items()}
    tasks = {k: f.result() for k, f in futures.items()}
    summaries = {f"{r}_step{s:g}": _summary(t) for (r, s), t in tasks.items()}

    normal, enlarged = tasks[("normal", STEP_MM)], tasks[("enlarged", STEP_MM)]
    i = _representative(normal, enlarged)
    normal_share = f"±{normal_range / 2:.1%}"
    ranges = f"{normal_share} and ±{normal_range * (1 + ENLARGEMENT) / 2:.2%} of each neck joint's range"
    fig55 = paths_figure(
        {"normal neck range": normal["paths"][i], f"enlarged by {ENLARGEMENT:.0%}": enlarged["paths"][i]},
        {"normal": normal["curvature"], f"+{ENLARGEMENT:.0%}": enlarged["curvature"]},
        f"Fig. 5.5: feedback reaching at {STEP_MM:g} mm steps, neck babbled within {ranges}",
        folder / "fig5_5_neck_range.png",
    )
    steps = (STEP_MM, *LARGER_STEPS_MM)
    j = _representative(normal, tasks[("normal", LARGER_STEPS_MM[-1])])
    fig56 = paths_figure(
        {f"step {s:g} mm": tasks[("normal", s)]["paths"][j] for s in steps},
        {f"{s:g} mm": tasks[("normal", s)]["curvature"] for s in steps},
        "Fig. 5.6: feedback reaching with the normal-range neck model at three step sizes",
        folder / "fig5_6_step_size.png",
    )
    fig53 = scatter_figure(eye, hand, folder / "fig5_3_eye_hand_scatter.png")

    c = {k: v["curvature_median"] for k, v in summaries.items()}
    normal_c, enlarged_c = c[f"normal_step{STEP_MM:g}"], c[f"enlarged_step{STEP_MM:g}"]
    larger = {s: c[f"normal_step{s:g}"] for s in LARGER_STEPS_MM}
    metrics = {
        "neck_range": normal_range,
        "neck_range_derived": derived_range,
        "fig5_3_hand_over_eye_sd": ratio,
        "fig5_3_hand_over_eye_sd_full_neck_range": ratio_full,
        "fig5_3_hand_sd_mm": spread_mm(hand),
        "fig5_3_eye_sd_mm": spread_mm(eye),
        "fig5_3_eye_sd_full_neck_range_mm": spread_mm(eye_full),
        "fig5_5_curvature_median_normal": normal_c,
        "fig5_5_curvature_median_enlarged": enlarged_c,
        "fig5_5_more_curved": more_curved(normal, enlarged),
        **{f"fig5_6_curvature_median_step{s:g}": larger[s] for s in LARGER_STEPS_MM},
        **{
            f"fig5_6_more_curved_step{s:g}": more_curved(normal, tasks[("normal", s)])
            for s in LARGER_STEPS_MM
        },
        "reaches": summaries,
        "targets": n,
        "babbling": {str(e): dataclasses.asdict(_babble_config(ctx, e)) for e in (False, True)},
    }
    samples = f"{len(datasets[False])} analytic-perception samples at 320x240 per model, {n} targets"
    notes = {
        "neck.range": (
            f"babbling's neck range, {normal_share} of each joint's range about the babbling posture; "
            f"derived anew here: {derived_range:.4f} (bisection of Fig. 5.3's measurement at {POSTURES} "
            f"postures of seed {DERIVATION_SEED} for a ratio of {RATIO:g})"
        ),
        "neck.hand_over_eye": (
            f"{POSTURES} postures other than the derivation's, the neck as babbling draws it "
            f"({normal_share} of each joint's range): the eye moves {spread_mm(eye):.1f} mm, the hand "
            f"{spread_mm(hand):.0f} mm (RMS about the mean)"
        ),
        "neck.hand_over_eye_full_range": (
            f"the eye over each neck joint's whole range moves {spread_mm(eye_full):.1f} mm"
        ),
        "neck.curvature_normal": (
            f"{samples}; largest deviation from the start-end chord over its length, true hand path"
        ),
        "neck.curvature_enlarged": (
            f"{paired_note(metrics['fig5_5_more_curved'])}; both models babbled with the same seed (the "
            "same arm postures), only the neck's range differs"
        ),
    }
    base = summaries[f"normal_step{STEP_MM:g}"]
    for s in LARGER_STEPS_MM:
        paired, run_s = metrics[f"fig5_6_more_curved_step{s:g}"], summaries[f"normal_step{s:g}"]
        notes[f"neck.curvature_step{s:g}"] = (
            f"{paired_note(paired)}; against {normal_c:.4f} at {STEP_MM:g} mm; median path over chord "
            f"length {run_s['length_ratio_median']:.3f} against {base['length_ratio_median']:.3f}; "
            f"mean final error {run_s['final_error_mean_mm']:.2f} mm"
        )
    return Outcome(metrics, notes, [fig53, fig55, fig56])

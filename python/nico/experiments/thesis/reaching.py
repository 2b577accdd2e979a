"""§4.3, §5.1 and §5.2 on the robot's own babbling (``nico.experiments.reach_tests``): 400 samples from
rendered images at 320x240 with the head fixed, and 400 with the neck moving (gyro-corrected); the forward
model by the knee margin; blind ITGA, the §4.3 two-resolution protocol on the kinematic arm and on
the simulated robot itself (motors, rendered images), the neck-babbled model (Fig. 5.4) and pointing at
out-of-reach targets (Fig. 5.9) with the reachable-or-not classifier."""

from __future__ import annotations

from nico.core import vision
from nico.experiments import reach_tests as reach_experiment
from nico.experiments import robot_reach
from nico.experiments.path_shape import paired_note
from nico.experiments.thesis import Context, Outcome
from nico.skills.babbling import BabbleConfig


def babble_config(ctx: Context, neck: bool, ball_method: str = "centroid") -> BabbleConfig:
    """The robot's babbling: rendered (analytic in a quick run), the balls located by ``ball_method``."""
    perception, samples = ("analytic", 150) if ctx.quick else ("rendered", 400)
    return BabbleConfig(
        samples=samples, seed=ctx.seed + int(neck), perception=perception, neck=neck, ball_method=ball_method
    )


def prefetch(ctx: Context) -> None:
    ctx.dataset(babble_config(ctx, False))
    ctx.dataset(babble_config(ctx, True))
    if not ctx.quick:  # analytic babbling locates no ball image: the methods differ only when rendered
        ctx.dataset(babble_config(ctx, False, "outline"))


def _seen(movement: dict) -> str:
    """How often the robot saw its lower arm along the movements, and the true lower arm's angle to the
    target where the seen one stopped them, if any did."""
    seen = (
        f"; the lower arm and the hand seen in both images at {movement['seen_fraction']:.0%} of the "
        "postures passed (elsewhere it is out of view, cut to a stub by the image's edge, or seen too "
        "nearly end on to show a direction)"
    )
    angle = movement["stopped_true_forearm_angle_deg_mean"]
    return seen + ("" if angle is None else f"; where it stopped, the true lower arm lay {angle:.1f}° off")


def headline(metrics: dict) -> dict:
    """`nico experiment reach-summary`'s numbers, under the names scripts rely on, from run()'s metrics."""
    names = {
        "blind_mean_mm": "blind_mean_error_mm",
        "blind_frac_below_5mm": "blind_fraction_below_5mm",
        "fJ_step2_mean_mm": "fJ_step2_mean_error_mm",
        "feedback_mean_mm": "feedback_640_mean_error_mm",
        "robot_feedback_mean_mm": "robot_feedback_mean_mm",
        "neck_blind_mean_mm": "neck_blind_mean_error_mm",
        "neck_curvature": "neck_feedback_curvature",
        "blind_cv_model_mean_mm": "blind_cv_model_mean_error_mm",
        "pointing_max_angle_deg": "pointing_max_angle_deg",
        "pointing_fraction_within_3deg": "pointing_fraction_within_3deg",
        "samples": "samples",
        "hidden_units": "hidden_units",
        "margin_mm": "margin_mm",
    }
    return {short: metrics[long] for short, long in names.items() if long in metrics}


def run(ctx: Context) -> Outcome:
    prefetch(ctx)
    config = reach_experiment.ReachConfig(
        targets=10 if ctx.quick else 100,
        pointing_targets=5 if ctx.quick else 20,
        seen_stop_targets=2 if ctx.quick else 10,
        seed=ctx.seed + 100,
    )
    ctx.status("reaching: waiting for babbling (head fixed, then with the neck)")
    base = ctx.dataset(babble_config(ctx, False)).result()
    neck = ctx.dataset(babble_config(ctx, True)).result()
    result = reach_experiment.run(base, config, neck, progress=lambda s: ctx.status(f"reaching: {s}"))
    files = reach_experiment.write(result, ctx.folder("reaching"))
    m = result["metrics"]
    t = m["tests"]
    if not ctx.quick:
        ctx.status("reaching: blind on the model of the babbling that fitted the balls' outlines")
        outline = ctx.dataset(babble_config(ctx, False, "outline")).result()
        t["outline_babbling"] = reach_experiment.knee_model_blind(outline, int(base.config["width"]), config)
    ctx.status(f"reaching: §4.3 on the robot, {config.targets} targets, by blob centroid and by outline")
    on_robot = robot_reach.run(
        str(files["model"]), config.targets, config.seed + 4, ctx.executor, ball_methods=vision.BALL_METHODS
    )
    t["on_robot"], t["on_robot_outline"] = robot, robot_outline = on_robot["centroid"], on_robot["outline"]
    m["robot_feedback_mean_mm"] = robot["mean_mm"]
    m["robot_feedback_p95_mm"] = robot["p95_mm"]
    m["robot_feedback_outline_mean_mm"] = robot_outline["mean_mm"]
    blind = t[f"f~J~_step{config.step_size:g}"]
    cv = t["cross_validated_model"]
    pointing = t["pointing"]["blind"]
    fig54, steps = t["fig5_4"], t["pointing_step"]
    fixed, adaptive = steps["fixed"], steps["adaptive"]
    vis, seen = t["fig5_10"], t["seen_stop"]
    eq5_9, held = seen["eq5_9"], seen["elbow_held"]
    aimed = t["pointing"]["blind_aimed"]
    outline_blind = t.get("outline_babbling")
    c = base.config
    located = " (blob centroids)" if c["perception"] == "rendered" else ""
    babbling = f"{len(base)} samples, {c['perception']} perception{located} at {c['width']} px"
    notes = {
        "reaching.hidden_units": f"{babbling}; knee margin {m['margin_mm']:.2f} mm, spread {m['spread']:g}",
        "reaching.blind": f"mean {blind['mean_mm']:.2f} mm, max {blind['max_mm']:.1f} mm; {babbling}"
        + (
            ": rendered babbling adds the blob centroid's error (a ball partly hidden by the hand kept, as "
            "the thesis's centroid cannot tell) that the analytic simulation (itga_resolution) leaves out"
            if located
            else ""
        ),
        "reaching.blind_cross_validated": (
            f"beyond the thesis (nico.core.model_selection): {cv['hidden_units']} centres, spread "
            f"{cv['spread']:g}, ridge {cv['ridge']:g} by 5-fold CV on the babbling samples; "
            f"mean {cv['mean_mm']:.2f} mm, max {cv['max_mm']:.1f} mm"
        ),
        "reaching.feedback_640": (
            "10 mm blind to 50 mm, then 5 mm steps with the hand seen; kinematic arm, "
            f"{config.targets} targets"
        ),
        "reaching.robot_feedback": (
            "the same protocol on the simulated robot: the C++ ReachController lock-step with the motors, "
            f"target and hand located in rendered images by their blob centroids; {robot['seen']} of "
            f"{config.targets} targets seen, p95 {robot['p95_mm']:.2f} mm, hand seen on "
            f"{robot['mean_feedback_ticks']:.1f} of {robot['mean_ticks']:.1f} ticks"
        ),
        "reaching.robot_feedback_outline": (
            "beyond the thesis: the same reaches (model, targets, robots), the balls located by their fitted "
            f"outlines and a hand ball partly hidden not used; p95 {robot_outline['p95_mm']:.2f} mm, hand "
            f"seen on {robot_outline['mean_feedback_ticks']:.1f} of {robot_outline['mean_ticks']:.1f} ticks"
        ),
        "reaching.neck_blind": (
            f"the neck babbles within ±{neck.config['neck_range'] / 2:.1%} of each neck joint's range "
            "(Fig. 5.3's hand/eye ratio of 3: the neck experiment); the model's margin by the knee over "
            f"its whole training curve ({t['neck']['margin_mm']:g} mm, {t['neck']['hidden_units']} "
            "centres); the samples are rotated by the realistic gyro's integral since the start, whose "
            "error grows over the babbling (bias and scale error: "
            f"{t['neck']['gyro_rotation_error_deg_mean']:.2f}° mean against the true rotation). The "
            f"samples' x' lie {t['neck']['sample_error_mm_mean']:.0f} mm from the true start-frame "
            f"positions on average, {t['neck']['translation_error_mm_mean']:.0f} mm with the true "
            "rotation (the ignored translation alone)"
        ),
        "reaching.neck_curvature": (
            "largest distance of the true hand path from its start-end chord over the chord's length, "
            f"{config.targets} targets; {paired_note(fig54['more_curved'])} than the head-fixed model's"
        ),
        "reaching.fig5_4_head_fixed_curvature": (
            f"the head-fixed model's feedback reaches at the same targets and 1 mm steps; path over chord "
            f"length {fig54['length_ratio_median_head_fixed']:.2f} against the neck model's "
            f"{fig54['length_ratio_median_neck']:.2f}"
        ),
        "reaching.fig5_4_curvature_ratio": "the two median curvatures' ratio",
        "reaching.fig5_9_fixed_step": (
            f"{steps['targets']} out-of-reach targets, {steps['steps']} shoulder steps of "
            f"{steps['step_mm']:g} mm from where the elbow is dropped, aimed as the controller aims; "
            f"median {fixed['sign_changes_median']:g} crossings of the line (late RMS offset "
            f"{fixed['late_rms_offset_mm_median']:.1f} mm)"
        ),
        "reaching.fig5_9_adaptive_step": (
            f"the controller's own shoulder phase (its last step shortened to the remaining distance), held "
            f"where it stops: median {adaptive['sign_changes_median']:g} crossings, late RMS offset "
            f"{adaptive['late_rms_offset_mm_median']:.1f} mm"
        ),
        "reaching.fig5_9_eq5_9": (
            "Eq. 5.9's own shoulder steps (towards the far target, never shortened) do not swing across the "
            f"line in simulation: J~'# of a full step shrinks as the arm nears the line (median "
            f"{steps['eq5_9']['sign_changes_median']:g} crossings); the thesis saw the oscillation on the "
            "physical Nico"
        ),
        "reaching.fig5_10_lower_arm_dominant": (
            f"every one of the {vis['frames']} head-fixed babbling postures rendered at {vis['width']} px "
            "by the right camera, the upper arm red and the lower arm pink (Fig. 5.10's caption); the "
            f"taped arm seen in {vis['arm_seen_fraction']:.0%} of the frames, its lower part on "
            f"{vis['image_fraction_lower_mean']:.1%} and its upper part on "
            f"{vis['image_fraction_upper_mean']:.1%} of the image on average"
        ),
        "reaching.fig5_10_upper_arm_barely_seen": "a frame without the taped arm counts as one",
        "reaching.seen_stop_eq5_9": (
            f"{seen['targets']} out-of-reach targets, both cameras rendered at every posture at "
            f"{seen['width']} px; the lower arm is aligned when it points at the target's image within 3° "
            f"in both images. {eq5_9['stopped_fraction']:.0%} of the movements stopped on it; the elbow "
            f"where they stopped or ended {eq5_9['median_elbow_deg_at_stop']:.0f}° (median; 0° is straight)"
            + _seen(eq5_9)
        ),
        "reaching.seen_stop_elbow_held": (
            "the shoulder turned with the elbow held (f~'s elbow aims it): "
            f"{held['stopped_bent_fraction']:.0%} stopped with the elbow bent" + _seen(held)
        ),
        "reaching.neck_9_over_6_inputs": (
            f"{t['neck']['heldout_rmse_9input_mm']:.1f} against {t['neck']['heldout_rmse_6input_mm']:.1f} mm"
        ),
        "reaching.pointing": (
            f"blind, {config.pointing_targets} targets 400–700 mm away, the shoulder steps J~'#(xt − x~) as "
            f"Eq. 5.9 has them: mean {pointing['mean_deg']:.1f}°, max {pointing['max_deg']:.1f}° (J~'s "
            "direction error near the stretched arm tilts the fixed point off the line)"
        ),
        "reaching.pointing_aimed": (
            "beyond Eq. 5.9: the shoulder steps aim at the hand's place on the line from the shoulder as f~ "
            f"places it; the same targets, mean {aimed['mean_deg']:.1f}°, max {aimed['max_deg']:.1f}°"
        ),
        "reaching.reachability": "targets reached within a fixed number of steps, held-out test set",
    }
    if outline_blind:  # rendered babbling only: a quick run's analytic one locates no ball image
        notes["reaching.blind_outline"] = (
            "beyond the thesis: the same babbling postures, the balls located by their fitted outlines and a "
            f"ball partly hidden by the hand not kept; {outline_blind['samples']} samples, "
            f"{outline_blind['hidden_units']} units, mean {outline_blind['mean_mm']:.2f} mm, max "
            f"{outline_blind['max_mm']:.1f} mm"
        )
    names = ("fig_knee", "fig_errors", "fig5_4", "fig_pointing", "fig5_9", "fig5_10")
    return Outcome(m, notes, [files[k] for k in names if k in files])

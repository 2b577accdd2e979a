"""§6.3 on the simulated robot itself, the headline of §6.3.2 and Figs. 6.6–6.9: the same-subject, across-
subject and mixed protocols (``nico.skills.attention.robot_protocols``) with the motors, the objects
located in the peripheral images and every frame of the caregiver's head rendered and estimated. Each
caregiver's session with the robot is two tasks of ``ctx.executor`` (her learning and her evaluation
episodes); the protocols are scored from the five recordings. The forward model is the reaching
experiment's, from the robot's own babbling."""

from __future__ import annotations

from nico.experiments import attention_figures, sweeps
from nico.experiments.thesis import Context, Outcome, thesis
from nico.experiments.thesis.reaching import babble_config
from nico.skills.attention import robot_protocols
from nico.skills.attention.caregiver import SUBJECTS
from nico.skills.reaching import itga_protocols as reaching


def prefetch(ctx: Context) -> None:
    ctx.dataset(babble_config(ctx, False))


def run(ctx: Context) -> Outcome:
    ctx.status("attend: waiting for babbling (head fixed)")
    data = ctx.dataset(babble_config(ctx, False)).result()
    folder = ctx.folder("attend")
    model = folder / "forward_model.rbfn"
    reaching.train_forward_model(data.theta_deg, data.x_mm).net.save(str(model))
    learning, tests = (10, 5) if ctx.quick else (100, 100)
    names = list(SUBJECTS)
    ctx.status(f"attend: {len(names)} caregivers x ({learning} learning + {tests} evaluation) on the robot")
    sessions = robot_protocols.Sessions(str(model), tuple(names), ctx.seed)
    # the longer learning tasks first, so the evaluation tasks fill the workers' ends
    calls = [
        (part, (i, count))
        for part, count in ((sessions.learning, learning), (sessions.evaluation, tests))
        for i in range(len(names))
    ]
    done = sweeps.run_tasks(ctx.executor, calls, ctx.progress)
    records = [
        robot_protocols.merge(a, b) for a, b in zip(done[: len(names)], done[len(names) :], strict=True)
    ]
    m, measured = robot_protocols.score(records)
    mixed = measured["mixed"]
    episodes = [e for r in records for e in r["episodes"]]
    figures = [
        attention_figures.velocity_figure(episodes, 20, folder / "head_velocity.png"),
        attention_figures.delay_figure(measured["delays"], folder / "social_delay.png"),
        attention_figures.samples_figure(
            {
                "train": (mixed["train_inputs"], mixed["train_objects"]),
                "test": (mixed["inputs"], list(zip(mixed["looked_at"], mixed["answers"], strict=True))),
            },
            folder / "head_pose_samples.png",
        ),
        attention_figures.table_figure(
            mixed["learner"].net.predict(mixed["inputs"]),
            mixed["answers"],
            mixed["looked_at"],
            folder / "fig6_9_mixed_test_set.png",
        ),
    ]
    return Outcome(m, notes(m, ctx.seed), figures)


def notes(m: dict, seed: int) -> dict[str, str]:
    """The rows' notes: how each was measured, and where it falls short of the thesis, why."""
    setting = (
        f"every frame rendered (320x240 foveal, the caregiver's view), the points made by the motors; "
        f"{m['learning_episodes']} learning and {m['evaluation_episodes']} evaluation episodes recorded "
        f"once per caregiver, seed {seed}"
    )
    below = (
        "; below the thesis: the caregivers' heads turn little or not at all toward objects within their "
        "eye-only range, and the 2-s sample often finds a head already turning back (see the attention rows)"
    )
    out = {}
    for key, spread in (
        ("same_subject", "the mean of the five caregivers, ± 95 % over them (t)"),
        ("cross_subject", "each caregiver's learner tested on the next; the mean, ± 95 % over them (t)"),
        ("mixed", f"one run, {m['mixed_misclassified']} of {m['mixed_trials']} misclassified, binomial"),
    ):
        short = m[key]["mean"] < thesis(f"sec6_3_2_recognition.{key}")
        out[f"attend.{key}"] = f"± {m[key]['ci95']:.2f}: {spread}; {setting}" + (below if short else "")
    out["attend.pointed"] = (
        f"the caregiver judges the arm line, as the thesis's subjects did; same subject "
        f"{m['pointed']['same_subject']:.2f}, across {m['pointed']['cross_subject']:.2f}"
    )
    out["attend.delay_mean"] = (
        f"from the rendered head poses' velocity curve, as §6.3.1 reads it, over all "
        f"{m['learning_episodes']} learning episodes"
    )
    out["attend.head_pose"] = (
        f"{m['frames']} frames, {m['head_pose_found_fraction']:.0%} with every facial feature found"
    )
    out["attend.collection_minutes"] = (
        f"points {m['point_duration_mean_s']:.1f} s each, the trunk turned "
        f"{m['trunk_turn_mean_deg']:.0f} deg on average"
    )
    out["attend.table6_1"] = (
        "mixed to same-subject rate on the robot; Nagai's model: 45–48e4 samples, Triesch et al.: 10e4 steps"
    )
    return out

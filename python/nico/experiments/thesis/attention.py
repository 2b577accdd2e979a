"""§6.3.2, Figs. 6.7 and 6.9, Table 6.1: joint attention learned by pointing with five simulated caregivers
(``nico.experiments.sweeps.attention_sweep``: subjects × seeds × variants through the executor)."""

from __future__ import annotations

import dataclasses

import numpy as np

from nico.experiments import attention_figures, sweeps
from nico.experiments.thesis import Context, Outcome, thesis
from nico.skills.attention import protocols as joint_attention


def run(ctx: Context) -> Outcome:
    seeds = (ctx.seed,) if ctx.quick else tuple(range(ctx.seed, ctx.seed + 10))
    variants = ("thesis", "eye_cue") if ctx.quick else tuple(joint_attention.LEARNER_VARIANTS)
    config = sweeps.AttentionSweepConfig(seeds=seeds, variants=variants)
    ctx.status(f"attention: {len(variants)} variants x {len(seeds)} seeds x 5 subjects")
    result = sweeps.attention_sweep(config, ctx.executor, ctx.progress)
    folder = ctx.folder("attention")
    sweeps.write_result(result, folder / "attention_sweep.json")
    figure = attention_figures.delay_figure(
        np.array(result["delays"]["measured"]), folder / "social_delay.png"
    )
    m = result["metrics"]
    m["fig6_9"], fig69 = fig6_9(config, ctx.seed, folder / "fig6_9_mixed_test_set.png")
    rates = m["variants"]["thesis"]
    runs = f"{len(seeds)} seed(s), ±95 % interval"
    a = config.attention
    caveat = (
        f"simulated caregivers; head pose from the noisy-truth estimator ({a.pose_noise_deg:g}° per axis, "
        f"the mean of {a.pose_frames} frames)"
    )
    above = (
        "; above the thesis: the simulated estimator's error is small and unbiased, the thesis's image-based "
        "estimate of real caregivers was not"
    )
    if "single_frame" in m["variants"]:
        above += f" (one frame, as the thesis took it: {m['variants']['single_frame']['mixed']['mean']:.2f})"
    below = (
        "; below the thesis: the caregivers' heads make only part of each gaze shift, and none of it along "
        "an axis where the object lies within their eye-only range (L and R, to either side of the middle, "
        "share one head pose), where the thesis's subjects were asked to move their heads whenever possible; "
        f"and {m['sampled_at_rest']:.0%} of the learning samples, {a.sample_delay_s:g} s after completion, "
        "caught the head still resting on the object"
    )

    notes = {
        "attention.delay_mean": (
            f"minimum of the {a.box_frames}-frame box-filtered head-velocity curve after the turn, "
            f"{m['social_delay_mean_s'] - m['social_delay_true_mean_s']:.2f} s after the head comes to rest; "
            "the caregivers' timing is the population model's (a share of the point watched, a Hick-Hyman "
            "choice among six objects, a main-sequence head turn), none of it set to the thesis's delay; "
            f"their heads come to rest {m['social_delay_true_mean_s']:.2f} s after completion on average"
        ),
        "attention.delay_sd": (
            "mostly the spread across caregivers of the share of the point they watch before choosing, a "
            "spread of our estimate, so weak evidence of the model"
        ),
        "attention.collection_minutes": "simulated time of the learning episodes",
        "attention.eye_cue": f"beyond the thesis; {runs}",
    }
    for key in ("same_subject", "cross_subject", "mixed"):
        reference = thesis(f"sec6_3_2_recognition.{key}")
        beyond = key == "mixed" and rates[key]["mean"] > reference
        short = rates[key]["mean"] < reference
        notes[f"attention.{key}"] = f"± {rates[key]['ci95']:.2f}, {runs}; {caveat}" + (
            above if beyond else below if short else ""
        )
    notes["attention.fig6_9_misclassified"] = (
        f"{m['fig6_9']['misclassified']} of 100 misclassified (the thesis's "
        f"{thesis('sec6_3_2_recognition.fig6_9_misclassified_of_100')}) in the mixed run of seed {ctx.seed} "
        "(thesis variant) plotted in fig6_9_mixed_test_set.png; over "
        f"{len(seeds)} seed(s) the mixed rate's complement is {100 * (1 - rates['mixed']['mean']):.1f} of 100"
    )
    return Outcome(m, notes, [figure, fig69])


def fig6_9(config: sweeps.AttentionSweepConfig, seed: int, path) -> tuple[dict, object]:
    """Fig. 6.9: one mixed run's test set (the thesis variant) as the learner places it on the table."""
    attention = dataclasses.replace(config.attention, **joint_attention.LEARNER_VARIANTS["thesis"])
    train, (truth, inputs) = joint_attention.mixed_sets(attention, seed, list(config.subjects))
    learner = joint_attention.fit_learner(train, attention)
    answers = learner.answer(inputs)
    wrong = sum(a != t for a, t in zip(answers, truth, strict=True))
    figure = attention_figures.table_figure(learner.net.predict(inputs), answers, truth, path)
    rate = 1.0 - wrong / len(truth)
    return {"misclassified": int(wrong), "test_samples": len(truth), "rate": rate, "seed": seed}, figure

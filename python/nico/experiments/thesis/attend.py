"""§6.3 on the simulated robot itself (``nico.skills.attention.embodied``), Figs. 6.6 and 6.8: the mixed
protocol — the learning episodes in turn with the five caregivers, the evaluation trials likewise — with the
motors, the objects located in the peripheral images and every frame of the caregiver's head rendered and
estimated. The forward model is the reaching experiment's, from the robot's own babbling."""

from __future__ import annotations

from nico.experiments import attention_figures
from nico.experiments.thesis import Context, Outcome, thesis
from nico.experiments.thesis.reaching import babble_config
from nico.skills.attention import embodied as embodied_attention
from nico.skills.attention.caregiver import SUBJECTS
from nico.skills.reaching import itga_protocols as reaching


def prefetch(ctx: Context) -> None:
    ctx.dataset(babble_config(ctx, False))


def run(ctx: Context) -> Outcome:
    ctx.status("attend: waiting for babbling (head fixed)")
    data = ctx.dataset(babble_config(ctx, False)).result()
    net = reaching.train_forward_model(data.theta_deg, data.x_mm).net
    train, test = (15, 5) if ctx.quick else (100, 100)
    names = list(SUBJECTS)

    def progress(what: str, done: int, total: int) -> None:
        ctx.status(f"attend: {what} {done}/{total} on the robot")
        ctx.progress(done + (train if what == "evaluation" else 0), train + test)

    result = embodied_attention.session(net, names, train, test, ctx.seed, names, progress=progress)
    folder = ctx.folder("attend")
    figures = [
        attention_figures.velocity_figure(result["episodes"], 20, folder / "head_velocity.png"),
        attention_figures.samples_figure(result["samples"], folder / "head_pose_samples.png"),
    ]
    m = result["metrics"]
    setting = f"{train} learning / {test} evaluation episodes, five caregivers in turn, seed {ctx.seed}"
    notes = {
        "attend.recognition": (
            f"{setting}; every frame rendered (320x240 foveal), the point made by the motors"
            + (
                "; below the thesis: the caregivers' heads turn little or not at all toward objects within "
                "their eye-only range, and the 2-s sample often finds a head already turning back (see the "
                "attention rows)"
                if m["recognition_rate"] < thesis("sec6_3_2_recognition.mixed")
                else ""
            )
        ),
        "attend.pointed": "the caregiver judges the arm line, as the thesis's subjects did",
        "attend.delay_mean": "from the rendered head poses' velocity curve, as §6.3.1 reads it",
        "attend.head_pose": (
            f"{m['frames']} frames, {m['head_pose_found_fraction']:.0%} with every facial feature found"
        ),
        "attend.collection_minutes": (
            f"points {m['point_duration_mean_s']:.1f} s each, the trunk turned "
            f"{m['trunk_turn_mean_deg']:.0f} deg on average"
        ),
    }
    return Outcome(m, notes, figures)

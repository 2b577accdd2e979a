"""`nico attend`: joint attention learned and tested on the simulated robot (skills.attention.embodied)."""

from __future__ import annotations

import dataclasses

import typer

from nico.cli.common import CAMERA_YAML_HELP, PERCEPTION_HELP, babble_config, dataset_or_babble, emit_json
from nico.cli.config import configured, option, record
from nico.experiments import attention_figures
from nico.experiments.run_folder import RunFolder

PROTOCOLS = ("same", "cross", "mixed")
#: the thesis's rate each protocol is compared with (a key of sec6_3_2_recognition in thesis_numbers.json)
THESIS_RATE = {"same": "same_subject", "cross": "cross_subject", "mixed": "mixed"}


def _subjects(protocol: str, subject: str) -> tuple[list[str], list[str]]:
    from nico.skills.attention.caregiver import SUBJECTS

    names = list(SUBJECTS)
    if subject not in SUBJECTS:
        raise typer.BadParameter(f"--subject must be one of {', '.join(names)}, not {subject!r}")
    if protocol == "same":
        return [subject], [subject]
    if protocol == "cross":
        return [subject], [names[(names.index(subject) + 1) % len(names)]]
    if protocol == "mixed":
        return names, names
    raise typer.BadParameter(f"--protocol must be one of {', '.join(PROTOCOLS)}, not {protocol!r}")


@dataclasses.dataclass
class AttendRun:
    protocol: str = option(
        "same",
        "same: learn and test with --subject; cross: test with the next subject; mixed: all five subjects in "
        "turn for both (§6.3.2).",
    )
    subject: str = option(
        "dan", "The caregiver (ada, ben, cleo, dan, eve; see nico.skills.attention.caregiver)."
    )
    train: int = option(100, "Learning episodes (samples).")
    test: int = option(20, "Evaluation trials.")
    seed: int = option(0, "Seed of the robot, the caregivers and the objects picked.")
    model: str | None = option(
        None,
        "Forward model to point with (.rbfn: nico develop's train/forward_model.rbfn); default: babble now "
        "(or --dataset) and train one.",
    )
    dataset: str | None = option(
        None, "Babbling dataset (nico babble's dataset.npz) to train the forward model on."
    )
    samples: int = option(400, "Samples when babbling now.")
    perception: str = option("rendered", PERCEPTION_HELP)
    face_width: int = option(320, "Foveal camera width for the head pose [px] (4:3).")
    camera_yaml: str | None = option(None, CAMERA_YAML_HELP)
    sample_delay: float = option(2.0, "Head pose taken this long after pointing completes [s].")
    window: str = option("fixed", "fixed: --sample-delay; learned: each caregiver's median delay.")
    video: bool = option(
        False,
        "Also record one learning episode with the first caregiver as an MP4 clip: the foveal view with her "
        "head direction as estimated beside the scene (listed in the run folder's videos.json).",
    )


@configured(AttendRun)
def attend(run: AttendRun, out: str | None, as_json: bool) -> None:
    """Joint attention on the simulated robot (thesis §6.2-6.3, Fig. 6.3): every episode runs on the motors
    and the cameras at 10 Hz. The robot looks at its caregiver, looks down and locates the objects in its
    peripheral images, points at a random one blind with its forward model, and watches the caregiver's
    rendered head through its foveal camera, estimating the pose from every frame; the pose 2 s after pointing
    completes is paired with the object. Then the caregiver looks at objects on her own and the robot
    answers by pointing. Reports the recognition rate, what the arm indicated, the social delays, the image
    head-pose error and the simulated collection time; writes metrics, config and the head-velocity curves
    (Fig. 6.6), and with --video the clip."""
    import time

    import numpy as np
    from rich.console import Console
    from rich.progress import Progress

    from nico.core.learning import ModelFileError, Rbfn
    from nico.experiments import videos
    from nico.experiments.thesis_numbers import thesis
    from nico.skills.attention import embodied as ea
    from nico.skills.attention import protocols as ja
    from nico.skills.reaching import itga_protocols as reaching

    if run.train < 5 or run.test < 1:
        raise typer.BadParameter("--train must be at least 5 (5-fold cross-validation) and --test at least 1")
    if run.window not in ("fixed", "learned"):
        raise typer.BadParameter(f"--window must be fixed or learned, not {run.window!r}")
    learners, testers = _subjects(run.protocol, run.subject)
    console = Console(stderr=as_json)
    folder = RunFolder.create("attend", out)
    start = time.perf_counter()
    if run.model:
        try:
            net = Rbfn.load(run.model)
        except (ModelFileError, OSError) as error:
            raise typer.BadParameter(f"--model: {error}") from None
    else:
        data = dataset_or_babble(
            run.dataset,
            babble_config(run.samples, run.seed, 320, run.perception, False, run.camera_yaml),
            console,
            "babbling",
        )
        net = reaching.train_forward_model(data.theta_deg, data.x_mm).net
    attention = ja.AttentionConfig(sample_delay_s=run.sample_delay, window=run.window)
    config = ea.EmbodiedConfig(face_width=run.face_width, camera_yaml=run.camera_yaml)
    folder.write_config(
        record("attend", run)
        | {"subjects": learners, "test_subjects": testers, "attention": attention, "embodied": config}
    )
    with Progress(console=console, transient=True) as bar:
        task = bar.add_task("episodes", total=run.train + run.test)

        def progress(what: str, done: int, total: int) -> None:
            bar.update(task, advance=1, description=f"{what} {done}/{total}")

        result = ea.session(
            net, learners, run.train, run.test, run.seed, testers, attention, config, progress
        )
        if run.video:
            bar.update(task, description="recording an episode")
            videos.joint_attention(videos.Videos(folder.path), net, run.seed, learners[0], attention, config)
    m = result["metrics"] | {"protocol": run.protocol, "wall_s": time.perf_counter() - start}
    claim = thesis(f"sec6_3_2_recognition.{THESIS_RATE[run.protocol]}")
    console.print(
        f"{run.protocol} ({', '.join(learners)} -> {', '.join(testers)}): "
        f"recognition {m['recognition_rate']:.2f} (thesis {claim:.2f}); the arm indicated the "
        f"looked-at object in {m['pointed_rate']:.0%} of {run.test} trials"
    )
    console.print(
        f"social delay {m['delay_mean_s']:.2f} ± {m['delay_sd_s']:.2f} s (thesis "
        f"{thesis('fig6_7_social_delay.mean_s')} ± {thesis('fig6_7_social_delay.sd_s')}); "
        f"head pose from {m['frames']} rendered frames: {m['head_pose_error_deg']:.2f} deg mean error "
        f"({m['head_pose_found_fraction']:.0%} found); {m['collection_sim_minutes']:.1f} simulated minutes "
        f"per 100 samples (thesis < {thesis('sec6_3_2_recognition.collection_minutes_for_100_at_most')}); "
        f"learning points {m['pointing_angle_mean_deg']:.1f} deg off"
    )
    folder.write_metrics(m)
    episodes = result["episodes"]
    attention_figures.velocity_figure(episodes, attention.box_frames, folder / "head_velocity.png")
    delays = [e.measured_delay_s(attention.box_frames) for e in episodes]
    attention_figures.delay_figure(np.array(delays), folder / "social_delay.png")
    console.print(f"wrote {folder}")
    if as_json:
        emit_json({**m, "output": str(folder)})


COMMANDS = {"attend": attend}

"""`nico attend`: joint attention learned and tested on the simulated robot (nico.embodied_attention)."""

from __future__ import annotations

import json

import typer

from nico.cli import app, emit_json
from nico.cli_reaching import PERCEPTION_HELP, _babble_config, _dataset, _results_folder

PROTOCOLS = ("same", "cross", "mixed")


def _subjects(protocol: str, subject: str) -> tuple[list[str], list[str]]:
    from nico.caregiver import SUBJECTS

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


@app.command()
def attend(
    protocol: str = typer.Option(
        "same",
        help="same: learn and test with --subject; cross: test with the next subject; mixed: all five "
        "subjects in turn for both (§6.3.2).",
    ),
    subject: str = typer.Option("dan", help="The caregiver (ada, ben, cleo, dan, eve; see nico.caregiver)."),
    train: int = typer.Option(100, help="Learning episodes (samples)."),
    test: int = typer.Option(20, help="Evaluation trials."),
    seed: int = typer.Option(0, help="Seed of the robot, the caregivers and the objects picked."),
    model: str = typer.Option(
        None,
        help="Forward model to point with (.rbfn: nico develop's train/forward_model.rbfn); default: "
        "babble now (or --dataset) and train one.",
    ),
    dataset: str = typer.Option(None, help="Babbling dataset (nico babble) to train the forward model on."),
    samples: int = typer.Option(400, help="Samples when babbling now."),
    perception: str = typer.Option("rendered", help=PERCEPTION_HELP),
    face_width: int = typer.Option(320, help="Foveal camera width for the head pose [px] (4:3)."),
    sample_delay: float = typer.Option(2.0, help="Head pose taken this long after pointing completes [s]."),
    window: str = typer.Option(
        "fixed", help="fixed: --sample-delay; learned: each caregiver's median delay."
    ),
    out: str = typer.Option(None, help="Output folder (default: results/attend-<UTC timestamp>/)."),
    as_json: bool = typer.Option(False, "--json", help="Print the metrics as one JSON object (last line)."),
) -> None:
    """Joint attention on the simulated robot (thesis §6.2-6.3, Fig. 6.3): every episode runs on the motors
    and the cameras at 10 Hz. The robot looks at its caregiver, looks down and locates the objects in its
    peripheral images, points at a random one blind with its forward model, and watches the caregiver's
    rendered head through its foveal camera, estimating the pose from every frame; the pose 2 s after pointing
    completes is paired with the object. Then the caregiver looks at objects on her own and the robot
    answers by pointing. Reports the recognition rate, what the arm indicated, the social delays, the image
    head-pose error and the simulated collection time; writes metrics, config and the head-velocity curves
    (Fig. 6.6)."""
    import dataclasses
    import time

    import numpy as np
    from rich.console import Console
    from rich.progress import Progress

    from nico import embodied_attention as ea
    from nico import joint_attention as ja
    from nico import reaching
    from nico.learning import ModelFileError, Rbfn

    if train < 5 or test < 1:
        raise typer.BadParameter("--train must be at least 5 (5-fold cross-validation) and --test at least 1")
    if window not in ("fixed", "learned"):
        raise typer.BadParameter(f"--window must be fixed or learned, not {window!r}")
    learners, testers = _subjects(protocol, subject)
    console = Console(stderr=as_json)
    start = time.perf_counter()
    if model:
        try:
            net = Rbfn.load(model)
        except (ModelFileError, OSError) as error:
            raise typer.BadParameter(f"--model: {error}") from None
    else:
        data = _dataset(
            dataset, _babble_config(samples, seed, 320, perception, False, None), console, "babbling"
        )
        net = reaching.train_forward_model(data.theta_deg, data.x_mm, 130.0).net
    attention = ja.AttentionConfig(sample_delay_s=sample_delay, window=window)
    config = ea.EmbodiedConfig(face_width=face_width)
    with Progress(console=console, transient=True) as bar:
        task = bar.add_task("episodes", total=train + test)

        def progress(what: str, done: int, total: int) -> None:
            bar.update(task, advance=1, description=f"{what} {done}/{total}")

        result = ea.session(net, learners, train, test, seed, testers, attention, config, progress)
    m = result["metrics"] | {"protocol": protocol, "wall_s": time.perf_counter() - start}
    thesis = {"same": 0.95, "cross": 0.62, "mixed": 0.85}[protocol]
    console.print(
        f"{protocol} ({', '.join(learners)} -> {', '.join(testers)}): "
        f"recognition {m['recognition_rate']:.2f} (thesis {thesis:.2f}); the arm indicated the "
        f"looked-at object in {m['pointed_rate']:.0%} of {test} trials"
    )
    console.print(
        f"social delay {m['delay_mean_s']:.2f} ± {m['delay_sd_s']:.2f} s (thesis 2.08 ± 0.67); "
        f"head pose from {m['frames']} rendered frames: {m['head_pose_error_deg']:.2f} deg mean error "
        f"({m['head_pose_found_fraction']:.0%} found); {m['collection_sim_minutes']:.1f} simulated minutes "
        f"per 100 samples (thesis < 30); learning points {m['pointing_angle_mean_deg']:.1f} deg off"
    )
    folder = _results_folder(out, "attend")
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "metrics.json").write_text(json.dumps(m, indent=2, sort_keys=True) + "\n")
    run_config = {
        "protocol": protocol,
        "subjects": learners,
        "test_subjects": testers,
        "train": train,
        "test": test,
        "seed": seed,
        "model": model,
        "dataset": dataset,
        "attention": dataclasses.asdict(attention),
        "embodied": dataclasses.asdict(config),
    }
    (folder / "config.json").write_text(json.dumps(run_config, indent=2, default=str) + "\n")
    episodes = result["episodes"]
    ea.velocity_figure(episodes, attention.box_frames, folder / "head_velocity.png")
    delays = [e.measured_delay_s(attention.box_frames) for e in episodes]
    ja.delay_figure(np.array(delays), folder / "social_delay.png")
    console.print(f"wrote {folder}")
    if as_json:
        emit_json({**m, "output": str(folder)})

"""`nico attention`: joint-attention learning with the simulated caregivers (thesis Ch. 6)."""

from __future__ import annotations

import json

import typer

from nico.cli import app, emit_json
from nico.cli_reaching import _results_folder


@app.command()
def attention(
    seeds: int = typer.Option(5, help="Runs of every protocol, seeds 0..N-1 (95 % intervals over them)."),
    pose_noise: float = typer.Option(
        None, help="Noisy-truth head-pose error, one sigma per axis [deg]; default: the image estimator's."
    ),
    pose_frames: int = typer.Option(1, help="Frames averaged into each head-pose sample (1: the thesis)."),
    image_poses: int = typer.Option(
        30, help="Rendered caregiver poses on which to measure the image-based estimator (0: skip)."
    ),
    sample_delay: float = typer.Option(2.0, help="Head pose taken this long after pointing completes [s]."),
    pointing_model: str = typer.Option(
        None,
        help="A forward model (.rbfn, e.g. nico develop's train/forward_model.rbfn) the robot also points "
        "with in a variant robot_pointing, the caregiver following its arm.",
    ),
    out: str = typer.Option(None, help="Output folder (default: results/attention-<UTC timestamp>/)."),
    as_json: bool = typer.Option(False, "--json", help="Print the metrics as one JSON object (last line)."),
) -> None:
    """Learn joint attention by pointing (thesis §6.2-6.3): five simulated caregivers follow the robot's point
    after their social delay; the head pose 2 s after completion is paired with the object; an RBFN (spread
    and margin by cross-validation) maps head pose to object. Reports the social delay (Fig. 6.7) and the
    same-subject (80/20), across-subject and mixed (100/100) recognition rates beside the thesis's, plus two
    extensions: a delay window learned per caregiver and the caregiver's eyes as a second cue."""
    from rich.console import Console
    from rich.table import Table

    from nico import joint_attention as ja

    if seeds < 1:
        raise typer.BadParameter("--seeds must be at least 1")
    console = Console(stderr=as_json)
    config = ja.AttentionConfig(sample_delay_s=sample_delay, pose_frames=pose_frames)
    if pose_noise is not None:
        config.pose_noise_deg = pose_noise
    if pointing_model:
        from nico.attention_pointing import pointer
        from nico.learning import ModelFileError

        try:
            pointer(pointing_model)
        except (ModelFileError, OSError) as error:
            raise typer.BadParameter(f"--pointing-model: {error}") from None
    with console.status("pointing, watching, learning"):
        result = ja.experiment(
            list(range(seeds)), config=config, image_poses=image_poses, pointing_model=pointing_model
        )
    m = result["metrics"]
    table = Table("variant", "same subject", "across subjects", "mixed")
    table.add_row("thesis [§6.3.2]", "0.95", "0.62", "0.85")
    for name, rates in m["variants"].items():
        table.add_row(
            name,
            *(
                f"{rates[k]['mean']:.2f} ± {rates[k]['ci95']:.2f}"
                for k in ("same_subject", "cross_subject", "mixed")
            ),
        )
    console.print(table)
    console.print(
        f"social delay {m['social_delay_mean_s']:.2f} ± {m['social_delay_sd_s']:.2f} s (thesis 2.08 ± 0.67); "
        f"{m['sim_minutes_per_100_samples']:.1f} simulated minutes per 100 samples (thesis < 30)"
    )
    if "head_pose_image" in m:
        h = m["head_pose_image"]
        console.print(
            f"head pose from rendered 320x240 images: mean error {h['mean_deg']:.2f} deg "
            f"(max {h['max_deg']:.2f}, {h['found_fraction']:.0%} found; target <= 3); "
            f"the noisy-truth estimator uses {config.pose_noise_deg:g} deg per axis"
        )
    folder = _results_folder(out, "attention")
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "metrics.json").write_text(json.dumps(m, indent=2, sort_keys=True) + "\n")
    (folder / "config.json").write_text(
        json.dumps({"seeds": seeds, **config.__dict__}, indent=2, default=list) + "\n"
    )
    ja.delay_figure(result["delays"], folder / "social_delay.png")
    console.print(f"wrote {folder}")
    if as_json:
        emit_json({**m, "output": str(folder)})

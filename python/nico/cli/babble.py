"""`nico babble`: motor babbling on the simulated robot, saved as a dataset."""

from __future__ import annotations

import dataclasses

from nico.cli.common import (
    BALL_METHOD_HELP,
    CAMERA_YAML_HELP,
    PERCEPTION_HELP,
    babble_config,
    emit_json,
    run_babbling,
)
from nico.cli.config import configured, option, record
from nico.experiments.run_folder import RunFolder
from nico.skills.babbling import BabbleConfig

DEFAULTS = BabbleConfig()


@dataclasses.dataclass
class BabbleRun:
    samples: int = option(DEFAULTS.samples, "Samples to keep (the hand ball seen by both cameras).")
    seed: int = option(DEFAULTS.seed, "Seed of the postures and of the simulated robot.")
    width: int = option(DEFAULTS.width, "Camera width [px]: 80, 160, 320 or 640 (4:3).")
    perception: str = option(DEFAULTS.perception, PERCEPTION_HELP)
    ball_method: str = option(DEFAULTS.ball_method, BALL_METHOD_HELP)
    neck: bool = option(DEFAULTS.neck, "Move the neck too; the gyro-integrated head rotation is recorded.")
    camera_yaml: str | None = option(DEFAULTS.camera_yaml, CAMERA_YAML_HELP)


@configured(BabbleRun)
def babble(run: BabbleRun, out: str | None, as_json: bool) -> None:
    """Motor babbling on the in-process simulated Nico (thesis §4.2, §5.1): calibrate the encoders, move the
    right arm (and the neck with --neck) to random postures, keep a sample whenever both peripheral cameras
    see the hand ball. Each sample holds θ [deg] from the encoders, the perceived ball x [mm, eye frame], the
    gyro-derived head rotation and, for evaluation only, the truth. Writes dataset.npz (its configuration
    inside), config.json and metrics.json to the run folder."""
    from rich.console import Console

    config = babble_config(
        run.samples, run.seed, run.width, run.perception, run.neck, run.camera_yaml, run.ball_method
    )
    folder = RunFolder.create("babble", out)
    folder.write_config(record("babble", run))
    console = Console(stderr=as_json)
    dataset = run_babbling(config, console, f"babbling ({run.perception}, {run.width}x{config.height})")
    path = dataset.save(folder / "dataset.npz")
    error = dataset.perception_error_mm
    metrics = {
        "samples": len(dataset),
        **dataset.stats,
        "perception_mean_error_mm": float(error.mean()),
        "perception_max_error_mm": float(error.max()),
    }
    folder.write_metrics(metrics)
    console.print(
        f"kept {len(dataset)} of {dataset.stats['attempts']} postures "
        f"({100 * dataset.stats['visible_fraction']:.0f}% seen), {dataset.stats['sim_s']:.0f} s simulated; "
        f"perception error mean {error.mean():.2f} mm, max {error.max():.2f} mm; wrote {path}"
    )
    if as_json:
        emit_json(metrics | {"dataset": str(path), "output": str(folder)})


COMMANDS = {"babble": babble}

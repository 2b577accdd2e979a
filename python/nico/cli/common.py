"""What every command shares: the JSON line, the perception option's help, babbling with a progress bar."""

from __future__ import annotations

import typer

from nico.core import strict_json


def emit_json(metrics: dict) -> None:
    """Prints the metrics as one strict JSON object (null for NaN) on the last line of stdout."""
    typer.echo(strict_json.dumps(metrics))


PERCEPTION_HELP = (
    "rendered: simulator images through the lens and nico.core.vision; analytic: the true centre quantised."
)
BALL_METHOD_HELP = (
    "How the balls are located in rendered images: centroid (the colour blob's centroid, the thesis's) or "
    "outline (the ball's outline fitted to the blob's edge, beyond the thesis)."
)
CAMERA_YAML_HELP = (
    "The robot's stereo calibration (stereo.yaml of nico calibrate-cameras or nico develop's cameras stage) "
    "that all its perception uses; default: the simulator's true cameras."
)


def run_babbling(config, console, label: str):
    """Babble with a progress bar on `console`."""
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

    from nico.skills.babbling import Babbler

    columns = [
        TextColumn("{task.description}"),
        BarColumn(),
        MofNCompleteColumn(),
        TextColumn("{task.fields[tried]}"),
    ]
    with Progress(
        *columns, TimeElapsedColumn(), console=console, transient=not console.is_terminal
    ) as progress:
        task = progress.add_task(label, total=config.samples, tried="")
        babbler = Babbler(config)
        return babbler.run(
            lambda kept, attempts: progress.update(task, completed=kept, tried=f"{attempts} postures tried")
        )


def check_ball_method(method: str) -> None:
    """A clear error for a ball method that is not one of vision.BALL_METHODS."""
    from nico.core import vision

    if method not in vision.BALL_METHODS:
        methods = ", ".join(vision.BALL_METHODS)
        raise typer.BadParameter(f"--ball-method must be one of {methods}, got '{method}'")


def babble_config(
    samples: int,
    seed: int,
    width: int,
    perception: str,
    neck: bool,
    camera_yaml: str | None,
    ball_method: str = "centroid",
):
    from nico.skills.babbling import BabbleConfig

    config = BabbleConfig(
        samples=samples,
        seed=seed,
        width=width,
        perception=perception,
        neck=neck,
        camera_yaml=camera_yaml,
        ball_method=ball_method,
    )
    try:
        config.validate()
    except ValueError as error:
        raise typer.BadParameter(str(error)) from None
    return config


def dataset_or_babble(path: str | None, config, console, label: str):
    from nico.skills.babbling import BabbleDataset, DatasetError

    if path is None:
        return run_babbling(config, console, label)
    try:
        return BabbleDataset.load(path)
    except DatasetError as error:
        raise typer.BadParameter(str(error)) from None

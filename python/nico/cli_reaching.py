"""`nico babble`, `nico reach` and `nico point`: motor babbling and the reaching/pointing experiments."""

from __future__ import annotations

import datetime
import os
from pathlib import Path

import typer

from nico.cli import app, emit_json

PERCEPTION_HELP = (
    "rendered: simulator images through the lens and nico.vision; analytic: the true centre quantised."
)


def _results_folder(out: str | None, command: str) -> Path:
    """``out``, else a new ``results/<command>-<UTC timestamp>/``, which ``results/<command>-latest`` then
    links to."""
    if out is not None:
        return Path(out)
    stamp = datetime.datetime.now(datetime.timezone.utc).strftime("%Y%m%dT%H%M%SZ")
    folder = Path("results") / f"{command}-{stamp}"
    folder.mkdir(parents=True, exist_ok=True)
    latest = folder.with_name(f"{command}-latest")
    staged = latest.with_name(f".{latest.name}.{os.getpid()}")
    staged.symlink_to(folder.name)
    staged.replace(latest)  # atomic: a reader never finds the link missing
    return folder


def run_babbling(config, console, label: str):
    """Babble with a progress bar on `console`."""
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

    from nico.babbling import Babbler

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


def _babble_config(samples: int, seed: int, width: int, perception: str, neck: bool, camera_yaml: str | None):
    from nico.babbling import BabbleConfig

    config = BabbleConfig(
        samples=samples, seed=seed, width=width, perception=perception, neck=neck, camera_yaml=camera_yaml
    )
    try:
        config.validate()
    except ValueError as error:
        raise typer.BadParameter(str(error)) from None
    return config


@app.command()
def babble(
    samples: int = typer.Option(400, help="Samples to keep (the hand ball seen by both cameras)."),
    seed: int = typer.Option(0, help="Seed of the postures and of the simulated robot."),
    width: int = typer.Option(320, help="Camera width [px]: 80, 160, 320 or 640 (4:3)."),
    perception: str = typer.Option("rendered", help=PERCEPTION_HELP),
    neck: bool = typer.Option(
        False, help="Move the neck too; the gyro-integrated head rotation is recorded."
    ),
    camera_yaml: str = typer.Option(
        None, help="Stereo calibration (nico calibrate-cameras) instead of the model's."
    ),
    out: str = typer.Option(None, help="Dataset file (default: results/babble-<UTC timestamp>.npz)."),
    as_json: bool = typer.Option(False, "--json", help="Print the metrics as one JSON object (last line)."),
) -> None:
    """Motor babbling on the in-process simulated Nico (thesis §4.2, §5.1): calibrate the encoders, move the
    right arm (and the neck with --neck) to random postures, keep a sample whenever both peripheral cameras
    see the hand ball. Each sample holds θ [deg] from the encoders, the perceived ball x [mm, eye frame], the
    gyro-derived head rotation and, for evaluation only, the truth. Writes one .npz with its configuration."""
    from rich.console import Console

    config = _babble_config(samples, seed, width, perception, neck, camera_yaml)
    console = Console(stderr=as_json)
    dataset = run_babbling(config, console, f"babbling ({perception}, {width}x{config.height})")
    path = Path(out) if out else _results_folder(None, "babble").with_suffix(".npz")
    path.parent.mkdir(parents=True, exist_ok=True)
    dataset.save(path)
    error = dataset.perception_error_mm
    metrics = {
        "samples": len(dataset),
        **dataset.stats,
        "perception_mean_error_mm": float(error.mean()),
        "perception_max_error_mm": float(error.max()),
        "dataset": str(path),
    }
    console.print(
        f"kept {len(dataset)} of {dataset.stats['attempts']} postures "
        f"({100 * dataset.stats['visible_fraction']:.0f}% seen), {dataset.stats['sim_s']:.0f} s simulated; "
        f"perception error mean {error.mean():.2f} mm, max {error.max():.2f} mm; wrote {path}"
    )
    if as_json:
        emit_json(metrics)


def _dataset(path: str | None, config, console, label: str):
    from nico.babbling import BabbleDataset, DatasetError

    if path is None:
        return run_babbling(config, console, label)
    try:
        return BabbleDataset.load(path)
    except DatasetError as error:
        raise typer.BadParameter(str(error)) from None


@app.command()
def reach(
    dataset: str = typer.Option(None, help="Babbling dataset (nico babble); default: babble now."),
    neck_dataset: str = typer.Option(
        None, help="Neck-babbling dataset (nico babble --neck); default: babble now."
    ),
    neck: bool = typer.Option(True, help="Also run the neck tests (§5.1)."),
    samples: int = typer.Option(400, help="Samples per babbling run when babbling now."),
    seed: int = typer.Option(0, help="Seed of babbling (the neck run uses seed + 1)."),
    width: int = typer.Option(320, help="Babbling camera width [px]."),
    perception: str = typer.Option("rendered", help=PERCEPTION_HELP),
    targets: int = typer.Option(100, help="Reachable targets per test."),
    pointing_targets: int = typer.Option(20, help="Out-of-reach targets for pointing."),
    target_seed: int = typer.Option(100, help="Seed of the targets."),
    spread: float = typer.Option(130.0, help="RBF spread [deg]."),
    out: str = typer.Option(None, help="Output folder (default: results/reach-<UTC timestamp>/)."),
    as_json: bool = typer.Option(False, "--json", help="Print the metrics as one JSON object (last line)."),
) -> None:
    """Learn the forward model from babbling (OLS, spread 130, knee margin) and test it (thesis §4.2.3–5.2):
    blind ITGA in the four variants (Fig. 4.8) from the mid-range posture, 2 mm steps (Fig. 4.10), the §4.3
    protocol (10 mm blind until 50 mm, then 5 mm with the hand seen at 640x480), the neck-babbled model
    (blind and with feedback, Fig. 5.4) and pointing at out-of-reach targets (§5.2). Errors are where the
    true arm ends [mm]. Writes config.json, metrics.json, the model and figures."""
    from rich.console import Console
    from rich.table import Table

    from nico import reach_experiment

    console = Console(stderr=as_json)
    base = _dataset(
        dataset,
        _babble_config(samples, seed, width, perception, False, None),
        console,
        "babbling, head fixed",
    )
    neck_data = None
    if neck:
        neck_data = _dataset(
            neck_dataset,
            _babble_config(samples, seed + 1, width, perception, True, None),
            console,
            "babbling with the neck",
        )
    config = reach_experiment.ReachConfig(
        targets=targets, pointing_targets=pointing_targets, seed=target_seed, spread=spread
    )
    with console.status("reaching tests") as status:
        result = reach_experiment.run(base, config, neck_data, progress=lambda s: status.update(s))
    folder = _results_folder(out, "reach")
    files = reach_experiment.write(result, config, base.config, folder)
    m = result["metrics"]

    table = Table("test", "mean [mm]", "median [mm]", "max [mm]", "< 5 mm")
    for name, t in m["tests"].items():
        if "mean_mm" in t:
            table.add_row(
                name,
                f"{t['mean_mm']:.2f}",
                f"{t['median_mm']:.2f}",
                f"{t['max_mm']:.1f}",
                f"{t['fraction_below_5mm']:.0%}",
            )
    for name in ("blind", "feedback"):
        t = m["tests"].get("neck", {}).get(name)
        if t:
            table.add_row(
                f"neck {name}",
                f"{t['mean_mm']:.2f}",
                f"{t['median_mm']:.2f}",
                f"{t['max_mm']:.1f}",
                f"{t['fraction_below_5mm']:.0%}",
            )
    console.print(table)
    p = m["tests"]["pointing"]
    console.print(
        f"forward model: {m['hidden_units']} units, knee margin {m['margin_mm']:g} mm "
        f"(thesis: {reach_experiment.THESIS_NUMBERS['hidden_units']}); "
        f"pointing angle max {p['blind']['max_deg']:.2f} deg blind, "
        f"{p['feedback']['max_deg']:.2f} deg with feedback"
    )
    console.print(f"wrote {folder}")
    if as_json:
        emit_json(m | {"output": str(folder), "files": {k: str(v) for k, v in files.items()}})


@app.command()
def point(
    dataset: str = typer.Option(None, help="Babbling dataset (nico babble); default: babble now."),
    samples: int = typer.Option(400, help="Samples when babbling now."),
    seed: int = typer.Option(0, help="Seed of babbling and of the robot."),
    width: int = typer.Option(320, help="Babbling camera width [px]."),
    perception: str = typer.Option("rendered", help=PERCEPTION_HELP),
    targets: int = typer.Option(20, help="Out-of-reach targets the robot points at."),
    target_seed: int = typer.Option(1, help="Seed of the targets."),
    spread: float = typer.Option(130.0, help="RBF spread [deg]."),
    out: str = typer.Option(None, help="Output folder (default: results/point-<UTC timestamp>/)."),
    as_json: bool = typer.Option(False, "--json", help="Print the metrics as one JSON object (last line)."),
) -> None:
    """Point at out-of-reach targets on the simulated robot (thesis §5.2): the forward model from babbling
    (OLS, knee margin), the target ball seen at 320x240, then the C++ ReachController lock-step at 10 Hz —
    blind ITGA that turns into shoulder-only steps once κ(J~) passes 30 or the reach stalls — with the motors
    following. Scored by the true arm line: the angle [deg] between shoulder -> hand and shoulder -> target.
    Writes config.json and metrics.json."""
    import dataclasses
    import json
    import time

    import numpy as np
    from rich.console import Console

    from nico import reaching
    from nico.babbling import ready_robot
    from nico.robot_reach import RobotReacher, point_on_robot

    console = Console(stderr=as_json)
    config = _babble_config(samples, seed, width, perception, False, None)
    data = _dataset(dataset, config, console, "babbling, head fixed")
    start = time.perf_counter()
    model = reaching.train_forward_model(data.theta_deg, data.x_mm, spread)
    reacher = RobotReacher(ready_robot(config), model.net)
    with console.status("pointing") as status:
        result = point_on_robot(
            reacher,
            targets,
            np.random.default_rng(target_seed),
            lambda k: status.update(f"pointing: target {k}/{targets}"),
        )
    metrics = {
        **{f"pointing_{k}": v for k, v in result.items() if k != "angles_deg"},
        "hidden_units": model.net.num_centers,
        "margin_mm": model.margin_mm,
        "wall_s": time.perf_counter() - start,
    }
    folder = _results_folder(out, "point")
    folder.mkdir(parents=True, exist_ok=True)
    run_config = {"babbling": data.config, "spread": spread, "targets": targets, "target_seed": target_seed}
    run_config["robot"] = dataclasses.asdict(reacher.config)
    (folder / "config.json").write_text(json.dumps(run_config, indent=2, default=str))
    (folder / "metrics.json").write_text(json.dumps(metrics | {"angles_deg": result["angles_deg"]}, indent=2))
    console.print(
        f"pointed at {result['targets']} targets ({result['unseen_skipped']} unseen skipped): mean "
        f"{result['mean_deg']:.2f} deg, max {result['max_deg']:.2f} deg, "
        f"{result['fraction_within_3deg']:.0%} within 3 deg; {result['mean_ticks']:.0f} ticks each"
    )
    console.print(f"wrote {folder}")
    if as_json:
        emit_json(metrics | {"output": str(folder)})

"""The `nico` command."""

from __future__ import annotations

import json

import typer

import nico

app = typer.Typer(
    help="Nico: a simulated infant humanoid that learns to reach, point and share attention.",
    no_args_is_help=True,
    add_completion=False,
    rich_markup_mode=None,  # help texts carry units in [brackets]; don't read them as markup
)


def _version(value: bool) -> None:
    if value:
        typer.echo(f"nico {nico.__version__}")
        raise typer.Exit()


@app.callback()
def _root(
    version: bool = typer.Option(
        False, "--version", callback=_version, is_eager=True, help="Print the version."
    ),
) -> None:
    """Nico: a simulated infant humanoid that learns to reach, point and share attention."""


def emit_json(metrics: dict) -> None:
    """Prints the metrics as one JSON object on the last line of stdout."""
    typer.echo(json.dumps(metrics, sort_keys=True))


@app.command()
def check(
    seed: int = typer.Option(0, help="Seed of the random postures, controls and messages."),
    as_json: bool = typer.Option(False, "--json", help="Print the metrics as one JSON object (last line)."),
) -> None:
    """Check the install: both MuJoCo engines load, step and agree on every scene; every
    nico_lcm message type round-trips Python -> C++ -> Python."""
    from rich.console import Console
    from rich.table import Table

    from nico.check import run_check

    metrics = run_check(seed)
    console = Console(stderr=as_json)
    console.print("build: " + ", ".join(f"{k} {v}" for k, v in metrics["build"].items()))
    table = Table("scene", "joints", "warnings C++ 2.2", "warnings PyPI", "hand ball max diff [mm]")
    for name, s in metrics["scenes"].items():
        table.add_row(
            name,
            str(s["joints"]),
            str(s["warnings_core"]),
            str(s["warnings_pypi"]),
            f"{s['hand_ball_max_diff_mm']:.2e}",
        )
    console.print(table)
    failures = metrics["lcm_round_trip_failures"]
    console.print(
        f"nico_lcm types round-tripped: {metrics['lcm_types'] - len(failures)}/{metrics['lcm_types']}"
        + (f" (failed: {', '.join(failures)})" if failures else "")
    )
    console.print("[green]OK[/green]" if metrics["ok"] else "[red]FAILED[/red]")
    if as_json:
        emit_json(metrics)
    if not metrics["ok"]:
        raise typer.Exit(1)


@app.command("lcm-check")
def lcm_check(
    url: str = typer.Option("", help="LCM URL of the peer (default: $LCM_DEFAULT_URL, else LCM's default)."),
    timeout: float = typer.Option(5.0, help="Seconds to wait for each type's echo."),
    seed: int = typer.Option(0, help="Seed of the random messages."),
    as_json: bool = typer.Option(False, "--json", help="Print the metrics as one JSON object (last line)."),
) -> None:
    """Round-trip every nico_lcm type through a running `nico-lcm-echo` (another process, or a
    robot daemon that echoes) over real LCM, and report which types came back intact."""
    from nico.lcm_echo_check import round_trip_over

    results = round_trip_over(url, seed=seed, timeout_s=timeout)
    failures = sorted(name for name, ok in results.items() if not ok)
    where = url or "the default URL"
    typer.echo(
        f"round-tripped {len(results) - len(failures)}/{len(results)} nico_lcm types over '{where}'"
        + (f"; failed: {', '.join(failures)}" if failures else ""),
        err=as_json,
    )
    if as_json:
        emit_json({"url": url, "lcm_types": len(results), "lcm_round_trip_failures": failures})
    if failures:
        raise typer.Exit(1)


@app.command()
def calibrate(
    trials: int = typer.Option(1, help="Calibrations from as many random power-on offsets (in-process)."),
    seed: int = typer.Option(0, help="Seed of the first power-on; trial i uses seed + i."),
    scene: str = typer.Option("reach", help="Scene of the in-process simulator."),
    lcm_url: str = typer.Option(
        None, "--lcm-url", help="Calibrate the robot on this LCM URL (nico-sim or a robot daemon) instead."
    ),
    speed: float = typer.Option(0.25, help="Seek speed toward the limiter [joint range per second]."),
    connect_timeout: float = typer.Option(5.0, help="Over LCM: seconds to wait for the robot."),
    as_json: bool = typer.Option(False, "--json", help="Print the metrics as one JSON object (last line)."),
) -> None:
    """Calibrate every joint's encoder against its mechanical limiter (thesis §3.1.3) and print a
    table per joint. In-process, --trials N repeats it from N random power-on offsets and reports
    the spread of the references (in the motors' true frame) and the calibrated-angle error
    against simulator truth, both in encoder counts."""
    import time

    from rich.console import Console
    from rich.table import Table

    from nico import calibration as calib
    from nico._core import drivers

    console = Console(stderr=as_json)
    if not console.is_terminal:
        console.width = 120  # keep the table whole in logs and pipes
    options = calib.calibration_options(speed=speed)
    try:
        if lcm_url is not None:
            if trials != 1:
                raise typer.BadParameter("--trials needs the in-process simulator (omit --lcm-url)")
            from nico.robot import Robot

            start = time.perf_counter()
            robot = Robot.over_lcm(lcm_url, connect_timeout=connect_timeout)
            result = robot.calibrate(options)
            metrics = {
                "mode": "lcm",
                "url": lcm_url,
                "ticks": result.ticks,
                "joints": calib.joint_rows(result, robot.table),
                "wall_s": time.perf_counter() - start,
            }
        else:
            metrics = {
                "mode": "in-process",
                **calib.run_trials(trials, seed, scene, options, show_progress=True),
            }
    except drivers.CalibrationError as error:
        console.print(f"[red]calibration failed[/red] (joint {error.joint}; motors stopped): {error}")
        raise typer.Exit(1) from None
    except drivers.DriverError as error:
        console.print(f"[red]driver error[/red]: {error}")
        raise typer.Exit(1) from None

    in_process = metrics["mode"] == "in-process"
    columns = ["limiter", "at", "reference", "travel", "of range"]
    if in_process:
        columns += ["zero spread [counts]", "max angle error [counts]"]
    table = Table()
    table.add_column("joint", no_wrap=True)
    for column in columns:
        table.add_column(column, justify="right")
    for name, j in metrics["joints"].items():
        row = [
            name,
            j["limiter_side"],
            f"{j['limiter_value']:+.4f}",
            str(j["reference_counts"]),
            f"{j['travel']:.4f}",
            f"{100.0 * j['travel'] / j['expected_travel']:.1f}%",
        ]
        if in_process:
            row += [str(j["zero_spread_counts"]), f"{j['max_angle_error_counts']:.3f}"]
        table.add_row(*row)
    console.print(table)
    if in_process:
        console.print(
            f"{metrics['trials']} trial(s), {metrics['ticks_per_trial']:.0f} ticks each, "
            f"{metrics['wall_s']:.1f} s: "
            f"max zero spread {metrics['max_zero_spread_counts']} counts, "
            f"max angle error {metrics['max_angle_error_counts']:.3f} counts"
        )
    else:
        console.print(
            f"calibrated over LCM in {metrics['ticks']} ticks ({metrics['wall_s']:.1f} s); published"
        )
    if as_json:
        emit_json(metrics)


@app.command("calibrate-cameras")
def calibrate_cameras(
    views: int = typer.Option(25, help="Chessboard views per peripheral camera."),
    stereo_views: int = typer.Option(15, help="Chessboard views seen by both peripheral cameras."),
    seed: int = typer.Option(0, help="Seed of the board poses."),
    width: int = typer.Option(640, help="Calibration image width in px (the height follows at 4:3)."),
    out: str = typer.Option(
        None, help="Output folder (default: results/calibrate-cameras-<UTC timestamp>/)."
    ),
    as_json: bool = typer.Option(False, "--json", help="Print the metrics as one JSON object (last line)."),
) -> None:
    """Calibrate the peripheral cameras from chessboards rendered in the simulator (OpenCV calibrateCamera
    with zero tangential distortion and K3 = 0, then stereoCalibrate); write <camera>.yaml and stereo.yaml
    (nico.vision's format), config.json and metrics.json; compare K1/K2 with the simulator's lens."""
    import datetime
    from pathlib import Path

    from rich.console import Console
    from rich.progress import Progress
    from rich.table import Table

    from nico import camera_calibration as cc

    console = Console(stderr=as_json)
    if not console.is_terminal:
        console.width = 130  # keep the table whole in logs and pipes
    if views < 3 or stereo_views < 1:
        raise typer.BadParameter("--views must be at least 3 and --stereo-views at least 1")
    if width % 4 != 0 or width <= 0:
        raise typer.BadParameter("--width must be a positive multiple of 4 (4:3 images)")
    config = cc.CalibrationConfig(
        views=views, stereo_views=stereo_views, seed=seed, width=width, height=width * 3 // 4
    )
    if out is None:
        stamp = datetime.datetime.now(datetime.timezone.utc).strftime("%Y%m%dT%H%M%SZ")
        folder = Path("results") / f"calibrate-cameras-{stamp}"
    else:
        folder = Path(out)
    total = views * len(config.cameras) + stereo_views
    with Progress(console=console, transient=as_json) as progress:
        task = progress.add_task("rendering and detecting chessboards", total=total)
        metrics = cc.calibrate(config, on_view=lambda: progress.advance(task))
    paths = cc.write_results(metrics, folder)

    table = Table(
        "camera",
        "views",
        "reproj. [px]",
        "K1 true -> calibrated",
        "K2 true -> calibrated",
        "fx true / calib.",
    )
    for name, c in metrics["cameras"].items():
        table.add_row(
            name,
            str(c["views"]),
            f"{c['reprojection_px']:.3f}",
            f"{c['true_k1']:+.4f} -> {c['k1']:+.4f} ({100 * c['k1_rel_error']:.2f}%)",
            f"{c['true_k2']:+.4f} -> {c['k2']:+.4f} ({100 * c['k2_rel_error']:.2f}%)",
            f"{c['true_fx']:.2f} / {c['fx']:.2f}",
        )
    console.print(table)
    s = metrics["stereo"]
    console.print(
        f"stereo: {s['views']} views, reprojection {s['reprojection_px']:.3f} px, baseline "
        f"{s['baseline_mm']:.3f} mm (true {s['true_baseline_mm']:.3f}), rotation error "
        f"{s['rotation_error_deg']:.4f} deg"
    )
    console.print(f"wrote {paths['stereo'].parent} ({metrics['wall_s']:.1f} s)")
    if as_json:
        emit_json({**cc.plain_metrics(metrics), "output": str(folder)})


from nico import cli_attend, cli_attention, cli_bench, cli_develop, cli_experiment, cli_reaching, cli_soak  # noqa: E402,F401  (they register commands)


def main() -> None:
    app()

"""`nico view`: the simulated robot live in MuJoCo's viewer."""

from __future__ import annotations

import typer


def view(
    scene: str = typer.Option("reach", help="Scene: reach, joint_attention, calibration, or a path."),
    seed: int = typer.Option(0, help="Seed of the simulated robot and of its postures."),
    seconds: float = typer.Option(0.0, min=0.0, help="Stop after this much simulated time [s]; 0: never."),
    speed: float = typer.Option(1.0, min=0.01, help="Simulated seconds per wall-clock second."),
) -> None:
    """Watch the simulated Nico babble, live in MuJoCo's viewer: the robot is powered on and its encoders
    calibrated (lock-step, before the window shows it), then it moves its right arm to random postures,
    each held until the encoders settle, as `nico babble` does, at 10 Hz in real time (--speed) until the
    window closes or --seconds have been simulated. Needs a display (DISPLAY or WAYLAND_DISPLAY); without
    one it says so and exits with 1: record a video instead (nico develop, reach, point or attend --video).
    Records no run."""
    from nico.tools.live_view import NO_DISPLAY_HINT, NoDisplay
    from nico.tools.live_view import view as run_view

    try:
        result = run_view(scene, seed, seconds, speed)
    except NoDisplay as error:
        typer.echo(f"nico view: {error}. {NO_DISPLAY_HINT}", err=True)
        raise typer.Exit(1) from None
    except FileNotFoundError as error:
        raise typer.BadParameter(str(error), param_hint="--scene") from None
    typer.echo(f"{result['postures']} postures in {result['sim_s']:.1f} s simulated")


COMMANDS = {"view": view}

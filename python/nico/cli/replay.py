"""`nico replay`: a recorded run's LCM log played into nico-reach, its commands set against the log's."""

from __future__ import annotations

import dataclasses
import shlex
from pathlib import Path

import typer

from nico.cli.common import emit_json
from nico.cli.config import configured, option, record
from nico.cli.launch import TTL0
from nico.experiments.run_folder import RunFolder


@dataclasses.dataclass
class ReplayRun:
    log: str = option("", "The LCM event log of the run (nico develop --lcm-log, lcm-logger).", argument=True)
    reach_args: str = option(
        "",
        'nico-reach\'s options, as the run gave them (e.g. "--model arm.rbfn --step-size 10"); --lockstep, '
        "--lcm-url and --json are added.",
        "--reach-args",
    )
    lcm_url: str = option(TTL0, "The LCM URL of the replay; the default stays on this machine.", "--lcm-url")
    speed: float = option(4.0, "Playback speed (lcm-logplayer -s): simulated seconds per second.")


@configured(ReplayRun)
def replay(run: ReplayRun, out: str | None, as_json: bool) -> None:
    """Replay a recorded run into nico-reach: a fresh `nico-reach --lockstep` hears the log's inputs (joint
    state, IMU, targets, seen hands, the lock-step ticks) from Debian's lcm-logplayer, and the commands it
    sends are set against those the log recorded. A run whose reaches nico-reach drove lock-step with the same
    options gives them again one for one. Exit 1 when they differ."""
    from nico.tools.replay import ReplayError
    from nico.tools.replay import replay as run_replay

    log = Path(run.log)
    if not log.is_file():
        raise typer.BadParameter(f"no such log: {log}", param_hint="LOG")
    folder = RunFolder.create("replay", out)
    folder.write_config(record("replay", run))
    try:
        result = run_replay(
            log, shlex.split(run.reach_args), run.lcm_url, run.speed, folder.path / "nico-reach.txt"
        )
    except (ReplayError, OSError) as error:
        typer.echo(f"nico replay: {error}", err=True)
        raise typer.Exit(1) from None
    metrics = {k: v for k, v in result.items() if k not in ("recorded", "replayed")}
    folder.write_metrics(result)
    verdict = "identical" if result["identical"] else f"differ from command {result['first_difference']}"
    typer.echo(
        f"{result['commands_replayed']} commands replayed, {result['commands_recorded']} recorded: {verdict}",
        err=as_json,
    )
    if as_json:
        emit_json(metrics | {"output": str(folder.path)})
    if not result["identical"]:
        raise typer.Exit(1)


COMMANDS = {"replay": replay}

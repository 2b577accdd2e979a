"""`nico launch`: nodes as processes on one LCM URL, watched."""

from __future__ import annotations

import dataclasses

import typer

from nico.cli.common import emit_json
from nico.cli.config import configured, option, record
from nico.experiments.run_folder import RunFolder

TTL0 = "udpm://239.255.76.67:7667?ttl=0"


@dataclasses.dataclass
class LaunchRun:
    nodes: list[str] | None = option(
        None,
        "The nodes, each NAME=COMMAND, e.g. sim='nico-sim' reach='nico-reach --model m.rbfn'.",
        argument=True,
    )
    lcm_url: str = option(
        TTL0,
        "The LCM URL every node is given (as LCM_DEFAULT_URL); the default stays on this machine.",
        "--lcm-url",
    )
    duration: float = option(0.0, "Stop every node after this many seconds; 0: until one ends or Ctrl-C.")
    grace: float = option(5.0, "Seconds a node has to stop after SIGINT before it is killed.")


@configured(LaunchRun)
def launch(run: LaunchRun, out: str | None, as_json: bool) -> None:
    """Start the nodes as processes on one LCM URL and watch them: each node's output goes to
    <out>/<name>.log; when a node ends the others are stopped, and one that died (a non-zero exit or a
    signal) ends the launch with exit 1, naming it. Ctrl-C stops every node (SIGINT, then SIGKILL after
    --grace), leaving none behind; exit 130."""
    from nico.robot.launcher import Launcher, NodeSpec, describe_exit

    try:
        specs = [NodeSpec.parse(text) for text in run.nodes or ()]
        if not specs:
            raise ValueError("no nodes given: nico launch NAME=COMMAND ...")
        folder = RunFolder.create("launch", out)
        launcher = Launcher(specs, folder.path, {"LCM_DEFAULT_URL": run.lcm_url}, run.grace)
    except ValueError as error:
        raise typer.BadParameter(str(error)) from None
    folder.write_config(record("launch", run))
    try:
        launcher.start()
    except FileNotFoundError as error:
        typer.echo(f"nico launch: {error}", err=True)
        raise typer.Exit(1) from None
    typer.echo(
        f"nico launch: {', '.join(s.name for s in specs)} on {run.lcm_url}; logs in {folder.path}", err=True
    )
    result = launcher.watch(run.duration)
    for name, code in result["exit_codes"].items():
        typer.echo(f"{name:12s} {describe_exit(code)}", err=True)
    if result["died"]:
        node = result["node"]
        typer.echo(
            f"nico launch: node '{node}' {describe_exit(result['exit_codes'][node])}; stopped the others",
            err=True,
        )
    folder.write_metrics(result)
    if as_json:
        emit_json(result | {"output": str(folder.path)})
    if result["died"]:
        raise typer.Exit(1)
    if result["ended_by"] in ("SIGINT", "SIGTERM"):
        raise typer.Exit(130)


COMMANDS = {"launch": launch}

"""The `nico` command."""

from __future__ import annotations

import typer

import nico
from nico.cli import check, rerun, view
from nico.cli.commands import RECORDING

#: the command modules in the order `nico --help` lists them; each names its commands in COMMANDS
GROUPS = (check, *RECORDING, rerun, view)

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


for group in GROUPS:
    for name, command in group.COMMANDS.items():
        app.command(name)(command)


def main() -> None:
    app()

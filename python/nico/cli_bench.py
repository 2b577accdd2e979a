"""`nico bench`: every benchmark of bench/ behind one command, the headline figures as one JSON object."""

from __future__ import annotations

import json
from typing import Annotated

import typer

from nico.cli import app, emit_json
from nico.cli_reaching import _results_folder


@app.command()
def bench(
    quick: bool = typer.Option(False, help="Fewer repeats and shorter runs: a smoke run, noisier figures."),
    only: Annotated[  # a list option in Annotated form: ruff's B008 flags a mutable default's call
        list[str] | None,
        typer.Option(
            metavar="NAME",
            help="Run only this benchmark (repeatable): rbfn, reach, vision, render, sim, develop.",
        ),
    ] = None,
    out: str = typer.Option(None, help="Output folder (default: results/bench-<UTC timestamp>/)."),
    as_json: bool = typer.Option(
        False, "--json", help="Print the headline figures as one JSON object (last line)."
    ),
) -> None:
    """Run the benchmarks of bench/, each in its own process: RBFN fit against numpy and a GP (scikit-learn,
    the `bench` extra), nico-reach's compute per tick and loop jitter over LCM, stereo vision per frame
    against OpenCV, rendering per frame, simulator speed, and the wall time of `nico develop --quick`. Ratios
    are against baselines measured in the same run. Writes every benchmark's full JSON to results.json; exits
    1 if a benchmark failed."""
    from rich.console import Console
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn
    from rich.table import Table

    from nico import bench_suite

    names = list(only) if only else list(bench_suite.BENCHMARKS)
    unknown = sorted(set(names) - set(bench_suite.BENCHMARKS))
    if unknown:
        raise typer.BadParameter(
            f"unknown benchmark {', '.join(unknown)}; one of {', '.join(bench_suite.BENCHMARKS)}"
        )
    console = Console(stderr=as_json)
    for note in bench_suite.notes(names):
        console.print(f"note: {note}")
    columns = [TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn()]
    with Progress(*columns, console=console, transient=not console.is_terminal) as progress:
        task = progress.add_task("benchmarks", total=len(names))

        def update(name: str, done: int) -> None:
            progress.update(task, description=f"bench {name}", completed=done)

        summary, full = bench_suite.run(names, quick, update)
        progress.update(task, completed=len(names))
    folder = _results_folder(out, "bench")
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / "results.json"
    path.write_text(json.dumps({"summary": summary, "benchmarks": full}, indent=2, sort_keys=True) + "\n")
    table = Table("figure", "value")
    for key, value in summary.items():
        if isinstance(value, int | float) and not isinstance(value, bool):
            table.add_row(key, f"{value:g}")
    console.print(table)
    for name, error in summary["failed"].items():
        console.print(f"[red]{name} failed[/red]: {error}")
    console.print(f"wrote {path}")
    if as_json:
        emit_json(summary | {"results": str(path)})
    if summary["failed"]:
        raise typer.Exit(1)

"""`nico bench`: every benchmark of bench/ behind one command, the headline figures as one JSON object."""

from __future__ import annotations

import dataclasses

import typer

from nico.cli.common import emit_json
from nico.cli.config import configured, option, record
from nico.core import strict_json
from nico.experiments.run_folder import RunFolder


@dataclasses.dataclass
class BenchRun:
    quick: bool = option(False, "Fewer repeats and shorter runs: a smoke run, noisier figures.")
    only: list[str] | None = option(
        None,
        "Run only this benchmark (repeatable): rbfn, reach, vision, render, sim, attention, ols, develop.",
    )


@configured(BenchRun)
def bench(run: BenchRun, out: str | None, as_json: bool) -> None:
    """Run the benchmarks of bench/, each in its own process: RBFN fit against numpy and a GP
    (scikit-learn), nico-reach's compute per tick and loop jitter over LCM, stereo vision per frame
    against OpenCV, rendering per frame, simulator speed, what an embodied joint-attention episode
    spends its time on (the caregiver's view against the whole scene), the C++ OLS selection's cost per
    candidate entry at N = 400, 800, 1600 (flat while no cache level is outgrown), and the wall time of
    `nico develop --quick`. Ratios are against baselines measured in the same run. Writes every
    benchmark's full JSON to results.json; exits 1 if a benchmark failed."""
    from rich.console import Console
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn
    from rich.table import Table

    from nico.tools import bench as bench_suite

    names = list(run.only) if run.only else list(bench_suite.BENCHMARKS)
    unknown = sorted(set(names) - set(bench_suite.BENCHMARKS))
    if unknown:
        raise typer.BadParameter(
            f"unknown benchmark {', '.join(unknown)}; one of {', '.join(bench_suite.BENCHMARKS)}"
        )
    console = Console(stderr=as_json)
    folder = RunFolder.create("bench", out)
    folder.write_config(record("bench", run))
    for note in bench_suite.notes(names):
        console.print(f"note: {note}")
    columns = [TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn()]
    with Progress(*columns, console=console, transient=not console.is_terminal) as progress:
        task = progress.add_task("benchmarks", total=len(names))

        def update(name: str, done: int) -> None:
            progress.update(task, description=f"bench {name}", completed=done)

        summary, full = bench_suite.run(names, run.quick, update)
        progress.update(task, completed=len(names))
    folder.write_metrics(summary)
    path = strict_json.write({"summary": summary, "benchmarks": full}, folder / "results.json")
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


COMMANDS = {"bench": bench}

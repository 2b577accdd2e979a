"""`nico experiment`: regenerate the thesis's figure and table experiments and write REPRODUCTION.md."""

from __future__ import annotations

import dataclasses
import datetime
import os
import time
from pathlib import Path

import typer

from nico.cli.common import emit_json
from nico.cli.config import configured, option, record
from nico.experiments.run_folder import RunFolder
from nico.experiments.thesis import EXPERIMENTS

NAMES = ", ".join(EXPERIMENTS)
#: Runs of one experiment whose --json line is its headline numbers under short names scripts rely on.
SUMMARIES = {"reach-summary": "reaching"}


def _describe(workers: int | None, dask_scheduler: str | None) -> str:
    if dask_scheduler:
        return f"Dask cluster at {dask_scheduler}"
    if workers == 1:
        return "in-process, serial"
    return f"process pool of {workers or os.cpu_count()} workers"


@dataclasses.dataclass
class ExperimentRun:
    name: str = option(
        "all",
        f"Experiment to run: all, or one of {NAMES}; or reach-summary (reaching, with its headline numbers "
        "as the --json line).",
        argument=True,
    )
    workers: int | None = option(
        None, "Worker processes of the local pool (default: one per core; 1: serial)."
    )
    dask_scheduler: str | None = option(
        None, "Run the tasks on this Dask scheduler instead (tcp://host:8786; needs the dask extra)."
    )
    quick: bool = option(False, "A fast smoke run: small sets, few seeds and targets.")
    seed: int = option(0, "Seed of babbling, training sets, targets and caregivers.")
    reproduction_file: str | None = option(
        None, "Where to write REPRODUCTION.md and .json (default: in the run folder).", "--reproduction"
    )


@configured(ExperimentRun)
def experiment(run: ExperimentRun, out: str | None, as_json: bool) -> None:
    """Regenerate the thesis's figure and table experiments on the simulated Nico (encoder and camera
    calibration, perception error by resolution, the RBFN sweeps of Figs. 4.3–4.7, ITGA of Figs. 4.8–4.10,
    reaching, neck and pointing of §4.3–5.2, joint attention of Ch. 6; and, beyond the thesis, its learners
    beside published peers) and write REPRODUCTION.md: per figure and table our number beside the thesis's,
    the deviation and its explanation, the figures. Independent runs (sweep points, babbling, seeds) go
    through one executor: a local process pool or a Dask cluster."""
    from rich.console import Console
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

    from nico.core.paths import source_commit
    from nico.experiments import comparisons, reproduction, sweeps
    from nico.experiments.thesis import Context, run_experiments
    from nico.robot import transport

    names = list(EXPERIMENTS) if run.name == "all" else [SUMMARIES.get(run.name, run.name)]
    if names[0] not in EXPERIMENTS:
        raise typer.BadParameter(f"unknown experiment '{run.name}'; all, reach-summary, or one of {NAMES}")
    console = Console(stderr=True)
    folder_name = "experiment" if run.name == "all" else run.name
    record_folder = RunFolder.create(folder_name, out)
    record_folder.write_config(record("experiment", run, folder_name))
    folder = record_folder.path
    start = time.perf_counter()
    load = os.getloadavg()[0]
    commit = source_commit()  # the code the numbers come from, before the run writes anything
    try:
        executor = sweeps.make_executor(run.workers, run.dask_scheduler)
    except sweeps.SweepError as error:
        raise typer.BadParameter(str(error), param_hint="--dask-scheduler") from None
    except ValueError as error:
        raise typer.BadParameter(str(error), param_hint="--workers") from None
    columns = (TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn())
    with executor, Progress(*columns, console=console, transient=not console.is_terminal) as progress:
        bar = progress.add_task("starting", total=None)
        ctx = Context(
            out=folder,
            executor=executor,
            quick=run.quick,
            seed=run.seed,
            status=lambda text: progress.reset(bar, description=text, total=None),
            progress=lambda done, total: progress.update(bar, completed=done, total=total),
        )
        results = run_experiments(names, ctx)
    flags = [f"--out {out}"] if out else []
    flags += [f"--workers {run.workers}"] if run.workers else []
    flags += [f"--dask-scheduler {run.dask_scheduler}"] if run.dask_scheduler else []
    flags += ["--quick"] if run.quick else []
    summary = {
        "command": " ".join(["nico experiment", run.name, *flags]),
        "date": datetime.datetime.now(datetime.UTC).strftime("%Y-%m-%d %H:%M UTC"),
        "wall_s": time.perf_counter() - start,
        "machine": f"{os.cpu_count()} cores, load average {load:.1f} at the start",
        "executor": f"{_describe(run.workers, run.dask_scheduler)}; the robot over {transport.default()}",
        "transport": transport.default(),
        "mode": "Quick run (--quick): small sets, few seeds and targets; not the thesis's sizes."
        if run.quick
        else "Full run.",
        "out": str(folder),
        "seed": run.seed,
        "commit": commit,
    }
    record_folder.write_metrics({name: e["metrics"] for name, e in results.items()})
    target = Path(run.reproduction_file) if run.reproduction_file else folder / "REPRODUCTION.md"
    paths = reproduction.write(results, summary, folder, target)
    for experiment_name, e in results.items():
        counts = comparisons.counts(e["rows"])
        verdict = (
            f"FAILED: {e['error']}"
            if "error" in e
            else f"{counts['meets']} meet, {counts['misses']} miss the thesis's claims"
        )
        console.print(f"{experiment_name:16s} {e['wall_s']:6.1f} s  {verdict}")
    console.print(f"wrote {paths['markdown']} ({summary['wall_s']:.0f} s)")
    if as_json and run.name in SUMMARIES:
        from nico.experiments.thesis.reaching import headline

        emit_json({**headline(results[names[0]]["metrics"]), "out": str(folder)})
    elif as_json:
        # one experiment: its metrics at the top level too, under the names scripts read
        single = results[names[0]]["metrics"] if len(names) == 1 else {}
        emit_json({**single, **summary, "reproduction": str(paths["markdown"]), "experiments": results})
    if any("error" in e for e in results.values()):
        raise typer.Exit(1)


COMMANDS = {"experiment": experiment}

"""`nico develop`: the whole development in one command, with a report."""

from __future__ import annotations

import time

import typer

from nico.cli import app, emit_json
from nico.cli_reaching import _results_folder
from nico.develop import STAGES


@app.command()
def develop(
    seed: int = typer.Option(
        0, help="Seed of the robot's power-on, the camera views, babbling and the targets."
    ),
    out: str = typer.Option(None, help="Run folder (default: results/develop-<UTC timestamp>/)."),
    quick: bool = typer.Option(False, help="A fast smoke run: 150 samples, 8+5 camera views, 25 targets."),
    from_stage: str = typer.Option(
        "calibrate", "--from", help=f"Resume at this stage of --out's run: {', '.join(STAGES)}."
    ),
    as_json: bool = typer.Option(False, "--json", help="Print the metrics as one JSON object (last line)."),
) -> None:
    """The development of thesis Ch. 3–6 on the simulated Nico, in process: calibrate the encoders, calibrate
    the cameras, babble 400 samples, learn the forward model (knee margin), test reaching, test pointing, then
    joint attention with five simulated caregivers (noisy-truth head pose). Every stage saves its results
    under --out/<stage>/ as it ends, so Ctrl-C keeps the finished stages and --from resumes. Writes
    report.md and report.html."""
    from rich.console import Console

    from nico import report
    from nico.develop import DevelopConfig, Development, StageNotReady

    if from_stage not in STAGES:
        raise typer.BadParameter(f"--from must be one of {', '.join(STAGES)}")
    if from_stage != "calibrate" and out is None:
        raise typer.BadParameter("--from needs --out: the folder of the run to resume")
    console = Console(stderr=as_json)
    folder = _results_folder(out, "develop")
    start = time.perf_counter()
    with console.status("starting") as status:
        development = Development(
            DevelopConfig(seed=seed, quick=quick),
            folder,
            lambda stage, text: status.update(f"{stage}: {text}"),
        )
        try:
            results = development.run(from_stage)
        except StageNotReady as error:
            raise typer.BadParameter(str(error)) from None
        except KeyboardInterrupt:
            done = ", ".join(development.results) or "none"
            console.print(f"interrupted; finished stages kept in {folder}: {done}")
            raise typer.Exit(130) from None
    summary = {
        "seed": seed,
        "quick": quick,
        "wall_s": time.perf_counter() - start,
        "sim_s": sum(r.get("sim_s", 0.0) for r in results.values() if not r.get("resumed")),
        "samples_total": int(results["babble"]["samples"]),
    }
    paths = report.write(results, summary, folder)
    for stage, metrics in results.items():
        wall = metrics.get("wall_s")
        console.print(
            f"{stage:16s} {'' if wall is None else f'{wall:6.1f} s'}  {metrics.get('status', 'done')}"
        )
    console.print(f"report: {paths['html']}")
    if as_json:
        emit_json({**summary, "stages": results, "report": str(paths["html"]), "output": str(folder)})

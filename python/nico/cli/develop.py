"""`nico develop`: the whole development in one command, with a report."""

from __future__ import annotations

import contextlib
import dataclasses
import time

import typer

from nico.cli.common import BALL_METHOD_HELP, check_ball_method, emit_json
from nico.cli.config import configured, option, record
from nico.experiments.develop import ANY_ROBOT_STAGES, STAGES, DevelopConfig
from nico.experiments.run_folder import RunFolder
from nico.robot.transport import TRANSPORTS

DEFAULTS = DevelopConfig()
PROCESSES = "processes"


@dataclasses.dataclass
class DevelopRun:
    seed: int = option(
        DEFAULTS.seed, "Seed of the robot's power-on, the camera views, babbling and the targets."
    )
    quick: bool = option(DEFAULTS.quick, "A fast smoke run: 150 samples, 8+5 camera views, 25 targets.")
    video: bool = option(
        DEFAULTS.video,
        "Record short MP4 clips (babbling, a blind and a feedback reach, pointing, a joint-attention "
        "episode) into the stage folders; report.html shows them.",
    )
    ball_method: str = option(DEFAULTS.ball_method, BALL_METHOD_HELP)
    from_stage: str = option(
        STAGES[0], f"Resume at this stage of --out's run: {', '.join(STAGES)}.", "--from"
    )
    stages: str = option(
        "",
        "Run only these stages, comma-separated (in their order; the earlier stages' results are read from "
        "--out). Default: every stage from --from on.",
    )
    transport: str = option(
        TRANSPORTS[0],
        "How the simulated robot is commanded: lcm-lockstep (nico-sim's node and the LCM motor driver on an "
        "in-process bus, every command and reading as nico_lcm messages), direct (into the simulator's "
        "driver; the same numbers, to measure what the bus costs) or processes (the robot's movements in the "
        "reach, point and joint-attention stages with nico-sim, nico-reach and the head-pose node as "
        "processes over udpm on a real-time clock, their logs in <stage>/nodes/; the rest lcm-lockstep).",
    )
    sim_speed: float = option(
        DEFAULTS.sim_speed,
        "With --transport processes: nico-sim's simulated seconds per wall-clock second (1: real time; the "
        "full joint-attention stage then takes about 20 minutes).",
        "--sim-speed",
    )
    lcm_log: str | None = option(
        None,
        "Record the run's LCM traffic into this LCM event log (lcm-logplayer and lcm's EventLog read it).",
        "--lcm-log",
    )
    robot: str = option(
        DEFAULTS.robot,
        "The robot to develop: its description, the robot.toml beside its MJCF (default: Nico's, "
        "models/nico/robot.toml). Another robot runs " + ",".join(ANY_ROBOT_STAGES) + ".",
    )


@configured(DevelopRun)
def develop(run: DevelopRun, out: str | None, as_json: bool) -> None:
    """The development of thesis chapters 3–6 on the simulated Nico, in process: calibrate the encoders,
    calibrate the cameras, babble 400 samples, learn the forward model (knee margin), test reaching, test
    pointing, then joint attention with five simulated caregivers (noisy-truth head pose) and on the robot
    itself, then set its forward model beside published peers at equal budgets of its own babbling. Every
    stage saves its results under --out/<stage>/ as it ends, so Ctrl-C keeps the finished stages and --from
    resumes. Writes config.json, metrics.json, report.md and report.html (a still of the robot and, unless
    --no-video, the clips)."""
    from rich.console import Console

    from nico.core import robot_description
    from nico.experiments import report
    from nico.experiments.develop import Development, StageNotReady, message_counts_since, plan_stages
    from nico.experiments.node_processes import ProcessesError
    from nico.robot import transport

    only = [s.strip() for s in run.stages.split(",") if s.strip()]
    check_ball_method(run.ball_method)
    config = DevelopConfig(
        seed=run.seed,
        quick=run.quick,
        video=run.video,
        robot=run.robot,
        ball_method=run.ball_method,
        processes=run.transport == PROCESSES,
        sim_speed=run.sim_speed,
    )
    if not run.sim_speed > 0:
        raise typer.BadParameter("--sim-speed must be > 0", param_hint="--sim-speed")
    try:
        stages = plan_stages(run.from_stage, only, robot_description.load(run.robot))
    except (ValueError, robot_description.DescriptionError) as error:
        raise typer.BadParameter(str(error)) from None
    in_process = TRANSPORTS[0] if run.transport == PROCESSES else run.transport
    try:
        transport.check(in_process)
    except ValueError as error:
        raise typer.BadParameter(f"{error}, {PROCESSES}", param_hint="--transport") from None
    if run.lcm_log is not None and run.transport != "lcm-lockstep":
        raise typer.BadParameter("--lcm-log records the lcm-lockstep transport's traffic")
    if stages[0] != STAGES[0] and out is None:
        raise typer.BadParameter("--from and --stages after calibrate need --out: the folder of the run")
    console = Console(stderr=as_json)
    folder = RunFolder.create("develop", out)
    folder.write_config(record("develop", run) | {"used": config.effective()})
    start, sent = time.perf_counter(), transport.traffic()
    log = transport.recording(run.lcm_log) if run.lcm_log else contextlib.nullcontext()
    with console.status("starting") as status, transport.using(in_process), log:
        development = Development(config, folder.path, lambda stage, text: status.update(f"{stage}: {text}"))
        try:
            results = development.run(run.from_stage, only)
        except StageNotReady as error:
            raise typer.BadParameter(str(error)) from None
        except ProcessesError as error:
            console.print(f"nico develop: {error}; finished stages kept in {folder}")
            raise typer.Exit(1) from None
        except KeyboardInterrupt:
            done = ", ".join(development.results) or "none"
            console.print(f"interrupted; finished stages kept in {folder}: {done}")
            raise typer.Exit(130) from None
    summary = {
        "seed": run.seed,
        "quick": run.quick,
        "wall_s": time.perf_counter() - start,
        "sim_s": sum(r.get("sim_s", 0.0) for r in results.values() if not r.get("resumed")),
        "samples_total": int(results["babble"]["samples"]),
        "transport": run.transport,
        "messages": message_counts_since(sent),
        "lcm_log": run.lcm_log,
    }
    folder.write_metrics({**summary, "stages": results})
    paths = report.write(results, summary, folder.path)
    for stage, metrics in results.items():
        wall = metrics.get("wall_s")
        console.print(
            f"{stage:16s} {'' if wall is None else f'{wall:6.1f} s'}  {metrics.get('status', 'done')}"
        )
    console.print(f"report: {paths['html']}")
    if as_json:
        emit_json({**summary, "stages": results, "report": str(paths["html"]), "output": str(folder)})


COMMANDS = {"develop": develop}

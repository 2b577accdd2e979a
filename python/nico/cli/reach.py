"""`nico reach` and `nico point`: the forward model from babbling, reaching and pointing."""

from __future__ import annotations

import dataclasses

from nico.cli.common import (
    BALL_METHOD_HELP,
    CAMERA_YAML_HELP,
    PERCEPTION_HELP,
    babble_config,
    dataset_or_babble,
    emit_json,
)
from nico.cli.config import configured, option, record
from nico.experiments.reach_tests import ReachConfig
from nico.experiments.run_folder import RunFolder
from nico.skills.babbling import BabbleConfig

BABBLING, REACHING = BabbleConfig(), ReachConfig()
VIDEO_HELP = (
    "Also record {what} on the simulated robot as MP4 clips (listed in the run folder's videos.json)."
)


@dataclasses.dataclass
class ReachRun:
    dataset: str | None = option(None, "Babbling dataset (nico babble's dataset.npz); default: babble now.")
    neck_dataset: str | None = option(
        None, "Neck-babbling dataset (nico babble --neck); default: babble now."
    )
    neck: bool = option(True, "Also run the neck tests (§5.1).")
    samples: int = option(BABBLING.samples, "Samples per babbling run when babbling now.")
    seed: int = option(BABBLING.seed, "Seed of babbling (the neck run uses seed + 1).")
    width: int = option(BABBLING.width, "Babbling camera width [px].")
    perception: str = option(BABBLING.perception, PERCEPTION_HELP)
    ball_method: str = option(BABBLING.ball_method, BALL_METHOD_HELP)
    targets: int = option(REACHING.targets, "Reachable targets per test.")
    pointing_targets: int = option(REACHING.pointing_targets, "Out-of-reach targets for pointing.")
    target_seed: int = option(REACHING.seed, "Seed of the targets.")
    spread: float = option(REACHING.spread, "RBF spread [deg].")
    video: bool = option(False, VIDEO_HELP.format(what="a blind and a feedback reach to one target"))


@configured(ReachRun)
def reach(run: ReachRun, out: str | None, as_json: bool) -> None:
    """Learn the forward model from babbling (OLS, spread 130, knee margin) and test it (thesis §4.2.3–5.2):
    blind ITGA in the four variants (Fig. 4.8) from the mid-range posture, 2 mm steps (Fig. 4.10), the §4.3
    protocol (10 mm blind until 50 mm, then 5 mm with the hand seen at 640x480), the neck-babbled model
    (blind and with feedback, Fig. 5.4) and pointing at out-of-reach targets (§5.2). Errors are where the
    true arm ends [mm]. Writes config.json, metrics.json, the model and figures (with --video, the clips)."""
    from rich.console import Console
    from rich.table import Table

    from nico.experiments import reach_tests, videos
    from nico.experiments.thesis_numbers import thesis
    from nico.skills.robot_reacher import RobotReachConfig

    console = Console(stderr=as_json)
    folder = RunFolder.create("reach", out)
    babbling = babble_config(run.samples, run.seed, run.width, run.perception, False, None, run.ball_method)
    base = dataset_or_babble(run.dataset, babbling, console, "babbling, head fixed")
    neck_data = None
    if run.neck:
        neck_data = dataset_or_babble(
            run.neck_dataset,
            babble_config(run.samples, run.seed + 1, run.width, run.perception, True, None, run.ball_method),
            console,
            "babbling with the neck",
        )
    config = ReachConfig(
        targets=run.targets, pointing_targets=run.pointing_targets, seed=run.target_seed, spread=run.spread
    )
    folder.write_config(record("reach", run) | {"reach": config, "babbling": base.config})
    with console.status("reaching tests") as status:
        result = reach_tests.run(base, config, neck_data, progress=lambda s: status.update(s))
        if run.video:
            status.update("recording a blind and a feedback reach")
            net = result["model"].net
            shown = RobotReachConfig(ball_method=run.ball_method)
            videos.reaching(videos.Videos(folder.path), babbling, net, shown, run.target_seed)
    files = reach_tests.write(result, folder.path)
    m = result["metrics"]
    folder.write_metrics(m)

    table = Table("test", "mean [mm]", "median [mm]", "max [mm]", "< 5 mm")
    for name, t in m["tests"].items():
        if "mean_mm" in t:
            table.add_row(
                name,
                f"{t['mean_mm']:.2f}",
                f"{t['median_mm']:.2f}",
                f"{t['max_mm']:.1f}",
                f"{t['fraction_below_5mm']:.0%}",
            )
    for name in ("blind", "feedback"):
        t = m["tests"].get("neck", {}).get(name)
        if t:
            table.add_row(
                f"neck {name}",
                f"{t['mean_mm']:.2f}",
                f"{t['median_mm']:.2f}",
                f"{t['max_mm']:.1f}",
                f"{t['fraction_below_5mm']:.0%}",
            )
    console.print(table)
    p = m["tests"]["pointing"]
    console.print(
        f"forward model: {m['hidden_units']} units, knee margin {m['margin_mm']:g} mm "
        f"(thesis: {thesis('sec4_3_physical.hidden_units_approx')}); "
        f"pointing angle max {p['blind']['max_deg']:.2f} deg blind, "
        f"{p['feedback']['max_deg']:.2f} deg with feedback (Eq. 5.9); aimed "
        f"{p['blind_aimed']['max_deg']:.2f} deg blind, {p['feedback_aimed']['max_deg']:.2f} deg with feedback"
    )
    console.print(f"wrote {folder}")
    if as_json:
        emit_json(m | {"output": str(folder), "files": {k: str(v) for k, v in files.items()}})


@dataclasses.dataclass
class PointRun:
    dataset: str | None = option(None, "Babbling dataset (nico babble's dataset.npz); default: babble now.")
    samples: int = option(BABBLING.samples, "Samples when babbling now.")
    seed: int = option(BABBLING.seed, "Seed of babbling and of the robot.")
    width: int = option(BABBLING.width, "Babbling camera width [px].")
    perception: str = option(BABBLING.perception, PERCEPTION_HELP)
    ball_method: str = option(BABBLING.ball_method, BALL_METHOD_HELP)
    targets: int = option(20, "Out-of-reach targets the robot points at.")
    target_seed: int = option(1, "Seed of the targets.")
    spread: float = option(REACHING.spread, "RBF spread [deg].")
    camera_yaml: str | None = option(None, CAMERA_YAML_HELP)
    video: bool = option(False, VIDEO_HELP.format(what="one more point at an out-of-reach target"))


@configured(PointRun)
def point(run: PointRun, out: str | None, as_json: bool) -> None:
    """Point at out-of-reach targets on the simulated robot (thesis §5.2): the forward model from babbling
    (OLS, knee margin), the target ball seen at 320x240, then the C++ ReachController lock-step at 10 Hz —
    blind ITGA that turns into shoulder-only steps once κ(J~) passes 30 or the reach stalls — with the motors
    following. Scored by the true arm line: the angle [deg] between shoulder -> hand and shoulder -> target.
    Writes config.json and metrics.json (and with --video, the clip)."""
    import time

    import numpy as np
    from rich.console import Console

    from nico.experiments import videos
    from nico.skills.babbling import ready_robot
    from nico.skills.reaching import itga_protocols as reaching
    from nico.skills.robot_reacher import RobotReachConfig, RobotReacher, point_on_robot

    console = Console(stderr=as_json)
    folder = RunFolder.create("point", out)
    config = babble_config(
        run.samples, run.seed, run.width, run.perception, False, run.camera_yaml, run.ball_method
    )
    data = dataset_or_babble(run.dataset, config, console, "babbling, head fixed")
    start = time.perf_counter()
    model = reaching.train_forward_model(data.theta_deg, data.x_mm, run.spread)
    robot_config = RobotReachConfig(camera_yaml=run.camera_yaml, ball_method=run.ball_method)
    reacher = RobotReacher(ready_robot(config), model.net, robot_config)
    folder.write_config(record("point", run) | {"babbling": data.config, "robot": reacher.config})
    with console.status("pointing") as status:
        result = point_on_robot(
            reacher,
            run.targets,
            np.random.default_rng(run.target_seed),
            lambda k: status.update(f"pointing: target {k}/{run.targets}"),
        )
        if run.video:
            status.update("recording a point")
            videos.pointing(videos.Videos(folder.path), config, model.net, reacher.config, run.target_seed)
    metrics = {
        **{f"pointing_{k}": v for k, v in result.items() if k != "angles_deg"},
        "hidden_units": model.net.num_centers,
        "margin_mm": model.margin_mm,
        "wall_s": time.perf_counter() - start,
    }
    folder.write_metrics(metrics | {"angles_deg": result["angles_deg"]})
    console.print(
        f"pointed at {result['targets']} targets ({result['unseen_skipped']} unseen skipped): mean "
        f"{result['mean_deg']:.2f} deg, max {result['max_deg']:.2f} deg, "
        f"{result['fraction_within_3deg']:.0%} within 3 deg; {result['mean_ticks']:.0f} ticks each"
    )
    console.print(f"wrote {folder}")
    if as_json:
        emit_json(metrics | {"output": str(folder)})


COMMANDS = {"reach": reach, "point": point}

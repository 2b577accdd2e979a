"""`nico develop`: the whole development on the simulated Nico, stage by stage.

calibrate (encoders) -> cameras (chessboard calibration) -> babble -> train (knee margin) -> reach -> point
-> joint_attention -> peers (the forward model beside published alternatives). Each stage writes
``<out>/<stage>/metrics.json`` (and its artifacts) when it ends, so a later run can resume with ``--from
STAGE`` and an interrupted run leaves the finished stages usable.
"""

from __future__ import annotations

import dataclasses
import time
from collections.abc import Callable, Sequence
from pathlib import Path

import numpy as np

from nico.body.kinematics import ArmKinematics
from nico.core import robot_description, vision
from nico.core.learning import Rbfn
from nico.core.robot_description import RobotDescription
from nico.experiments import (
    attention_figures,
    attention_processes,
    node_processes,
    robot_processes,
    robot_reach,
    videos,
)
from nico.experiments import reach_tests as reach_experiment
from nico.experiments.peers import forward_models
from nico.experiments.run_folder import RunFolder
from nico.experiments.sweeps import make_executor
from nico.robot import camera_calibration as cc
from nico.robot import encoder_calibration as calib
from nico.robot import transport
from nico.robot.video import still
from nico.skills.attention import embodied as embodied_attention
from nico.skills.attention import protocols as joint_attention
from nico.skills.babbling import BabbleConfig, BabbleDataset, Babbler, ready_robot, simulated_robot
from nico.skills.reaching import itga_protocols as reaching
from nico.skills.reaching import reachability
from nico.skills.robot_reacher import RobotReachConfig, RobotReacher, point_on_robot

STAGES = ("calibrate", "cameras", "babble", "train", "reach", "point", "joint_attention", "peers")
#: The stages any described robot runs; the later ones are written for Nico (its joint-attention scene, its
#: trunk turn, the thesis's pointing).
ANY_ROBOT_STAGES = STAGES[:5]


@dataclasses.dataclass
class DevelopConfig:
    seed: int = 0
    quick: bool = False  #: fewer samples, views and targets: a smoke run of every stage
    samples: int = 400
    camera_views: int = 25
    stereo_views: int = 15
    targets: int = 100
    pointing_targets: int = 20
    #: How babbling and the robot locate the balls (vision.BALL_METHODS). The development is the product, so
    #: it keeps the project's outline fit; "centroid" is the thesis's (nico experiment's reproduction rows).
    ball_method: str = "outline"
    video: bool = (
        True  #: short clips of babbling, reaching, pointing and joint attention (experiments.videos)
    )
    robot: str = ""  #: the robot's description (robot.toml); "" = Nico's
    #: The reach and point stages' movements on the robot by nico-sim and nico-reach as processes over LCM,
    #: on a real-time clock (experiments.robot_processes), on a robot powered on afresh; the rest in process.
    processes: bool = False
    sim_speed: float = 1.0  #: with processes: nico-sim's simulated seconds per second (1: real time)

    def effective(self) -> DevelopConfig:
        if not self.quick:
            return self
        return dataclasses.replace(
            self, samples=150, camera_views=8, stereo_views=5, targets=25, pointing_targets=8, quick=False
        )


def plan_stages(start: str, only: Sequence[str] | None, robot: RobotDescription) -> list[str]:
    """The stages a run takes: those ``only`` names (in STAGES order), else every stage from ``start`` on.
    ValueError for an unknown stage, or one ``robot`` cannot run."""
    for stage in [start, *(only or ())]:
        if stage not in STAGES:
            raise ValueError(f"unknown stage '{stage}'; one of {', '.join(STAGES)}")
    stages = [s for s in STAGES if s in only] if only else list(STAGES[STAGES.index(start) :])
    beyond = [s for s in stages if s not in ANY_ROBOT_STAGES]
    if beyond and robot.path != robot_description.NICO.path:
        raise ValueError(
            f"stages {', '.join(beyond)} run on Nico only; {robot.name} runs {','.join(ANY_ROBOT_STAGES)} "
            "(--stages)"
        )
    return stages


def message_counts_since(before: dict[str, int]) -> dict[str, int]:
    """Messages published on the process's lock-step buses since ``before`` (transport.traffic())."""
    now = transport.traffic()
    return {
        channel: n - before.get(channel, 0)
        for channel, n in sorted(now.items())
        if n > before.get(channel, 0)
    }


class StageNotReady(RuntimeError):
    """--from a stage whose predecessors have not written their results in that folder."""


class Development:
    def __init__(
        self, config: DevelopConfig, folder: Path, on_stage: Callable[[str, str], None] | None = None
    ):
        self.requested = config
        self.config = config.effective()
        self.folder = folder
        self.say = on_stage or (lambda stage, text: None)
        self.body = robot_description.load(config.robot)
        self.robot = None
        self.results: dict[str, dict] = {}
        self.model: reaching.ForwardModel | None = None
        self.attention_seeds = 1 if config.quick else 3

    def stage_dir(self, stage: str) -> Path:
        path = self.folder / stage
        path.mkdir(parents=True, exist_ok=True)
        return path

    def _videos(self, stage: str) -> videos.Videos:
        return videos.Videos(self.stage_dir(stage), self.config.video)

    def _load(self, stage: str) -> dict:
        path = self.folder / stage / "metrics.json"
        if not path.is_file():
            raise StageNotReady(
                f"stage '{stage}' has no results in {self.folder} (run the earlier stages first)"
            )
        return RunFolder(path.parent).read_metrics()

    def run(self, start: str = "calibrate", only: Sequence[str] | None = None) -> dict:
        """The stages from ``start`` on, or just the stages ``only`` names (in STAGES order); the results of
        the stages before the first one run are read from the folder."""
        stages = plan_stages(start, only, self.body)
        self.folder.mkdir(parents=True, exist_ok=True)
        for stage in STAGES[: STAGES.index(stages[0])]:
            self.results[stage] = {**self._load(stage), "resumed": True}
        for stage in stages:
            t0, sent = time.perf_counter(), transport.traffic()
            metrics = getattr(self, f"_{stage}")()
            metrics["wall_s"] = time.perf_counter() - t0
            metrics["messages"] = message_counts_since(sent)
            RunFolder(self.stage_dir(stage)).write_metrics(metrics)
            self.results[stage] = metrics
        return self.results

    # ---- stages -------------------------------------------------------------------------------------
    def _calibration(self) -> str | None:
        """The stereo calibration the cameras stage wrote, which all of the robot's perception uses."""
        path = self.folder / "cameras" / "stereo.yaml"
        return str(path) if path.is_file() else None

    def _babble_config(self) -> BabbleConfig:
        return BabbleConfig(
            samples=self.config.samples,
            seed=self.config.seed,
            camera_yaml=self._calibration(),
            robot=self.config.robot,
            ball_method=self.config.ball_method,
        )

    def _power_on(self):
        if self.robot is None:
            self.robot = simulated_robot(self._babble_config())
        return self.robot

    def _calibrate(self) -> dict:
        self.say("calibrate", "seeking each joint's limiter")
        robot = self._power_on()
        result = robot.calibrate()
        errors = calib.angle_errors_counts(robot.sim, result.joints)
        return {
            "ticks": result.ticks,
            "sim_s": robot.sim.time,
            "joints": len(errors),
            "max_angle_error_counts": float(max(abs(e) for e in errors.values())),
        }

    def _cameras(self) -> dict:
        c = self.config
        config = cc.CalibrationConfig(
            views=c.camera_views, stereo_views=c.stereo_views, seed=c.seed, robot=c.robot
        )
        total = c.camera_views * len(config.cameras) + c.stereo_views
        done = [0]

        def on_view():
            done[0] += 1
            self.say("cameras", f"chessboard view {done[0]}/{total}")

        metrics = cc.calibrate(config, on_view=on_view)
        cc.write_results(metrics, self.stage_dir("cameras"))
        plain = cc.plain_metrics(metrics)
        return {k: plain[k] for k in ("reprojection_px", "k1_rel_error", "k2_rel_error")} | {"views": total}

    def _babble(self) -> dict:
        robot = self._power_on()
        if not robot.calibrated:
            self.say("babble", "powered on again: calibrating the encoders")
            robot.calibrate()
        sim_before = robot.sim.time
        config = self._babble_config()
        babbler = Babbler(config, robot)
        still(robot, self.folder / videos.STILL)
        with self._videos("babble").clip("babbling", robot):
            dataset = babbler.run(
                lambda kept, attempts: self.say(
                    "babble", f"{kept}/{config.samples} samples, {attempts} postures"
                )
            )
        dataset.save(self.stage_dir("babble") / "dataset.npz")
        return {
            "samples": len(dataset),
            "attempts": dataset.stats["attempts"],
            "visible_fraction": dataset.stats["visible_fraction"],
            "sim_s": robot.sim.time - sim_before,
            "perception_mean_error_mm": float(dataset.perception_error_mm.mean()),
            "camera_calibration_used": config.camera_yaml is not None,
        }

    def _dataset(self) -> BabbleDataset:
        return BabbleDataset.load(self.folder / "babble" / "dataset.npz")

    def _train(self) -> dict:
        self.say("train", "OLS with the knee-heuristic margin")
        dataset = self._dataset()
        model = reaching.train_forward_model(dataset.theta_deg, dataset.x_mm)
        folder = self.stage_dir("train")
        model.net.save(str(folder / "forward_model.rbfn"))
        reach_experiment.knee_figure(model, folder / "knee.png")
        self.model = model
        return reach_experiment.model_metrics(model, dataset)

    def _model_path(self) -> str:
        return str(self.folder / "train" / "forward_model.rbfn")

    def _forward_model(self) -> reaching.ForwardModel:
        if self.model is None:
            metrics = self.results["train"]
            net = Rbfn.load(self._model_path())
            self.model = reaching.ForwardModel(
                net=net, margin_mm=metrics["margin_mm"], knee=None, spread=metrics["spread"]
            )
        return self.model

    def _reach_config(self) -> reach_experiment.ReachConfig:
        return reach_experiment.ReachConfig(
            targets=self.config.targets,
            pointing_targets=self.config.pointing_targets,
            seed=self.config.seed + 100,
            robot=self.config.robot,
        )

    def _reach(self) -> dict:
        config = self._reach_config()
        tests, _ = reach_experiment.reach_tests(
            self._forward_model(),
            int(self._dataset().config["width"]),
            config,
            lambda s: self.say("reach", s),
        )
        reach_experiment.errors_figure(tests, self.stage_dir("reach") / "reach_errors.png")
        tests["on_robot"] = self._reach_on_robot(config)
        self.say("reach", "recording a blind and a feedback reach")
        videos.reaching(
            self._videos("reach"),
            self._babble_config(),
            self._forward_model().net,
            self._robot_config(),
            config.seed + 4,
        )
        return {
            **reach_experiment.headline_metrics(tests, config),
            "robot_reach_mean_error_mm": tests["on_robot"]["mean_mm"],
            "sim_s": tests["on_robot"]["sim_s"],
            "targets": config.targets,
            "tests": tests,
        }

    def _reacher(self) -> RobotReacher:
        """The calibrated simulated robot (readied now if this run resumed past babbling) with the model."""
        if self.robot is None or not self.robot.calibrated:
            self.robot = ready_robot(self._babble_config(), self.robot)
        return RobotReacher(self.robot, self._forward_model().net, self._robot_config())

    def _robot_config(self) -> RobotReachConfig:
        return RobotReachConfig(camera_yaml=self._calibration(), ball_method=self.config.ball_method)

    def _reach_on_robot(self, config: reach_experiment.ReachConfig) -> dict:
        """§4.3 on the simulated robot: motors follow the ReachController, cameras see target and hand."""
        if self.config.processes:
            return self._reach_in_processes(config)
        reacher = self._reacher()
        sim_before = self.robot.sim.time
        count = max(3, config.targets // 10)
        results = robot_reach.reaches(
            reacher,
            robot_reach.targets(count, config.seed + 4, self.body),
            lambda k: self.say("reach", f"on the robot: target {k}/{count}"),
        )
        return robot_reach.summary(results, self.robot.sim.time - sim_before)

    def _process_options(self, stage: str) -> node_processes.ProcessOptions:
        """The nodes of ``stage`` as processes: logs in <stage>/nodes/, nico-sim at the config's speed."""
        logs = self.stage_dir(stage) / "nodes"
        return node_processes.ProcessOptions(logs=logs, speed=self.config.sim_speed)

    def _reach_in_processes(self, config: reach_experiment.ReachConfig) -> dict:
        """_reach_on_robot's reaches with nico-sim and nico-reach as processes; their logs and reports in
        reach/nodes/."""
        count = max(3, config.targets // 10)
        run = robot_processes.reaches(
            self._model_path(),
            robot_reach.targets(count, config.seed + 4, self.body),
            self._babble_config(),
            self._robot_config(),
            self._process_options("reach"),
            lambda k: self.say("reach", f"on the robot, as processes: target {k}/{count}"),
        )
        sim_s = run["nodes"]["sim"]["ticks"] * node_processes.TICK_S
        return robot_reach.summary(run["results"], sim_s) | {"transport": "processes", "nodes": run["nodes"]}

    def _point(self) -> dict:
        self.say("point", "pointing at out-of-reach targets")
        config = self._reach_config()
        pointing, _ = reach_experiment.pointing_tests(self._forward_model(), config)
        self.say("point", "learning which targets are within reach")
        width = int(self._dataset().config["width"])
        tests = {
            "pointing": pointing,
            "reachability": reachability.evaluate(
                self._forward_model().net,
                ArmKinematics(),
                vision.peripheral_rig_from_model(width),
                train=2 * self.config.targets,
                test=self.config.targets,
                seed=config.seed + 3,
            ),
        }
        self.say("point", "pointing on the robot")
        tests["on_robot"] = self._point_on_robot(config)
        self.say("point", "recording a point")
        videos.pointing(
            self._videos("point"),
            self._babble_config(),
            self._forward_model().net,
            self._robot_config(),
            config.seed + 5,
        )
        return {
            **reach_experiment.headline_metrics(tests, config),
            "robot_pointing_max_angle_deg": tests["on_robot"]["max_deg"],
            "sim_s": tests["on_robot"]["sim_s"],
            "tests": tests,
        }

    def _point_on_robot(self, config: reach_experiment.ReachConfig) -> dict:
        """§5.2 on the simulated robot: the ReachController points lock-step, the motors follow."""
        count = max(3, config.pointing_targets // 4)
        rng = np.random.default_rng(config.seed + 5)
        if self.config.processes:
            run = robot_processes.points(
                self._model_path(),
                count,
                rng,
                self._babble_config(),
                self._robot_config(),
                self._process_options("point"),
                lambda k: self.say("point", f"on the robot, as processes: {k}/{count}"),
            )
            return run | {"transport": "processes"}
        reacher = self._reacher()
        return point_on_robot(reacher, count, rng, lambda k: self.say("point", f"on the robot: {k}/{count}"))

    def _joint_attention(self) -> dict:
        self.say("joint_attention", "pointing to five simulated caregivers, learning where they look")
        seeds = [self.config.seed + k for k in range(self.attention_seeds)]
        variants = ["thesis", "eye_cue"] if self.requested.quick else None
        image_poses = 10 if self.requested.quick else 50
        model = self._model_path()
        result = joint_attention.experiment(seeds, variants, image_poses=image_poses, pointing_model=model)
        attention_figures.delay_figure(
            result["delays"], self.stage_dir("joint_attention") / "social_delay.png"
        )
        m = result["metrics"]
        on_robot = self._attend_on_robot()
        robot = {f"robot_attention_{k}": v for k, v in on_robot.items() if isinstance(v, int | float)}
        sim_s = 60.0 * m["sim_minutes_per_100_samples"] + on_robot["sim_s"]
        return {**m, **robot, "on_robot": on_robot, "sim_s": sim_s, "samples": 100}

    def _attend_on_robot(self) -> dict:
        """§6.3.2's same-subject protocol on the simulated robot itself (nico attend): motors, the objects
        located in the peripheral images, every frame of the caregiver's head rendered and estimated."""
        train, test = (10, 3) if self.requested.quick else (100, 20)
        config = embodied_attention.EmbodiedConfig(camera_yaml=self._calibration(), aimed_pointing=True)
        net, seed = self._forward_model().net, self.config.seed
        if self.config.processes:
            result = attention_processes.session(
                net,
                ["dan"],
                train,
                test,
                self._process_options("joint_attention"),
                seed,
                config,
                lambda what, k, n: self.say("joint_attention", f"on the robot, as processes: {what} {k}/{n}"),
            )
        else:
            result = embodied_attention.session(
                net,
                ["dan"],
                train,
                test,
                seed,
                config=config,
                progress=lambda what, k, n: self.say("joint_attention", f"on the robot: {what} {k}/{n}"),
            )
        folder = self.stage_dir("joint_attention")
        attention_figures.velocity_figure(result["episodes"], 20, folder / "head_velocity.png")
        self.say("joint_attention", "recording an episode")
        videos.joint_attention(
            self._videos("joint_attention"),
            self._forward_model().net,
            self.config.seed,
            config=config,
        )
        return result["metrics"] | ({"nodes": result["nodes"]} if self.config.processes else {})

    def _peers(self) -> dict:
        """The thesis's forward model beside its peers (`nico experiment peers`' first family), all learning
        from this run's own babbling, through a process pool."""
        self.say("peers", "forward models at equal budgets of this run's babbling")
        with make_executor() as pool:
            result = forward_models.on_babbling(self._dataset(), self.config.seed, pool, self.requested.quick)
        forward_models.figure(result, self.stage_dir("peers") / "forward_models.png")
        return {key: result[key] for key in ("forward_models", "ratios", "perception")}

"""What an experiment is given and what it gives back: the run's ``Context`` (folder, executor, size, seed,
progress, shared babbling datasets) and its ``Outcome`` (metrics, notes of its comparison rows, figures)."""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from concurrent.futures import Executor, Future
from pathlib import Path

from nico.skills.babbling import BabbleConfig, BabbleDataset, babble


@dataclasses.dataclass
class Outcome:
    metrics: dict
    notes: dict[str, str]  #: per row of comparisons.toml (by id), how ours was measured or why it deviates
    figures: list[Path] = dataclasses.field(default_factory=list)


@dataclasses.dataclass
class Context:
    out: Path
    executor: Executor
    quick: bool = False
    seed: int = 0
    status: Callable[[str], None] = lambda _: None
    progress: Callable[[int, int], None] = lambda done, total: None
    _datasets: dict[str, Future] = dataclasses.field(default_factory=dict)

    def folder(self, name: str) -> Path:
        path = self.out / name
        path.mkdir(parents=True, exist_ok=True)
        return path

    def dataset(self, config: BabbleConfig) -> Future:
        """A babbling dataset as a future: ``out/babble/<name>.npz`` if an earlier run saved it, else
        babbled on the executor (submitted once per run; experiments asking for the same config share it)."""
        # the neck's range is in the name, so babbling saved at another range is never taken for this one
        kind = f"neck_range{config.neck_range:g}" if config.neck else "head_fixed"
        perception = config.perception + (f"_{config.ball_method}" if config.perception == "rendered" else "")
        name = f"{perception}_{config.width}_{kind}_{config.samples}_seed{config.seed}"
        if name not in self._datasets:
            path = self.out / "babble" / f"{name}.npz"
            if path.is_file():
                future: Future = Future()
                future.set_result(BabbleDataset.load(path))
            else:
                future = self.executor.submit(babble, config)
                future.add_done_callback(lambda f, p=path: f.exception() or _save(f.result(), p))
            self._datasets[name] = future
        return self._datasets[name]


def _save(dataset: BabbleDataset, path: Path) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    dataset.save(path)

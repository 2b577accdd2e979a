"""The command modules that run something and record it (config.json): what `nico --help` lists between
`check` and `rerun`, and what `nico rerun` can run again. Each names its commands in COMMANDS."""

from __future__ import annotations

from nico.cli import (
    attend,
    attention,
    babble,
    bench,
    calibrate,
    develop,
    experiment,
    launch,
    reach,
    replay,
    soak,
)

RECORDING = (calibrate, babble, reach, attention, attend, develop, experiment, soak, bench, launch, replay)

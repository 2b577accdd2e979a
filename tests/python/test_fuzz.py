"""The fuzz smoke: every harness in fuzz/ (libFuzzer on the C++ decoders, nodes and loaders; atheris on the
Python loaders) builds with clang, passes its known-crash regression inputs and fuzzes for seconds without
a crash or sanitizer report. `make fuzz` runs the same harnesses for minutes each."""

import subprocess
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def test_fuzz_smoke_finds_no_crash():
    # the first run builds the project's libraries with clang (minutes); later runs are incremental
    result = subprocess.run(
        ["bash", "scripts/fuzz.sh", "--smoke"], cwd=ROOT, capture_output=True, text=True, timeout=1800
    )
    report = result.stdout + result.stderr
    assert result.returncode == 0, report
    harnesses = sorted(p.stem for p in (ROOT / "fuzz").glob("fuzz_*.*") if p.suffix in (".cpp", ".py"))
    assert len(harnesses) >= 6
    for harness in harnesses:
        assert f"fuzz: {harness} ok" in report, report

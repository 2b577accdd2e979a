"""Where the project's data files are: the source tree when editable, the wheel's copy otherwise."""

from __future__ import annotations

from pathlib import Path

_PACKAGE_DIR = Path(__file__).resolve().parent.parent  # nico/core -> nico
_SOURCE_ROOT = _PACKAGE_DIR.parent.parent  # python/nico -> repository root


def _resource_dir(name: str) -> Path:
    for candidate in (_SOURCE_ROOT / name, _PACKAGE_DIR / name):
        if candidate.is_dir():
            return candidate
    raise FileNotFoundError(f"nico's {name}/ folder is neither in {_SOURCE_ROOT} nor in {_PACKAGE_DIR}")


def models_dir() -> Path:
    """The folder of the MJCF models (models/)."""
    return _resource_dir("models")


def lcmtypes_dir() -> Path:
    """The folder of the .lcm message definitions (lcmtypes/)."""
    return _resource_dir("lcmtypes")


def bench_dir() -> Path:
    """The folder of the benchmark scripts (bench/; a source checkout only)."""
    return _resource_dir("bench")


def scene_path(name: str = "reach") -> Path:
    """Path of models/nico/scene_<name>.xml; raises FileNotFoundError listing the scenes there are."""
    path = models_dir() / "nico" / f"scene_{name}.xml"
    if not path.is_file():
        scenes = sorted(p.stem.removeprefix("scene_") for p in path.parent.glob("scene_*.xml"))
        raise FileNotFoundError(f"no scene '{name}' in {path.parent}; there are: {', '.join(scenes)}")
    return path


def source_commit() -> str | None:
    """The git commit of a source checkout (with "+changes" when its code, models or build files differ from
    it), or None for an installed wheel or without git."""
    import subprocess

    def git(*args: str) -> str:
        return subprocess.run(
            ["git", "-C", str(_SOURCE_ROOT), *args], capture_output=True, text=True, timeout=10, check=True
        ).stdout.strip()

    try:
        commit = git("rev-parse", "HEAD")
        changed = git("status", "--porcelain", "--", "python", "cpp", "models", "lcmtypes", "CMakeLists.txt")
    except (OSError, subprocess.SubprocessError):
        return None
    return commit + ("+changes" if changed else "")

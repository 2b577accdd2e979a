"""The nico command for a subprocess, and reading its output the way scripts do: the last stdout line as one
strict JSON object."""

import sys

from nico.core import strict_json


def nico_command(*args: str) -> list[str]:
    """The nico command line with ``args`` on this interpreter (and its -S: a worktree on PYTHONPATH)."""
    return [
        sys.executable,
        *(["-S"] if sys.flags.no_site else []),
        "-c",
        "from nico.cli.app import main; main()",
        *args,
    ]


def json_line(stdout: str) -> dict:
    """The last line of ``stdout``, parsed strictly (NaN or Infinity fail the test)."""
    value = strict_json.loads(stdout.strip().splitlines()[-1])
    assert isinstance(value, dict), value
    return value

"""What the benchmarks that print one section of benchmarks/RESULTS.md share (benchmarks/startup.py,
benchmarks/sweep.py; benchmarks/run.py composes their sections): the environment of the commands they
time, and the `main()` that prints the section alone."""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
from pathlib import Path
from typing import Callable

ROOT = Path(__file__).resolve().parent.parent


def environment() -> dict:
    """The environment of the timed commands: a private, empty cache folder, this tree's mechrecon,
    compiled to bytecode first as an installed package is (pip compiles it), so that no run pays
    for compiling where PYTHONDONTWRITEBYTECODE is set."""
    subprocess.run(
        [sys.executable, "-m", "compileall", "-q", str(ROOT / "mechrecon")],
        check=False,
        capture_output=True,
    )
    return dict(
        os.environ,
        XDG_CACHE_HOME=tempfile.mkdtemp(prefix="mechrecon-bench-cache-"),
        PYTHONPATH=str(ROOT),
    )


def print_section(section: Callable[[dict, int], list[str]], description: str, runs: int) -> None:
    """The `main()` of a section's script: `--runs` (default `runs`), then the section's lines."""
    parser = argparse.ArgumentParser(description=description)
    parser.add_argument("--runs", type=int, default=runs)
    args = parser.parse_args()
    print("\n".join(section(environment(), args.runs)))

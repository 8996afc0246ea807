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


def compile_package(python: str, tree: Path) -> None:
    """The tree's mechrecon compiled to bytecode, as an installed package is (pip compiles it): no
    timed run then pays for compiling it, nor for writing the bytecode, and where
    PYTHONDONTWRITEBYTECODE is set every run would compile it again."""
    subprocess.run(
        [python, "-m", "compileall", "-q", str(tree / "mechrecon")],
        check=False,
        capture_output=True,
    )


def environment() -> dict:
    """The environment of the timed commands: a private, empty cache folder, this tree's mechrecon,
    compiled first (compile_package)."""
    compile_package(sys.executable, ROOT)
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

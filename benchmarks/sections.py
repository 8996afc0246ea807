"""What the benchmarks that print one section of benchmarks/RESULTS.md share (benchmarks/startup.py,
benchmarks/sweep.py; benchmarks/run.py composes their sections): the environment of the commands they
time, and the `main()` that prints the section alone."""

from __future__ import annotations

import argparse
import os
import re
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


def split_sections(text: str) -> list[str]:
    """RESULTS.md's text cut before each `## ` heading (the first piece is what precedes them)."""
    return re.split(r"(?m)^(?=## )", text)


def replace_section(text: str, heading: str, lines: list[str]) -> str:
    """RESULTS.md's text with the section headed `heading` replaced by `lines` (a section measured
    alone), or with `lines` put before the first section when there is none such."""
    sections = split_sections(text)
    body = "\n".join(lines).strip("\n") + "\n\n"
    for k, section in enumerate(sections):
        if section.startswith(heading + "\n"):
            sections[k] = body
            return "".join(sections)
    first = next((k for k, s in enumerate(sections) if s.startswith("## ")), len(sections))
    sections.insert(first, body)
    return "".join(sections)

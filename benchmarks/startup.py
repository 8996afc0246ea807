"""The start-up section of benchmarks/RESULTS.md: how long a command takes before it does anything,
against `python -c pass`, and what it imports on the way (`python -X importtime`).

  python benchmarks/startup.py [--runs 9]     # prints the section
"""

from __future__ import annotations

import re
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Callable

from sections import print_section

ROOT = Path(__file__).resolve().parent.parent
FILE = "mechanisms/bennett.yaml"
# A stand-in engine that notes when it was started and fails: `analyze` up to its first engine run.
FAKE_ENGINE = '#!/bin/sh\ndate +%s.%N >> "$0.started"\nexit 1\n'


def wall_of(argv: list[str], env: dict) -> float:
    start = time.time()
    subprocess.run(argv, cwd=ROOT, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.time() - start


def _until_engine(engine: Path, env: dict) -> float:
    """Seconds from starting `mechrecon analyze` to its first engine process."""
    started = Path(f"{engine}.started")
    started.unlink(missing_ok=True)
    begin = time.time()
    argv = [
        sys.executable,
        "-m",
        "mechrecon",
        "analyze",
        FILE,
        "--no-cache",
        "--singular",
        str(engine),
    ]
    subprocess.run(argv, cwd=ROOT, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return float(started.read_text().split()[0]) - begin


def _top_imports(args: list[str], env: dict, count: int) -> list[tuple[str, float]]:
    """The `count` slowest imports, with what they import (cumulative seconds), of
    `python -X importtime -m mechrecon ARGS`."""
    done = subprocess.run(
        [sys.executable, "-X", "importtime", "-m", "mechrecon", *args],
        cwd=ROOT,
        env=env,
        capture_output=True,
        text=True,
    )
    found = re.findall(r"^import time:\s+\d+ \|\s+(\d+) \| (\S.*)$", done.stderr, re.M)
    ranked = sorted(((name, int(us) / 1e6) for us, name in found), key=lambda item: -item[1])
    return ranked[:count]


def in_turn(cases: dict[str, Callable[[], float]], runs: int) -> dict[str, list[float]]:
    """Each case's seconds over `runs` rounds, the cases measured in turn within a round, so that a
    busy moment of the machine hits every case."""
    seconds: dict[str, list[float]] = {name: [] for name in cases}
    for _ in range(runs):
        for name, measure in cases.items():
            seconds[name].append(measure())
    return seconds


def startup_section(env: dict, runs: int = 9) -> list[str]:
    """The lines of the section: medians of `runs` runs, the commands measured in turn."""
    with tempfile.TemporaryDirectory(prefix="mechrecon-fake-engine-") as folder:
        engine = Path(folder) / "Singular"
        engine.write_text(FAKE_ENGINE)
        engine.chmod(0o755)
        python = sys.executable
        cases = {
            "`python -c pass`": lambda: wall_of([python, "-c", "pass"], env),
            f"`mechrecon validate {FILE}`": lambda: wall_of(
                [python, "-m", "mechrecon", "validate", FILE], env
            ),
            "`mechrecon --help`": lambda: wall_of([python, "-m", "mechrecon", "--help"], env),
            f"`mechrecon equations {FILE}`": lambda: wall_of(
                [python, "-m", "mechrecon", "equations", FILE], env
            ),
            f"`mechrecon analyze {FILE}` up to its first engine run": lambda: _until_engine(
                engine, env
            ),
        }
        seconds = in_turn(cases, runs)
        base = statistics.median(seconds["`python -c pass`"])
        lines = [
            "",
            "## Start-up",
            "",
            f"Wall time of each command, median of {runs} runs (± spread), the commands run in turn; "
            "the ratio is against `python -c pass` in the same run (target for `validate`: <= 8x).",
            "",
            "| command | wall | ÷ `python -c pass` |",
            "|---|---|---|",
        ]
        for name, values in seconds.items():
            median = statistics.median(values)
            lines.append(
                f"| {name} | {median:.3f} s ± {max(values) - min(values):.3f} "
                f"| {median / base:.1f}x |"
            )
        analyze = ["analyze", FILE, "--no-cache", "--singular", str(engine)]
        for args, shown in ((["validate", FILE], f"validate {FILE}"), (analyze, f"analyze {FILE}")):
            lines += imports_table(args, shown, env)
    return lines


def imports_table(args: list[str], shown: str, env: dict) -> list[str]:
    """The slowest imports of one command, as a table."""
    lines = [
        "",
        f"Slowest top-level imports of `python -X importtime -m mechrecon {shown}` "
        "(cumulative, with what they import):",
        "",
        "| module | seconds |",
        "|---|---|",
    ]
    lines += [f"| {name.strip()} | {value:.3f} |" for name, value in _top_imports(args, env, 10)]
    return lines


def main() -> None:
    print_section(startup_section, __doc__, runs=9)


if __name__ == "__main__":
    main()

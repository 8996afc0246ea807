"""The section "Targets" of benchmarks/RESULTS.md: each row of the performance issue's table (issue 16)
measured in one run, mechrecon and Macaulay2 alternating (ours, Macaulay2, ours, ...), so that a busy
moment of the machine hits both. The unit is Macaulay2's time on the Kong 7R on this machine
(saturate, then minimalPrimes, as a process): the issue states its targets as ratios to it.

    python benchmarks/targets.py [--runs 3] [--write]   # prints the section; --write puts it in RESULTS.md
"""

from __future__ import annotations

import argparse
import statistics
import sys
from dataclasses import dataclass
from datetime import date
from pathlib import Path
from typing import Optional

sys.path.insert(0, str(Path(__file__).resolve().parent))

from sections import ROOT, environment, replace_section  # noqa: E402

SEVEN_R = ROOT / "mechanisms" / "kong2017-7r.yaml"
EIGHT_R = ROOT / "mechanisms" / "kong2017-8r-split-link.yaml"
GENERIC_7R = ROOT / "benchmarks" / "mechanisms" / "generic-7r.yaml"
SYMMETRIC_BRICARDS = ("bricard-line-symmetric", "bricard-plane-symmetric")
FOURBAR_PREFIX = "fourbar-"
# The generic 7R runs once, cut at this many times the unit: far past its target (7x), so that a cut
# run still says by how much the target is missed.
GENERIC_CAP_UNITS = 10.0
M2_CAP = 300.0  # seconds per Macaulay2 run
HEADING = "## Targets"


@dataclass(frozen=True)
class SideBySide:
    ours: Optional[float]  # median wall seconds of `mechrecon analyze`, None when no run finished
    cpu: Optional[float]  # median CPU seconds of those runs (with the engine runs they waited for)
    m2: Optional[float]  # median wall seconds of Macaulay2's process on the same equations


def side_by_side(path: Path, runs: int, env: dict) -> SideBySide:
    """`runs` analyses of the file and as many Macaulay2 runs on its equations, alternating."""
    from run import macaulay2_run, mechrecon_run, summary

    from mechrecon.algebra.loop import loop_system
    from mechrecon.model.mechanism import load_mechanism

    system = loop_system(load_mechanism(path))
    walls, cpus, m2 = [], [], []
    for _ in range(runs):
        wall, _, stages, _ = mechrecon_run(path, 1, env)
        walls += wall
        cpus += [s.get("process_cpu") for s in stages]
        m2.append(macaulay2_run(system, M2_CAP)[0])
    return SideBySide(summary(walls)[0], summary(cpus)[0], summary(m2)[0])


def _ratio(value: Optional[float]) -> str:
    return "—" if value is None else f"{value:.2g}x"


def _verdict(value: Optional[float], target: float, at_least: bool, cut: bool = False) -> str:
    """ "met", or by what factor the measured ratio misses the target."""
    if value is None:
        return "not measured"
    if (value >= target) if at_least else (value <= target):
        return "met"
    factor = target / value if at_least else value / target
    more = "more than " if cut else ""
    if f"{factor:.2g}" == "1":  # "missed by 1x" would read as met: say by how much, in percent
        return f"missed by {more}{(factor - 1) * 100:.2g}%"
    return f"missed by {more}{factor:.2g}x"


def _validate_ratio(env: dict, runs: int) -> float:
    """`mechrecon validate` ÷ `python -c pass`, medians of `runs`, the two in turn."""
    from startup import FILE, in_turn, wall_of

    python = sys.executable
    seconds = in_turn(
        {
            "bare": lambda: wall_of([python, "-c", "pass"], env),
            "validate": lambda: wall_of([python, "-m", "mechrecon", "validate", FILE], env),
        },
        runs,
    )
    return statistics.median(seconds["validate"]) / statistics.median(seconds["bare"])


def _worst_presentation(
    path: Path, env: dict, cap: float, runs: int, labels=None
) -> Optional[float]:
    """The slowest presentation ÷ the fastest, each the median of `runs` rounds (every presentation
    once a round, so that a busy moment of the machine hits them all); None when a run was cut."""
    from run import presentation_times

    return _spread([dict(presentation_times(path, 1, env, cap, labels)) for _ in range(runs)])


def _spread(rounds: list[dict]) -> Optional[float]:
    """max ÷ min of the per-label medians over rounds ({label: seconds, None when cut}); None when
    any run was cut or there is nothing."""
    labels = list(rounds[0]) if rounds else []
    if not labels or any(None in r.values() or set(r) != set(labels) for r in rounds):
        return None
    medians = [statistics.median(r[label] for r in rounds) for label in labels]
    return max(medians) / min(medians)


def targets_section(env: dict, runs: int = 3, preface: str = "") -> list[str]:
    """The lines of the section; `preface` opens its paragraph (e.g. when it was measured alone)."""
    from run import EIGHT_R_PRESENTATIONS, mechrecon_run, summary

    seven = side_by_side(SEVEN_R, runs, env)
    unit = seven.m2
    library = {
        path.stem: side_by_side(path, runs, env)
        for path in sorted((ROOT / "mechanisms").glob("*.yaml"))
        if path != EIGHT_R
    }
    ratios = {name: m.m2 / m.ours for name, m in library.items() if m.m2 is not None and m.ours}
    fourbars = {name: r for name, r in ratios.items() if name.startswith(FOURBAR_PREFIX)}
    cap = 20 * (unit or M2_CAP)  # a run of the 8R or of a presentation
    eight = summary(mechrecon_run(EIGHT_R, runs, env, cap=cap)[0])[0]
    generic_cap = GENERIC_CAP_UNITS * (unit or M2_CAP)
    generic = mechrecon_run(GENERIC_7R, 1, env, cap=generic_cap)[0][0]
    validate = _validate_ratio(env, 9)
    seven_presentations = _worst_presentation(SEVEN_R, env, cap, runs)
    eight_presentations = _worst_presentation(EIGHT_R, env, cap, runs, EIGHT_R_PRESENTATIONS)

    def lowest(found: dict) -> str:
        name = min(found, key=found.get)
        at_least_one = sum(r >= 1 for r in found.values())
        return f"lowest {_ratio(found[name])} ({name}); {at_least_one} of {len(found)} rows >= 1x"

    seven_ratio = unit / seven.ours if unit and seven.ours else None
    cpu_ratio = seven.cpu / seven.ours if seven.cpu and seven.ours else None
    bricards = {name: ratios.get(name) for name in SYMMETRIC_BRICARDS}
    rows = [
        (
            "7R: Macaulay2 ÷ our whole `analyze`",
            f"{_ratio(seven_ratio)} ({seven.ours:.2f} s against {unit:.2f} s)"
            if seven_ratio
            else "—",
            ">= 8x",
            _verdict(seven_ratio, 8, True),
        ),
        (
            "7R: our CPU ÷ our wall",
            f"{cpu_ratio:.2f} ({seven.cpu:.2f} s CPU)" if cpu_ratio else "—",
            "<= 1.5",
            _verdict(cpu_ratio, 1.5, False),
        ),
        (
            "library (every file but the 8R): Macaulay2 ÷ our whole `analyze`",
            lowest(ratios) if ratios else "—",
            ">= 1x on every row",
            _verdict(min(ratios.values(), default=None), 1, True),
        ),
        (
            "the four-bars: Macaulay2 ÷ our whole `analyze`",
            lowest(fourbars) if fourbars else "—",
            ">= 1.5x",
            _verdict(min(fourbars.values(), default=None), 1.5, True),
        ),
        (
            "`mechrecon validate FILE` ÷ `python -c pass`",
            f"{validate:.1f}x",
            "<= 8x",
            _verdict(validate, 8, False),
        ),
    ]
    for name, ratio in bricards.items():
        rows.append(
            (
                f"{name}: Macaulay2 ÷ ours",
                f"{_ratio(ratio)} ({library[name].ours:.2f} s)" if ratio else "—",
                ">= 1x",
                _verdict(ratio, 1, True),
            )
        )
    eight_units = eight / unit if eight and unit else None
    generic_units = generic / unit if generic and unit else None
    rows += [
        (
            "split-link 8R ÷ Macaulay2's 7R time",
            f"{_ratio(eight_units)} ({eight:.1f} s)" if eight_units else "—",
            "<= 1.2x",
            _verdict(eight_units, 1.2, False),
        ),
        (
            "generic 7R ÷ Macaulay2's 7R time (one run)",
            f"{_ratio(generic_units)} ({generic:.1f} s)"
            if generic_units
            else f"> {GENERIC_CAP_UNITS:g}x (cut at {generic_cap:.0f} s)",
            "<= 7x",
            _verdict(generic_units or GENERIC_CAP_UNITS, 7, False, cut=generic_units is None),
        ),
        (
            f"7R, slowest of its 15 presentations ÷ fastest (medians of {runs} rounds)",
            f"{seven_presentations:.2f}" if seven_presentations else "—",
            "<= 1.2",
            _verdict(seven_presentations, 1.2, False),
        ),
        (
            f"8R, slowest of {len(EIGHT_R_PRESENTATIONS)} presentations ÷ fastest "
            f"(medians of {runs} rounds)",
            f"{eight_presentations:.2f}" if eight_presentations else "—",
            "<= 1.2",
            _verdict(eight_presentations, 1.2, False),
        ),
    ]
    lines = [
        "",
        HEADING,
        "",
        f"{preface}The performance issue's targets, measured in this run. Medians of {runs} runs, cache off, "
        "`mechrecon analyze` and Macaulay2 (saturate, minimalPrimes, as a process) alternating on each "
        "file. CPU is the user and system time of `analyze` and of the engine runs it waited for. "
        f"The unit is Macaulay2's 7R on this machine: {unit:.2f} s."
        if unit
        else "Macaulay2 was not found: no ratio can be measured.",
        "",
        "| what | measured | target | |",
        "|---|---|---|---|",
    ]
    lines += [
        f"| {what} | {measured} | {target} | {verdict} |"
        for what, measured, target, verdict in rows
    ]
    return lines


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--write", action="store_true", help="replace the section in RESULTS.md")
    args = parser.parse_args()
    preface = (
        f"Measured alone on {date.today().isoformat()} (`python benchmarks/targets.py --write`). "
        if args.write
        else ""
    )
    lines = targets_section(environment(), args.runs, preface)
    print("\n".join(lines))
    if args.write:
        results = Path(__file__).resolve().parent / "RESULTS.md"
        results.write_text(replace_section(results.read_text(), HEADING, lines))


if __name__ == "__main__":
    main()

"""`make bench-compare`: is a new commit slower than an old one, stage by stage?

Both commits are checked out into temporary git worktrees (removed afterwards) and run by the same
Python, each with its own tree first on PYTHONPATH (checked: the import path of `mechrecon` is printed
once per side). The runs alternate old, new, old, new ... so that a change in the machine's load hits
both sides; every run has the cache off, each side a private XDG_CACHE_HOME of its own (compiled
templates stay warm in it, as on a user's machine). Cases: the 7R, the split-link 8R
(`--8r`, it is the slowest case by far) and the library (every mechanisms/*.yaml but the 8R, one run
per file, summed per round into one "library" case). From each run it keeps the wall time, the CPU
time (shown, never deciding) and the per-stage `timings` of the JSON output; a stage is compared where
both sides report it, the others are listed. It prints a markdown table (case / stage, old median, new
median, new ÷ old, spread) and exits 1 when a gating row is slower than the rule allows (the rule is
printed with the table).

  python benchmarks/compare.py [--old f524651] [--new HEAD] [--runs 3] [--8r] [--library NAME ...]
                               [--max-ratio 1.1] [--floor 0.05] [--output FILE]
  make bench-compare OLD=<rev> NEW=<rev> BENCH_ARGS="--8r --output compare.md"

OLD and NEW are git revisions or directories (a directory is used as it is, uncommitted changes
included). Numbers only mean something on an otherwise quiet machine.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import resource
import signal
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from datetime import date
from pathlib import Path
from typing import Optional

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(Path(__file__).resolve().parent))  # benchmarks/*.py

from sections import compile_package  # noqa: E402

SEVEN_R = "mechanisms/kong2017-7r.yaml"
EIGHT_R = "mechanisms/kong2017-8r-split-link.yaml"
LIBRARY = "library"
WALL = "wall"
# CPU seconds of the run and every engine process it waited for: steadier than the wall time on
# a loaded machine, but a race's losers count too, so it is shown and never decides
CPU = "cpu"
INFORMATION = (CPU,)
SIDES = ("old", "new")
DEFAULT_OLD = "f524651"  # the last commit before issue 14's work

Sample = dict[str, float]  # one run: the wall time and each stage's seconds
# one case's runs on one side; None for a run that failed or timed out
Runs = list[Optional[Sample]]


# ---------------------------------------------------------------------------------------------------
# The pure part: medians, the rule, the table (tested without an engine in tests/test_bench_compare.py)


def median_of(runs: Runs, stage: str) -> Optional[float]:
    """The median seconds of `stage` over the runs that finished and report it (None if none do)."""
    values = [run[stage] for run in runs if run is not None and stage in run]
    return statistics.median(values) if values else None


def spread_of(runs: Runs, stage: str) -> Optional[float]:
    """Largest minus smallest seconds of `stage` over the finished runs (None with fewer than two)."""
    values = [run[stage] for run in runs if run is not None and stage in run]
    return max(values) - min(values) if len(values) > 1 else None


def stages_of(runs: Runs) -> list[str]:
    """The stages the runs report, the wall time first, then in the order the runs report them."""
    seen: dict[str, None] = {WALL: None}
    for run in runs:
        for stage in run or {}:
            seen.setdefault(stage, None)
    return list(seen)


def summed(files: Sequence[Runs]) -> Runs:
    """One case out of several files' runs: round k sums round k of every file, stage by stage (over
    the files that report the stage); a round in which some file failed is a failed round."""
    rounds = min((len(runs) for runs in files), default=0)
    out: Runs = []
    for k in range(rounds):
        samples = [runs[k] for runs in files]
        if any(sample is None for sample in samples):
            out.append(None)
            continue
        total: Sample = {}
        for sample in samples:
            for stage, seconds in sample.items():
                total[stage] = total.get(stage, 0.0) + seconds
        out.append(total)
    return out


@dataclass(frozen=True)
class Rule:
    """When a new median counts as slower than the old one. Below `floor` seconds a timing is noise
    (clock resolution, process start-up, the shared machine), so there the ratio means nothing and the
    difference is compared with `floor` instead."""

    max_ratio: float = 1.1
    floor: float = 0.05

    def describe(self) -> str:
        return (
            f"A row passes when new ÷ old ≤ {self.max_ratio:g}; where the old median is under "
            f"{self.floor:g} s (noise) it passes when new − old ≤ {self.floor:g} s instead. Only the "
            "gating cases (the 7R, the 8R, the library summed) decide the exit code; the per-file "
            "rows of the library are for information unless `--gate-files`, and so is the cpu "
            "row (CPU seconds of the run and its engine processes, a race's losers included)."
        )

    def judge(self, old: float, new: float) -> tuple[bool, str]:
        """(passes, how it was judged)."""
        if old < self.floor:
            return new - old <= self.floor, "absolute"
        return new <= old * self.max_ratio, "ratio"


@dataclass(frozen=True)
class Row:
    case: str
    stage: str
    old: Optional[float]
    new: Optional[float]
    passes: bool
    how: str  # "ratio", "absolute", or why there is nothing to compare
    spreads: tuple[Optional[float], Optional[float]] = (None, None)  # old, new: max - min
    gating: bool = True  # False for a row shown for information (INFORMATION)

    @property
    def ratio(self) -> Optional[float]:
        if self.old is None or self.new is None or self.old <= 0:
            return None
        return self.new / self.old


@dataclass(frozen=True)
class CaseResult:
    case: str
    rows: tuple[Row, ...]
    only_old: tuple[str, ...]  # stages only the old side reports
    only_new: tuple[str, ...]
    failed: tuple[int, int]  # runs that failed or timed out, old and new
    runs: tuple[int, int]
    gating: bool

    @property
    def passes(self) -> bool:
        """Every row within the rule, and no more failed runs on the new side than on the old."""
        return (
            all(row.passes for row in self.rows if row.gating) and self.failed[1] <= self.failed[0]
        )


def compare_case(case: str, old: Runs, new: Runs, rule: Rule, gating: bool = True) -> CaseResult:
    """Median against median for every stage both sides report."""
    old_stages, new_stages = stages_of(old), stages_of(new)
    rows = []
    for stage in [s for s in new_stages if s in old_stages]:
        old_median, new_median = median_of(old, stage), median_of(new, stage)
        spreads = (spread_of(old, stage), spread_of(new, stage))
        gates = stage not in INFORMATION
        if old_median is None or new_median is None:
            # no finished run on one side: the failure counts decide (CaseResult.passes)
            rows.append(
                Row(case, stage, old_median, new_median, True, "no finished run", spreads, gates)
            )
            continue
        passes, how = rule.judge(old_median, new_median)
        rows.append(Row(case, stage, old_median, new_median, passes, how, spreads, gates))
    return CaseResult(
        case,
        tuple(rows),
        only_old=tuple(s for s in old_stages if s not in new_stages),
        only_new=tuple(s for s in new_stages if s not in old_stages),
        failed=(old.count(None), new.count(None)),
        runs=(len(old), len(new)),
        gating=gating,
    )


def cases(
    runs: dict[str, dict[str, Runs]],
    library: Sequence[str],
    eight_r: bool,
    rule: Rule,
    gate_files: bool = False,
) -> list[CaseResult]:
    """The gating cases (the 7R, the 8R when run, the library summed per round), then each library
    file but the 7R on its own, for information unless `gate_files`."""

    def case(name: str, file: str, gating: bool = True) -> CaseResult:
        return compare_case(name, runs[file]["old"], runs[file]["new"], rule, gating)

    results = [case("7R", SEVEN_R)] + ([case("8R", EIGHT_R)] if eight_r else [])
    if library:
        results.append(
            compare_case(
                LIBRARY,
                summed([runs[f]["old"] for f in library]),
                summed([runs[f]["new"] for f in library]),
                rule,
            )
        )
        results += [case(Path(f).stem, f, gate_files) for f in library if f != SEVEN_R]
    return results


def timings_of(document: object) -> Sample:
    """The stage seconds of one analysis document: its `timings`, or those of the first section
    that has them (the schema may move them), numbers only."""
    if not isinstance(document, dict):
        return {}
    timings = document.get("timings")
    if not isinstance(timings, dict):
        nested = [
            v["timings"]
            for v in document.values()
            if isinstance(v, dict) and isinstance(v.get("timings"), dict)
        ]
        timings = nested[0] if nested else {}
    return {
        stage: float(value)
        for stage, value in timings.items()
        if isinstance(value, (int, float)) and not isinstance(value, bool)
    }


def schedule(files: Sequence[str], runs: int) -> Iterator[tuple[int, str, str]]:
    """(round, file, side) in the order they run: round after round, every file in each round, the old
    side then the new one, so that both sides see the same drift in the machine's load."""
    for k in range(runs):
        for file in files:
            for side in SIDES:
                yield k, file, side


def seconds(value: Optional[float]) -> str:
    return "—" if value is None else f"{value:.3f} s"


def verdict(row: Row, gating: bool) -> str:
    """ok, **SLOWER** (decides the exit code) or slower (for information), and how it was judged."""
    if row.how not in ("ratio", "absolute"):
        return row.how
    mark = "ok" if row.passes else ("**SLOWER**" if gating and row.gating else "slower")
    return mark if row.how == "ratio" else f"{mark} (abs.)"


def markdown(results: Sequence[CaseResult], rule: Rule, header: Sequence[str] = ()) -> str:
    """The comparison as markdown: the header lines, the rule, one table, the stages only one side
    reports, failed runs, and a last line saying whether the gating cases pass."""
    lines = list(header) + ([""] if header else [])
    lines += [
        rule.describe(),
        "",
        "| case | stage | old median | new median | new ÷ old | verdict | spread old / new |",
        "|---|---|---|---|---|---|---|",
    ]
    for result in results:
        for row in result.rows:
            ratio = "—" if row.ratio is None else f"{row.ratio:.2f}"
            spread = " / ".join(seconds(value) for value in row.spreads)
            lines.append(
                f"| {row.case} | {row.stage} | {seconds(row.old)} | {seconds(row.new)} | "
                f"{ratio} | {verdict(row, result.gating)} | {spread} |"
            )
    notes = []
    for result in results:
        if result.only_old or result.only_new:
            notes.append(
                f"- {result.case}: only old reports {', '.join(result.only_old) or 'nothing'}; "
                f"only new reports {', '.join(result.only_new) or 'nothing'} (not compared)."
            )
        if any(result.failed):
            notes.append(
                f"- {result.case}: failed or timed out: old {result.failed[0]} of "
                f"{result.runs[0]} runs, new {result.failed[1]} of {result.runs[1]}."
            )
    if notes:
        lines += ["", "Stages or runs not compared:", ""] + notes
    failing = [r.case for r in results if r.gating and not r.passes]
    lines += [
        "",
        f"**Slower: {', '.join(failing)}.**" if failing else "All gating cases within the rule.",
    ]
    return "\n".join(lines) + "\n"


# ---------------------------------------------------------------------------------------------------
# Running: worktrees, one timed run, the alternating loop


@dataclass(frozen=True)
class Tree:
    side: str
    rev: str  # what the user named
    commit: str
    path: Path
    temporary: bool  # a worktree made here (removed afterwards), not a directory the user gave
    # this side's XDG_CACHE_HOME for the whole comparison: results are never cached (--no-cache),
    # while compiled templates stay warm from run to run, as on a user's machine
    cache: Path


def git(*argv: str, cwd: Path = ROOT) -> str:
    return subprocess.run(
        ["git", *argv], cwd=cwd, check=True, capture_output=True, text=True
    ).stdout.strip()


def checkout(side: str, rev: str, folder: Path) -> Tree:
    """A directory as it is, or a revision in a detached worktree under `folder`."""
    if Path(rev).is_dir():
        path = Path(rev).resolve()
        return Tree(
            side,
            rev,
            git("rev-parse", "--short", "HEAD", cwd=path) + " + work tree",
            path,
            temporary=False,
            cache=folder / f"cache-{side}",
        )
    commit = git("rev-parse", "--verify", f"{rev}^{{commit}}")
    path = folder / side
    git("worktree", "add", "--detach", "--quiet", str(path), commit)
    return Tree(side, rev, commit[:10], path, temporary=True, cache=folder / f"cache-{side}")


def remove(tree: Tree) -> None:
    if tree.temporary:
        subprocess.run(
            ["git", "worktree", "remove", "--force", str(tree.path)], cwd=ROOT, capture_output=True
        )


def environment(tree: Tree, cache: str) -> dict[str, str]:
    return dict(os.environ, PYTHONPATH=str(tree.path), XDG_CACHE_HOME=cache)


def imported_from(python: str, tree: Tree) -> str:
    """Where `import mechrecon` resolves for this tree's runs; stops when it is not inside the tree
    (an editable install or a stray path winning over PYTHONPATH would compare the wrong code)."""
    with tempfile.TemporaryDirectory(prefix="mechrecon-compare-cache-") as cache:
        where = subprocess.run(
            [python, "-c", "import mechrecon; print(mechrecon.__file__)"],
            env=environment(tree, cache),
            cwd=tree.path,
            capture_output=True,
            text=True,
            check=True,
        ).stdout.strip()
    if not Path(where).resolve().is_relative_to(tree.path.resolve()):
        sys.exit(f"compare: the {tree.side} side imports {where}, not its tree {tree.path}")
    return where


def command(python: str, tree: Tree) -> list[str]:
    """The CLI of this tree: `python -m mechrecon` where the tree has a __main__, else the module
    that holds the command group (mechrecon/cli.py before the layered subpackages)."""
    module = "mechrecon" if (tree.path / "mechrecon" / "__main__.py").exists() else "mechrecon.cli"
    return [python, "-m", module]


def run_once(python: str, tree: Tree, file: str, cap: float) -> Optional[Sample]:
    """Wall and CPU seconds and the JSON's stage timings of one `analyze --no-cache` of the tree's own
    copy of `file`; None when it fails, prints no JSON, or runs over `cap` seconds. The CPU seconds
    are what this process's waited-for children grew by: the one run, and the engine processes that
    it waited for (runs are one at a time)."""
    argv = command(python, tree) + [
        "analyze",
        str(tree.path / file),
        "--no-cache",
        "--format",
        "json",
        "-q",
    ]
    cache = str(tree.cache)
    before = children_cpu()
    start = time.monotonic()
    proc = subprocess.Popen(
        argv,
        cwd=tree.path,
        env=environment(tree, cache),
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        stdin=subprocess.DEVNULL,
        text=True,
        start_new_session=True,
    )
    try:
        out, err = proc.communicate(timeout=cap)
    except subprocess.TimeoutExpired:
        out, err = None, f"stopped after {cap:g} s (--cap)"
    finally:
        if proc.poll() is None:
            stop(proc)
    wall = time.monotonic() - start
    cpu = children_cpu() - before
    try:
        # exit 1: an expect check failed, the timings are still valid
        document = json.loads(out) if out is not None and proc.returncode in (0, 1) else None
    except ValueError:
        document = None
    if document is None:
        # why, in the last lines of its stderr (the table only counts failed runs)
        tail = "\n  ".join((err or "").strip().splitlines()[-3:])
        print(
            f"compare: {tree.side} {file} failed (exit {proc.returncode}):\n  {tail}",
            file=sys.stderr,
        )
        return None
    return {WALL: wall, CPU: cpu, **timings_of(document)}


def children_cpu() -> float:
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def stop(proc: subprocess.Popen) -> None:
    """SIGTERM first (mechrecon then kills its engine runs, which have sessions of their own), SIGKILL
    whatever is left of the group a few seconds later."""
    for signum, grace in ((signal.SIGTERM, 5.0), (signal.SIGKILL, None)):
        try:
            os.killpg(proc.pid, signum)
        except ProcessLookupError:
            break
        try:
            proc.wait(timeout=grace)
            break
        except subprocess.TimeoutExpired:
            continue
    proc.wait()


def library_files(trees: Sequence[Tree], only: Sequence[str]) -> tuple[list[str], list[str]]:
    """The library files both trees have (the 8R left out), limited to `only` (stems or file names)
    when given; and the files only one tree has."""
    names = [{p.name for p in (tree.path / "mechanisms").glob("*.yaml")} for tree in trees]
    both = sorted((names[0] & names[1]) - {Path(EIGHT_R).name})
    if only:
        wanted = {Path(name).stem for name in only}
        unknown = wanted - {Path(name).stem for name in both}
        if unknown:
            sys.exit(f"compare: not in both libraries: {', '.join(sorted(unknown))}")
        both = [name for name in both if Path(name).stem in wanted]
    return [f"mechanisms/{name}" for name in both], sorted(names[0] ^ names[1])


def differing_inputs(trees: Sequence[Tree], files: Sequence[str]) -> list[str]:
    return [
        f for f in files if (trees[0].path / f).read_bytes() != (trees[1].path / f).read_bytes()
    ]


def measure(
    python: str, trees: dict[str, Tree], files: Sequence[str], runs: int, cap: float
) -> dict[str, dict[str, Runs]]:
    """runs[file][side]: every file's runs on both sides, in the alternating order of `schedule`."""
    results: dict[str, dict[str, Runs]] = {file: {side: [] for side in SIDES} for file in files}
    total = len(files) * runs * len(SIDES)
    for n, (k, file, side) in enumerate(schedule(files, runs), start=1):
        sample = run_once(python, trees[side], file, cap)
        results[file][side].append(sample)
        wall = "failed" if sample is None else f"{sample[WALL]:.2f} s"
        print(
            f"[{n}/{total}] round {k + 1} {side} {Path(file).stem}: {wall}",
            file=sys.stderr,
            flush=True,
        )
    return results


def arguments(argv: Optional[Sequence[str]]) -> argparse.Namespace:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument(
        "--old", default=DEFAULT_OLD, help="revision or directory (default %(default)s)"
    )
    parser.add_argument("--new", default="HEAD", help="revision or directory (default %(default)s)")
    parser.add_argument("--runs", type=int, default=3, help="runs per case and side (default 3)")
    parser.add_argument("--8r", dest="eight_r", action="store_true", help=f"also {EIGHT_R}")
    parser.add_argument(
        "--library",
        nargs="*",
        metavar="NAME",
        help="only these library files (stems); without names: no library at all",
    )
    parser.add_argument("--max-ratio", type=float, default=1.1)
    parser.add_argument(
        "--floor",
        type=float,
        default=0.05,
        help="seconds under which timings are compared by difference (default 0.05)",
    )
    parser.add_argument(
        "--gate-files",
        action="store_true",
        help="the library's per-file rows decide the exit code too",
    )
    parser.add_argument("--cap", type=float, default=900.0, help="seconds before a run is stopped")
    parser.add_argument("--python", default=sys.executable, help="the interpreter of both sides")
    parser.add_argument("--output", type=Path, help="write the markdown here (default: stdout)")
    return parser.parse_args(argv)


def main(argv: Optional[Sequence[str]] = None) -> int:
    args = arguments(argv)
    header = ["# Old against new", ""]
    with tempfile.TemporaryDirectory(prefix="mechrecon-compare-") as folder:
        trees: dict[str, Tree] = {}
        try:
            for side, rev in zip(SIDES, (args.old, args.new)):
                trees[side] = checkout(side, rev, Path(folder))
            pair = [trees[side] for side in SIDES]
            sides = []
            for tree in pair:
                where = imported_from(args.python, tree)
                print(f"{tree.side}: {tree.rev} = {tree.commit}, imports {where}", file=sys.stderr)
                sides.append(f"- {tree.side}: `{tree.rev}` = {tree.commit}, imports `{where}`")
                compile_package(args.python, tree.path)
            library, one_sided = (
                ([], []) if args.library == [] else library_files(pair, args.library or ())
            )
            files = list(dict.fromkeys([SEVEN_R] + library + ([EIGHT_R] if args.eight_r else [])))
            differing = differing_inputs(pair, files)
            load = os.getloadavg()[0]
            runs = measure(args.python, trees, files, args.runs, args.cap)
            load_after = os.getloadavg()[0]
        finally:
            for tree in trees.values():
                remove(tree)

    header += [
        f"`benchmarks/compare.py` on {date.today().isoformat()}: {platform.node()}, {os.cpu_count()} "
        f"cores, Python {platform.python_version()}; {args.runs} run{'s' if args.runs != 1 else ''} "
        "per case and side, old and new alternately, cache off. Load average (1 min) "
        f"{load:.2f} at the start, {load_after:.2f} at the end.",
        "",
    ] + sides
    header.append(
        f"- library: {len(library)} files ({', '.join(Path(f).stem for f in library) or 'none'})"
        + (f"; in one tree only: {', '.join(one_sided)}" if one_sided else "")
    )
    if differing:
        header.append(
            f"- inputs that differ between the trees (each side runs its own): "
            f"{', '.join(differing)}"
        )
    rule = Rule(args.max_ratio, args.floor)
    results = cases(runs, library, args.eight_r, rule, args.gate_files)
    text = markdown(results, rule, header)
    if args.output:
        args.output.write_text(text)
        print(f"written {args.output}", file=sys.stderr)
    else:
        sys.stdout.write(text)
    return 0 if all(r.passes for r in results if r.gating) else 1


if __name__ == "__main__":
    sys.exit(main())

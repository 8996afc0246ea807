"""The one library entry point: a mechanism in, a frozen Analysis out (write, execute, read).

Every engine takes the same way through (`_stages`), told apart only by what its mechrecon.engines.base
.Engine says it writes, reads and can do; see docs/engines.md."""

from __future__ import annotations

import threading
import time
from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from typing import Callable, Optional, Union

from mechrecon import engines
from mechrecon.algebra.linkage_system import linkage_system
from mechrecon.algebra.loop import LoopSystem, split_loop_system
from mechrecon.algebra.pose_system import PoseConstraintError, certify, is_pose, pose_system
from mechrecon.engines import cache, race
from mechrecon.engines.base import Candidate, Profile, RunResult
from mechrecon.engines.limits import default_limit
from mechrecon.engines.processes import clear_interrupt
from mechrecon.engines.records import RawComponent, RawMeet, peak_memory_mib
from mechrecon.engines.singular.engine import AUTO_CANDIDATES  # Options' knobs are Singular's
from mechrecon.engines.singular.script import ALGORITHMS, STRATEGIES
from mechrecon.errors import CircuitError, CircuitTimeout, EngineError, EngineTimeout, InputError
from mechrecon.interpret.circuits import TORUS_ATTEMPT, circuits, curve_script
from mechrecon.interpret.linkage_types import LinkageType, classify_modes
from mechrecon.interpret.modes import Component, interpret
from mechrecon.interpret.real_splitting import first_run as first_split_run
from mechrecon.interpret.real_splitting import real_split
from mechrecon.interpret.transitions import SharedSubmode, Transition, transitions_of
from mechrecon.model.linkage import is_linkage, linkage_key
from mechrecon.model.presentation import canonical
from mechrecon.pipeline.ahead import Ahead
from mechrecon.pipeline.notes import FAILED, TIMEOUT, UNSUPPORTED, Note
from mechrecon.pipeline.real_modes import assign_real_modes, meet_real_modes
from mechrecon.plurals import counted

__all__ = [
    "ALGORITHMS",
    "AUTO_CANDIDATES",
    "CIRCUIT_BUDGET",
    "DEFAULT_TIMEOUT",
    "ENGINES",
    "STRATEGIES",
    "Analysis",
    "Engine",
    "Options",
    "analyze",
    "computation_system",
]

DEFAULT_TIMEOUT = 600.0
ENGINES = engines.ENGINES
# Seconds one mode's absolute primes may take (absPrimdecGTZ is quick on most modes, and very slow
# on some large ones): past it the mode's splitting is reported undecided, with a note.
REAL_SPLITTING_BUDGET = 10.0
# Seconds the circuits of one mode may take: past it the mode is reported without circuits (a note says
# why) rather than holding up the exact results.
CIRCUIT_BUDGET = 30.0
# Why a pose-space analysis has no circuits.
POSE_CIRCUITS = (
    "circuits are not computed in pose space: a mode's real poses are not all within the legs' reach, "
    "so the pieces of its real set are not the mechanism's circuits"
)
CIRCUITS_ENGINE = (
    "singular"  # interpret/circuits renders Singular scripts (templates/singular/critical)
)


@dataclass(frozen=True)
class Options:
    algorithm: str = (
        "auto"  # with strategy "auto", the AUTO_CANDIDATES race (engines/singular/engine.py)
    )
    strategy: str = (
        "auto"  # race direct decomposition and satstd (and facstd late); or one strategy alone
    )
    timeout: float = DEFAULT_TIMEOUT
    singular: Optional[str] = None
    keep_scripts: Optional[str] = None
    use_cache: bool = True
    progress: Optional[Callable[[str], None]] = None  # told the name of each stage as it starts
    circuits: bool = True  # compute the circuits of each mode (numerical continuation; seconds)
    # whether each mode's prime over Q splits over C and R (one Singular run; interpret.real_splitting)
    real_splitting: bool = True
    verify: bool = (
        True  # check the result numerically (mechrecon.pipeline.verify; a fraction of a second)
    )
    engine: str = "singular"  # which engine saturates and decomposes: "singular" or "macaulay2"
    macaulay2: Optional[str] = (
        None  # the M2 binary (default: $MECHRECON_MACAULAY2, else M2 on PATH)
    )
    cross_check: bool = (
        False  # also run the other engine and compare the results (Analysis.cross_check)
    )
    # bytes of memory each engine process may take (engines.limits; None: no limit)
    memory_limit: Optional[int] = field(default_factory=default_limit)
    # a multi-loop linkage's equations: each loop's closure, "split" (A = conj(B)) or "product"
    # (algebra.linkage_system), or each leg's constraint on the platform's pose, "pose"
    # (algebra.pose_system); "auto" takes pose for a parallel mechanism of three legs or more, split
    # otherwise (benchmarks/RESULTS.md compares them)
    loop_equations: str = "auto"

    def __post_init__(self):
        if self.engine not in ENGINES:
            raise InputError(f"--engine: '{self.engine}' is not one of {', '.join(ENGINES)}")
        if self.algorithm not in ALGORITHMS + ("auto",):
            raise InputError(
                f"--algorithm: '{self.algorithm}' is not one of auto, {', '.join(ALGORITHMS)}"
            )
        if self.strategy not in STRATEGIES + ("auto",):
            raise InputError(
                f"--strategy: '{self.strategy}' is not one of auto, {', '.join(STRATEGIES)}"
            )
        if not self.timeout > 0:
            raise InputError(f"--timeout: must be positive, got {self.timeout}")
        if self.loop_equations not in LOOP_EQUATIONS:
            raise InputError(
                f"--loop-equations: '{self.loop_equations}' is not one of {', '.join(LOOP_EQUATIONS)}"
            )
        if self.memory_limit is not None and not self.memory_limit > 0:
            raise InputError(f"--memory-limit: must be positive, got {self.memory_limit}")

    def binary(self, engine: str) -> Optional[str]:
        """The binary named for `engine` (--singular, --macaulay2), or None: look it up."""
        return {"singular": self.singular, "macaulay2": self.macaulay2}.get(engine)


@dataclass(frozen=True)
class Engine:
    name: str
    version: str
    algorithm: str
    strategy: str
    seconds: float
    cached: bool = False


@dataclass(frozen=True)
class Analysis:
    mechanism: object
    system: LoopSystem
    components: tuple[Component, ...]
    engine: Engine
    transitions: tuple[Transition, ...] = ()
    shared_submodes: tuple[SharedSubmode, ...] = ()
    circuits: tuple = ()  # per mode, in mode order: a CircuitReport, or None where not computed
    notes: tuple[Note, ...] = ()  # what could not be computed, and why
    timings: dict = field(default_factory=dict)
    peak_memory: dict = field(default_factory=dict)  # MiB Singular took at most, per engine stage
    scripts: tuple[str, ...] = ()  # the rendered scripts, kept for debugging
    verification: Optional[object] = None  # a verify.Verification, when Options.verify
    cross_check: Optional[object] = None  # a crosscheck.CrossCheck, when Options.cross_check
    types: tuple[LinkageType, ...] = ()  # the linkage type of each mode, in mode order
    # per mode, in mode order: how its prime over Q splits over C and R (interpret.real_splitting)
    real_splits: tuple = ()
    # per mode, in mode order: its real modes (interpret.real_modes.RealMode: the circuits and
    # transitions each holds) where it splits over the reals, else None
    real_modes: tuple = ()
    # per mode, in mode order, for a parallel mechanism: the platform's motion
    # (interpret.platform_motion.PlatformMotion), else ()
    platform_motions: tuple = ()

    @property
    def modes(self) -> tuple[Component, ...]:
        return tuple(c for c in self.components if c.mode is not None)

    @property
    def undecided(self) -> tuple[Component, ...]:
        """The components whose reality is undecided (real is None; real_reason says why): while
        there are any, the modes found may not be all the modes, and the answer is incomplete."""
        return tuple(c for c in self.components if c.real is None)


def _stage(options: Options, name: str) -> None:
    if options.progress is not None:
        options.progress(name)


def _mode_turn(options: Options, stage: str, position: int, count: int) -> None:
    """Report one mode's turn in a per-mode stage ("circuits: mode 2 of 3"), after the stage itself:
    with several modes a long stage then shows how far it has come."""
    if count > 1:
        _stage(options, f"{stage}: mode {position} of {count}")


LOOP_EQUATIONS = ("auto", "split", "product", "pose")
# Legs from which "auto" takes the pose formulation: with two legs the joint space is small, and a
# one-loop linkage keeps its single-loop names.
POSE_LEGS = 3


def formulation(mechanism, loop_equations: str = "auto") -> str:
    """The equations the analysis of `mechanism` uses: "single" (one loop's DH rows), "split",
    "product" or "pose". "auto" takes pose for three legs or more unless a leg has no pose
    constraint the formulation can take (then split); InputError for pose without legs or with
    such a leg."""
    if not is_linkage(mechanism):
        return "single"
    if loop_equations == "pose" and not mechanism.legs:
        raise InputError(
            f"{mechanism.file}: --loop-equations pose needs a parallel mechanism (a legs: file)"
        )
    if loop_equations == "pose" or (loop_equations == "auto" and len(mechanism.legs) >= POSE_LEGS):
        try:
            pose_system(mechanism)  # remembered: computation_system takes it from there
        except PoseConstraintError as error:
            if loop_equations == "pose":
                raise InputError(
                    f"{mechanism.file}: {error}; analyse it in joint space (--loop-equations split)"
                ) from error
            return "split"
        return "pose"
    return "split" if loop_equations == "auto" else loop_equations


def computation_system(mechanism, loop_equations: str = "auto") -> LoopSystem:
    """The equations every engine gets: the split closure (loop.split_loop_system) of the canonical
    presentation (presentation.canonical), so that the same linkage written from any starting joint or
    in either direction is the same computation. Variables keep the user's joint numbers; only the
    ring's order follows the canonical presentation. A linkage of several loops gets every loop's
    closure (algebra.linkage_system), a parallel mechanism in pose space each leg's constraints on the
    platform's pose (algebra.pose_system)."""
    form = formulation(mechanism, loop_equations)
    if form == "pose":
        return pose_system(mechanism)
    if is_linkage(mechanism):
        return linkage_system(mechanism, form)
    return split_loop_system(canonical(mechanism).mechanism)


def analyze(mechanism, options: Options = Options(), *, engine: Optional[str] = None) -> Analysis:
    """Analyse `mechanism` with options.engine (or `engine`, which overrides it): "singular" (default)
    or "macaulay2". With options.cross_check the other engine runs too, and the Analysis returned (the
    chosen engine's) carries the comparison in .cross_check (a mechrecon.pipeline.crosscheck.CrossCheck)."""
    if engine is not None:
        options = replace(options, engine=engine)
    clear_interrupt()  # a new analysis: an interrupt of an earlier one (kill_all) does not stop this one
    if not options.cross_check:
        if options.use_cache and not options.keep_scripts:
            return _analyze_through_cache(mechanism, options)
        return _analyze(mechanism, options)
    from mechrecon.pipeline.crosscheck import cross_check

    single = replace(options, cross_check=False)
    primary = _analyze(mechanism, single)
    other = "macaulay2" if options.engine == "singular" else "singular"
    secondary = _analyze(mechanism, replace(single, engine=other))
    _stage(options, "cross-check")
    start = time.monotonic()
    by_singular, by_macaulay2 = (
        (primary, secondary) if options.engine == "singular" else (secondary, primary)
    )
    check = cross_check(
        by_singular,
        by_macaulay2,
        timeout=options.timeout,
        macaulay2=options.macaulay2,
        memory_limit=options.memory_limit,
    )
    timings = dict(
        primary.timings,
        cross_check_engine=secondary.engine.seconds,
        cross_check=time.monotonic() - start,
    )
    return replace(primary, cross_check=check, timings=timings)


def _analyze_through_cache(mechanism, options: Options) -> Analysis:
    """A whole Analysis from the cache when this linkage was analysed before with the same options, code
    and engines (only the file's own words, its name and expectations, may differ); else a fresh one,
    stored unless a time limit cut a stage short (that result depends on the machine's speed)."""
    used = _Engines(options)
    joints = (
        f"{linkage_key(mechanism)} {formulation(mechanism, options.loop_equations)}"
        if is_linkage(mechanism)
        else "\n".join(
            repr(
                (
                    j.type,
                    j.a,
                    j.alpha.cos,
                    j.alpha.sin,
                    j.d,
                    None if j.theta is None else (j.theta.cos, j.theta.sin),
                )
            )
            for j in mechanism.joints
        )
    )
    key = cache.result_key(
        *used.versions(),
        options.algorithm,
        options.strategy,
        f"circuits {options.circuits}",
        f"verify {options.verify}",
        f"real splitting {options.real_splitting}",
        joints,
    )
    hit = cache.load_result(key)
    if isinstance(hit, Analysis):
        _stage(options, "cache")
        return replace(hit, mechanism=mechanism, engine=replace(hit.engine, cached=True))
    analysis = _analyze(mechanism, options, used)
    if not any(note.kind == TIMEOUT for note in analysis.notes):
        cache.store_result(key, analysis)
    return analysis


def _analyze(mechanism, options: Options, used: Optional[_Engines] = None) -> Analysis:
    used = used or _Engines(options)
    with Ahead() as ahead:
        return _stages(used, mechanism, options, ahead)


class _EngineRuns:
    """One engine's binary, found when first needed, and every run of its scripts through the cache.
    `needed_by`: the engine this one helps (its real test, its circuits), named when it is missing."""

    def __init__(self, engine, options: Options, needed_by=None):
        self.engine, self.options, self.needed_by = engine, options, needed_by
        self._found: Optional[tuple[Profile, str]] = None
        self._lock = threading.Lock()  # runs ahead may ask at once

    def found(self) -> tuple[Profile, str]:
        """(the profile with its binary, the binary's version)."""
        with self._lock:
            if self._found is None:
                try:
                    profile = self.engine.profile.find(self.options.binary(self.engine.name))
                    profile = profile.limited(self.options.memory_limit)
                except EngineError as error:
                    if self.needed_by is None:
                        raise
                    helped, label = self.needed_by.profile.label, self.engine.profile.label
                    raise EngineError(
                        f"the {helped} engine runs the exact real test in {label}: {error}"
                    ) from error
                self._found = (profile, profile.version(self.options.timeout))
            return self._found

    def race(
        self,
        candidates: Sequence[Candidate],
        timeout: Optional[float] = None,
        ahead: Optional[Ahead] = None,
    ) -> tuple[Candidate, RunResult]:
        profile, version = self.found()
        timeout = timeout or self.options.timeout
        return _through_cache(profile, version, candidates, self.options, timeout, ahead)

    def run(
        self, name: str, script: str, timeout: Optional[float] = None, ahead: Optional[Ahead] = None
    ) -> RunResult:
        return self.race((Candidate(name, script),), timeout, ahead)[1]


class _Engines:
    """The engines one analysis uses: the chosen one (`main`, found at once: its absence is the first
    error), the one that counts real points and the one that runs the circuits (found when needed)."""

    def __init__(self, options: Options):
        engine = engines.engine(options.engine)
        self.main = _EngineRuns(engine, options)
        self.main.found()
        helpers = {engine.name: self.main}

        def helper(name: str) -> _EngineRuns:
            if name not in helpers:
                helpers[name] = _EngineRuns(engines.engine(name), options, needed_by=engine)
            return helpers[name]

        self.real_test = self.main if engine.exact_real_test else helper(engine.real_test_engine)
        self.circuits = helper(CIRCUITS_ENGINE)
        self._all = tuple(helpers.values())

    def versions(self) -> tuple[str, ...]:
        """'singular 4.3.1' for each engine; 'missing' for a helper not installed (the analysis may not
        need it: fields the real test does not support)."""
        names = []
        for runs in self._all:
            try:
                names.append(f"{runs.engine.name} {runs.found()[1]}")
            except EngineError:
                names.append(f"{runs.engine.name} missing")
        return tuple(names)


def _through_cache(
    profile: Profile,
    version: str,
    candidates: Sequence[Candidate],
    options: Options,
    timeout: float,
    ahead: Optional[Ahead] = None,
) -> tuple[Candidate, RunResult]:
    """The first-finishing of the candidates (engines.race) and its result, or the output the cache
    recorded (keyed by all candidates, so the same race gives the same answer). A run started for
    `ahead` is killed when that block ends before it does."""
    key = None
    if options.use_cache:
        key = cache.cache_key(
            "\0".join(c.script for c in candidates), f"{profile.engine} {version}"
        )
        entry = cache.load(key)
        named = {c.name: c for c in candidates}
        if entry is not None and entry[0] in named:
            winner = named[entry[0]]
            return winner, RunResult(
                script=winner.script, output=entry[1], seconds=0.0, cached=True
            )
    watch = {} if ahead is None else dict(on_start=ahead.on_start, cancel=ahead.cancel)
    winner, result = race.race(
        profile, candidates, timeout=timeout, keep_dir=options.keep_scripts, **watch
    )
    if key is not None:
        cache.store(key, winner.name, result.output, result.seconds)
    return winner, result


class _Ran:
    """The engine runs of the algebra stages: their scripts, seconds, and whether all were cached."""

    def __init__(self):
        self.scripts: list[str] = []
        self.seconds = 0.0
        self.cached = True

    def add(self, result: RunResult) -> RunResult:
        self.scripts.append(result.script)
        self.seconds += result.seconds
        self.cached = self.cached and result.cached
        return result


def _stages(used: _Engines, mechanism, options: Options, ahead: Ahead) -> Analysis:
    """Every engine's way through: equations, decomposition (its candidates raced), the real test when
    the engine has none of its own, interpretation, transitions, then the stages after the algebra
    (_finish). The transitions and each mode's first circuits script start together once the modes are
    known; the verification's closed configurations are found while the engine decomposes."""
    engine = used.main.engine
    ran = _Ran()
    timings = {}
    _stage(options, "equations")
    start = time.monotonic()
    system = computation_system(mechanism, options.loop_equations)
    timings["equations"] = time.monotonic() - start

    configurations = _configurations_ahead(ahead, mechanism, options)
    _stage(options, "decomposition")
    candidates = engine.candidates(system, options.strategy, options.algorithm)
    winner, result = used.main.race(candidates if engine.can_race else candidates[:1])
    raw = engine.parse_decomposition(ran.add(result).output, system)
    if is_pose(system):
        system = certify(system, raw.leg_primes)
    timings[engine.name] = result.seconds
    timings[engine.saturation_timing] = raw.saturation_ms / 1000.0
    peak_memory = {"decomposition": peak_memory_mib(result.output)}
    notes: list[Note] = []
    if not engine.exact_real_test:
        timings["real_test"] = _test_reality(used, system, raw.components, ran, notes)

    start = time.monotonic()
    components = interpret(raw.components, system)
    timings["interpretation"] = time.monotonic() - start

    modes = [c for c in components if c.mode is not None]
    transitions, shared = (), ()

    def run(name: str, script: str, timeout: float, early: bool = False) -> RunResult:
        return used.circuits.run(name, script, timeout, ahead if early else None)

    def run_cached(script: str, timeout: float, name: str) -> str:
        return ahead.take((name, script), lambda: run(name, script, timeout)).output

    # Everything below depends on the modes alone: start the transitions and each mode's first
    # circuits script at once, and take their results when needed.
    script = (
        engine.transitions_script(system, [m.generators for m in modes])
        if len(modes) >= 2
        else None
    )
    if script is not None:
        ahead.start(
            ("transitions", script), lambda: used.main.run("transitions", script, ahead=ahead)
        )
    if options.circuits and not is_pose(system):
        for mode in modes:
            try:
                curve = curve_script(mode, system)
            except NotImplementedError:  # reported by the circuits stage
                continue
            ahead.start(
                ("circuits-curve", curve),
                lambda curve=curve: run(
                    "circuits-curve",
                    curve,
                    min(options.timeout, CIRCUIT_BUDGET, TORUS_ATTEMPT),
                    True,
                ),
            )
    if options.real_splitting:
        for mode in modes:
            first = first_split_run(system, mode)
            if first is not None:
                split_script, name, budget = first
                timeout = _split_timeout(options, budget or REAL_SPLITTING_BUDGET)
                ahead.start(
                    (name, split_script),
                    lambda s=split_script, n=name, t=timeout: run(n, s, t, True),
                )
    if script is not None:
        _stage(options, "transitions")
        start = time.monotonic()
        result = ran.add(
            ahead.take(("transitions", script), lambda: used.main.run("transitions", script))
        )
        meets = engine.parse_transitions(result.output, system)
        if not engine.exact_real_test:
            points = [m for m in meets if m.dimension == 0]
            _count_real_points(used, system, points, "realtest-transitions", ran)
        mode_ids = {position: m.mode for position, m in enumerate(modes, start=1)}
        transitions, shared = transitions_of(meets, system, mechanism, mode_ids)
        timings["transitions"] = time.monotonic() - start
        peak_memory["transitions"] = peak_memory_mib(result.output)

    version = used.main.found()[1]
    record = Engine(
        engine.name, version, winner.algorithm, winner.strategy, round(ran.seconds, 3), ran.cached
    )
    memory = {stage: round(mib, 1) for stage, mib in peak_memory.items() if mib is not None}
    return _finish(
        Analysis(
            mechanism,
            system,
            components,
            record,
            transitions,
            shared,
            notes=tuple(notes),
            timings=timings,
            peak_memory=memory,
            scripts=tuple(ran.scripts),
        ),
        run_cached,
        options,
        configurations,
    )


def _count_real_points(
    used: _Engines, system, primes: Sequence[Union[RawComponent, RawMeet]], name: str, ran: _Ran
) -> float:
    """For an engine without an exact real test of its own: the real points of each of `primes`,
    counted by the real-test engine (set on each record); the seconds it took (0 when not run: no
    primes, or a field the test does not support)."""
    engine = used.main.engine
    script = engine.real_test_script(system, [p.generators for p in primes]) if primes else None
    if script is None:
        return 0.0
    result = ran.add(used.real_test.run(name, script))
    for prime, count in zip(primes, engine.parse_real_counts(result.output, len(primes))):
        prime.real_points = count
    return result.seconds


def _test_reality(
    used: _Engines, system, raws: Sequence[RawComponent], ran: _Ran, notes: list[Note]
) -> float:
    """The separate real test of the components (_count_real_points) and its seconds. Its time limit
    leaves every component's reality undecided, with the reason, and a note: the analysis goes on and
    says that its answer is incomplete, rather than ending with no analysis at all."""
    start = time.monotonic()
    try:
        return _count_real_points(used, system, raws, "realtest", ran)
    except EngineTimeout as error:
        reason = f"time limit of {used.real_test.options.timeout:g} s"
        for raw in raws:
            raw.real_points, raw.real_reason = None, reason
        notes.append(
            Note(
                "real_test",
                TIMEOUT,
                f"real points not counted: {error}; the reality of "
                f"{counted(len(raws), 'component')} is undecided",
            )
        )
        return time.monotonic() - start


def _configurations_ahead(ahead: Ahead, mechanism, options: Options) -> Callable[[], object]:
    """Start finding the verification's closed configurations, which need the DH parameters alone, while
    the engine decomposes (the main thread only waits then); returns the getter."""
    if not options.verify:
        return lambda: None
    from mechrecon.pipeline.verify import closed_configurations

    ahead.start("configurations", lambda: closed_configurations(mechanism))
    return lambda: ahead.take("configurations", lambda: closed_configurations(mechanism))


def _finish(
    analysis: Analysis, run_cached, options: Options, configurations=lambda: None
) -> Analysis:
    """The stages after the algebra, the same for every engine: circuits (through Singular, by
    `run_cached`) and the numerical self-check (on `configurations()`, when found ahead)."""
    analysis = _named(analysis, run_cached, options)
    if options.real_splitting and analysis.modes:
        _stage(options, "real splitting")
        start = time.monotonic()
        splits, notes = _real_splits(analysis, run_cached, options)
        analysis = replace(analysis, real_splits=splits, notes=analysis.notes + notes)
        analysis, conjugates, disjoint = meet_real_modes(analysis, _budgeted(run_cached, options))
        analysis.timings["real_splitting"] = time.monotonic() - start
    if options.circuits and is_pose(analysis.system):
        analysis = replace(
            analysis,
            circuits=(None,) * len(analysis.modes),
            notes=analysis.notes + (Note("circuits", UNSUPPORTED, POSE_CIRCUITS),),
        )
    elif options.circuits:
        _stage(options, "circuits")
        start = time.monotonic()
        reports, transitions, notes = _circuits(
            analysis.modes,
            analysis.transitions,
            analysis.system,
            run_cached,
            options,
            None if is_linkage(analysis.mechanism) else analysis.mechanism,
        )
        analysis.timings["circuits"] = time.monotonic() - start
        analysis = replace(
            analysis, circuits=reports, transitions=transitions, notes=analysis.notes + notes
        )
    if options.real_splitting and analysis.modes:
        analysis = replace(analysis, real_modes=assign_real_modes(analysis, conjugates, disjoint))
    if options.verify:
        from mechrecon.pipeline.verify import verify

        _stage(options, "verification")
        start = time.monotonic()
        analysis = replace(analysis, verification=verify(analysis, configurations=configurations()))
        analysis.timings["verification"] = time.monotonic() - start
    return analysis


def _named(analysis: Analysis, run_cached, options: Options) -> Analysis:
    """Each mode's linkage type; a parallel mechanism's also its platform's motion (one Singular
    script per mode)."""
    if not is_linkage(analysis.mechanism):
        return replace(analysis, types=classify_modes(analysis.mechanism, analysis.modes))
    from mechrecon.interpret.linkage_motion import linkage_types

    if analysis.mechanism.platform is not None:
        _stage(options, "platform motion")
    types, motions = linkage_types(
        analysis.mechanism, analysis.modes, analysis.system, _budgeted(run_cached, options)
    )
    return replace(analysis, types=types, platform_motions=motions)


def _budgeted(run_cached, options: Options) -> Callable[..., str]:
    """run(script, name[, budget]) within the real splitting's time limit per script (or a
    smaller budget)."""

    def run(script: str, name: str, budget: float = REAL_SPLITTING_BUDGET) -> str:
        return run_cached(script, _split_timeout(options, budget), name)

    return run


def _split_timeout(options: Options, budget: float) -> float:
    """The time limit of one real-splitting script: the same for a run started ahead, whose result
    is taken up by its script and name only."""
    return min(options.timeout, REAL_SPLITTING_BUDGET, budget)


def _real_splits(analysis: Analysis, run_cached, options: Options):
    """Each mode's absolute primes and which of them are real; on an engine failure or a time limit,
    None for that mode and a note."""

    run = _budgeted(run_cached, options)
    splits, notes = [], []
    for position, mode in enumerate(analysis.modes, start=1):
        _mode_turn(options, "real splitting", position, len(analysis.modes))
        try:
            splits.append(real_split(analysis.system, mode, run))
            continue
        except EngineTimeout as error:
            kind, text = TIMEOUT, f"mode {mode.mode}: real splitting not computed: {error}"
        except EngineError as error:
            kind, text = FAILED, f"mode {mode.mode}: real splitting not computed: {error}"
        splits.append(None)
        notes.append(Note("real_splitting", kind, text))
    return tuple(splits), tuple(notes)


def _circuits(modes, transitions, system, profile, options: Options, mechanism=None):
    """Circuits of each mode (connected pieces of its real set), and the circuit of each transition."""
    reports, notes = [], []
    placed = {t.id: [] for t in transitions}
    for position, mode in enumerate(modes, start=1):
        _mode_turn(options, "circuits", position, len(modes))
        on_mode = [t for t in transitions if mode.mode in t.modes]
        try:
            report = circuits(
                mode,
                system,
                profile,
                points=[dict(t.point) for t in on_mode],
                timeout=min(options.timeout, CIRCUIT_BUDGET),
                mechanism=mechanism,
            )
        except NotImplementedError as reason:
            report = None  # DOF >= 2, or a field the real form does not support
            notes.append(
                Note("circuits", UNSUPPORTED, f"mode {mode.mode}: circuits not computed: {reason}")
            )
        except (
            CircuitTimeout
        ) as failure:  # the circuits' own budget: the mode is reported without them
            report = None
            notes.append(
                Note("circuits", TIMEOUT, f"mode {mode.mode}: circuits not computed: {failure}")
            )
        except CircuitError as failure:
            # the numerical continuation could not connect the curve reliably: say so, report nothing
            report = None
            notes.append(
                Note("circuits", FAILED, f"mode {mode.mode}: circuits not computed: {failure}")
            )
        reports.append(report)
        if report is not None:
            for t, k in zip(on_mode, report.point_circuits):
                placed[t.id].append((mode.mode, k))
    updated = tuple(replace(t, circuit=tuple(placed[t.id])) for t in transitions)
    return tuple(reports), updated, tuple(notes)

"""Modes over the reals (mechrecon.interpret.real_splitting): a prime over Q that is two
conjugate components over C, each with real points, is two motion modes."""

import dataclasses
import re
import subprocess
from pathlib import Path
from types import SimpleNamespace

import pytest
import yaml

from conftest import MECHANISMS
from mechrecon.errors import EngineTimeout
from mechrecon.interpret import projection_certificate, real_splitting
from mechrecon.model.mechanism import load_mechanism
from mechrecon.pipeline.analysis import Options, analyze, computation_system
from mechrecon.pipeline.checks import observed
from mechrecon.views.document import to_document
from mechrecon.views.table import headline

replayed = pytest.mark.usefixtures("replayed_engines")
QUICK = Options(circuits=False, verify=False)


@replayed
def test_a_folded_sarrus_mode_is_two_real_modes():
    mechanism = load_mechanism(MECHANISMS / "sarrus-6r-equal-limbs.yaml")
    analysis = analyze(mechanism, QUICK)
    splits = analysis.real_splits
    assert [s.conjugates for s in splits] == [2, 2, 1]
    assert [s.real for s in splits] == [2, 2, 1]
    # theta4 = theta5 = theta6 = +-120 degrees: exp(+-2 pi I / 3), the roots of b^2 + b + 1
    assert splits[0].minimal_polynomial == "b^2 + b + 1"
    assert headline(analysis) == "3 components, 3 motion modes over Q (5 over the reals)"
    document = to_document(analysis)
    assert [m["real_components"] for m in document["modes"]] == [2, 2, 1]
    assert observed(analysis)["real_modes"] == mechanism.expect.real_modes


@replayed
def test_the_kong_7r_modes_are_absolutely_prime():
    analysis = analyze(load_mechanism(MECHANISMS / "kong2017-7r.yaml"), QUICK)
    assert [(s.conjugates, s.real) for s in analysis.real_splits] == [(1, 1)] * 3
    assert "over the reals" not in headline(analysis)


@replayed
def test_without_the_stage_nothing_is_claimed():
    analysis = analyze(
        load_mechanism(MECHANISMS / "kong2017-7r.yaml"),
        Options(circuits=False, verify=False, real_splitting=False),
    )
    assert analysis.real_splits == ()
    assert [m["real_components"] for m in to_document(analysis)["modes"]] == [None] * 3


@replayed
def test_each_real_mode_holds_its_own_circuits_and_transitions():
    analysis = analyze(load_mechanism(MECHANISMS / "sarrus-6r-equal-limbs.yaml"))
    transitions = {t.id: t for t in analysis.transitions}
    for mode, report, real in zip(analysis.modes, analysis.circuits, analysis.real_modes):
        if real is None:
            continue
        # the real modes share out the mode's circuits and its transitions
        assert sorted(c for r in real for c in r.circuits) == list(range(1, report.count + 1))
        on_mode = sorted(t.id for t in analysis.transitions if mode.mode in t.modes)
        assert sorted(t for r in real for t in r.transitions) == on_mode
        locked = {}
        for r in real:
            for t in r.transitions:
                # a transition on a real mode lies on one of that real mode's circuits
                assert dict(transitions[t].circuit)[mode.mode] in r.circuits
                # the locked limb's angle (+120 or -120 degrees) tells the two real modes apart
                locked.setdefault(r.index, set()).update(
                    round(j.value) for j in transitions[t].joints if abs(round(j.value)) == 120
                )
        assert sorted(map(sorted, locked.values())) == [[-120], [120]]
    assert [r is None for r in analysis.real_modes] == [False, False, True]
    document = to_document(analysis)
    assert [len(m["real_modes"] or ()) for m in document["modes"]] == [2, 2, 0]


FIELDS = Path(__file__).resolve().parent / "fields"


@pytest.mark.requires_singular
def test_a_mode_over_an_extension_splits_over_the_reals():
    analysis = analyze(load_mechanism(FIELDS / "sarrus-6r-root3-limbs.yaml"), QUICK)
    assert not analysis.system.field.is_rational
    splits = analysis.real_splits
    assert [(s.conjugates, s.real) for s in splits] == [(2, 2), (2, 2), (1, 1)]
    assert all("a as a variable" in s.reason for s in splits[:2])
    assert headline(analysis) == "3 components, 3 motion modes over Q(a) (5 over the reals)"
    # the two real modes of a folded mode do not meet: no transition between them
    assert all(t.modes[0] != t.modes[1] for t in analysis.transitions)


@pytest.mark.requires_singular
def test_a_mode_over_an_extension_that_stays_one_real_mode(monkeypatch):
    mechanism = load_mechanism(MECHANISMS / "bennett-60-90.yaml")
    analysis = analyze(mechanism, QUICK)
    assert [(s.conjugates, s.real) for s in analysis.real_splits] == [(1, 1)]
    # without the smooth point, the projection's certificate says the same; without both,
    # absPrimdecGTZ over Q with a as a variable
    monkeypatch.setattr(real_splitting, "smooth_sign_point", lambda mode, system: False)
    split = real_splitting.real_split(analysis.system, analysis.modes[0], _singular)
    assert (split.conjugates, split.real) == (1, 1) and "birational" in split.reason
    monkeypatch.setattr(
        real_splitting, "absolutely_prime_by_projection", lambda system, mode, run: None
    )
    split = real_splitting.real_split(analysis.system, analysis.modes[0], _singular)
    assert (split.conjugates, split.real) == (1, 1) and "a as a variable" in split.reason


def _singular(script: str, name: str, budget: float = 600.0) -> str:
    try:
        return subprocess.run(
            ["Singular", "-q", "--no-warn"],
            input=script,
            capture_output=True,
            text=True,
            check=True,
            timeout=budget,
        ).stdout
    except subprocess.TimeoutExpired as error:
        raise EngineTimeout(f"Singular timed out after {budget:g} s") from error


@replayed
def test_a_root_of_a_univariate_generator_goes_straight_to_the_absolute_primes(monkeypatch):
    # the folded modes hold u5^2 + u5 + 1 and u3^2 + u3 + 1: no birational projection can certify
    # them, so none is tried (each try may cost its whole time limit) and absPrimdecGTZ decides
    tried = []
    original = projection_certificate.absolutely_prime_by_projection

    def spy(system, mode, run):
        tried.append(list(mode.generators))
        return original(system, mode, run)

    monkeypatch.setattr(real_splitting, "absolutely_prime_by_projection", spy)
    fresh = dataclasses.replace(QUICK, use_cache=False)  # an earlier test's analysis is cached
    analysis = analyze(load_mechanism(MECHANISMS / "sarrus-6r-equal-limbs.yaml"), fresh)
    assert [(s.conjugates, s.real) for s in analysis.real_splits] == [(2, 2), (2, 2), (1, 1)]
    assert tried == [list(analysis.modes[2].generators)]
    system = analysis.system
    assert real_splitting._root_of_a_univariate(system, analysis.modes[0]) == "u5^2+u5+1"
    assert real_splitting._root_of_a_univariate(system, analysis.modes[2]) is None
    # a square root of 2 splits; u1^2 - 1 = (u1 - 1)(u1 + 1) does not count, nor a linear one
    for generators, expected in (
        (("u1^2-2", "u2-1"), "u1^2-2"),
        (("u1^2-1", "u2-1"), None),
        (("u1-3", "u2^2+u3"), None),
    ):
        mode = SimpleNamespace(generators=generators)
        assert real_splitting._root_of_a_univariate(system, mode) == expected


# --- the birational projection's certificate (interpret/projection_certificate.py) ---------------------


def _fourbar_system():
    mechanism = load_mechanism(MECHANISMS / "fourbar-grashof.yaml")
    return computation_system(mechanism)


@pytest.mark.requires_singular
def test_a_smooth_rational_point_of_the_image_proves_absolute_primality():
    # u1^2 + u2^2 = 2 with u3, u4 fixed: prime over Q, birational onto its (u1, u2) plane curve, and
    # smooth at (1, 1) (or another rational point): irreducible over C
    mode = SimpleNamespace(generators=("u1^2+u2^2-2", "u3-1", "u4+1"), dimension=1)
    reason = projection_certificate.absolutely_prime_by_projection(
        _fourbar_system(), mode, _singular
    )
    assert reason is not None and reason.startswith("absolutely prime: birational")
    assert "(u1, u2)" in reason


@pytest.mark.requires_singular
def test_the_point_search_goes_past_a_value_that_leaves_no_equation():
    # h = u1 u2 + u2 + u3 on the surface u4 = 1: at u2 = u3 = 0 nothing is left to solve for u1; the
    # search takes the next values (a `continue` there once looped until the time limit)
    mode = SimpleNamespace(generators=("u1*u2+u2+u3", "u4-1"), dimension=2)
    reason = projection_certificate.absolutely_prime_by_projection(
        _fourbar_system(), mode, _singular
    )
    assert reason is not None and "(u1, u2, u3)" in reason


def _tries_in(script: str) -> int:
    return len(re.findall(r"^mechrecon_orders\[\d+\] = ", script, re.MULTILINE))


@pytest.mark.requires_singular
def test_the_tries_in_one_run_certify_as_each_alone():
    # u2 = u3 = u1^2: the projection onto (u2, u3) is two to one, the next one, onto (u1, u2), is
    # birational with the smooth point (0, 0); one run answers, and each try alone says the same
    mode = SimpleNamespace(generators=("u3-u2", "u2-u1^2", "u4+1"), dimension=1)
    runs = []

    def counted(script, name, budget):
        runs.append(_tries_in(script))
        return _singular(script, name, budget)

    together = projection_certificate.absolutely_prime_by_projection(
        _fourbar_system(), mode, counted
    )
    assert together is not None and "(u1, u2)" in together
    order = _fourbar_system().ordered_names
    assert len(runs) == 1 and runs[0] == len(
        projection_certificate.candidate_projections(mode.generators, order, 1)
    )

    def slow_together(script, name, budget):
        runs.append(_tries_in(script))
        if runs[-1] > 1:
            raise EngineTimeout("the tries together ran out of time")
        return _singular(script, name, budget)

    runs.clear()
    alone = projection_certificate.absolutely_prime_by_projection(
        _fourbar_system(), mode, slow_together
    )
    assert alone == together and runs[1:] == [1, 1]  # (u2, u3), then (u1, u2)


DONE_ONLY = "@@MECHRECON done 1\n"  # a run that certified nothing


def test_the_projection_tries_do_not_depend_on_the_joint_numbers(tmp_path):
    # the 7R written from its fourth joint: every try's script is the first file's, renamed (the
    # projections follow the ring's order, the canonical presentation's, not the joint numbers)
    data = yaml.safe_load((MECHANISMS / "kong2017-7r.yaml").read_text())
    data.pop("expect", None)
    data["joints"] = data["joints"][3:] + data["joints"][:3]
    (tmp_path / "rotated.yaml").write_text(yaml.safe_dump(data))
    first = computation_system(load_mechanism(MECHANISMS / "kong2017-7r.yaml"))
    second = computation_system(load_mechanism(tmp_path / "rotated.yaml"))
    to_first = {f"u{j}": f"u{(j + 2) % 7 + 1}" for j in range(1, 8)}
    assert [to_first[n] for n in second.ordered_names] == list(first.ordered_names)

    def renamed(text, names):
        return re.sub(r"\bu\d+\b", lambda m: names[m.group(0)], text)

    generators = ("u1*u2+u3-2", "u4-u1^2", "u5+u6*u7-1", "u2-u6", "u3*u5-u7")
    scripts: dict[str, list[str]] = {}
    for label, system, mode_generators in (
        ("first", first, generators),
        ("second", second, [renamed(g, {v: k for k, v in to_first.items()}) for g in generators]),
    ):
        mode = SimpleNamespace(generators=tuple(mode_generators), dimension=1)
        captured = scripts[label] = []

        def capture(script, name, budget, into=captured):
            into.append(script)
            return DONE_ONLY

        projection_certificate.absolutely_prime_by_projection(system, mode, capture)
    assert len(scripts["first"]) == 1
    assert [renamed(s, to_first) for s in scripts["second"]] == scripts["first"]


@pytest.mark.requires_singular
def test_no_certificate_for_a_prime_that_splits_over_c():
    # u1^2 + u2^2 = 0 is prime over Q and two lines over Q(I); its one rational point (0, 0) is
    # singular, so no projection may certify it
    mode = SimpleNamespace(generators=("u1^2+u2^2", "u3-1", "u4+1"), dimension=1)
    assert (
        projection_certificate.absolutely_prime_by_projection(_fourbar_system(), mode, _singular)
        is None
    )


@replayed
@pytest.mark.parametrize("name", ["sarrus-7r", "slider-crank-layered"])
def test_the_modes_without_a_smooth_sign_point_are_decided_by_a_projection(name):
    analysis = analyze(load_mechanism(MECHANISMS / f"{name}.yaml"), QUICK)
    assert [(s.conjugates, s.real) for s in analysis.real_splits] == [(1, 1)]
    assert analysis.real_splits[0].reason.startswith("absolutely prime: birational onto")
    assert not [n for n in analysis.notes if n.stage == "real_splitting"]


def test_a_linear_space_is_absolutely_prime_without_an_engine_run():
    def run(*_):
        raise AssertionError("no script should run for a linear space")

    mode = SimpleNamespace(generators=("u1-1", "u2-u4", "u3+1"), dimension=1)
    split = real_splitting.real_split(_fourbar_system(), mode, run)
    assert (split.conjugates, split.real, split.reason) == (
        1,
        1,
        "absolutely prime: a linear space",
    )
    curved = SimpleNamespace(generators=("u1^2+u2^2-2", "u3-1", "u4+1"), dimension=1)
    assert not real_splitting._linear(_fourbar_system(), curved)


class _FirstRun(Exception):
    pass


@replayed
@pytest.mark.parametrize(
    "name, firsts",
    [
        ("kong2017-7r", {"absolute-projection"}),
        ("sarrus-6r-equal-limbs", {"absolute", "absolute-projection"}),
        ("bennett-60-90", {None}),  # a smooth point with every u_j = +-1: no run
    ],
)
def test_the_run_started_ahead_is_the_one_real_splitting_makes_first(name, firsts):
    # the analysis starts first_run's script while other stages run, and real_split takes it up by
    # its script and name: were they to differ, the run ahead would be wasted
    analysis = analyze(load_mechanism(MECHANISMS / f"{name}.yaml"), QUICK)
    seen = set()
    for mode in analysis.modes:
        calls = []

        def run(script, name, budget=None, calls=calls):
            calls.append((script, name, budget))
            raise _FirstRun

        try:
            real_splitting.real_split(analysis.system, mode, run)
        except _FirstRun:
            pass
        first = real_splitting.first_run(analysis.system, mode)
        assert first == (calls[0] if calls else None)
        seen.add(first and first[1])
    assert seen == firsts

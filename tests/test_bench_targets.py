"""The pure part of benchmarks/targets.py and of the section splicing it uses (benchmarks/sections.py):
the met-or-missed verdict and replacing one section of RESULTS.md. No engine, no subprocess."""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

import pytest

BENCHMARKS = Path(__file__).resolve().parent.parent / "benchmarks"


@pytest.fixture(scope="module")
def targets():
    sys.path.insert(0, str(BENCHMARKS))  # targets.py imports its neighbour sections.py
    spec = importlib.util.spec_from_file_location("bench_targets", BENCHMARKS / "targets.py")
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module  # dataclasses look their module up while the class is built
    spec.loader.exec_module(module)
    yield module
    sys.modules.pop(spec.name, None)
    sys.path.remove(str(BENCHMARKS))


def test_the_presentations_spread_compares_medians_over_rounds(targets):
    rounds = [{"a": 1.0, "b": 3.0}, {"a": 5.0, "b": 2.0}, {"a": 1.2, "b": 2.2}]
    assert targets._spread(rounds) == pytest.approx(2.2 / 1.2)  # one slow round of "a" is outvoted
    assert targets._spread([{"a": 2.0, "b": 1.0}]) == 2.0
    assert targets._spread([{"a": 1.0, "b": None}, {"a": 1.0, "b": 1.0}]) is None  # a cut run
    assert targets._spread([]) is None


def test_a_verdict_says_met_or_by_what_factor_the_target_is_missed(targets):
    assert targets._verdict(9.0, 8, at_least=True) == "met"
    assert targets._verdict(2.0, 8, at_least=True) == "missed by 4x"
    assert targets._verdict(1.4, 1.5, at_least=False) == "met"
    assert targets._verdict(6.0, 1.2, at_least=False) == "missed by 5x"
    assert targets._verdict(10.0, 7, at_least=False, cut=True) == "missed by more than 1.4x"
    assert targets._verdict(None, 8, at_least=True) == "not measured"
    # just past the target: the factor would round to "1x"
    assert targets._verdict(1.23, 1.2, at_least=False) == "missed by 2.5%"
    assert targets._verdict(1.504, 1.5, at_least=False) == "missed by 0.27%"
    assert targets._verdict(7.9, 8, at_least=True) == "missed by 1.3%"


def test_one_section_is_replaced_and_the_others_kept(targets):
    text = "# Results\n\nintro\n\n## Targets\n\nold\n\n## Library\n\nrows\n"
    new = targets.replace_section(text, "## Targets", ["", "## Targets", "", "new"])
    assert new == "# Results\n\nintro\n\n## Targets\n\nnew\n\n## Library\n\nrows\n"


def test_a_missing_section_goes_before_the_first_one(targets):
    text = "# Results\n\nintro\n\n## Library\n\nrows\n"
    new = targets.replace_section(text, "## Targets", ["", "## Targets", "", "new"])
    assert new == "# Results\n\nintro\n\n## Targets\n\nnew\n\n## Library\n\nrows\n"
    # a heading that only starts like it is another section
    text = "# Results\n\n## Targets of old\n\nkept\n"
    new = targets.replace_section(text, "## Targets", ["## Targets", "", "new"])
    assert "kept" in new and new.index("## Targets\n") < new.index("## Targets of old")

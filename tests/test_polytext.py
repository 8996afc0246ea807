"""Polynomials printed by Singular, read back (mechrecon.algebra.polytext): the term-by-term reading
gives what sympy's parser gives, on recorded engine output."""

from __future__ import annotations

import re
from pathlib import Path

import pytest
import sympy

from mechrecon.algebra.polytext import _IDENT, _expanded, symbols_for, to_sympy
from mechrecon.errors import EngineError

RECORDED = Path(__file__).parent / "data" / "singular-4.3.1"
POLYNOMIAL = re.compile(r"[0-9A-Za-z_^*+\-/()]*[A-Za-z][0-9A-Za-z_^*+\-/()]*")
# over Q, over Q(sqrt 3) (coefficients such as (a) and (-a+1)), a 2-DOF mode and a planar linkage
MECHANISMS = ("kong2017-7r", "bennett-60-90", "sarrus-7r", "fourbar-grashof")


def _recorded_polynomials(mechanism: str, at_most: int = 150) -> list[str]:
    found = []
    for output in sorted((RECORDED / mechanism).glob("*.out")):
        for line in output.read_text(encoding="utf-8").splitlines():
            if POLYNOMIAL.fullmatch(line.strip()) and not line.startswith("@@"):
                found.append(line.strip())
    return found[:at_most]


@pytest.mark.parametrize("mechanism", MECHANISMS)
def test_recorded_polynomials_read_as_sympy_parses_them(mechanism):
    lines = _recorded_polynomials(mechanism)
    assert len(lines) >= 10, "the recording holds polynomials"
    table = symbols_for(sorted({n for line in lines for n in _IDENT.findall(line)}))
    for line in lines:
        expected = sympy.sympify(line.replace("^", "**"), locals=dict(table), rational=True)
        assert _expanded(line, table) is not None, line
        assert sympy.expand(to_sympy(line, table) - expected) == 0, line


def test_other_shapes_go_to_sympy_parser():
    table = symbols_for(["u1", "u2"])
    u1, u2, a = table["u1"], table["u2"], table["a"]
    for text, value in (
        ("2*(u1+1)", 2 * u1 + 2),
        ("(u1+1)^2", (u1 + 1) ** 2),
        ("u1*(u2+1)", u1 * u2 + u1),
    ):
        assert _expanded(text, table) is None
        assert sympy.expand(to_sympy(text, table) - value) == 0
    assert to_sympy("-1/2*u1^2*u2+(a+1)*u2-3", table) == (
        -sympy.Rational(1, 2) * u1**2 * u2 + (a + 1) * u2 - 3
    )


@pytest.mark.parametrize("text", ["u1+__import__", "u1;u2", "2u1", "-"])
def test_text_that_is_no_polynomial_of_ours_is_an_engine_error(text):
    with pytest.raises(EngineError):
        to_sympy(text, symbols_for(["u1", "u2"]))

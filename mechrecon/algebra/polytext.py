"""Polynomials as text (Singular's short=0 form) to sympy, for names mechrecon generated itself."""

from __future__ import annotations

import re
from collections.abc import Iterable
from typing import Optional

import sympy

from mechrecon.errors import EngineError

_IDENT = re.compile(r"[A-Za-z_][A-Za-z_0-9]*")
_ALLOWED = re.compile(r"^[0-9A-Za-z_^*+\-/() ]+$")
# One term of Singular's expanded form: a sign, a coefficient (p, p/q, or a polynomial in the field's
# parameter in parentheses) and a monomial (x^e*y*...).
_TERM = re.compile(
    r"([+-]?)(?:(\d+)(?:/(\d+))?|\(([^()]*)\))?((?:\*?[A-Za-z_][A-Za-z_0-9]*(?:\^\d+)?)*)"
)
_FACTOR = re.compile(r"\*?([A-Za-z_][A-Za-z_0-9]*)(?:\^(\d+))?")


def symbols_for(names: Iterable[str]) -> dict[str, sympy.Symbol]:
    table = {name: sympy.Symbol(name) for name in names}
    table["a"] = sympy.Symbol("a")  # the field's algebraic parameter, if any
    return table


def to_sympy(text: str, table: dict[str, sympy.Symbol]) -> sympy.Expr:
    """Parse a polynomial printed by Singular. Every identifier must be one of ours: the text is
    checked before sympy sees it, so nothing but arithmetic on known symbols is ever evaluated."""
    if not _ALLOWED.match(text):
        raise EngineError(f"unexpected polynomial text from Singular: {text[:120]!r}")
    unknown = {name for name in _IDENT.findall(text) if name not in table}
    if unknown:
        raise EngineError(f"unexpected names {sorted(unknown)} in Singular output: {text[:120]!r}")
    expanded = _expanded(text.replace(" ", ""), table)
    if expanded is not None:
        return expanded
    try:
        return sympy.sympify(text.replace("^", "**"), locals=dict(table), rational=True)
    except (sympy.SympifyError, SyntaxError, TypeError) as error:
        raise EngineError(f"unreadable polynomial text from Singular: {text[:120]!r}") from error


def _expanded(text: str, table: dict[str, sympy.Symbol]) -> Optional[sympy.Expr]:
    """The polynomial of a text in Singular's expanded form, built term by term (several times
    faster than sympy's parser); None for any other text, which sympy's parser then reads."""
    terms = []
    position = 0
    while position < len(text):
        match = _TERM.match(text, position)
        if match is None:  # never: every part of the pattern may be empty
            return None
        sign, numerator, denominator, inner, monomial = match.groups()
        end = match.end()
        has_coefficient = numerator is not None or inner is not None
        if end == position or (position > 0 and not sign):
            return None
        if not has_coefficient and not monomial:
            return None
        if monomial and monomial.startswith("*") != has_coefficient:
            return None
        if inner is not None:
            coefficient = _expanded(inner, table)
            if coefficient is None:
                return None
        elif numerator is not None:
            coefficient = sympy.Rational(int(numerator), int(denominator or 1))
        else:
            coefficient = sympy.S.One
        factors = [coefficient]
        for name, exponent in _FACTOR.findall(monomial):
            factors.append(table[name] ** int(exponent) if exponent else table[name])
        term = sympy.Mul(*factors)
        terms.append(-term if sign == "-" else term)
        position = end
    return sympy.Add(*terms) if terms else None

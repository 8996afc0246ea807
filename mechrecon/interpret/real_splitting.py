"""Modes over the reals: a prime over Q can split over an extension into conjugate components.

A motion mode is found as a prime over Q. Over C it may be several components, conjugate over a
number field Q(b) (the Sarrus linkage with equal limbs has a mode with theta4 = theta5 = theta6 =
+-120 degrees: u4^2 + u4 + 1 = 0, b = exp(2 pi I / 3) or its conjugate). Each conjugate with real
points is a motion mode of its own (the same criterion as for the modes themselves).

Method, exact. A prime over Q with a smooth point over Q is absolutely prime: the points with every
u_j = +-1 are tried first (most modes have one), then a birational projection
(interpret.projection_certificate), unless a generator in one variable, irreducible of degree 2 or
more, shows the mode splits. Otherwise primdec.lib's absPrimdecGTZ gives the
mode's absolute primes (an ideal in the variables and b, b's minimal polynomial m among its
generators, and the number of conjugates). For each root beta of m (in radicals: sympy.roots), the
conjugate is that ideal at b = beta, over the field Q(beta) (real) or Q(Re beta, Im beta, I)
(complex: mechrecon.algebra.field writes it over its real subfield); the exact real test of
templates/singular/_realtest.sing.j2 then says whether it has real points. Over an extension
field, when m's roots have no radical form, or past the time limit, the splitting is left
undecided (None), never guessed.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Callable, Optional

import sympy
from sympy.polys.rings import ring

from mechrecon.algebra.field import domain_with_elements, polynomial_text
from mechrecon.algebra.polytext import symbols_for, to_sympy
from mechrecon.algebra.pose_system import is_pose
from mechrecon.engines.records import records
from mechrecon.engines.singular.script import render
from mechrecon.errors import EngineError, EngineTimeout
from mechrecon.interpret.extension_splitting import absolute_extension_script, on_embedding
from mechrecon.interpret.extension_splitting import parse as parse_extension
from mechrecon.interpret.projection_certificate import absolutely_prime_by_projection
from mechrecon.interpret.projection_certificate import first_run as first_projection_run
from mechrecon.interpret.smooth_points import smooth_sign_point
from mechrecon.numeric.evaluator import sympy_polynomial

GENERATOR = "a"  # absPrimdecGTZ's name for b


@dataclass(frozen=True)
class RealSplit:
    """How the mode's prime over Q falls apart over C and over R."""

    conjugates: Optional[int]  # absolute components (1: irreducible over C); None when not computed
    real: Optional[int]  # how many of them have real points: the motion modes it holds
    minimal_polynomial: Optional[str]  # of b, when conjugates > 1
    reason: str  # how it was decided, or why not
    # the conjugates with real points, each (beta, its generators in the variables and b): the
    # real modes the mode holds, in this order (interpret.real_modes), when it splits
    parts: tuple = ()


def _modes_script(template: str, purpose: str, system, modes, **values) -> str:
    """A script of `template` run on each mode's generators."""
    return render(
        template, system, purpose=purpose, modes=[list(m.generators) for m in modes], **values
    )


def absolute_script(system, modes) -> str:
    return _modes_script("absolute", "absolute primes of the motion modes", system, modes)


def _root_of_a_univariate(system, mode) -> Optional[str]:
    """A generator of the mode in one variable, irreducible over Q of degree 2 or more, when there
    is one: then the mode is not absolutely prime. Each of its components over C lies in a
    hyperplane v = beta, beta a root of that generator; the Galois group permutes the components
    transitively and moves beta, so there are at least two. No certificate of primality is then
    sought (it cannot exist), only the absolute primes."""
    if not system.field.is_rational:
        return None
    table = symbols_for(list(system.variable_names))
    for text in mode.generators:
        expression = to_sympy(text, table)
        if len(expression.free_symbols) != 1:
            continue
        polynomial = sympy.Poly(expression, *expression.free_symbols, domain=sympy.QQ)
        if polynomial.degree() >= 2 and polynomial.is_irreducible:
            return text
    return None


def _linear(system, mode) -> bool:
    """Whether every generator of the mode has degree 1 in the variables."""
    table = symbols_for(list(system.variable_names))
    names = [table[n] for n in system.variable_names]
    return all(sympy.Poly(to_sympy(g, table), *names).total_degree() == 1 for g in mode.generators)


# Slices the rational-point search may try per mode (templates/singular/rational-point.sing.j2): a
# pose-space mode whose poses are a rational family has such a point within a few of them.
RATIONAL_SLICES = 60


def rational_point_script(system, modes) -> str:
    return _modes_script(
        "rational-point",
        "a smooth rational point on a motion mode",
        system,
        modes,
        budget=RATIONAL_SLICES,
    )


def _rational_pose(system, mode, run: Callable[..., str]) -> bool:
    """Whether the search of rational-point.sing.j2 finds a smooth point over Q on the mode: with
    the mode prime over Q, that proves it absolutely prime (interpret.smooth_points)."""
    try:
        output = run(rational_point_script(system, [mode]), "rational-point")
    except EngineTimeout:
        return False
    return any(words[:1] == ["point"] for words, _ in records(output))


def first_run(system, mode) -> Optional[tuple[str, str, Optional[float]]]:
    """(script, name, budget or None for the default) of the engine run real_split makes first on
    `mode`, or None when it decides without one: the analysis starts it while other stages run. The
    same script with the same budget gives the same answer, taken up by real_split's `run`."""
    if _linear(system, mode):
        return None
    if is_pose(system):
        return rational_point_script(system, [mode]), "rational-point", None
    if smooth_sign_point(mode, system):
        return None
    if _root_of_a_univariate(system, mode) is None:  # always None over an extension field
        return first_projection_run(system, mode)
    return absolute_script(system, [mode]), "absolute", None


def real_split(system, mode, run: Callable[..., str]) -> RealSplit:
    """The RealSplit of one mode. `run(script, name[, budget])` runs a Singular script and returns
    its output (the analysis's cached runner, with its time limit)."""
    if _linear(system, mode):
        # a linear space is irreducible over every field (pose space's modes often are)
        return RealSplit(1, 1, None, "absolutely prime: a linear space")
    if is_pose(system) and _rational_pose(system, mode, run):
        return RealSplit(
            1, 1, None, "absolutely prime: a smooth point with rational Study parameters"
        )
    if smooth_sign_point(mode, system):
        # a variety irreducible over the field with a smooth point over it is irreducible over C
        return RealSplit(1, 1, None, "absolutely prime: a smooth point with every u_j = +-1")
    if _root_of_a_univariate(system, mode) is None:
        certificate = absolutely_prime_by_projection(system, mode, run)
        if certificate is not None:
            return RealSplit(1, 1, None, certificate)
    if not system.field.is_rational:
        if not system.field.has_real_form:
            return RealSplit(None, None, None, "the field has no real form")
        output = run(absolute_extension_script(system, [mode]), "absolute-extension")
        return _split_extension(system, parse_extension(output), run)
    output = run(absolute_script(system, [mode]), "absolute")
    primes: list[tuple[int, list[str]]] = []
    done = False
    for words, payload in records(output):
        if words and words[0] == "absolute":
            primes.append((int(words[3]), list(payload)))
        elif words and words[0] == "done":
            done = True
    if not done or not primes:
        raise EngineError("Singular's absolute primes are incomplete (the script did not finish)")
    return _split(system, primes, run)


def _split_extension(system, primes, run) -> RealSplit:
    """As _split, for P' over Q (extension_splitting): only the conjugates over a's embedding."""
    degree = int(sympy.degree(sympy.sympify(system.field.minpoly.replace("^", "**"))))
    total = sum(count for count, _, _ in primes)
    if total % degree:
        raise EngineError("absolute primes not equally many over each embedding of a")
    conjugates = total // degree
    if conjugates == 1:
        return RealSplit(1, 1, None, "absolutely prime (absPrimdecGTZ, a as a variable)")
    if len(primes) != 1:
        return RealSplit(conjugates, None, None, "several absolute primes of one prime")
    ((_, generators, value),) = primes
    m, rest = _minimal_and_rest(generators)
    if m is None:
        return RealSplit(conjugates, None, None, "no minimal polynomial of b among the generators")
    roots = sympy.roots(m)
    if sum(roots.values()) != m.degree():
        return RealSplit(conjugates, None, _text(m), "b's roots have no radical form")
    ordered = sorted(roots, key=sympy.default_sort_key)
    own = [beta for beta in ordered if on_embedding(system.field, value, beta)]
    if len(own) != conjugates:
        raise EngineError("the conjugates over a's embedding are not as many as expected")
    how = "absPrimdecGTZ over Q with a as a variable"
    return _real_parts(system, conjugates, m, rest, own, run, how, ", over a's embedding")


def _minimal_and_rest(generators):
    """b's minimal polynomial (the generator in b alone of least degree) and the generators in the
    variables; the other generators in b alone vanish at every root of it."""
    b = sympy.Symbol(GENERATOR)
    alone, rest = [], []
    for g in generators:
        expr = sympy.sympify(g.replace("^", "**"))
        (alone if not (expr.free_symbols - {b}) else rest).append((g, expr))
    if not alone:
        return None, [g for g, _ in rest]
    m = min((sympy.Poly(e, b) for _, e in alone), key=lambda p: p.degree())
    return m, [g for g, _ in rest]


def _split(system, primes: Sequence[tuple[int, list[str]]], run) -> RealSplit:
    conjugates = sum(count for count, _ in primes)
    if conjugates == 1:
        return RealSplit(1, 1, None, "absolutely prime (absPrimdecGTZ)")
    if len(primes) != 1:
        return RealSplit(conjugates, None, None, "several absolute primes of one prime over Q")
    ((_, generators),) = primes
    b = sympy.Symbol(GENERATOR)
    minimal = [
        g for g in generators if not (sympy.sympify(g.replace("^", "**")).free_symbols - {b})
    ]
    if len(minimal) != 1:
        return RealSplit(conjugates, None, None, "no minimal polynomial of b among the generators")
    m = sympy.Poly(sympy.sympify(minimal[0].replace("^", "**")), b)
    roots = sympy.roots(m)
    if sum(roots.values()) != m.degree():
        return RealSplit(conjugates, None, _text(m), "b's roots have no radical form")
    rest = [g for g in generators if g != minimal[0]]
    ordered = sorted(roots, key=sympy.default_sort_key)
    return _real_parts(system, conjugates, m, rest, ordered, run, "absPrimdecGTZ")


def _real_parts(system, conjugates, m, rest, betas, run, how: str, where: str = "") -> RealSplit:
    """The RealSplit of `conjugates` absolute components over Q(b), m(b) = 0: the conjugates at the
    roots `betas` of m, with generators `rest`, that have real points (the exact real test)."""
    names = list(system.variable_names)
    parts = tuple(
        (beta, tuple(rest)) for beta in betas if _has_real_points(system, rest, names, beta, run)
    )
    text = _text(m)
    reason = (
        f"{how}: {conjugates} conjugate components over Q(b), {text} = 0{where}; the exact real "
        f"test of each: {len(parts)} with real points"
    )
    return RealSplit(conjugates, len(parts), text, reason, parts)


def _text(m: sympy.Poly) -> str:
    """b's minimal polynomial, written in b."""
    return str(m.as_expr().subs(m.gen, sympy.Symbol("b"))).replace("**", "^")


def constants_of(beta) -> list:
    """What Q(beta) is generated by, for domain_for: beta, or its real and imaginary parts and I."""
    beta = sympy.nsimplify(beta) if beta.is_Float else beta
    return [beta] if beta.is_real else [sympy.re(beta), sympy.im(beta), sympy.I]


def conjugate_field(betas) -> tuple:
    """One field that holds every beta (its sympy domain and Field), and each beta in it: built
    once from the betas' constants, each beta its constants' images (re + I * im)."""
    constants = [constants_of(beta) for beta in betas]
    domain, field, elements = domain_with_elements([c for cs in constants for c in cs])
    values, k = [], 0
    for cs in constants:
        part = elements[k : k + len(cs)]
        values.append(part[0] if len(cs) == 1 else part[0] + part[2] * part[1])
        k += len(cs)
    return domain, field, values


def conjugate_texts(generators, names, value, domain) -> list[str]:
    """The generators (in the variables and b) at b = beta, as Singular text over `domain` (a field
    that holds beta; `value` is beta in it)."""
    R, *_ = ring(",".join(names), domain)
    texts = []
    for text in generators:
        poly = R.zero
        for monomial, coefficient in sympy_polynomial(text, names + [GENERATOR]).items():
            c = domain.from_sympy(sympy.sympify(coefficient)) * value ** monomial[-1]
            poly += R({monomial[:-1]: c})
        texts.append(polynomial_text(poly, names, domain))
    return texts


def _has_real_points(system, generators, names, beta, run) -> bool:
    domain, field, (value,) = conjugate_field([beta])
    if not field.has_real_form:
        raise EngineError("a conjugate's field has no real form")
    texts = conjugate_texts(generators, names, value, domain)
    conjugate = dataclasses.replace(system, field=field)
    script = render(
        "realtest", conjugate, purpose="real points of a conjugate component", primes=[texts]
    )
    for words, _ in records(run(script, "realtest-conjugate")):
        if words and words[0] == "real":
            return int(words[1]) > 0
    raise EngineError("the real test of a conjugate component printed no count")

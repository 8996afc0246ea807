"""An exact certificate that a mode is absolutely prime, from a birational projection onto a
hypersurface (templates/singular/absolute-projection.sing.j2 does the algebra).

P is prime over the field k, of dimension d. Let pi project V(P) onto d + 1 of its variables. A
Groebner basis of P, lexicographic with those variables last, that holds for each other variable v
an element D_v v + (terms in later variables), and a single element h in the d + 1 variables,
shows: the image of V(P) is dense in V(h) (h irreducible over k: checked by factoring), and on the
open set where no D_v vanishes the basis solves for each v in turn, an inverse of pi. So V(P) and
V(h) are birational over k, and their components over C correspond. A smooth point of V(h) with
coordinates in k is fixed by Gal(kbar/k), which permutes those components transitively: on one of
them, it is on all, and a point on two components is singular. So such a point proves V(h), and
with it V(P), irreducible over C. The projection is tried onto the variables of P's generators in
exactly d + 1 variables first, then onto every other set of d + 1 variables in order, each try
within ATTEMPT seconds; at most ATTEMPTS of them, and none after TIMEOUTS tries ran out of time
(counts, not a total time, so that the same engine answers give the same tries on any machine).
"""

from __future__ import annotations

import itertools
import re
from collections.abc import Callable, Sequence
from typing import Optional

from mechrecon.engines.records import records
from mechrecon.engines.singular.script import render
from mechrecon.errors import EngineTimeout

ATTEMPT = 2.0  # seconds for one projection's Groebner basis and point search
ATTEMPTS = 24  # projections tried at most
TIMEOUTS = 3  # tries that may run out of time before the others are given up
_NAME = re.compile(r"[A-Za-z_][A-Za-z_0-9]*")


def candidate_projections(generators, names, dimension: int) -> list[tuple[str, ...]]:
    """The variable sets of the generators in exactly dimension + 1 of the variables `names` (in
    the generators' order), then every other set of dimension + 1 of them; each in the order of
    `names`, none twice."""
    known = set(names)
    found: list[tuple[str, ...]] = []
    for text in generators:
        used = {w for w in _NAME.findall(text) if w in known}
        if len(used) == dimension + 1:
            ordered = tuple(n for n in names if n in used)
            if ordered not in found:
                found.append(ordered)
    rest = itertools.combinations(names, dimension + 1)
    return found + [c for c in rest if c not in found]


def projection_script(system, mode, projections: Sequence[tuple[str, ...]]) -> str:
    """The script that tries `projections` in turn, until one certifies."""
    names = list(system.ordered_names)
    orders = [
        [n for n in names if n not in projection] + list(projection) for projection in projections
    ]
    return render(
        "absolute-projection",
        system,
        purpose="absolute primality of a motion mode through a birational projection",
        generators=list(mode.generators),
        projection_orders=orders,
        dimension=mode.dimension,
    )


def _certificate(
    projections: Sequence[tuple[str, ...]], output: str, names: Sequence[str]
) -> Optional[str]:
    """The description of the first try in `output` that certifies, or None; its projection's
    variables in the order of `names` (the joints')."""
    tries: list[dict[str, str]] = []
    for words, payload in records(output):
        if words and words[0] == "try":
            tries.append({})
        elif tries and words and words[0] in ("birational", "irreducible"):
            tries[-1][words[0]] = words[1]
        elif tries and words and words[0] == "point":
            tries[-1]["point"] = ", ".join(f"{line} = 0" for line in payload)
    for projection, flags in zip(projections, tries):
        if (
            flags.get("birational") == "1"
            and flags.get("irreducible") == "1"
            and flags.get("point")
        ):
            shown = ", ".join(n for n in names if n in projection)
            return (
                f"absolutely prime: birational onto an irreducible hypersurface in "
                f"({shown}) with a smooth point over the field ({flags['point']})"
            )
    return None


def _projections(system, mode) -> list[tuple[str, ...]]:
    names = list(system.ordered_names)
    return candidate_projections(mode.generators, names, mode.dimension)[:ATTEMPTS]


def first_run(system, mode) -> tuple[str, str, float]:
    """(script, name, budget) of the run absolutely_prime_by_projection makes first."""
    return (
        projection_script(system, mode, _projections(system, mode)),
        "absolute-projection",
        ATTEMPT,
    )


def absolutely_prime_by_projection(system, mode, run: Callable[..., str]) -> Optional[str]:
    """The certificate's one-line description when one of the candidate projections gives it, else
    None (then the mode is decided another way). `run(script, name, budget)` runs a script.
    The tries follow the ring's order (the canonical presentation's), not the joints' numbers, so
    that every presentation of a linkage tries the same projections in the same order."""
    projections = _projections(system, mode)
    try:
        output = run(projection_script(system, mode, projections), "absolute-projection", ATTEMPT)
    except EngineTimeout:
        return _one_by_one(system, mode, projections, run)
    return _certificate(projections, output, system.variable_names)


def _one_by_one(system, mode, projections, run: Callable[..., str]) -> Optional[str]:
    """Each try alone, within ATTEMPT seconds of its own; none after TIMEOUTS ran out of time."""
    timeouts = 0
    for projection in projections:
        try:
            output = run(
                projection_script(system, mode, [projection]), "absolute-projection", ATTEMPT
            )
        except EngineTimeout:
            timeouts += 1  # this projection's basis is dear: the next one, or absPrimdecGTZ
            if timeouts == TIMEOUTS:
                return None
            continue
        certificate = _certificate([projection], output, system.variable_names)
        if certificate is not None:
            return certificate
    return None

"""Circuits of a motion mode: the connected components of its real configuration set.

A mode is a prime component of the closure ideal in u_j = exp(I theta_j) (R joints) and d_j (P joints).
Its real configurations are the real solutions of its *real form* R: each generator written with
u_j = x_j + I y_j and split into real and imaginary parts, plus x_j^2 + y_j^2 = 1. The variables R
determines (x2 = 1, x3 = x5, x1 = 1 - y5^2 (x6 + 1), ...) are substituted away (Singular's elimpart, an
isomorphism): for a 1-DOF mode the real set is a curve C in the remaining *free* coordinates z.

Method for a curve (templates/singular/circuits-curve.sing.j2 and _torus_critical.sing.j2 do the exact
part):

1. Critical points, exactly. A set Z is computed that is finite (checked) and holds every singular point
   of C and every critical point of a function f on C; f is drawn with a fixed seed. Over Q and Q(I), Z
   is found on the complex curve P of the mode, in the u_j and d_j (fewer unknowns and lower degrees
   than the real form has), since on the torus |u_j| = 1 the function f = sum c_j x_j is the rational
   function G = sum c_j (u_j + 1/u_j)/2, and at a real point of P the real tangent spans the complex
   one: f is critical on C exactly where G is critical on P.
   a. The plane projection (modes without prismatic joints): a pair (u_a, u_b) of variables, those of
      a two-variable generator first, then every other pair (a two-variable generator often relates its
      pair by a Moebius map, so that the projection onto it is not birational, while two unrelated
      variables are), and a Groebner basis of P lexicographic in the other variables that holds
      g(u_a, u_b) and, for each other v, D_v(u_a, u_b) v + (terms in lower variables): P is then
      birational to the plane curve g = 0 off the points where some D_v vanishes. With
      f = c_a x_a + c_b x_b, Z = P + (G_a g_b - G_b g_a) * prod D_v (cleared of denominators).
   b. Else the maximal minors of [Jacobian of P * diag(u_j); u_j dG/du_j] in the variables P's linear
      substitutions leave (f: the free x_j, plus a positive quadratic in the free d_j, so that f is
      proper on C).
   c. Else (and over Q(a)) Z = C + the maximal minors of [Jacobian of C; grad f] in the real form itself,
      with f linear in the free x_j, y_j plus the quadratic in the free d_j.
   In a and b, Z is made radical (Seidenberg: the squarefree eliminant of each variable) and only then
   split into its real form, whose points are the points of Z on the torus. Z comes back in shape form
   {p(t), z_i - q_i(t)} with t a random linear form over Q, so its real points are exactly the real
   roots of p: isolated exactly (sympy), refined to WORKING_DIGITS digits (mpmath), mapped through the
   q_i (mechrecon.numeric.shape_form).
2. Nodes. A real point of Z is a singular point of C when the (n-1)-th singular value of the Jacobian of
   C there (WORKING_DIGITS digits) is below SINGULAR_TOLERANCE times the largest; at a smooth point it is
   a non-zero algebraic number, far above. The nodes are the real singular points and the given
   `points` (each first projected onto C; one within MERGE_TOLERANCE of a node is that node).
3. Levels. The real critical values and the values of f at the given points cut the line into
   intervals; a rational level is taken strictly inside each (and one below and one above all of them
   when f is unbounded, i.e. with free d_j). Every piece of C minus the nodes meets a level (f is not
   constant on it, and its extreme values are cut values). The points of C on each level are solved
   exactly-then-numerically as in 1 (second Singular run): the *samples*.
4. Connection. From each sample C is followed both ways by arclength continuation (numeric.continuation:
   tangent predictor, Gauss-Newton corrector on all generators of C plus the hyperplane normal to the
   tangent, step halved unless the corrector contracts (first correction <= half the step, each next
   one <= half the last) and the tangent turns by at most MAX_TURN; steps shrink geometrically near
   nodes). A path ends where
   it crosses a level (its point there must be within MATCH_TOLERANCE of a sample of that level), where
   it comes within the node radius (NODE_RADIUS, or less when nodes and samples are closer) of a node,
   or at infinity (beyond the outer levels of an unbounded curve, which are monotone arcs). Each end of
   each sample must be reached exactly once; otherwise (a jump between branches) the continuation is
   rerun with steps 4 and 16 times smaller, then CircuitError (CircuitTimeout when the time budget
   runs out first).
5. Disjoint sets (union-find) over samples and nodes give the circuits (an isolated real singular point
   is a circuit by itself); union along sample-to-sample paths only gives the *branches*: the pieces
   left once the nodes (singular points and given points) are removed.

Finitely many real points (a 0-DOF mode, or a curve whose real form is finite): each is a circuit; they
are the branches of a rigid mode, while on a curve they are isolated singular points (0 branches).

Numbering: circuits holding given points come first, in the order of the points; the others follow by
their lexicographically smallest sample (joint angles in (-pi, pi]). The counts do not depend on the
seed; it only fixes f, the separating forms and hence which samples are reported.
"""

from __future__ import annotations

import math
import time
from collections.abc import Sequence
from dataclasses import dataclass
from fractions import Fraction
from typing import Optional

import mpmath

from mechrecon.engines import (
    run as engine_run,  # looked up at each run: tests may stand in a recording
)
from mechrecon.engines.records import records
from mechrecon.engines.singular.script import render
from mechrecon.errors import CircuitError, CircuitTimeout, EngineError, EngineTimeout
from mechrecon.interpret.lattice_circuits import lattice_circuits
from mechrecon.interpret.polygon_circuits import polygon_circuits
from mechrecon.numeric.continuation import (
    OutOfTime,
    StepControl,
    TrackingFailure,
    least_squares_tangent,
    track,
)
from mechrecon.numeric.disjoint_sets import DisjointSets
from mechrecon.numeric.evaluator import compile_polynomials, parse_polynomial
from mechrecon.numeric.newton import gauss_newton
from mechrecon.numeric.shape_form import real_points, shape_form
from mechrecon.numeric.vectors import distance, dot, norm, segment_distance, unit

# Seconds the critical points from the complex curve may take before those from the real curve
# are computed instead (the symmetric Bricards need them; a Sarrus 6R stalls there).
TORUS_ATTEMPT = 8.0
GENERATOR = "a"  # the real coordinate of the field's generator, over Q(a) with a real
WORKING_DIGITS = 60  # exact points are evaluated at this precision
SINGULAR_TOLERANCE = 1e-25  # sigma_(n-1)(J) / sigma_1(J) below this: a singular point of the curve
MERGE_TOLERANCE = (
    1e-4  # a given point this close to a node (all real coordinates x_j, y_j, d_j) is that node
)
ON_MODE_TOLERANCE = (
    1e-3  # a given point must be this close to the real curve (all real coordinates)
)
POINT_TOLERANCE = (
    1e-4  # a given point must be this close to one of the real points of a finite mode
)
NEWTON_TOLERANCE = 1e-12  # corrector convergence (relative step size)
MATCH_TOLERANCE = 1e-7  # a path's point on a level must be this close to a sample of that level
NODE_RADIUS = 1e-4  # a path ends at a node when it comes this close (or closer, see _node_radius)
MAX_STEP = 0.05  # arclength continuation: largest step (free coordinates are O(1))
MAX_TURN = 0.15  # largest angle (radians) between consecutive tangents
MAX_STEPS = 200000
STEP_GROWTH = 1.6  # an accepted step h allows min(STEP_GROWTH h, MAX_STEP) next
MIN_STEP = 1e-13  # a halved step below this is a tracking failure
SEED = 20170501


@dataclass(frozen=True)
class CircuitReport:
    count: int  # number of connected components of the real set
    samples: tuple  # one configuration per circuit: {joint index: angle (rad, R) or d (P)}
    point_circuits: tuple  # for each given point, the 1-based circuit it lies on
    branches: (
        int  # pieces of the real set once the given points and the singular points are removed
    )
    method: str  # one line: how it was computed, with tolerances
    # the curve's real singular points, as joint values (as samples); none off a curve
    singular: tuple = ()


# --- the curve ------------------------------------------------------------------------------------------


class _Curve:
    """The real curve in the free coordinates: generators, f, and evaluation in floats and mpmath."""

    def __init__(self, free, generators, function, coordinates, real_vars):
        self.free = list(free)
        self.n = len(self.free)
        self.generators = [_unit_scaled(parse_polynomial(g, self.free)) for g in generators]
        self.function = parse_polynomial(function, self.free)
        self.m = len(self.generators)
        self.compiled = compile_polynomials(self.generators + [self.function], self.n)
        self.floats = self.compiled.bind([float(c) for c in self.compiled.coefficients])
        self.real_vars = list(real_vars)
        self.coordinates = [
            parse_polynomial(c, self.free) if c.strip() != "0" else {} for c in coordinates
        ]
        compiled = compile_polynomials(self.coordinates, self.n)
        self.coordinate_values = compiled.bind([float(c) for c in compiled.coefficients]).values

    def evaluate(self, z):
        values, jac = self.floats.values_and_jacobian(z)
        return values[:-1], jac[:-1], values[-1], jac[-1]

    def evaluate_mp(self, z):
        coeffs = [mpmath.mpf(c.numerator) / c.denominator for c in self.compiled.coefficients]
        values, jac = self.compiled.bind(coeffs).values_and_jacobian(z)
        return values[:-1], jac[:-1], values[-1], jac[-1]

    def f(self, z) -> float:
        return self.evaluate(z)[2]

    def full(self, z) -> list[float]:
        """All real coordinates (x_j, y_j, d_j) from the free ones."""
        return [float(v) for v in self.coordinate_values(z)]

    # -- Newton's method --
    def tangent(self, z, previous=None):
        _, jac, _, grad = self.evaluate(z)
        guide = (
            previous
            if previous is not None
            else unit([g + 0.1 * (i + 1) for i, g in enumerate(grad)])
        )
        return least_squares_tangent(jac, guide, previous)

    def correct(self, z0, normal, offset, level=None, first_limit=None):
        """Gauss-Newton on the generators plus one more equation: normal . z = offset, or f = level.
        Returns the point or None when it does not contract."""

        def linearise(z):
            values, jac, fval, grad = self.evaluate(z)
            if level is None:
                return jac + [normal], [-v for v in values] + [offset - dot(normal, z)]
            return jac + [grad], [-v for v in values] + [level - fval]

        return gauss_newton(linearise, z0, NEWTON_TOLERANCE, first_limit=first_limit)

    def project(self, z0):
        """The point of the curve near z0 (Gauss-Newton with the tangent hyperplane through the iterate)."""

        def linearise(z):
            t, _ = self.tangent(z)
            if t is None:
                return None
            values, jac, _, _ = self.evaluate(z)
            return jac + [t], [-v for v in values] + [0.0]

        return gauss_newton(
            linearise,
            z0,
            NEWTON_TOLERANCE,
            iterations=60,
            contracting=False,
            fallback=lambda z: norm(self.evaluate(z)[0]) < 1e-10,
        )

    def is_singular(self, z_mp) -> bool:
        """Is the real point (mpmath coordinates) a singular point of the curve?"""
        with mpmath.workdps(WORKING_DIGITS):
            _, jac, _, _ = self.evaluate_mp(z_mp)
            if self.n < 2:
                return False
            sv = mpmath.svd_r(mpmath.matrix(jac), compute_uv=False)
            values = sorted((abs(v) for v in sv), reverse=True)
            if not values or values[0] == 0:
                return True
            if len(values) < self.n - 1:
                return True
            return values[self.n - 2] < SINGULAR_TOLERANCE * values[0]


def _unit_scaled(polynomial: dict) -> dict:
    """The polynomial divided by its largest coefficient (in absolute value): Gröbner bases carry
    integers of very different sizes from one generator to the next, and Newton's least squares
    weighs each generator by its scale."""
    largest = max((abs(c) for c in polynomial.values()), default=Fraction(1))
    return {k: c / largest for k, c in polynomial.items()}


# --- exact points ---------------------------------------------------------------------------------------


def _shape_points(lines: list[str], names: Sequence[str]) -> list[list[mpmath.mpf]]:
    """The real points of a shape form {p(t), z_i - q_i(t)} (printed lexicographic basis), in the order
    of `names`, to WORKING_DIGITS digits."""
    all_names = list(names) + ["mechrecon_t"]
    form = shape_form([parse_polynomial(line, all_names) for line in lines], len(names))
    return real_points(form, WORKING_DIGITS)


# --- Singular runs --------------------------------------------------------------------------------------


def _real_variables(system) -> tuple[list[str], list[int]]:
    """The real coordinates (x_u, y_u for each R joint, d for each P joint, and a: the generator
    of Q(a) with a real, or the real b of Q(b, I)) and which of them are unbounded (the d)."""
    names, flags = [], []
    for v in system.variables:
        if v.kind == "R":
            names += [f"x_{v.name}", f"y_{v.name}"]
            flags += [0, 0]
        else:
            names.append(v.name)
            flags.append(1)
    if system.field.has_real_variable:
        names.append(GENERATOR)
        flags.append(0)
    return names, flags


def _on_embedding(system, names: Sequence[str], full: Sequence) -> bool:
    """With a real variable a (Field.has_real_variable), the real form holds a copy of the mode for
    each real root of a's minimal polynomial (a is constant on each copy): keep the points of the
    copy where a is the field's real generator, the one root in its isolating interval."""
    if not system.field.has_real_variable:
        return True
    low, high = system.field.interval
    value = full[list(names).index(GENERATOR)]
    return float(low) < float(value) < float(high)


def _script(system, stage: str, seed: int, **values) -> str:
    names, flags = _real_variables(system)
    return render(
        f"circuits-{stage}",
        system,
        purpose=f"circuits of a mode ({stage})",
        stage=stage,
        real_vars=names,
        prismatic_flags=flags,
        libraries=["elim.lib", "presolve.lib"],
        seed=seed,
        generators=values.pop("generators", []),
        **values,
    )


def _run(profile, script: str, deadline: float, name: str) -> str:
    """`profile` is Singular's engines.base.Profile, or a function (script, timeout, name) -> output
    (the analysis passes one that goes through its cache)."""
    remaining = deadline - time.monotonic()
    if remaining <= 0:
        raise CircuitTimeout("circuits: the computation ran out of time (raise --timeout)")
    try:
        if callable(profile):
            return profile(script, remaining, name)
        return engine_run.run_script(profile, script, timeout=remaining, name=name).output
    except EngineTimeout as error:  # the circuits' own time budget, not a broken engine
        raise CircuitTimeout(f"circuits: {error}") from error


# --- the report -----------------------------------------------------------------------------------------


def _joint_values(system, full: Sequence[float]) -> dict[int, float]:
    names, _ = _real_variables(system)
    value = dict(zip(names, full))
    result = {}
    for v in system.variables:
        if v.kind == "R":
            angle = math.atan2(value[f"y_{v.name}"], value[f"x_{v.name}"])
            result[v.joint] = (
                math.pi if angle <= -math.pi + 1e-12 else angle
            ) + 0.0  # (-pi, pi], no -0.0
        else:
            result[v.joint] = value[v.name] + 0.0
    return result


def _point_real_coordinates(system, point) -> dict[str, float]:
    coords = {}
    for v in system.variables:
        if v.name not in point:
            raise ValueError(f"a given point has no value for {v.name}")
        value = complex(point[v.name])
        if v.kind == "R":
            coords[f"x_{v.name}"], coords[f"y_{v.name}"] = value.real, value.imag
        else:
            coords[v.name] = value.real
    if system.field.has_real_variable:
        coords[GENERATOR] = float(system.field.real_value(30))
    return coords


def _sort_key(values: dict[int, float]):
    return tuple(round(values[k], 9) for k in sorted(values))


def curve_script(component, system, seed: int = SEED, torus: bool = True) -> str:
    """The first Singular script `circuits` runs for a mode (its real form and critical points): it
    depends on the mode alone, so a caller may run it ahead (mechrecon.pipeline.analysis does, alongside the
    transitions). NotImplementedError where circuits are not computed. `torus`: the critical points
    from the complex curve first (plane projection, then the torus); False: from the real curve."""
    if component.dimension >= 2:
        raise NotImplementedError("circuits are computed for modes of DOF 0 and 1 only")
    if not system.field.has_real_form:
        raise NotImplementedError("circuits need coefficients in Q, Q(I) or Q(a) with a real")
    return _script(system, "curve", seed, generators=list(component.generators), torus=torus)


def circuits(
    component,
    system,
    profile,
    points=(),
    timeout: float = 600.0,
    seed: int = SEED,
    mechanism=None,
) -> CircuitReport:
    """The circuits (connected components of the real set) of a mode; see the module docstring.

    `points`: configurations on the mode ({variable name: complex value}, u_j for R joints, d_j for P
    joints), e.g. transition configurations; each is assigned to its circuit. `seed` fixes the random
    choices (f, the separating forms); the result does not depend on it. A mode of DOF 2 or more
    gets its circuits when it is binomial (mechrecon.interpret.lattice_circuits) or, given the
    `mechanism`, a planar polygon with generic lengths (mechrecon.interpret.polygon_circuits)."""
    deadline = time.monotonic() + timeout
    points = list(points)
    if component.dimension >= 2:
        return _of_dof_two_or_more(component, system, points, mechanism)
    try:  # the complex curve is far quicker on most modes, and stalls on a few
        first = min(deadline, time.monotonic() + TORUS_ATTEMPT)
        output = _run(profile, curve_script(component, system, seed), first, "circuits-curve")
    except CircuitTimeout:
        script = curve_script(component, system, seed, torus=False)
        output = _run(profile, script, deadline, "circuits-curve-real")
    parsed = records(output)
    realdim = None
    for words, _ in parsed:
        if words and words[0] == "realdim":
            realdim = int(words[1])
    if realdim is None:
        raise EngineError("Singular output lacks the circuits markers")
    if realdim >= 2:
        raise NotImplementedError("the real form of this mode has dimension 2 or more")
    if realdim < 0:
        if points:
            raise ValueError("a given point lies on a mode without real points")
        return CircuitReport(
            0, (), (), 0, "no real points: the real form of the mode is empty (exact)"
        )
    if realdim == 0:
        return _finite(system, parsed, points, component.dimension)
    return _curve(system, profile, parsed, points, deadline, seed)


def _of_dof_two_or_more(component, system, points, mechanism) -> CircuitReport:
    """A smooth real set of dimension 2 or more: removing points leaves it connected, so its
    branches are its circuits."""
    found = lattice_circuits(component.generators, system.variables, system.field.value(30), points)
    if found is None and mechanism is not None:
        found = polygon_circuits(mechanism, component, system, points)
    if found is None:
        raise NotImplementedError(
            "circuits of a mode of DOF 2 or more are computed only when its generators are "
            "binomials (locked joints, relations between joint angles) or it is a planar polygon "
            "with generic lengths"
        )
    return CircuitReport(
        found.count, found.samples, found.point_circuits, found.count, found.method
    )


def _record(parsed, kind: str, label: Optional[str] = None):
    for words, payload in parsed:
        if words and words[0] == kind and (label is None or (len(words) > 1 and words[1] == label)):
            return words, payload
    raise EngineError(f"Singular output lacks the record '{kind} {label or ''}'")


def _finite(system, parsed, points, dimension: int) -> CircuitReport:
    """Finitely many real points: each is a circuit. They are branches of a rigid (0-DOF) mode; on a curve
    they are isolated singular points, which the branch count removes."""
    names, _ = _real_variables(system)
    words, payload = _record(parsed, "points", "real")
    found = _shape_points(payload, names) if int(words[2]) > 0 else []
    configs = [[float(c) for c in p] for p in found if _on_embedding(system, names, p)]
    configs.sort(key=lambda full: _sort_key(_joint_values(system, full)))
    assignment = []
    for point in points:
        coords = _point_real_coordinates(system, point)
        vector = [coords[n] for n in names]
        distances = [distance(vector, c) for c in configs]
        if not distances or min(distances) > POINT_TOLERANCE:
            raise ValueError("a given point is not one of the real configurations of the mode")
        assignment.append(distances.index(min(distances)) + 1)
    samples = tuple(_joint_values(system, c) for c in configs)
    method = (
        f"finitely many real points: the real solutions of the real form (x_j^2 + y_j^2 = 1), "
        f"shape form in Singular, real roots isolated exactly (sympy), given points matched within "
        f"{POINT_TOLERANCE:g}"
    )
    branches = len(configs) if dimension == 0 else 0
    return CircuitReport(len(configs), samples, tuple(assignment), branches, method)


def _rational_between(low, high) -> Fraction:
    """A simple rational strictly between two reals (low < high)."""
    mid = Fraction(mpmath.nstr((low + high) / 2, 40))
    margin = (high - low) / 4
    denominator = 1
    while True:
        candidate = mid.limit_denominator(denominator)
        value = mpmath.mpf(candidate.numerator) / candidate.denominator
        if low + margin <= value <= high - margin:
            return candidate
        denominator *= 10


def _curve(system, profile, parsed, points, deadline, seed) -> CircuitReport:
    names, unbounded_flags = _real_variables(system)
    free = _record(parsed, "free")[1]
    curve = _Curve(
        free,
        _record(parsed, "curve")[1],
        _record(parsed, "function")[1][0],
        _record(parsed, "coordinates")[1],
        names,
    )
    prismatic = {n for n, flag in zip(names, unbounded_flags) if flag}
    unbounded = any(v in prismatic for v in free)
    words, payload = _record(parsed, "points", "critical")
    critical = _shape_points(payload, curve.free) if int(words[2]) > 0 else []
    critical = [
        p for p in critical if _on_embedding(system, names, curve.full([float(c) for c in p]))
    ]

    with mpmath.workdps(WORKING_DIGITS):
        critical_values = [curve.evaluate_mp(p)[2] for p in critical]
        singular = [p for p in critical if curve.is_singular(p)]
    singular_float = [[float(c) for c in p] for p in singular]

    # given points -> nodes (merged with a singular point when close to it)
    nodes = list(singular_float)
    point_node = []
    given_values = []
    for number, point in enumerate(points, start=1):
        coords = _point_real_coordinates(system, point)
        given_full = [coords[n] for n in names]
        z0 = [coords[n] for n in curve.free]
        close = [
            k for k, s in enumerate(nodes) if distance(curve.full(s), given_full) < MERGE_TOLERANCE
        ]
        if close:
            point_node.append(close[0])
            continue
        z = curve.project(z0)
        if z is None or distance(curve.full(z), given_full) > ON_MODE_TOLERANCE:
            raise ValueError(f"given point {number} does not lie on the real set of the mode")
        close = [k for k, s in enumerate(nodes) if distance(s, z) < MERGE_TOLERANCE]
        if close:
            point_node.append(close[0])
            continue
        nodes.append(z)
        point_node.append(len(nodes) - 1)
        given_values.append(mpmath.mpf(curve.f(z)))

    # levels between the cut values (and beyond them when f is unbounded on the curve)
    with mpmath.workdps(WORKING_DIGITS):
        cuts = sorted(critical_values + given_values)
        distinct = []
        for v in cuts:
            if not distinct or v - distinct[-1] > mpmath.mpf(10) ** -12 * (1 + abs(v)):
                distinct.append(v)
        levels: list[Fraction] = []
        if unbounded:
            levels.append(Fraction(int(mpmath.floor(distinct[0])) - 1) if distinct else Fraction(0))
        for low, high in zip(distinct, distinct[1:]):
            levels.append(_rational_between(low, high))
        if unbounded and distinct:
            levels.append(Fraction(int(mpmath.ceil(distinct[-1])) + 1))

    samples: list[list[float]] = []
    sample_level: list[int] = []
    if levels:
        script = _script(
            system,
            "fibres",
            seed,
            free=curve.free,
            curve=_record(parsed, "curve")[1],
            function=_record(parsed, "function")[1][0],
            levels=[(level.numerator, level.denominator) for level in levels],
        )
        fibres = records(_run(profile, script, deadline, "circuits-fibres"))
        for k, level in enumerate(levels):
            words, payload = _record(fibres, "points", f"level{k + 1}")
            found = _shape_points(payload, curve.free) if int(words[2]) > 0 else []
            for p in found:
                point = [float(c) for c in p]
                if not _on_embedding(system, names, curve.full(point)):
                    continue
                z = curve.correct(point, None, None, level=float(level))
                samples.append(z if z is not None else point)
                sample_level.append(k)

    last_error = None
    for scale in (1.0, 0.25, 0.0625):
        try:
            edges = _connect(
                curve,
                samples,
                sample_level,
                [float(v) for v in levels],
                nodes,
                unbounded,
                MAX_STEP * scale,
                deadline,
            )
            break
        except TrackingFailure as err:
            last_error = err
    else:
        raise CircuitError(f"circuits: the numerical continuation failed ({last_error})")

    # disjoint sets: samples 0..S-1, nodes S..S+N-1
    count_s = len(samples)
    sets = DisjointSets(range(count_s + len(nodes)))
    find = sets.find
    for a, b in edges:
        if b[0] == "sample":
            sets.union(a, b[1])
    branch_roots = {find(i) for i in range(count_s)}
    branches = len(branch_roots)
    for a, b in edges:
        if b[0] == "node":
            sets.union(a, count_s + b[1])

    classes = sets.classes()
    configurations = [
        curve.full(samples[x]) if x < count_s else curve.full(nodes[x - count_s])
        for x in range(count_s + len(nodes))
    ]
    values = [_joint_values(system, c) for c in configurations]
    # Numbering: circuits holding given points first, in the order of the points; then the others by
    # their lexicographically smallest sample configuration.
    first_point = {}
    for number, k in enumerate(point_node):
        first_point.setdefault(find(count_s + k), number)
    keyed = []
    for root, members in classes.items():
        best = min(members, key=lambda x: _sort_key(values[x]))
        keyed.append(
            ((first_point.get(root, len(point_node)), _sort_key(values[best])), root, best)
        )
    keyed.sort()
    circuit_of = {root: i + 1 for i, (_, root, _) in enumerate(keyed)}
    report_samples = tuple(values[best] for _, _, best in keyed)
    assignment = tuple(circuit_of[find(count_s + k)] for k in point_node)
    method = (
        f"f = {_record(parsed, 'function')[1][0]} on the real curve in ({', '.join(curve.free)}); "
        f"exact critical points ({_critical_method(parsed)}; Singular, shape form, real roots "
        f"isolated exactly by sympy, "
        f"{WORKING_DIGITS} digits; singular if sigma_min(J) < {SINGULAR_TOLERANCE:g} sigma_max); "
        f"{len(critical)} real critical points, {len(singular)} singular, {len(levels)} levels, "
        f"{count_s} samples; arclength continuation (Newton tolerance {NEWTON_TOLERANCE:g}, "
        f"level match {MATCH_TOLERANCE:g}, node radius <= {NODE_RADIUS:g}, merge {MERGE_TOLERANCE:g})"
    )
    singular_values = tuple(_joint_values(system, curve.full(s)) for s in singular_float)
    return CircuitReport(len(keyed), report_samples, assignment, branches, method, singular_values)


def _critical_method(parsed) -> str:
    """How the curve script found the critical points (its "critical" record; the script over Q(a)
    with a real prints none: the real curve itself)."""
    words = next((w for w, _ in parsed if w and w[0] == "critical"), ["critical", "real"])
    if words[1] == "plane":
        return (
            f"on the complex curve, through its birational projection to ({words[2]}, {words[3]})"
        )
    if words[1] == "torus":
        return "on the complex curve"
    return "on the real curve"


def _node_radius(nodes, samples) -> float:
    radius = NODE_RADIUS
    for i, a in enumerate(nodes):
        for b in nodes[i + 1 :]:
            radius = min(radius, 0.25 * distance(a, b))
        for s in samples:
            radius = min(radius, 0.5 * distance(a, s))
    return radius


def _connect(
    curve, samples, sample_level, levels, nodes, unbounded, max_step, deadline=float("inf")
):
    """Follow the curve from every unused end of every sample; returns edges (sample, target) with
    target ("sample", index) or ("node", index) or ("infinity",)."""
    radius = _node_radius(nodes, samples)
    by_level: dict[int, list[int]] = {}
    for i, k in enumerate(sample_level):
        by_level.setdefault(k, []).append(i)
    walk = _Walk(curve, levels, samples, by_level, nodes, radius)
    used = set()
    edges = []
    top, bottom = len(levels) - 1, 0
    for i in range(len(samples)):
        for direction in (1, -1):
            if (i, direction) in used:
                continue
            used.add((i, direction))
            if unbounded and (
                (direction == 1 and sample_level[i] == top)
                or (direction == -1 and sample_level[i] == bottom)
            ):
                edges.append((i, ("infinity",)))
                continue
            target = walk.follow(samples[i], sample_level[i], direction, max_step, deadline)
            if target[0] == "sample":
                end = (target[1], target[2])
                if end in used:
                    raise TrackingFailure(
                        f"a path from sample {i} reached a used end of sample {target[1]}"
                    )
                used.add(end)
                edges.append((i, ("sample", target[1])))
            else:
                edges.append((i, target))
    return edges


class _Walk:
    """The paths of `_connect`: each from a sample in one direction (`follow`), where it may step and
    where it ends."""

    def __init__(self, curve, levels, samples, by_level, nodes, radius):
        self.curve, self.levels = curve, levels
        self.samples, self.by_level, self.nodes, self.radius = samples, by_level, nodes, radius
        self.side: list[int] = []  # on which side of each level the path is (+1 above)
        self.crossed: list[int] = []
        self.fnew = 0.0

    def follow(self, start, start_level, direction, max_step, deadline=float("inf")):
        """Track from a sample on level start_level, upwards in f (direction 1) or downwards (-1)."""
        curve = self.curve
        z = list(start)
        tangent, _ = curve.tangent(z)
        if tangent is None:
            raise TrackingFailure("no tangent at a sample")
        grad = curve.evaluate(z)[3]
        if dot(grad, tangent) * direction < 0:
            tangent = [-x for x in tangent]
        fz = curve.f(z)
        self.side = [1 if fz > m else -1 for m in self.levels]
        self.side[start_level] = direction
        self.crossed = []
        control = StepControl(
            max_step=max_step,
            first_step=max_step / 4,
            growth=STEP_GROWTH,
            min_step=MIN_STEP,
            max_turn=MAX_TURN,
            max_steps=MAX_STEPS,
        )
        limit = self.limit if self.nodes else None
        try:
            return track(
                z,
                tangent,
                control,
                self.correct,
                self.tangent,
                self.arrive,
                accept=self.accept,
                limit=limit,
                deadline=deadline,
            )
        except OutOfTime as error:
            message = "circuits: the numerical continuation ran out of time (raise --timeout)"
            raise CircuitTimeout(message) from error

    def limit(self, z, h):
        """Steps shrink geometrically near the nodes."""
        nearest = min(distance(z, p) for p in self.nodes)
        return min(h, max(0.5 * (nearest - self.radius), 0.25 * self.radius))

    def correct(self, predicted, tangent, step):
        return self.curve.correct(
            predicted, tangent, dot(tangent, predicted), first_limit=0.5 * step
        )

    def tangent(self, z, previous):
        return self.curve.tangent(z, previous)[0]

    def accept(self, new) -> bool:
        """A step crosses one level at the most."""
        self.fnew = self.curve.f(new)
        self.crossed = [
            j for j, m in enumerate(self.levels) if (1 if self.fnew > m else -1) != self.side[j]
        ]
        return len(self.crossed) <= 1

    def arrive(self, z, new, new_tangent):
        """("node", k) when the step passes within the node radius of node k; ("sample", b, end) when it
        crosses a level (at sample b, arriving at its end `end`); None to go on."""
        curve = self.curve
        for k, p in enumerate(self.nodes):
            if segment_distance(p, z, new) < self.radius:
                return ("node", k)
        if not self.crossed:
            return None
        j = self.crossed[0]
        level = self.levels[j]
        fz = curve.f(z)
        s = (level - fz) / (self.fnew - fz)
        guess = [a + s * (b - a) for a, b in zip(z, new)]
        point = curve.correct(guess, None, None, level=level)
        if point is None:
            raise TrackingFailure("no point on a crossed level")
        candidates = sorted((distance(point, self.samples[b]), b) for b in self.by_level.get(j, []))
        if not candidates or candidates[0][0] > MATCH_TOLERANCE:
            raise TrackingFailure(f"a path crossed level {j} away from its samples")
        b = candidates[0][1]
        arriving = dot(curve.evaluate(point)[3], new_tangent)
        return ("sample", b, -1 if arriving > 0 else 1)

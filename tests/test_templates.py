"""The engine templates (templates/singular, templates/macaulay2): every one renders, the version sits
on the first line only, lines fit in about 100 characters, records are printed by one macro per
engine, the shared procs (emit, shape form, real form) do what they say, and the `mechrecon equations`
text is the loop system itself."""

import re
from types import SimpleNamespace

import pytest

from conftest import MECHANISMS
from mechrecon import __version__
from mechrecon.algebra.field import RATIONALS
from mechrecon.algebra.loop import LoopSystem, Variable
from mechrecon.algebra.pose_system import is_pose
from mechrecon.engines.macaulay2 import script as m2
from mechrecon.engines.records import records
from mechrecon.engines.singular import script as singular
from mechrecon.interpret import circuits
from mechrecon.interpret.extension_splitting import absolute_extension_script
from mechrecon.interpret.platform_motion import platform_script
from mechrecon.interpret.projection_certificate import projection_script
from mechrecon.interpret.real_splitting import absolute_script, rational_point_script
from mechrecon.model.mechanism import load_mechanism, parse_mechanism
from mechrecon.pipeline.analysis import computation_system
from mechrecon.resources import templates_dir
from mechrecon.templating import VERSION_LINE, environment, without_version
from mechrecon.views.equations import to_macaulay2, to_singular

WIDTH = 100
# A line that is nothing but one polynomial (data mechrecon substitutes, kept whole): exempt from WIDTH.
POLYNOMIAL_LINE = re.compile(r"^\s*[0-9A-Za-z_^*+\-/()]+[,;)]*$")
# alpha = 45 degrees: coefficients in Q(sqrt 2), where the exact real test does not apply
SQRT2_4R = "name: x\njoints:\n" + "  - {a: 1, alpha: 45}\n" * 4


def _system(name):
    return computation_system(load_mechanism(MECHANISMS / f"{name}.yaml"))


SYSTEMS = {
    "kong2017-7r": _system("kong2017-7r"),  # Q, seven variables in a presentation order
    "slider-crank": _system("slider-crank"),  # Q(I), a prismatic joint
    "sqrt2-4r": computation_system(parse_mechanism(SQRT2_4R, "sqrt2.yaml")),  # Q(sqrt 2)
    # pose space: the Study parameters, each leg's constraints (algebra/pose_system.py)
    "kong2014-3rer": computation_system(
        load_mechanism(MECHANISMS / "multiloop" / "kong2014-3rer.yaml")
    ),
}


def _modes(system):
    return [[system.equations[0]], list(system.equations[1:3])]


def _scripts(system):
    """(name, text) of every engine script mechrecon renders for `system`."""
    names, flags = circuits._real_variables(system)
    modes = _modes(system)
    mode = SimpleNamespace(dimension=1, generators=tuple(modes[1]))
    scripts = [
        (
            f"singular/decompose-{s}-{a}-{t}",
            singular.decomposition_script(system, algorithm=a, strategy=s, real_test=t),
        )
        for s in singular.STRATEGIES
        for a in singular.ALGORITHMS
        for t in (True, False)
        if (s != "orientation" or is_pose(system))  # pose space's own strategy
        and (s != "planar" or getattr(system, "planar", None))  # a planar linkage's
    ]
    scripts += [
        ("singular/transitions", singular.transitions_script(system, modes)),
        ("singular/realtest", m2.singular_real_test_script(system, modes)),
        ("singular/doctor", singular.doctor_script()),
        (
            "singular/absolute",
            absolute_script(system, [SimpleNamespace(generators=tuple(m)) for m in modes]),
        ),
        *(
            [
                (
                    "singular/absolute-extension",
                    absolute_extension_script(
                        system, [SimpleNamespace(generators=tuple(m)) for m in modes]
                    ),
                )
            ]
            if not system.field.is_rational
            else []
        ),
        (
            "singular/rational-point",
            rational_point_script(system, [SimpleNamespace(generators=tuple(m)) for m in modes]),
        ),
        (
            "singular/absolute-projection",
            projection_script(system, mode, [tuple(system.variable_names[:2])]),
        ),
        ("macaulay2/decompose", m2.decomposition_script(system)),
        ("macaulay2/transitions", m2.transitions_script(system, modes)),
        ("macaulay2/compare", m2.compare_script(system, modes, modes[::-1])),
        ("macaulay2/doctor", m2.doctor_script()),
    ]
    if (system.field.is_rational or system.field.generator == "I") and not is_pose(system):
        scripts += [
            ("singular/circuits-curve", circuits.curve_script(mode, system)),
            ("singular/circuits-curve", circuits.curve_script(mode, system, torus=False)),
            (
                "singular/circuits-fibres",
                circuits._script(
                    system,
                    "fibres",
                    7,
                    free=names[:2],
                    curve=modes[1],
                    function="3*x_u1-2",
                    levels=[(-7, 3), (12345678901, 2)],
                ),
            ),
        ]
    return scripts


def _platform_scripts():
    """The platform-motion script of a parallel mechanism's mode (its closure equations stand in
    for the mode's generators), over Q and over Q(b, i) (an irrational length in a bodies file)."""
    legs = load_mechanism(MECHANISMS / "multiloop" / "fourbar-parallelogram-legs.yaml")
    text = (MECHANISMS / "multiloop" / "fourbar-parallelogram-bodies.yaml").read_text()
    bodies = parse_mechanism(
        text.replace("point: [2, ", "point: [sqrt(2), ") + "platform: coupler\n", "sqrt2.yaml"
    )
    scripts = []
    for key, linkage in (("parallelogram-legs", legs), ("parallelogram-sqrt2", bodies)):
        system = computation_system(linkage)
        mode = SimpleNamespace(generators=tuple(system.equations[:3]))
        scripts.append((key, "singular/platform-motion", platform_script(linkage, system, mode)))
    assert scripts[1][2].count("mechrecon_a") > 1  # the complex field's form was taken
    return scripts


ALL = [(key, name, text) for key, system in SYSTEMS.items() for name, text in _scripts(system)]
ALL.extend(_platform_scripts())


def test_every_engine_template_is_rendered_here():
    rendered = {
        name.split("/")[0]
        + "/"
        + re.sub(r"-(direct|sequential|satstd|facstd|orientation).*", "", name.split("/")[1])
        for _, name, _ in ALL
    }
    templates = {
        f"{folder}/{path.name.split('.')[0]}"
        for folder in ("singular", "macaulay2")
        for path in (templates_dir() / folder).glob("*.j2")
        if not path.name.startswith("_")
    }
    assert templates - {"singular/equations", "macaulay2/equations"} == rendered


@pytest.mark.parametrize("key, name, text", ALL, ids=[f"{k}:{n}" for k, n, _ in ALL])
def test_the_version_is_on_the_first_line_only(key, name, text):
    first, rest = text.split("\n", 1)
    comment = "--" if name.startswith("macaulay2") else "//"
    assert re.match(rf"^{comment} mechrecon {re.escape(__version__)}: \S", first)
    assert VERSION_LINE.match(first)
    assert __version__ not in rest
    assert without_version(text) == rest


def test_a_new_version_changes_the_first_line_and_nothing_else(monkeypatch):
    system = SYSTEMS["slider-crank"]
    before = [text for _, text in _scripts(system)]
    for module in (singular, m2):
        monkeypatch.setattr(module, "__version__", "99.0.0rc1")
    after = [text for _, text in _scripts(system)]
    assert [a.split("\n", 1)[0] for a in after] != [b.split("\n", 1)[0] for b in before]
    assert [without_version(a) for a in after] == [without_version(b) for b in before]


def test_without_version_leaves_other_text_alone():
    assert without_version("ring r = 0, (x), dp;\nquit;\n") == "ring r = 0, (x), dp;\nquit;\n"


@pytest.mark.parametrize("key, name, text", ALL, ids=[f"{k}:{n}" for k, n, _ in ALL])
def test_rendered_lines_fit_except_whole_polynomials(key, name, text):
    long = [
        line for line in text.splitlines() if len(line) > WIDTH and not POLYNOMIAL_LINE.match(line)
    ]
    assert not long


def test_template_sources_fit():
    for folder in ("singular", "macaulay2"):
        for path in (templates_dir() / folder).glob("*.j2"):
            for number, line in enumerate(path.read_text().splitlines(), start=1):
                assert len(line) <= WIDTH, f"{path.name}:{number}"


def test_no_singular_template_uses_continue():
    # in Singular, `continue` skips a for loop's increment: the loop then never ends (the projection
    # certificate's point search once ran into its time limit so)
    for path in (templates_dir() / "singular").glob("*.j2"):
        code = "\n".join(line.split("//", 1)[0] for line in path.read_text().splitlines())
        assert not re.search(r"\bcontinue\s*;", code), path.name


def test_records_are_printed_by_one_macro_per_engine():
    for folder in ("singular", "macaulay2"):
        printing = {
            path.name
            for path in (templates_dir() / folder).glob("*.j2")
            if "@@MECHRECON" in path.read_text().split("-#}", 1)[-1]
        }
        assert printing == {f"_emit.{'sing' if folder == 'singular' else 'm2'}.j2"}


def test_one_shape_form_proc_and_one_real_form_proc():
    sources = {path.name: path.read_text() for path in (templates_dir() / "singular").glob("*.j2")}
    defining = {
        kind: [name for name, text in sources.items() if f"proc mechrecon_{kind}(" in text]
        for kind in ("shape", "real_form", "emit")
    }
    assert defining == {
        "shape": ["_shape.sing.j2"],
        "real_form": ["_realform.sing.j2"],
        "emit": ["_emit.sing.j2"],
    }
    splitting = [name for name, text in sources.items() if "*y_{{ v }}" in text]
    assert splitting == ["_realform.sing.j2"]


def test_mechanism_text_never_reaches_any_script():
    clean = (
        "name: plain\nsource: a book\njoints:\n"
        + "  - {a: 2}\n  - {a: 4}\n  - {a: 5}\n  - {a: 6}\n"
    )
    dirty = clean.replace("plain", '"; system(\\"sh\\", \\"touch PWNED\\"); "')
    scripts = [
        [text for _, text in _scripts(computation_system(parse_mechanism(t, "m.yaml")))]
        for t in (clean, dirty)
    ]
    assert scripts[0] == scripts[1]


# --- the shared procs, run in the engines -------------------------------------------------------------


def _singular(text):
    from mechrecon.engines.run import run_script
    from mechrecon.engines.singular import PROFILE

    return run_script(PROFILE.find(None), text, timeout=60).output


@pytest.mark.requires_singular
def test_the_singular_emit_proc_prints_words_and_non_zero_generators():
    text = (
        environment("singular")
        .from_string(
            '{% include "_emit.sing.j2" %}\nring r = 0, (x, y), dp;\nshort = 0;\n'
            'mechrecon_emit("kind", 2, "w", ideal(x, 0, 2*y^2));\nmechrecon_emit("done", 0);\nquit;\n'
        )
        .render()
    )
    assert records(_singular(text)) == [(["kind", "2", "w"], ["x", "2*y^2"]), (["done", "0"], [])]


@pytest.mark.requires_macaulay2
def test_the_macaulay2_emit_function_prints_words_and_non_zero_generators(tmp_path):
    from mechrecon.engines.macaulay2 import PROFILE
    from mechrecon.engines.run import run_script

    text = (
        environment("macaulay2")
        .from_string(
            '{% include "_emit.m2.j2" %}\nR = QQ[x, y];\nmechreconEmit("kind", 2, "w", ideal(x, 0, 2*y^2));\n'
            'mechreconEmit("generators", gb ideal(y, x));\nmechreconEmit("done", 0);\nexit 0;\n'
        )
        .render()
    )
    output = run_script(PROFILE.find(None), text, timeout=60).output
    assert records(output) == [
        (["kind", "2", "w"], ["x", "2*y^2"]),
        (["generators"], ["y", "x"]),
        (["done", "0"], []),
    ]


_PROCS = (
    '{% include "_header.sing.j2" %}\n{% include "_realform.sing.j2" %}\n'
    '{% include "_shape.sing.j2" %}\n'
)
_TWO_JOINTS = LoopSystem(
    variables=(Variable("u1", 1, "R"), Variable("u2", 2, "R")),
    equations=(),
    equation_names=(),
    field=RATIONALS,
)


def _with_procs(body, field=RATIONALS):
    body += 'mechrecon_emit("done", 0);\nquit;\n'
    return (
        environment("singular")
        .from_string(_PROCS + body)
        .render(
            version=__version__,
            purpose="test",
            variables=["u1", "u2"],
            revolute=["u1", "u2"],
            prismatic=[],
            field=field,
            libraries=["rootsmr.lib"],
            seed=1,
        )
    )


@pytest.mark.requires_singular
def test_the_shape_proc_gives_a_shape_form_and_falls_back_to_the_radical():
    # three points (u1 = 1, +-sqrt 2; u2 = u1); then a double point: its quotient ring (u1, u2)^2 is
    # not cyclic, so no shape form exists until the ideal is replaced by its radical (one point)
    output = _singular(
        _with_procs(
            'mechrecon_shape(std(ideal((u1^2 - 2)*(u1 - 1), u2 - u1)), "points three");\n'
            'mechrecon_shape(std(ideal(u1^2, u1*u2, u2^2)), "points double");\n'
            'mechrecon_shape(std(ideal(1)), "points none");\n'
        )
    )
    found = {
        words[1]: (int(words[2]), payload)
        for words, payload in records(output)
        if words[0] == "points"
    }
    assert found["three"][0] == 3 and len(found["three"][1]) == 3
    assert [p for p in found["three"][1] if "u" not in p][0].startswith("mechrecon_t^3")
    assert found["double"][0] == 1 and sorted(found["double"][1]) == sorted(
        ["mechrecon_t", "u1", "u2"]
    )
    assert found["none"] == (0, [])


@pytest.mark.requires_singular
def test_the_shape_proc_keeps_the_field_of_the_basering():
    # over Q(I) (a = I): u1^2 + 1 splits into two points, whose shape form has coefficients in Q(I)
    gaussian = SYSTEMS["slider-crank"].field
    output = _singular(
        _with_procs(
            'mechrecon_shape(std(ideal(u1^2 + 1, u2 - a*u1 - 1)), "points two");\n', gaussian
        )
    )
    ((words, payload),) = [(w, p) for w, p in records(output) if w[0] == "points"]
    assert words == ["points", "two", "2"] and len(payload) == 3
    assert any("a" in p.replace("mechrecon_t", "") for p in payload)


@pytest.mark.requires_singular
def test_the_real_form_proc_splits_u_into_x_plus_i_y():
    # u1 = exp(+-2 pi i / 3) lies on the unit circle: two real points; |u1| = 1/2 does not
    output = _singular(
        _with_procs(
            "def W = mechrecon_real_form(ideal(u1^2 + u1 + 1, u2 - 1),"
            ' list("x_u1", "y_u1", "x_u2", "y_u2"));\n'
            'setring W;\nideal R = std(mechrecon_R);\nmechrecon_emit("count", nrRootsDeterm(R));\n'
            'mechrecon_emit("real form", R);\nsetring r;\n'
            'def V = mechrecon_real_form(ideal(2*u1 - 1, u2 - 1), list("y_u2", "x_u2", "x_u1", "y_u1"));\n'
            'setring V;\nmechrecon_emit("dim", dim(std(mechrecon_R)));\n'
        )
    )
    found = {words[0]: (words[1:], payload) for words, payload in records(output)}
    assert found["count"][0] == ["2"]
    assert sorted(found["real"][1]) == sorted(["2*x_u1+1", "4*y_u1^2-3", "x_u2-1", "y_u2"])
    assert found["dim"][0] == ["-1"]


# --- `mechrecon equations` ----------------------------------------------------------------------------

EXPECTED = {
    ("fourbar-grashof", "singular"): (
        "ring r = 0, (u1, u2, u3, u4), dp;\n"
        "ideal I =\n"
        "  u1*u2*u3*u4-1,\n"
        "  6*u1*u2*u3*u4+5*u1*u2*u3+4*u1*u2+2*u1+2*u2*u3*u4+4*u3*u4+5*u4+6,\n"
        "  6*u1*u2*u3*u4+5*u1*u2*u3+4*u1*u2+2*u1-2*u2*u3*u4-4*u3*u4-5*u4-6;\n"
    ),
    ("fourbar-grashof", "macaulay2"): (
        "R = QQ[u1, u2, u3, u4];\n"
        "I = ideal(\n"
        "  u1*u2*u3*u4-1,\n"
        "  6*u1*u2*u3*u4+5*u1*u2*u3+4*u1*u2+2*u1+2*u2*u3*u4+4*u3*u4+5*u4+6,\n"
        "  6*u1*u2*u3*u4+5*u1*u2*u3+4*u1*u2+2*u1-2*u2*u3*u4-4*u3*u4-5*u4-6);\n"
    ),
    ("slider-crank", "singular"): (
        "// a = I, minimal polynomial a^2+1\n"
        "ring r = (0, a), (u1, u2, u3, d4), dp;\n"
        "minpoly = a^2+1;\n"
        "ideal I =\n"
        "  (1)*u1*u2*u3+(-1),\n"
        "  (1)*u1*u2*u3*d4+(3*a)*u1*u2+(a)*u1+(a)*u2*u3+(3*a)*u3+(-1)*d4,\n"
        "  (1)*u1*u2*u3*d4+(3*a)*u1*u2+(a)*u1+(-a)*u2*u3+(-3*a)*u3+(1)*d4;\n"
    ),
    ("slider-crank", "macaulay2"): (
        "-- a = I, minimal polynomial a^2+1\n"
        "K = toField(QQ[a] / ideal(a^2+1));\n"
        "R = K[u1, u2, u3, d4];\n"
        "I = ideal(\n"
        "  (1)*u1*u2*u3+(-1),\n"
        "  (1)*u1*u2*u3*d4+(3*a)*u1*u2+(a)*u1+(a)*u2*u3+(3*a)*u3+(-1)*d4,\n"
        "  (1)*u1*u2*u3*d4+(3*a)*u1*u2+(a)*u1+(-a)*u2*u3+(-3*a)*u3+(1)*d4);\n"
    ),
}
WRITERS = {"singular": to_singular, "macaulay2": to_macaulay2}


def _loop(name):
    from mechrecon.algebra.loop import loop_system

    return loop_system(load_mechanism(MECHANISMS / f"{name}.yaml"))


@pytest.mark.parametrize("name, fmt", sorted(EXPECTED))
def test_equations_text_is_unchanged(name, fmt):
    assert WRITERS[fmt](_loop(name)) == EXPECTED[name, fmt]


@pytest.mark.parametrize("name", ["kong2017-7r", "slider-crank", "bricard-line-symmetric"])
@pytest.mark.parametrize("fmt", sorted(WRITERS))
def test_equations_text_round_trips(name, fmt):
    system = _loop(name)
    text = WRITERS[fmt](system)
    ring = (
        r"^ring r = \S+( a\))?, \(([^()]*)\), dp;$" if fmt == "singular" else r"^R = \S+\[(.*)\];$"
    )
    assert re.search(ring, text, re.M).groups()[-1].split(", ") == list(system.variable_names)
    body = text.split("ideal I =\n" if fmt == "singular" else "I = ideal(\n", 1)[1]
    ends = r"(,|;|\);)$"
    assert [re.sub(ends, "", line.strip()) for line in body.splitlines()] == list(system.equations)
    if not system.field.is_rational:
        assert f"minimal polynomial {system.field.minpoly}" in text


@pytest.mark.requires_singular
@pytest.mark.parametrize("name", ["fourbar-grashof", "slider-crank"])
def test_equations_text_is_a_singular_program(name):
    system = _loop(name)
    output = _singular(
        to_singular(system) + 'print("@@MECHRECON sizes " + string(ncols(I)) + " "'
        ' + string(nvars(r)));\nprint("@@MECHRECON done 0");\nquit;\n'
    )
    assert records(output)[0] == (
        ["sizes", str(len(system.equations)), str(len(system.variables))],
        [],
    )

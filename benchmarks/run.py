"""`make bench`: wall time and peak memory of mechrecon against the paper's pipeline and Macaulay2.

Everything is measured side by side in one run on this machine, several repetitions each, and written to
benchmarks/RESULTS.md (median and spread). Never part of `make test`.

  python benchmarks/run.py [--repeat 3] [--literal-cap 600] [--scaling-cap 300] [--quick]
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from datetime import date
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path[:0] = [str(ROOT), str(Path(__file__).resolve().parent)]  # mechrecon; benchmarks/*.py

from multiloop import multiloop_section  # noqa: E402
from sections import environment, split_sections  # noqa: E402
from startup import startup_section  # noqa: E402
from sweep import sweep_section  # noqa: E402
from targets import targets_section  # noqa: E402

from mechrecon import __version__  # noqa: E402
from mechrecon.algebra.loop import loop_system  # noqa: E402
from mechrecon.engines.singular import find_singular, singular_version  # noqa: E402
from mechrecon.model.mechanism import load_mechanism  # noqa: E402

TEMPLATES = Path(__file__).resolve().parent / "templates"


def timed(argv, timeout, cwd=None, env=None):
    """(wall seconds, peak RSS in MiB, returncode, stdout, CPU seconds) of one child process; wall
    None on timeout.

    wait4 gives the child's own resource use, which includes the descendants it waited for (Singular):
    the CPU seconds are the user and system time of the child and of the engine runs it waited for."""
    import threading

    start = time.monotonic()
    proc = subprocess.Popen(
        argv,
        cwd=cwd,
        env=env,
        stdout=subprocess.PIPE,
        stderr=subprocess.DEVNULL,
        stdin=subprocess.DEVNULL,
        text=True,
        start_new_session=True,
    )
    stopped = []

    def stop():
        stopped.append(True)
        # SIGTERM first: mechrecon then kills its Singular runs (in sessions of their own, which a
        # SIGKILL of its group would orphan); SIGKILL whatever is left a few seconds later.
        os.killpg(proc.pid, 15)
        time.sleep(5)
        try:
            os.killpg(proc.pid, 9)
        except ProcessLookupError:
            pass

    timer = threading.Timer(timeout, stop)
    timer.start()
    out = proc.stdout.read()
    _, status, usage = os.wait4(proc.pid, 0)
    timer.cancel()
    proc.returncode = os.waitstatus_to_exitcode(status)
    wall = time.monotonic() - start
    if stopped:  # however it exited once told to stop (Singular exits 0 on SIGTERM)
        return None, None, None, "", None
    return wall, usage.ru_maxrss / 1024, proc.returncode, out, usage.ru_utime + usage.ru_stime


def summary(values):
    done = [v for v in values if v is not None]
    if not done:
        return None, None
    return statistics.median(done), (max(done) - min(done)) if len(done) > 1 else 0.0


def mechrecon_run(path, repeat, env, cap=1800.0, extra=()):
    """Wall times, peak memories (MiB, the process and the Singular runs it waited for), the JSON
    timings of each run (with the run's CPU seconds as "process_cpu", see `timed`), and the last JSON report
    (None when it did not finish within `cap`); `extra` are more options of `analyze`."""
    walls, peaks, stages, report = [], [], [], None
    for _ in range(repeat):
        wall, peak, code, out, cpu = timed(
            [
                sys.executable,
                "-m",
                "mechrecon.cli.main",
                "analyze",
                str(path),
                "--no-cache",
                "--format",
                "json",
                "-q",
                *extra,
            ],
            timeout=cap,
            env=env,
        )
        ok = wall is not None and code in (0, 1)
        walls.append(wall if ok else None)
        peaks.append(peak if ok else None)
        if ok and out:
            report = json.loads(out)
            # the engine's own peaks per stage ride along with the stage seconds
            stages.append(
                dict(
                    report["timings"],
                    process_cpu=cpu,
                    **{
                        f"{stage}_peak_mib": mib
                        for stage, mib in report.get("peak_memory_mib", {}).items()
                    },
                )
            )
    return walls, peaks, stages, report


def singular_script(template: str, system, **values) -> str:
    import jinja2

    env = jinja2.Environment(
        loader=jinja2.FileSystemLoader(str(TEMPLATES)), undefined=jinja2.StrictUndefined
    )
    from mechrecon.algebra.pose_system import template_context

    return env.get_template(template).render(
        variables=list(system.variable_names),
        revolute=[v.name for v in system.revolute()],
        field=system.field,
        **{**template_context(system), **values},
    )


def literal_run(system, cap, singular):
    """The paper's pipeline: six equations (no g0), saturation by the product of all u_i, primdecGTZ."""
    six = [e for n, e in zip(system.equation_names, system.equations) if n != "g0"]
    script = singular_script("literal.sing.j2", system, equations=six)
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "literal.sing"
        path.write_text(script)
        wall, peak, _, _, _ = timed([singular, "-q", "--no-rc", str(path)], timeout=cap, cwd=folder)
    return wall, peak


def macaulay2_run(system, cap):
    """Macaulay2 on mechrecon's equations: saturate by the product, minimalPrimes (timed inside and
    as a process)."""
    m2 = shutil.which("M2")
    if not m2:
        return None, None, None
    script = singular_script("macaulay2.m2.j2", system, equations=list(system.equations))
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "bench.m2"
        path.write_text(script)
        wall, peak, _, out, _ = timed([m2, "--script", str(path)], timeout=cap, cwd=folder)
    inside = None
    for line in out.splitlines():
        if line.startswith("@@MECHRECON seconds"):
            inside = float(line.split()[2])
    return wall, inside, peak


def presentations(path):
    """The same loop written from every starting joint, in both directions (reversing an all-R loop:
    joint k becomes joint n + 1 - k, each link's a and alpha move to the joint before), and in other
    units (all lengths times 1000)."""
    import yaml

    data = yaml.safe_load(path.read_text())
    data.pop("expect", None)
    joints = data["joints"]
    n = len(joints)
    backwards = [
        dict(
            joints[n - 1 - p],
            a=joints[n - 2 - p].get("a", 0),
            alpha=joints[n - 2 - p].get("alpha", 0),
        )
        for p in range(n)
    ]
    out = []
    for label, chain in (("forward", joints), ("reversed", backwards)):
        for k in range(n):
            out.append((f"{label}, start {k + 1}", dict(data, joints=chain[k:] + chain[:k])))
    scaled = [
        dict(j, a=_thousandfold(j.get("a", 0)), d=_thousandfold(j.get("d", 0))) for j in joints
    ]
    out.append(("forward, start 1, lengths x 1000", dict(data, joints=scaled)))
    return out


def _thousandfold(length):
    """1000 times a length as the file writes it (2, 0.5 or "1/2"), exactly."""
    from fractions import Fraction

    return str(Fraction(str(length)) * 1000)


def times(ratio: float) -> str:
    """A ratio with two significant digits (0.031×, 2.8×, 230×)."""
    return f"{float(f'{ratio:.2g}'):g}×"


def fmt(value, unit="s"):
    if value is None:
        return "—"
    return f"{value:.2f} {unit}"


def stage_columns(stage):
    """Per-stage seconds from the JSON timings: the decomposition script's time is split into the
    saturation + decomposition it reports and the rest (eliminants, relations, the exact real test)."""
    singular = stage.get("singular")
    decomposition = stage.get("saturation_and_decomposition")
    real = singular - decomposition if singular is not None and decomposition is not None else None
    return [
        stage.get("equations"),
        decomposition,
        real,
        stage.get("transitions"),
        stage.get("circuits"),
        stage.get("verification"),
    ]


def peak_cell(process_peak, stage):
    """Peak memory: the whole process (with the Singular runs it waited for), then Singular's own peak in
    the decomposition and in the transitions script."""
    return " / ".join(
        fmt(v, "MiB")
        for v in (
            process_peak,
            stage.get("decomposition_peak_mib"),
            stage.get("transitions_peak_mib"),
        )
    )


def median_stages(stages):
    return {
        k: statistics.median(s[k] for s in stages if k in s) for k in (stages[0] if stages else {})
    }


SCALING = [  # (file, what it is) from 4R to 8R; generic and multi-mode side by side at 6R and 7R
    ("mechanisms/fourbar-grashof.yaml", "planar 4R, one mode"),
    ("mechanisms/fourbar-rhombus.yaml", "planar 4R, three modes"),
    ("mechanisms/bennett.yaml", "spatial 4R (Bennett), one mode"),
    ("benchmarks/mechanisms/generic-6r.yaml", "spatial 6R, generic: rigid"),
    ("mechanisms/bricard-line-symmetric.yaml", "spatial 6R, two modes"),
    ("mechanisms/orthogonal-6r-same-twist.yaml", "spatial 6R, five 2-DOF modes"),
    ("benchmarks/mechanisms/generic-7r.yaml", "spatial 7R, generic: one mode"),
    ("mechanisms/kong2017-7r.yaml", "spatial 7R, three modes (Kong 2017)"),
    ("mechanisms/kong2017-8r-split-link.yaml", "spatial 8R, two 2-DOF modes (derived)"),
]

# Sections of RESULTS.md that other scripts measure, pasted there by hand: benchmarks/compare.py's
# runs ("## Old against new ...") and benchmarks/soak.py's ("## Soak ...").
KEPT = ("## Old against new", "## Soak")


def comparisons(text: str) -> str:
    """The sections of RESULTS.md headed by one of KEPT: kept when the rest is measured again."""
    return "".join("\n" + s.rstrip("\n") + "\n" for s in split_sections(text) if s.startswith(KEPT))


TRIED = """## What was tried (Singular CPU seconds on the 7R unless stated)

- Saturation. The paper's six equations saturated by u1...u7 at once: over 28 minutes. With g0 kept:
  satstd then sequential saturation 2.3 s; sequential saturation alone 6.3 s; u7 first 42 s.
  **No saturation at all** (what runs now, `direct`): the minimal primes of I : (u1...un)^inf are the
  minimal primes of I that contain no u_i, so minAssGTZ(I) with those primes dropped: 1.15 s, the same 7
  primes. On the rest of the library it is within 0.1 s of satstd (plane-symmetric Bricard 0.50 s
  against 0.40 s), so `auto` still races the two and takes the first answer.
- minAssGTZ's "GTZ" option (the original algorithm, not the default Laplagne variant): 7R 1.05 s
  against 1.15 s, but the plane-symmetric Bricard 1.10 s against 0.51 s and the generic 6R 0.66 s
  against 0.56 s: not adopted.
- minAssChar: over 120 s. facstd first: over 60 s on the 7R and the line-symmetric Bricard (split
  equations), 16 s on the plane-symmetric Bricard against 0.4 s.
- Formulation: the product equations gave 3.7 s to over 60 s over the 14 presentations; the 28 split
  minors of A = Q1...Qm and conj(B) of one canonical presentation give every presentation the same
  computation.
- Real test. A random combination f = sum c_j cos(theta_j): 0.7 s for the 7R's seven components, 9.4 s
  for the plane-symmetric Bricard's one. Now: a triangle-inequality certificate first (a generator in
  the u_j alone with one coefficient outweighing the others has no zero on |u_j| = 1: the 7R's four
  non-real components at once); for a curve, its points at theta_j = 0 or pi (finitely many, counted
  exactly) as witnesses; then f = cos(theta_j) of one joint. 0.13 s for the 7R, 0.05 s for the Bricard.
- Orchestration: the transitions and each mode's first circuits script run at once; the verification's
  random closed configurations (which need only the DH parameters) are found during the decomposition.
- The circuits of the line- and plane-symmetric Bricards: the critical points of a linear f on their
  real curves (12 real variables) do not finish within the 20 s budget, with a random f or with one
  coordinate and a single determinant (tried: the determinant has 11389 terms, its standard basis 3.5
  s, the shape form over 16 s). They are reported as not computed, with a note.
- The 8R with a split link, whose modes have 2 DOF (the planar mode gains the split joint's freedom):
  over 900 s with `direct`, over 120 s with every strategy. Its std alone takes 24 s, facstd 14 s into
  16 pieces; 15 decompose in milliseconds, the 16th (a degree-40 surface) did not finish in 240 s with
  minAssGTZ, minAssChar or the fibre u8 = 3 (140 s for that curve alone); Macaulay2's minimalPrimes
  took 3.8 s. What Macaulay2 does first is birational: a generator a*x + b linear in x gives x = -b/a
  where a != 0, one variable fewer, and the ideal plus a factor of a where a = 0. **The `birational`
  algorithm** does that in Singular (`_minimal_primes.sing.j2`), minAssGTZ only on what is left: the
  degree-40 surface in 1.3 s, the whole 8R decomposition 16.5 s, the same 11 primes as Macaulay2.
  It finds the same primes as minAssGTZ on the library (a test) and is faster there except on the 7R
  (direct: 2.2 s against 1.3 s; satstd: 3.2 s against 2.4 s). facstd first is what the 8R needs and
  costs over 60 s on the 7R and the line-symmetric Bricard, so `auto` starts it only after 4 s.
- Real test of a 2-DOF mode: the critical points of cos(theta_j) on the surface ran over 5 minutes.
  Fixing two joints at 0 or pi (finitely many points, counted exactly) decides it at once.
- The generic 7R (`benchmarks/mechanisms/generic-7r.yaml`, issue 16; 2-core machine shared with
  other runs, 2026-12-19). Its 28 split equations: `std` 11 s over Q (dimension 3: the spurious
  components in u_j = 0 are 3-dimensional), 4.4 s mod 32003; the saturation one variable at a time
  did not finish in 590 s over Q; mod 32003 it took 160 s (u4 first 101 s, then 6-14 s for each
  other variable, which changes nothing more) and gives a curve of degree 84 (146 generators, degree
  <= 9); minAssGTZ of that curve mod 32003 did not finish in 140 s. Macaulay2's `saturate(I, u4)` on
  the same 28 equations gave no answer in 11 minutes. **All cut points**: the minors of A = conj(B)
  for every split Q1..Qm | Qm+1..Qn (m = 1..n-1; 166 equations), each of which vanishes wherever the
  u_j are non-zero, so the minimal primes off the axes are the same: `std` 6.1 s over Q and 1.2 s
  mod 32003, and the ideal is already a curve of degree 84 (dimension 1, 162 generators) before any
  saturation. What is left is dear still: over Q one quotient by u4 did not finish in 394 s (mod
  32003 it is 9 s and already gives the saturation; by the product of the u_j at once 18 s); satstd
  leaves the 162 generators; the `direct` script on them (minAssGTZ, no saturation) gave no answer
  in 300 s, nor Macaulay2's `saturate(I, u4)` on them in 240 s. For scale, Macaulay2 on the Kong 7R
  (the issue's unit) took 14.1 s wall on this machine (saturate 10.3 s, minimalPrimes 2.8 s). On the
  Kong 7R the cut-point equations give the same 7 components with `direct` (1.28 s against 1.89 s);
  with `satstd`+`birational` they are slower (17.6 s against 5.4 s), on the split-link 8R `direct`
  did not finish in 150 s. Primality without the decomposition: the projection onto (u6, u5) of the
  mod-32003 curve is irreducible but of degree 32, not 84, so a coordinate projection does not
  certify it by degree (the curve meets the centre of projection at infinity); a random linear
  projection mod 32003 (change of coordinates, then `eliminate`) did not finish in 225 s. Not built:
  the certificate that would finish the job is exact and needs no decomposition: with P a Groebner
  basis over Q (from a modular computation), I in P, u4 P in std(I) (so P lies in the saturation)
  and P prime, the saturation equals P; P is prime when P mod p has the same leading terms and is
  prime over F_p (the Z_(p)-lattice of standard monomials is free, so a zero divisor over Q would
  give one mod p). Its cost is the lift of a degree-84 curve over Q and a primality proof mod p, the
  same obstacle one characteristic lower.
- The Wunderlich twelve-bar (16 R joints, 5 loops). In the joints (a reference over Q(i)): facstd
  and minAssGTZ over 50 minutes, Macaulay2 over 40. In the bars' orientations z over Q: facstd
  0.4 s gives 16 pieces off the axes, but minAssGTZ and minAssChar on one of them (the 6A surface)
  each over 5 minutes. **Cycle by cycle** (what runs now, `planar`): the six faces' components
  combined, the sums saturated, then each final sum decomposed: 80 s, most of it two sums of 43 s.
  Decomposing the partial sums after every cycle instead did not pass the fourth cycle in 60 s.
  Over Q(i) (a reference with bars off one line) with i as Singular's parameter, or as a variable
  with i^2 + 1 in the ideal, the fourth cycle's sums alone took 16 s against 0.2 s over Q. The way
  back to the joints: saturating by the z's, then eliminating them, did not finish the 6A surface
  (degree 8 in z, 40 in u) in 75 s; eliminating z with t * prod z = 1 took 327 s; substituting the
  z's that a chain of joints gives as a monomial in the u's first (four here), 60 s.
- Start-up of a small analysis (planar 4R, 2-core machine, 2026-12-25): 1.25 s wall, of which
  0.75 s pass before the first engine run. `python -c pass` 0.02 s; `import sympy` 0.33 s alone
  (about Macaulay2's whole run on a four-bar; python-flint 0.9.0, on PyPI, imports in 0.07 s, but
  35 modules use sympy: a port, not built); a Singular process 0.01 s bare, 0.02 s with the
  libraries, so the five runs of a four-bar cost 0.1 s in starts. Compiling the engine templates
  took about 0.07 s a process: **they are kept compiled** between runs (Jinja's bytecode cache in
  $XDG_CACHE_HOME/mechrecon/templates, checked against each template's source): planar 4R 1.25 s
  to 1.13 s, Bennett 1.25 s to 1.11 s (medians of 7, alternating).
- The absolute-primality certificate tries one projection per Singular run (2 s each, so that a
  dear one is cut and the next tried): 17 runs of 0.047 s on the 7R's three modes, 0.8 s. One
  script for all would save the starts (about 0.35 s) but loses the cut per projection unless a
  timed-out run hands back what it printed: not built. Evaluating the DH constants once in the
  closure check (sympy's evalf): 0.054 s to 0.049 s for 16 closures, not adopted.
- Circuits of a 2-DOF mode by a roadmap (issue 15; Sarrus 7R mode, real form with 27 generators in 7
  free variables after elimpart): the polar curve of two linear functions needs the maximal minors
  of the Jacobian (random row combinations) with both gradients: the 4-minors alone took 109 s, the
  5-minors stopped Singular. With 5 generators whose Jacobian has full rank on the mode (a local
  complete intersection, one 7x7 determinant of degree 7): the polar curve's basis 14 s, but the
  other components of those 5 meet the mode along a curve (the singular-point candidates are
  1-dimensional, 20 s) and the critical points of f on the polar curve did not finish. In the u's,
  the mode is birational onto a hypersurface h(u1, u4, u5) of degree 11 (the primality certificate
  finds it): its polar curve (one 3x3 determinant of degree 19) is a curve of degree 123 in 1.3 s;
  the critical points of f on it (a determinant of degree 34) stopped Singular. Not built.
- Real splitting of the folded modes of the Sarrus 6R with equal limbs (theta = +-120 degrees): the
  projection certificate cannot exist there, and its tries cost 6 s a mode (three cut at 2 s), where
  absPrimdecGTZ answers in 0.05 s. **A generator in one variable, irreducible of degree 2 or more,
  proves the mode splits** and skips the tries: 15.6 s to 2.9 s for the whole analysis.
- Circuits' critical points: the trihedral Bricard and the Sarrus 6R spent TORUS_ATTEMPT (8 s) on
  the complex curve before the real curve answered in 0.35 s and 4.4 s; the symmetric Bricards need
  the complex curve (their real one does not finish in 20 s). A delayed race would have saved
  about 11 s of the library's 116 s, but its winner would decide the reported samples. The cause:
  the plane method tried only the pairs of two-variable generators, and on the trihedral Bricard
  each of those four relates its pair by a Moebius map (u2 u6 + 2 u2 - 2 u6 - 1), so no projection
  was birational. Every other pair is birational there and answers in about 10 ms (15 pairs, the
  slowest 0.1 s). **Every pair is now tried, those of two-variable generators first**: trihedral
  Bricard circuits 8.4 s to 0.17 s (whole analysis 10.2 s to 2.1 s), Sarrus 6R 11.2 s to 1.6 s
  (13.5 s to 3.2 s), the library 106 s to 84 s in one alternating run, every circuit and branch
  count the same.
- Circuits of a 2-DOF mode, more tries (Sarrus 7R mode, 2026-12-25): the critical points of a
  linear f on the surface in the u's (7 random combinations of its 39 generators in logarithmic
  coordinates, with f's gradient: the 6-minors of an 8x7 matrix) did not get past the minors in
  300 s; those of f on the birational hypersurface h(u1, u4, u5) (three 2x2 minors in 3 variables)
  did not finish in 300 s either: the projection's image is singular along a curve (its double
  curve), so every level of f meets the singular locus, and the critical scheme is not finite.
"""


EIGHT_R = ROOT / "mechanisms" / "kong2017-8r-split-link.yaml"
# A sample of the 8R's 17 presentations (its runs are the costliest): both directions, two starts each.
EIGHT_R_PRESENTATIONS = (
    "forward, start 1",
    "forward, start 4",
    "reversed, start 1",
    "reversed, start 5",
    "forward, start 1, lengths x 1000",
)


def eight_r_section(args, env):
    """The split-link 8R (modes of 2 DOF): the target is under a minute; against Macaulay2 on the same
    equations; and in several presentations."""
    walls, peaks, stages, report = mechrecon_run(EIGHT_R, args.repeat, env, cap=args.scaling_cap)
    median, spread = summary(walls)
    medians = median_stages(stages)
    stage = stage_columns(medians)
    m2_wall, m2_inside, _ = macaulay2_run(loop_system(load_mechanism(EIGHT_R)), args.m2_8r_cap)
    found = "did not finish"
    if report is not None:
        found = (
            f"{len(report['components'])} components, {len(report['modes'])} modes of DOF "
            + ", ".join(str(m["dof"]) for m in report["modes"])
        )
    m2 = f"{fmt(m2_wall)} / {fmt(m2_inside)}" if m2_wall else f"> {args.m2_8r_cap:.0f} s"
    ratio = (
        times(m2_wall / median)
        if m2_wall and median
        else (f"> {times(args.m2_8r_cap / median)}" if median else "—")
    )
    lines = [
        "",
        "## The 8R",
        "",
        f"`{EIGHT_R.relative_to(ROOT)}`: {found}. Target: under a minute. Median of {args.repeat} runs; "
        "Macaulay2 saturates and decomposes the same equations (capped).",
        "",
        "| mechrecon analyze | peak: process / decomposition / transitions | equations | decomposition "
        "| real test | transitions | circuits "
        "| verification | Macaulay2 (process / inside) | M2 ÷ mechrecon |",
        "|---|---|---|---|---|---|---|---|---|---|",
        f"| {fmt(median)} ± {fmt(spread)} | {peak_cell(summary(peaks)[0], medians)} | "
        + " | ".join(fmt(v) for v in stage)
        + f" | {m2} | {ratio} |",
        "",
        "| presentation | mechrecon analyze | ÷ best |",
        "|---|---|---|",
    ]
    lines += presentation_rows(EIGHT_R, 1, env, cap=args.scaling_cap, labels=EIGHT_R_PRESENTATIONS)
    print("\n".join(lines), flush=True)
    return lines


def presentation_times(path, repeat, env, cap=1800.0, labels=None):
    """(label, median wall time or None past the cap) of the mechanism in each of its presentations
    (only `labels`, when given)."""
    rows = []
    with tempfile.TemporaryDirectory() as folder:
        import yaml

        for label, data in presentations(path):
            if labels is not None and label not in labels:
                continue
            variant = Path(folder) / "variant.yaml"
            variant.write_text(yaml.safe_dump(data, sort_keys=False))
            rows.append((label, summary(mechrecon_run(variant, repeat, env, cap=cap)[0])[0]))
            print(path.stem, label, fmt(rows[-1][1]), flush=True)
    return rows


def presentation_rows(path, repeat, env, cap=1800.0, labels=None):
    """Table rows of the mechanism in each of its presentations (only `labels`, when given): the median
    wall time and its ratio to the best; "> cap" for a run that did not finish."""
    rows = presentation_times(path, repeat, env, cap, labels)
    best = min((t for _, t in rows if t is not None), default=None)
    return [
        f"| {label} | {fmt(t) if t else f'> {cap:.0f} s'} | {f'{t / best:.2f}' if t and best else '—'} |"
        for label, t in rows
    ]


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--literal-cap", type=float, default=600.0)
    parser.add_argument(
        "--scaling-cap", type=float, default=300.0, help="seconds per run of the scaling table"
    )
    parser.add_argument(
        "--m2-8r-cap", type=float, default=300.0, help="seconds for Macaulay2 on the 8R"
    )
    parser.add_argument("--quick", action="store_true", help="only the 7R, one repetition")
    args = parser.parse_args()
    singular = find_singular().executable
    env = environment()
    # the 8R has a section of its own (its paper-literal run would only run into the cap)
    files = [f for f in sorted((ROOT / "mechanisms").glob("*.yaml")) if f != EIGHT_R]
    if args.quick:
        files = [ROOT / "mechanisms" / "kong2017-7r.yaml"]
        args.repeat = 1
    lines = [
        "# Benchmark results",
        "",
        f"Generated by `make bench` on {date.today().isoformat()}: {platform.node()}, "
        f"{os.cpu_count()} cores, "
        f"Python {platform.python_version()}, Singular {singular_version(singular)}, mechrecon {__version__}"
        + (f", Macaulay2 at {shutil.which('M2')}" if shutil.which("M2") else "")
        + ".",
        f"Wall times, median of {args.repeat} runs (± spread), cache off; peak memory is the largest "
        f"resident "
        "set of the process and the Singular runs it waited for, then Singular's own peak (`memory(2)`) "
        "in the "
        "decomposition and the transitions scripts. Ratios are measured side by side in this one "
        "run. Stage columns come from the JSON timings; *real test* is the decomposition script's time after "
        "the decomposition (eliminants, relations, the exact real test). The whole `mechrecon analyze` also "
        "computes transitions, circuits and a numerical verification, which the other two pipelines do not: "
        "the last two columns compare the same algebra (saturation and decomposition) with mechrecon's "
        "decomposition stage. CPU is the user and system time of the process and of the engine runs "
        "it waited for (a race's losing candidates count).",
    ]
    if not args.quick:
        lines += targets_section(env, args.repeat)
    lines += [
        "",
        "## Every library mechanism",
        "",
        "| mechanism | joints | mechrecon analyze | CPU | peak: process / decomposition / transitions "
        "| equations "
        "| decomposition | real test | transitions "
        "| circuits | verification | paper-literal (Singular) "
        "| Macaulay2 (process / inside) | literal ÷ mechrecon "
        "| M2 ÷ mechrecon | literal ÷ decomposition | M2 inside ÷ decomposition |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for path in files:
        mechanism = load_mechanism(path)
        system = loop_system(mechanism)
        walls, peaks, stages, _ = mechrecon_run(path, args.repeat, env)
        median, spread = summary(walls)
        peak, _ = summary(peaks)
        medians = median_stages(stages)
        stage = stage_columns(medians)
        columns = " | ".join(fmt(v) for v in stage)
        decomposition = stage[1]
        literal, _ = literal_run(system, args.literal_cap, singular)
        m2_wall, m2_inside, _ = macaulay2_run(system, args.literal_cap)
        ratio = (
            f"{times(literal / median)}"
            if literal and median
            else (f"> {times(args.literal_cap / median)}" if median else "—")
        )
        m2_ratio = times(m2_wall / median) if m2_wall and median else "—"
        # the same algebra against the same algebra: saturation and minimal primes, nothing after them
        literal_algebra = (
            (
                times(literal / decomposition)
                if literal
                else f"> {times(args.literal_cap / decomposition)}"
            )
            if decomposition
            else "—"
        )
        m2_algebra = times(m2_inside / decomposition) if m2_inside and decomposition else "—"
        lines.append(
            f"| {path.stem} | {len(mechanism.joints)} | {fmt(median)} ± {fmt(spread)} "
            f"| {fmt(medians.get('process_cpu'))} | {peak_cell(peak, medians)} "
            f"| {columns} | {fmt(literal) if literal else f'> {args.literal_cap:.0f} s'} "
            f"| {fmt(m2_wall)} / {fmt(m2_inside)} | {ratio} | {m2_ratio} | {literal_algebra} | {m2_algebra} |"
        )
        print(lines[-1], flush=True)
    if not args.quick:
        lines += [
            "",
            "## How cost grows with the number of joints",
            "",
            f"One run each, capped at {args.scaling_cap:.0f} s.",
            "",
            "| mechanism | what | joints | components / modes (DOF) "
            "| mechrecon analyze | peak | decomposition |",
            "|---|---|---|---|---|---|---|",
        ]
        for name, what in SCALING:
            path = ROOT / name
            walls, peaks, stages, report = mechrecon_run(path, 1, env, cap=args.scaling_cap)
            found = "—"
            if report is not None:
                dofs = ", ".join(str(m["dof"]) for m in report["modes"])
                found = f"{len(report['components'])} / {len(report['modes'])} ({dofs})"
            wall = fmt(walls[0]) if walls[0] is not None else f"> {args.scaling_cap:.0f} s"
            decomposition = median_stages(stages).get("saturation_and_decomposition")
            lines.append(
                f"| {path.stem} | {what} | {len(load_mechanism(path).joints)} | {found} | {wall} "
                f"| {fmt(peaks[0], 'MiB')} | {fmt(decomposition)} |"
            )
            print(lines[-1], flush=True)
    if not args.quick:
        lines += eight_r_section(args, env)
    lines += [
        "",
        "## The 7R in every presentation",
        "",
        "Within 2x of the best case is the target.",
        "",
        "| presentation | mechrecon analyze | ÷ best |",
        "|---|---|---|",
    ]
    lines += presentation_rows(
        ROOT / "mechanisms" / "kong2017-7r.yaml", 1 if args.quick else args.repeat, env
    )
    lines += startup_section(env, 3 if args.quick else 9)
    lines += sweep_section(env, 1 if args.quick else 3)
    lines += multiloop_section(env, 1 if args.quick else 3)
    lines += ["", TRIED]
    out = Path(__file__).resolve().parent / "RESULTS.md"
    kept = comparisons(out.read_text() if out.exists() else "")
    out.write_text("\n".join(lines) + "\n" + kept)
    print(f"written {out}")


if __name__ == "__main__":
    main()

"""The Jinja environments that render engine code: one per folder of templates/ (singular,
macaulay2).

Every engine script (and the `mechrecon equations` text) is rendered here, so that all Singular and
Macaulay2 code lives in templates/ and is loaded the same way. Engine scripts start with one header
comment line naming the mechrecon version that wrote them (`// mechrecon 0.1.0: <purpose>` in
Singular, `-- mechrecon 0.1.0: <purpose>` in Macaulay2); that line is the only part of a rendered
script that changes with the version, and `without_version` drops it (for keys that should survive
a version bump).
"""

from __future__ import annotations

import re
from functools import cache
from typing import Optional

import jinja2

from mechrecon.resources import cache_dir, private_folders, templates_dir

ENGINE_FOLDERS = ("singular", "macaulay2")

# The header line of an engine script: a comment ("//" Singular, "--" Macaulay2), the version,
# the purpose.
VERSION_LINE = re.compile(r"^(//|--) mechrecon \S+: ")


def _primes_to(limit: int) -> list[int]:
    sieve = bytearray([1]) * (limit + 1)
    sieve[:2] = b"\0\0"
    for p in range(2, int(limit**0.5) + 1):
        if sieve[p]:
            sieve[p * p :: p] = bytearray(len(range(p * p, limit + 1, p)))
    return [p for p in range(limit + 1) if sieve[p]]


_SMALL_PRIMES = _primes_to(3163)  # trial divisors for numbers below 10^7


def _prime_after(n: int) -> int:
    n += 1
    while any(n % p == 0 for p in _SMALL_PRIMES if p * p <= n):
        n += 1
    return n


# The point at which every script evaluates the polynomials it prints, for the check after each record
# (mechrecon.engines.checks): the k-th variable of a ring takes CHECK_POINT[k - 1]. Primes, so that
# different monomials take different values; large and scattered (a multiplicative hash of k), so
# that small polynomials (u2+1, u3-1) do not share a value and swap unnoticed.
CHECK_POINT = tuple(_prime_after(10**6 + (k * 2654435761) % (9 * 10**6)) for k in range(1, 81))


class _CompiledTemplates(jinja2.FileSystemBytecodeCache):
    """The templates compiled to Python code, kept between runs as Python keeps its .pyc files:
    compiling them is a noticeable part of a small analysis. Jinja uses an entry only when its
    template's source checksum, Jinja's and Python's versions match. An entry that cannot be read
    or written is compiled afresh, never a failure."""

    def load_bytecode(self, bucket: jinja2.bccache.Bucket) -> None:
        try:
            super().load_bytecode(bucket)
        except Exception:  # noqa: BLE001 - unreadable, cut short, not a pickle: compile afresh
            bucket.reset()

    def dump_bytecode(self, bucket: jinja2.bccache.Bucket) -> None:
        try:
            super().dump_bytecode(bucket)
        except OSError:
            pass


def _compiled_templates() -> Optional[_CompiledTemplates]:
    folder = cache_dir() / "templates"
    try:
        private_folders(folder)
    except OSError:
        return None
    return _CompiledTemplates(str(folder))


@cache
def environment(folder: str) -> jinja2.Environment:
    """The environment of templates/<folder>/: undefined names are errors, nothing is escaped (the
    templates substitute only numbers and polynomials mechrecon generated), trailing newlines kept."""
    if folder not in ENGINE_FOLDERS:
        raise ValueError(f"no engine templates in {folder!r} (one of {', '.join(ENGINE_FOLDERS)})")
    env = jinja2.Environment(
        loader=jinja2.FileSystemLoader(str(templates_dir() / folder)),
        undefined=jinja2.StrictUndefined,
        autoescape=False,
        keep_trailing_newline=True,
        bytecode_cache=_compiled_templates(),
    )
    env.globals["check_point"] = CHECK_POINT
    return env


def render(folder: str, name: str, **context: object) -> str:
    """templates/<folder>/<name> rendered with `context`."""
    return environment(folder).get_template(name).render(**context)


def without_version(script: str) -> str:
    """`script` without its version header line (the first line, when it is one)."""
    first, newline, rest = script.partition("\n")
    return rest if VERSION_LINE.match(first) else script

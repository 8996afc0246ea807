"""A cache of engine outputs and of whole analyses, keyed by everything that determines them.

The key is a SHA-256 of the rendered script (which holds the polynomials, the field, the algorithm, the
strategy and the random seed), the engine and its version, and the mechrecon version. A hit replays the
recorded output through the same parser, so cached and fresh results go through identical code.
Entries are written to a temporary file and renamed into place, so concurrent runs never see half an
entry. An entry that cannot be read back whole, or that another version wrote, is a miss. The folder is
made private (0700): it holds the user's mechanisms and pickles this tool loads. A cache that cannot be
written (read-only, full) is said once, and the run goes on without it.
"""

from __future__ import annotations

import hashlib
import json
import shutil
import sys
from pathlib import Path
from typing import Optional

from mechrecon import __version__
from mechrecon.files import write_atomically
from mechrecon.resources import cache_dir, private_folders

# Bumped whenever what an entry holds changes, so that older entries are never misread.
FORMAT = 3


def cache_key(script: str, engine_version: str) -> str:
    """`engine_version`: the engine's name and version ("singular 4.3.1")."""
    digest = hashlib.sha256()
    for part in (f"format {FORMAT}", __version__, engine_version, script):
        digest.update(part.encode("utf-8"))
        digest.update(b"\0")
    return digest.hexdigest()


def load(key: str) -> Optional[tuple[str, str]]:
    """(name of the script that produced it, output), or None."""
    path = cache_dir() / key[:2] / f"{key}.json"
    try:
        entry = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None
    if (
        not isinstance(entry, dict)
        or entry.get("format") != FORMAT
        or entry.get("mechrecon") != __version__
    ):
        return None
    name, output = entry.get("name"), entry.get("output")
    return (name, output) if isinstance(name, str) and isinstance(output, str) else None


def store(key: str, name: str, output: str, seconds: float) -> None:
    entry = {
        "format": FORMAT,
        "mechrecon": __version__,
        "seconds": seconds,
        "name": name,
        "output": output,
    }
    _write(cache_dir() / key[:2] / f"{key}.json", json.dumps(entry).encode("utf-8"))


# --- whole analyses --------------------------------------------------------------------------------------
# A repeated run of the same mechanism skips every stage, not only the engine runs: replaying the outputs
# still leaves the Python stages to run (circuits continuation, verification, interpretation). The key
# holds a digest of mechrecon's own code and templates, so a changed stage never replays an old result;
# an entry is a pickle of the Analysis, written by this tool into the user's own cache folder only.


def code_digest() -> str:
    """SHA-256 of mechrecon's modules and templates (read once per process)."""
    if not _DIGEST:
        from mechrecon.resources import templates_dir

        digest = hashlib.sha256()
        package = Path(__file__).resolve().parent.parent  # the mechrecon package
        files = sorted(package.rglob("*.py")) + sorted(templates_dir().rglob("*.j2"))
        for path in files:
            digest.update(str(path.relative_to(path.parent.parent)).encode("utf-8") + b"\0")
            digest.update(path.read_bytes() + b"\0")
        _DIGEST.append(digest.hexdigest())
    return _DIGEST[0]


_DIGEST: list = []


def result_key(*parts: str) -> str:
    digest = hashlib.sha256()
    for part in (f"format {FORMAT}", "analysis", __version__, code_digest()) + parts:
        digest.update(part.encode("utf-8"))
        digest.update(b"\0")
    return digest.hexdigest()


def load_result(key: str):
    """The Analysis stored under `key`, or None (also for an entry that no longer unpickles)."""
    import pickle

    path = cache_dir() / "results" / key[:2] / f"{key}.pickle"
    try:
        entry = pickle.loads(path.read_bytes())
    except (
        Exception
    ):  # none yet, an entry from other code (the digest should prevent it), a damaged file
        return None
    if (
        not isinstance(entry, dict)
        or entry.get("format") != FORMAT
        or entry.get("mechrecon") != __version__
    ):
        return None
    return entry.get("analysis")


def store_result(key: str, analysis) -> None:
    import pickle

    entry = {"format": FORMAT, "mechrecon": __version__, "analysis": analysis}
    _write(cache_dir() / "results" / key[:2] / f"{key}.pickle", pickle.dumps(entry, protocol=4))


_UNWRITABLE: list = []  # the first failure to write; once set, no more writes are tried


def _write(path: Path, data: bytes) -> None:
    if _UNWRITABLE:
        return
    try:
        private_folders(path.parent)
        write_atomically(path, data)  # concurrent runs never see half an entry
    except OSError as error:  # a cache that cannot be written is no reason to fail an analysis
        _UNWRITABLE.append(error)
        reason = error.strerror or str(error)
        sys.stderr.write(
            f"mechrecon: warning: cannot write the cache in {cache_dir()} ({reason}); "
            "going on without caching\n"
        )


def info() -> dict:
    root = cache_dir()
    entries = (
        (list(root.glob("*/*.json")) + list(root.glob("results/*/*.pickle")))
        if root.is_dir()
        else []
    )
    return {
        "path": str(root),
        "entries": len(entries),
        "bytes": sum(p.stat().st_size for p in entries),
    }


def clear() -> int:
    count = info()["entries"]
    shutil.rmtree(cache_dir(), ignore_errors=True)
    return count

"""Where the templates and the built-in mechanisms live: inside the installed package, or beside it
in a source checkout (pyproject maps the top-level folders into the wheel as mechrecon/templates and
mechrecon/mechanisms); and where the user's cache lives ($XDG_CACHE_HOME/mechrecon)."""

from __future__ import annotations

import os
from pathlib import Path

_PACKAGE = Path(__file__).resolve().parent


def _first_existing(*candidates: Path) -> Path:
    for candidate in candidates:
        if candidate.is_dir():
            return candidate
    return candidates[-1]


def templates_dir() -> Path:
    return _first_existing(_PACKAGE / "templates", _PACKAGE.parent / "templates")


def mechanisms_dir() -> Path:
    return _first_existing(_PACKAGE / "mechanisms", _PACKAGE.parent / "mechanisms")


def cache_dir() -> Path:
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return Path(base) / "mechrecon"


def private_folders(folder: Path) -> None:
    """Make `folder` (inside cache_dir()) and the cache folders above it that are missing, each for
    its owner alone: the cache holds the user's mechanisms and files this tool loads as code."""
    root = cache_dir()
    root.parent.mkdir(parents=True, exist_ok=True)  # $XDG_CACHE_HOME itself is the user's
    current = root
    for part in ("",) + folder.relative_to(root).parts:
        current = current / part if part else root
        if not current.is_dir():
            current.mkdir(mode=0o700, exist_ok=True)
            os.chmod(current, 0o700)  # mkdir's mode is narrowed by the umask; be exact

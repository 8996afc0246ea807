"""Engine processes (Singular, Macaulay2): started in a session of their own, so that a timeout, Ctrl-C
or SIGTERM kills the whole process group, children included; every live one is known, so that an
interrupt ends them all.

A session of its own also means that no signal to the analysing process reaches an engine, so an
analysing process killed outright (SIGKILL, out of memory, a cluster worker that dies) could leave
its engines running. On Linux each engine therefore asks the kernel for SIGKILL when its parent dies
(prctl PR_SET_PDEATHSIG). The kernel sends it when the *thread* that started the engine ends, not
the process: every engine is started by the thread that then waits for it (run.run_script, the
candidates of a race), so that thread lives as long as the engine is wanted.
"""

from __future__ import annotations

import os
import shutil
import signal
import subprocess
import sys
import threading
from typing import Callable, Optional

_LIVE: set[subprocess.Popen] = set()
_LIVE_LOCK = threading.Lock()
# Set by kill_all: an engine killed then is no failure to keep scripts for, and no engine starts until
# the next top-level analysis clears it (clear_interrupt).
INTERRUPTED = threading.Event()


PR_SET_PDEATHSIG = 1  # linux/prctl.h


def _death_signal() -> Optional[Callable[[], None]]:
    """A preexec_fn that makes the child get SIGKILL when the thread that started it ends; None
    where there is no prctl (not Linux). The C function is found here, in the parent: the child
    between fork and exec only calls it."""
    if not sys.platform.startswith("linux"):
        return None
    import ctypes

    try:
        prctl = ctypes.CDLL(None, use_errno=True).prctl
    except (OSError, AttributeError):
        return None
    prctl.argtypes = [ctypes.c_int, ctypes.c_ulong, ctypes.c_ulong, ctypes.c_ulong, ctypes.c_ulong]
    prctl.restype = ctypes.c_int
    parent = os.getpid()

    def ask() -> None:
        prctl(PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0)
        if os.getppid() != parent:  # the parent died before prctl took effect
            os._exit(1)

    return ask


_DEATH_SIGNALS: dict[int, Optional[Callable[[], None]]] = {}  # per process (fork copies the dict)


def death_signal() -> Optional[Callable[[], None]]:
    pid = os.getpid()
    if pid not in _DEATH_SIGNALS:
        _DEATH_SIGNALS[pid] = _death_signal()
    return _DEATH_SIGNALS[pid]


def _before_exec(*steps: Optional[Callable[[], None]]) -> Optional[Callable[[], None]]:
    """One preexec_fn that runs each of `steps` (the memory limit, the death signal) in the child."""
    chosen = [step for step in steps if step is not None]
    if len(chosen) <= 1:
        return chosen[0] if chosen else None

    def run() -> None:
        for step in chosen:
            step()

    return run


def start(argv, cwd, merge_stderr: bool = True, address_space=None) -> subprocess.Popen:
    """`address_space`: the RLIMIT_AS of the process in bytes (engines.limits), or None."""
    from mechrecon.engines.limits import preexec
    from mechrecon.errors import EngineError

    with _LIVE_LOCK:
        if (
            INTERRUPTED.is_set()
        ):  # after an interrupt no new engine starts (a worker thread may still try)
            raise EngineError("interrupted")
    proc = subprocess.Popen(
        argv,
        cwd=cwd,
        stdin=subprocess.DEVNULL,
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT if merge_stderr else subprocess.PIPE,
        text=True,
        start_new_session=True,
        preexec_fn=_before_exec(preexec(address_space), death_signal()),
    )
    with _LIVE_LOCK:
        _LIVE.add(proc)
        late = INTERRUPTED.is_set()
    if late:  # kill_all ran while this one was starting
        kill_group(proc)
        with _LIVE_LOCK:
            _LIVE.discard(proc)
        raise EngineError("interrupted")
    return proc


def communicate(proc: subprocess.Popen, timeout: float):
    try:
        return proc.communicate(timeout=timeout)
    except BaseException:  # timeout, Ctrl-C and friends: never leave the engine running
        kill_group(proc)
        raise
    finally:
        with _LIVE_LOCK:
            _LIVE.discard(proc)


def kill_group(proc: subprocess.Popen) -> None:
    end_group(proc)
    proc.communicate()  # reap it and close the pipes


def end_group(proc: subprocess.Popen) -> None:
    """SIGKILL the process group of `proc` without waiting: the thread that runs it reaps it."""
    signal_group(proc, signal.SIGKILL)


def signal_group(proc: subprocess.Popen, signum: int) -> None:
    """Send `signum` to the process group of `proc`; nothing when it has ended already."""
    try:
        os.killpg(proc.pid, signum)
    except (ProcessLookupError, PermissionError):
        pass


def kill_all() -> None:
    """End every engine process still running (the worker threads of a batch, on Ctrl-C)."""
    INTERRUPTED.set()
    with _LIVE_LOCK:
        running = list(_LIVE)
    for proc in running:
        end_group(proc)


def clear_interrupt() -> None:
    """A new top-level analysis begins: an earlier interrupt (kill_all) is over, engines may start again."""
    INTERRUPTED.clear()


def find_binary(explicit, variable: str, default: str, label: str, option: str, hint: str) -> str:
    """The engine binary: `explicit` (the command-line option), else $variable, else `default` on PATH."""
    from mechrecon.errors import EngineError

    candidate = explicit or os.environ.get(variable)
    if candidate:
        path = shutil.which(candidate) if os.sep not in candidate else candidate
        if not path or not os.path.isfile(path) or not os.access(path, os.X_OK):
            raise EngineError(
                f"{label} not found at '{candidate}' (from {option} or {variable}); {hint}"
            )
        return path
    path = shutil.which(default)
    if not path:
        raise EngineError(f"{label} is not installed or not on PATH; {hint}")
    return path

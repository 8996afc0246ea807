"""Run several equivalent scripts at once, for any engine; the first to finish wins and the others are
killed.

No single strategy is fast everywhere (the 7R, the Bricard linkages and the split-link 8R each favour
another one: benchmarks/RESULTS.md). Racing them on the machine's cores costs at most the fastest one's
time (plus sharing a core), instead of the slowest one's. A costly fallback may start late (its
Candidate.delay), so that the cheap candidates keep the cores when they are fast. When it starts on a
machine whose cores are all taken by the race, the last-listed running candidate is paused (SIGSTOP)
for it, and goes on (SIGCONT) when another candidate fails: more racers than cores would only share
them, and slow the fallback that the delay has shown to be needed.
"""

from __future__ import annotations

import queue
import signal
import subprocess
import threading
import time
from collections.abc import Sequence
from typing import Optional

from mechrecon.engines import run
from mechrecon.engines.base import Candidate, Profile, RunResult
from mechrecon.engines.limits import cores
from mechrecon.engines.processes import end_group, signal_group
from mechrecon.errors import EngineError


class _Seats:
    """The race's running engines, one per candidate index, and which of them are paused: a late
    candidate takes a core from the last-listed running one; a failure gives it back."""

    def __init__(self, cores: int):
        self.cores = cores
        self.running: dict[int, subprocess.Popen] = {}
        self.paused: list[int] = []
        self.lock = threading.Lock()

    def started(self, index: int, proc) -> None:
        with self.lock:
            self.running[index] = proc

    def make_room(self) -> None:
        """Pause running candidates until one core is free for a late one."""
        with self.lock:
            active = sorted(i for i in self.running if i not in self.paused)
            while active and len(active) >= self.cores:
                last = active.pop()
                signal_group(self.running[last], signal.SIGSTOP)
                self.paused.append(last)

    def ended(self, index: int) -> None:
        """Candidate `index` is done (failed or cancelled): a paused one takes its core back."""
        with self.lock:
            self.running.pop(index, None)
            if index in self.paused:
                self.paused.remove(index)
            elif self.paused:
                first = min(self.paused)
                self.paused.remove(first)
                signal_group(self.running[first], signal.SIGCONT)


def race(
    profile: Profile,
    candidates: Sequence[Candidate],
    timeout: float,
    keep_dir=None,
    on_start=None,
    cancel=None,
) -> tuple[Candidate, RunResult]:
    """(candidate, result) of the first candidate to succeed; EngineError if all fail.
    A candidate with a delay starts only after that many seconds, if no other has won by then, or at
    once when every candidate without a delay has failed; it gets what is left of `timeout`. A lone
    candidate runs at once (nothing to wait for), as run_script runs it, with `on_start` and `cancel`
    (see there)."""
    if len(candidates) == 1:
        only = candidates[0]
        return only, run.run_script(
            profile,
            only.script,
            timeout,
            keep_dir=keep_dir,
            name=only.name,
            on_start=on_start,
            cancel=cancel,
        )
    cancel = threading.Event()
    # set when every undelayed candidate has failed (or the race is over): late ones stop waiting
    hurry = threading.Event()
    undelayed = sum(1 for c in candidates if c.delay <= 0)
    processes: list = []
    lock = threading.Lock()
    results: queue.Queue = queue.Queue()
    seats = _Seats(cores())

    def register(index: int, proc) -> None:
        with lock:
            processes.append(proc)
            late = cancel.is_set()
        if late:
            end_group(proc)
        else:
            seats.started(index, proc)

    def runner(index: int, candidate: Candidate) -> None:
        started = time.monotonic()
        if candidate.delay > 0:
            hurry.wait(candidate.delay)
            if not cancel.is_set():
                seats.make_room()
        if cancel.is_set():
            results.put((candidate, None, None))
            return
        waited = time.monotonic() - started
        outcome: tuple[Candidate, Optional[RunResult], Optional[BaseException]]
        outcome = (candidate, None, None)
        try:
            outcome = (
                candidate,
                run.run_script(
                    profile,
                    candidate.script,
                    max(timeout - waited, 1.0),
                    keep_dir=keep_dir,
                    name=candidate.name,
                    cancel=cancel,
                    on_start=lambda proc: register(index, proc),
                ),
                None,
            )
        except run.Cancelled:
            pass
        except BaseException as error:  # reported to the caller through the queue
            outcome = (candidate, None, error)
        if outcome[1] is None:
            seats.ended(index)
        results.put(outcome)

    threads = [
        threading.Thread(target=runner, args=(i, c), daemon=True) for i, c in enumerate(candidates)
    ]
    errors = []
    winner = None
    try:
        # started inside the try: an interrupt between two starts still cancels the started ones
        for thread in threads:
            thread.start()
        for _ in threads:
            candidate, result, error = results.get()
            if result is not None:
                winner = (candidate, result)
                break
            if error is not None:
                errors.append(error)
            if candidate.delay <= 0:
                undelayed -= 1
                if undelayed == 0:
                    hurry.set()
    finally:
        cancel.set()
        hurry.set()
        with lock:
            for proc in processes:
                end_group(proc)
        for thread in threads:
            if thread.ident is not None:  # started
                thread.join()
    if winner is not None:
        return winner
    first = errors[0] if errors else EngineError("every strategy was cancelled")
    if isinstance(first, EngineError):
        raise first
    raise EngineError(f"a strategy failed: {first}") from first

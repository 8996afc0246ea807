"""The race (any engine): the first script to finish wins, the others are killed, failures fall through."""

import stat
import time

import pytest

from mechrecon.engines.base import Candidate
from mechrecon.engines.race import race
from mechrecon.engines.singular import PROFILE
from mechrecon.errors import EngineError

FAKE = """#!/bin/sh
script="$5"
case "$(cat "$script")" in
  slow*) echo $$ > "{pids}/slow.pid"; sleep 30; echo "@@MECHRECON done 1";;
  fail*) echo "   ? error occurred in script";;
  waitflag*) echo $$ > "{pids}/slow.pid"; while [ ! -e "{pids}/flag" ]; do sleep 0.05; done
    echo "@@MECHRECON resumed"; echo "@@MECHRECON done 1";;
  look*) while [ ! -s "{pids}/slow.pid" ]; do sleep 0.05; done
    sed 's/.*) //' "/proc/$(cat "{pids}/slow.pid")/stat" | cut -c1 > "{pids}/state"
    touch "{pids}/flag"
    case "$(cat "$script")" in *fails*) echo "   ? error occurred in script";; esac
    echo "@@MECHRECON looked"; echo "@@MECHRECON done 1";;
  after*) while [ ! -s "{pids}/slow.pid" ]; do sleep 0.05; done
    echo "@@MECHRECON fast"; echo "@@MECHRECON done 1";;
  *) echo "@@MECHRECON fast"; echo "@@MECHRECON done 1";;
esac
"""


@pytest.fixture
def fake(tmp_path):
    path = tmp_path / "Singular"
    path.write_text(FAKE.replace("{pids}", str(tmp_path)))
    path.chmod(path.stat().st_mode | stat.S_IEXEC)
    return PROFILE.at(str(path)), tmp_path


def _candidates(*pairs, **delays):
    return [Candidate(name, script, delay=delays.get(name, 0.0)) for name, script in pairs]


def _alive(pid):
    try:
        with open(f"/proc/{pid}/stat") as f:
            return f.read().rsplit(") ", 1)[1][0] not in "ZX"
    except FileNotFoundError:
        return False


def test_first_to_finish_wins_and_the_loser_is_killed(fake):
    profile, folder = fake
    start = time.monotonic()
    # "after" finishes once "slow" has started, so the loser is surely running when it is killed
    winner, result = race(profile, _candidates(("slow", "slow"), ("fast", "after")), timeout=60)
    assert winner.name == "fast" and "@@MECHRECON fast" in result.output
    assert time.monotonic() - start < 20
    pid = int((folder / "slow.pid").read_text())
    time.sleep(0.2)
    assert not _alive(pid)


def test_a_failing_candidate_does_not_hide_a_good_one(fake):
    profile, _ = fake
    winner, _ = race(profile, _candidates(("fail", "fail"), ("fast", "fast")), timeout=60)
    assert winner.name == "fast"


def test_all_failing_raises_the_engine_error(fake):
    profile, _ = fake
    with pytest.raises(EngineError, match="reported an error"):
        race(profile, _candidates(("fail", "fail"), ("fail2", "fail again")), timeout=60)


def test_a_late_candidate_never_starts_when_another_wins_first(fake):
    profile, folder = fake
    winner, _ = race(profile, _candidates(("fast", "fast"), ("late", "slow"), late=0.5), timeout=60)
    assert winner.name == "fast"
    time.sleep(1.0)  # past the delay: the late candidate was cancelled, not started
    assert not (folder / "slow.pid").exists()


def test_a_late_candidate_starts_at_once_when_the_others_fail(fake):
    profile, _ = fake
    start = time.monotonic()
    winner, _ = race(
        profile, _candidates(("fail", "fail"), ("late", "fast"), late=30.0), timeout=60
    )
    # it did not wait out its delay: nothing was left to give the cores to
    assert winner.name == "late" and time.monotonic() - start < 20


def test_a_late_candidate_waits_its_delay_while_another_runs(fake):
    profile, _ = fake
    start = time.monotonic()
    winner, _ = race(profile, _candidates(("slow", "slow"), ("late", "fast"), late=0.5), timeout=60)
    assert winner.name == "late" and time.monotonic() - start >= 0.5


def test_a_late_candidate_pauses_the_last_running_one_when_the_cores_are_taken(fake, monkeypatch):
    profile, folder = fake
    monkeypatch.setattr("mechrecon.engines.race.cores", lambda: 1)
    winner, result = race(
        profile, _candidates(("first", "waitflag"), ("late", "look"), late=0.5), timeout=60
    )
    assert winner.name == "late" and "@@MECHRECON looked" in result.output
    assert (folder / "state").read_text().strip() == "T"  # stopped while the late one ran


def test_a_paused_candidate_goes_on_when_the_late_one_fails(fake, monkeypatch):
    profile, folder = fake
    monkeypatch.setattr("mechrecon.engines.race.cores", lambda: 1)
    winner, result = race(
        profile, _candidates(("first", "waitflag"), ("late", "look fails"), late=0.5), timeout=60
    )
    assert (folder / "state").read_text().strip() == "T"
    assert winner.name == "first" and "@@MECHRECON resumed" in result.output


def test_a_late_candidate_pauses_nothing_while_a_core_is_free(fake, monkeypatch):
    profile, folder = fake
    monkeypatch.setattr("mechrecon.engines.race.cores", lambda: 2)
    winner, _ = race(
        profile, _candidates(("first", "waitflag"), ("late", "look"), late=0.5), timeout=60
    )
    assert winner.name == "late" and (folder / "state").read_text().strip() in ("S", "R")

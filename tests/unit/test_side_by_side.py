"""`wvb.side_by_side`: the second part in a forked process, its value or its error here."""

from __future__ import annotations

import os
import signal
import time

import pytest

import wvb.side_by_side as sbs

forks = pytest.mark.skipif(not sbs.can_fork(), reason="this system does not fork, or has one core")


@forks
def test_both_values_come_back_and_the_second_part_ran_in_another_process():
    here, there = sbs.side_by_side(os.getpid, lambda: {"pid": os.getpid(), "paths": ["a.png"]})
    assert here == os.getpid()
    assert there["pid"] != os.getpid() and there["paths"] == ["a.png"]


@forks
def test_the_two_parts_run_at_the_same_time(tmp_path):
    # each part waits until the other has started: one after the other would time out
    def part(mine: str, other: str) -> bool:
        (tmp_path / mine).touch()
        deadline = time.monotonic() + 20.0
        while not (tmp_path / other).exists():
            if time.monotonic() > deadline:
                return False
            time.sleep(0.01)
        return True

    assert sbs.side_by_side(lambda: part("here", "there"), lambda: part("there", "here")) == (
        True,
        True,
    )


@forks
def test_an_error_of_the_second_part_is_raised_here_with_its_type_and_a_note():
    def fail() -> None:
        raise OSError(28, "No space left on device")

    with pytest.raises(OSError, match="No space left") as info:
        sbs.side_by_side(lambda: 1, fail, "the plots")
    assert any("in the process writing the plots" in note for note in info.value.__notes__)


@forks
def test_an_error_here_is_raised_once_the_second_part_has_ended(tmp_path):
    def slow() -> None:
        time.sleep(0.5)
        (tmp_path / "done").touch()

    def fail() -> None:
        raise ValueError("here")

    with pytest.raises(ValueError, match="here"):
        sbs.side_by_side(fail, slow)
    assert (tmp_path / "done").exists()


@forks
def test_a_child_killed_by_a_signal_is_an_error_naming_it():
    with pytest.raises(RuntimeError, match=r"the figures ended without a result .*signal 9"):
        sbs.side_by_side(lambda: 1, lambda: os.kill(os.getpid(), signal.SIGKILL))


@forks
def test_an_unpicklable_value_is_an_error_with_its_text():
    with pytest.raises(RuntimeError, match="PicklingError|lambda"):
        sbs.side_by_side(lambda: 1, lambda: lambda: 2)


def test_without_fork_the_parts_run_here_one_after_the_other(monkeypatch):
    monkeypatch.setattr(sbs, "can_fork", lambda: False)
    order: list[str] = []
    here, there = sbs.side_by_side(
        lambda: order.append("here") or os.getpid(), lambda: order.append("there") or os.getpid()
    )
    assert here == there == os.getpid()
    assert order == ["here", "there"]


class _Unusable:
    """A stand-in for a progress display's proxy of a stream (its lock held by another thread)."""

    def write(self, text: str) -> int:
        raise RuntimeError("the proxy was used")

    def flush(self) -> None:
        pass


@forks
def test_the_child_writes_to_the_process_streams_not_to_the_parents_proxies(monkeypatch):
    import sys

    monkeypatch.setattr(sys, "stderr", _Unusable())
    monkeypatch.setattr(sys, "stdout", _Unusable())

    def chatty() -> str:
        print("a library's warning", file=sys.stderr)
        return "drawn"

    assert sbs.side_by_side(lambda: "written", chatty) == ("written", "drawn")


class _Stubborn(Exception):
    """An exception whose constructor takes arguments of its own: it does not unpickle."""

    def __init__(self, message: str, step: int) -> None:
        super().__init__(message)
        self.step = step


@forks
def test_an_error_that_does_not_unpickle_arrives_with_its_type_and_message():
    def fail() -> None:
        raise _Stubborn("diverged", 12)

    # where a library registers a reducer for every exception (tblib, with Dask) it comes back
    # as itself; else as a RuntimeError with its type and message
    with pytest.raises((RuntimeError, _Stubborn), match="diverged") as info:
        sbs.side_by_side(lambda: 1, fail, "the plots")
    assert isinstance(info.value, _Stubborn) or str(info.value) == "_Stubborn: diverged"
    assert any("in the process writing the plots" in note for note in info.value.__notes__)


@forks
def test_a_failed_fork_runs_the_parts_one_after_the_other(monkeypatch):
    def no_fork() -> int:
        raise OSError(12, "Cannot allocate memory")

    monkeypatch.setattr(os, "fork", no_fork)
    assert sbs.side_by_side(os.getpid, os.getpid) == (os.getpid(), os.getpid())

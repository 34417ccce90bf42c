"""Two independent parts of a command's last stage at once: one here, one in a forked process.

A command ends by writing files that read the same results but not each other: results.nc and
the figures of a run, sweep.nc and the plots of a study. Each part keeps one core busy for one to
two seconds. Where the system forks (Linux) and the process may use more than one core, the
second part runs in a child process forked for it, which shares the results without copying or
pickling them and sends back only its return value; elsewhere the two run one after the other.
The child writes its files as this process would (atomically), and an exception it raises is
raised here, as if the part had run here.
"""

from __future__ import annotations

import os
import pickle
import sys
import traceback
import warnings
from collections.abc import Callable
from typing import TypeVar

from wvb.background import wait_for_imports

First = TypeVar("First")
Second = TypeVar("Second")


def can_fork() -> bool:
    """Whether `side_by_side` forks: on Linux, with more than one usable core."""
    if not sys.platform.startswith("linux") or not hasattr(os, "fork"):
        return False
    return len(os.sched_getaffinity(0)) > 1


def side_by_side(
    here: Callable[[], First], there: Callable[[], Second], what: str = "the figures"
) -> tuple[First, Second]:
    """`(here(), there())`, `there` in a forked child process while `here` runs in this one.

    Parameters
    ----------
    here, there : callable
        The two parts, without arguments. `there`'s return value and any exception it raises
        must pickle (paths, dicts of paths, the usual exceptions).
    what : str
        What `there` makes, for the message of a child that dies without a result.

    Raises
    ------
    The exception of `here`, else that of `there`; RuntimeError when the child process ends
    without a result (killed by a signal, say). Both parts have ended when this returns or
    raises.
    """
    if not can_fork():
        return here(), there()
    wait_for_imports()
    sys.stdout.flush()  # the child starts with empty buffers: nothing of ours is written twice
    sys.stderr.flush()
    read_end, write_end = os.pipe()
    with warnings.catch_warnings():
        # Python 3.12 and later warn of fork in a process with threads (a study's closing Dask
        # client, a progress spinner): the child runs `there` alone and touches nothing of theirs
        warnings.simplefilter("ignore", DeprecationWarning)
        pid = os.fork()
    if pid == 0:
        os.close(read_end)
        _child(there, write_end, what)
    os.close(write_end)
    try:
        first = here()
    except BaseException:
        try:
            _collect(pid, read_end, what)
        except RuntimeError:  # the child's failure too: the first error is the one raised
            pass
        raise
    return first, _outcome(_collect(pid, read_end, what), what)


def _child(there: Callable[[], Second], fd: int, what: str) -> None:
    """Run `there` in the forked child, send (ok, value or exception) through `fd`, and end the
    process without running the parent's exit handlers."""
    # the process's own streams, not a progress display's proxies of them: those take a lock
    # that another thread of the parent may have held at the fork
    if sys.__stdout__ is not None and sys.__stderr__ is not None:
        sys.stdout, sys.stderr = sys.__stdout__, sys.__stderr__
    try:
        try:
            outcome: tuple[bool, object] = (True, there())
        except BaseException as exc:  # noqa: BLE001 (raised again in the parent)
            exc.add_note(f"in the process writing {what}:\n{traceback.format_exc()}")
            outcome = (False, exc)
        try:
            payload = pickle.dumps(outcome)
        except Exception:  # noqa: BLE001 (an unpicklable value or exception: its text)
            kind = "result" if outcome[0] else "error"
            message = f"the process writing {what} gave a {kind} that does not pickle"
            payload = pickle.dumps((False, RuntimeError(f"{message}: {outcome[1]!r}")))
        with os.fdopen(fd, "wb") as pipe:
            pipe.write(payload)
        sys.stdout.flush()
        sys.stderr.flush()
    finally:
        os._exit(0)


def _collect(pid: int, fd: int, what: str) -> bytes:
    """The child's payload (read to its end), once the child has ended."""
    with os.fdopen(fd, "rb") as pipe:
        payload = pipe.read()
    _, status = os.waitpid(pid, 0)
    if not payload:
        code = os.waitstatus_to_exitcode(status)
        how = f"killed by signal {-code}" if code < 0 else f"exit code {code}"
        raise RuntimeError(f"the process writing {what} ended without a result ({how})")
    return payload


def _outcome(payload: bytes, what: str):
    """The child's return value, or its exception raised here."""
    try:
        ok, value = pickle.loads(payload)
    except Exception as exc:  # noqa: BLE001 (an exception that does not unpickle)
        raise RuntimeError(f"the process writing {what} failed, and its error is unreadable "
                           f"({exc!r})") from None  # fmt: skip
    if ok:
        return value
    raise value

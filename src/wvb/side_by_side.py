"""Two independent parts of a command's last stage at once: one here, one in a forked process.

A command ends by writing files that read the same results but not each other: results.nc and
the figures of a run, sweep.nc and the plots of a study. Each part keeps one core busy for one to
two seconds. Where the system forks (Linux) and the process may use more than one core, the
second part runs in a child process forked for it, which shares the results without copying or
pickling them and sends back only its return value; elsewhere, or when the fork fails, the two
run one after the other. The child writes its files as this process would (atomically), and an
exception it raises is raised here, as if the part had run here. A child whose parent is killed
finishes its part and ends.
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

# Python 3.12 and later warn of a fork in a process with threads (a study's closing Dask client, a
# progress spinner): the child runs its part alone, on streams of its own, and touches nothing of
# theirs
warnings.filterwarnings("ignore", category=DeprecationWarning, module=r"wvb\.side_by_side")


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
        The two parts, without arguments. `there`'s return value should pickle (paths, dicts of
        paths); an exception of `there` that does not is raised here as a RuntimeError with its
        type and message.
    what : str
        What `there` makes, for the messages about the child.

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
    try:
        read_end, write_end = os.pipe()
    except OSError:
        return here(), there()
    try:
        pid = os.fork()
    except OSError:  # no memory or no process left for a child: one after the other
        os.close(read_end)
        os.close(write_end)
        return here(), there()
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
    return first, _outcome(_collect(pid, read_end, what))


def _child(there: Callable[[], Second], fd: int, what: str) -> None:
    """Run `there` in the forked child, send (ok, value or exception) through `fd`, and end the
    process without running the parent's exit handlers."""
    _own_streams()
    try:
        try:
            outcome: tuple[bool, object] = (True, there())
        except BaseException as exc:  # noqa: BLE001 (raised again in the parent)
            exc.add_note(f"in the process writing {what}:\n{traceback.format_exc()}")
            outcome = (False, exc)
        payload = _payload(outcome, what)
        with os.fdopen(fd, "wb") as pipe:
            pipe.write(payload)
        sys.stdout.flush()
        sys.stderr.flush()
    finally:
        os._exit(0)


def _own_streams() -> None:
    """Give the child stdout and stderr of its own on the same files: the parent's stream objects
    (or a progress display's proxies of them) take locks that another of its threads may have
    held at the fork."""
    for name, fd in (("stdout", 1), ("stderr", 2)):
        encoding = getattr(getattr(sys, f"__{name}__", None), "encoding", None) or "utf-8"
        try:
            stream = open(os.dup(fd), "w", buffering=1, encoding=encoding,  # noqa: SIM115
                          errors="backslashreplace")  # fmt: skip
        except OSError:  # no such file descriptor
            stream = open(os.devnull, "w", encoding="utf-8")  # noqa: SIM115
        setattr(sys, name, stream)


def _payload(outcome: tuple[bool, object], what: str) -> bytes:
    """The pickled outcome, made readable where it would not unpickle in the parent."""
    ok, value = outcome
    try:
        payload = pickle.dumps(outcome)
        pickle.loads(payload)  # an exception with arguments of its own may not come back
        return payload
    except Exception:  # noqa: BLE001 (its text instead)
        if ok:
            text = f"the process writing {what} gave a result that does not pickle: {value!r}"
        else:
            text = f"{type(value).__name__}: {value}"
        error = RuntimeError(text)
        for note in getattr(value, "__notes__", []):
            error.add_note(note)
        return pickle.dumps((False, error))


def _collect(pid: int, fd: int, what: str) -> bytes:
    """The child's payload (read to its end), once the child has ended."""
    try:
        with os.fdopen(fd, "rb") as pipe:
            payload = pipe.read()
    finally:
        _, status = os.waitpid(pid, 0)
    if not payload:
        code = os.waitstatus_to_exitcode(status)
        how = f"killed by signal {-code}" if code < 0 else f"exit code {code}"
        raise RuntimeError(f"the process writing {what} ended without a result ({how})")
    return payload


def _outcome(payload: bytes):
    """The child's return value, or its exception raised here."""
    ok, value = pickle.loads(payload)
    if ok:
        return value
    raise value

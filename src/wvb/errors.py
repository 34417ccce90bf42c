"""The exceptions that the command line turns into exit codes.

Inner code raises these; `wvb.cli` is the one place that turns them into a one-line message and an
exit status (2 for bad input, 3 for a numerical failure of the integrator).
"""

from __future__ import annotations

import errno

WRITE_FAILURES = frozenset({errno.ENOSPC, errno.EDQUOT, errno.EFBIG, errno.EROFS})
"""errno values of a file system that refuses a write: full, over quota, over a file size limit,
read-only. The command line answers them with exit 2 and the file's name, not as a bug."""


class WvbError(Exception):
    """Base of the errors that wvb reports to its user without a traceback."""

    exit_code = 1


class ScenarioError(WvbError):
    """Bad input: a scenario, study or file that cannot be used.

    The message names the key by its dotted path (or the file) and the reason, on one line.
    """

    exit_code = 2


class SimulationError(WvbError):
    """A numerical failure of the time integration (NaN, divergence, no convergence).

    Parameters
    ----------
    message : str
        What went wrong.
    step : int
        [-] Index of the time step at which it happened.
    time : float
        [s] Simulated time of that step.
    """

    exit_code = 3

    def __init__(self, message: str, step: int, time: float) -> None:
        super().__init__(f"{message} at step {step}, t = {time:.6g} s")
        self.step = step
        self.time = time


class OverturnedError(SimulationError):
    """The mean wind alone overturns a car: no static equilibrium exists at the start.

    A physical result, not a numerical failure (only under Hertz contact, where the windward
    wheels can lift: tight contact holds them on the rails). There is no time history to
    write. The exit status is that of a `SimulationError` (3: no complete results); studies tell
    it apart by `kind` (docs/solver.md, docs/studies.md).

    Parameters
    ----------
    message : str
        What overturns and how far an equilibrium exists.
    car : int
        [-] Index of the car (0-based).
    """

    kind = "overturned"

    def __init__(self, message: str, car: int) -> None:
        WvbError.__init__(self, f"{message}, at the start (t = 0 s)")
        self.step, self.time, self.car = 0, 0.0, car

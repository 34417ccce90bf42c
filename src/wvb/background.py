"""Loading modules in a background thread while the main thread computes or waits.

A command's last stage (results.nc, the figures, the report) needs xarray's NetCDF engine,
matplotlib and SciPy's signal tools: about two seconds of imports. A run's time loop releases
the interpreter (its compiled kernels run without the GIL) and a study's client only waits for
its workers, so those imports can proceed meanwhile on an idle core.
"""

from __future__ import annotations

import importlib
import threading
from collections.abc import Sequence

_started: list[threading.Thread] = []


def import_in_background(modules: Sequence[str]) -> threading.Thread:
    """Import `modules` in order in a daemon thread, and return it.

    Start it once the main thread has imported what it needs itself, so that the two threads do
    not enter the same packages at once. A module that fails to import here raises where it is
    imported for use.
    """

    def load() -> None:
        for name in modules:
            try:
                importlib.import_module(name)
            except Exception:  # noqa: BLE001, S112 (raised again where it is used)
                continue

    thread = threading.Thread(target=load, name="wvb-imports", daemon=True)
    thread.start()
    _started.append(thread)
    return thread


def wait_for_imports() -> None:
    """Wait until every `import_in_background` of this process has ended (before a fork: the
    child then finds each module whole)."""
    while _started:
        _started.pop().join()

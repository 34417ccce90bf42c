"""The OpenSeesPy script and its eigen-analysis in a process of their own.

A scenario's script is arbitrary Python (docs/security.md). Run in a child process it cannot hang
wvb (the child is killed after `bridge.timeout` s, on any thread, a Dask worker's too), end it
(`os._exit`, `sys.exit`, a crash of OpenSees' C++ are the child's end, reported as an input error
naming `bridge.script`), or fill the disk (each file the child writes, its printed output
included, is capped at OUTPUT_LIMIT bytes). The child runs
`python -m wvb.bridge.opensees_process REQUEST.json` in wvb's working folder and writes the modes
to an .npz file beside the request, or the error to `error.txt`.
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

from wvb.bridge.opensees import OpenSeesModes, modes_in_this_process
from wvb.errors import ScenarioError

OUTPUT_LIMIT = 64 * 2**20  # [bytes] the largest file the script's process may write
RESULT, ERROR, OUTPUT = "modes.npz", "error.txt", "output.txt"


def opensees_modes(
    script: Path,
    deck_nodes: list[int],
    n_modes: int | None,
    max_frequency: float | None,
    timeout: float | None = None,
) -> OpenSeesModes:
    """The mass-normalised modes of the script's model along the deck, computed in a child process
    that may run at most `timeout` s (None: no limit)."""
    with tempfile.TemporaryDirectory(prefix="wvb-opensees-") as tmp:
        folder = Path(tmp)
        request = folder / "request.json"
        request.write_text(json.dumps({
            "script": str(Path(script).resolve()), "deck_nodes": [int(n) for n in deck_nodes],
            "n_modes": n_modes, "max_frequency": max_frequency,
        }), encoding="utf-8")  # fmt: skip
        code = _run_child(request, folder / OUTPUT, timeout, Path(script).name)
        if (folder / ERROR).is_file():
            raise ScenarioError((folder / ERROR).read_text(encoding="utf-8").strip())
        if (folder / RESULT).is_file():
            with np.load(folder / RESULT) as data:
                return OpenSeesModes(**{name: data[name] for name in OpenSeesModes.__slots__})
        said = _last_line(folder / OUTPUT)
        raise ScenarioError(
            f"bridge.script: {Path(script).name} failed: its process ended ({_exit_text(code)}) "
            "without a model" + (f" (it printed: {said})" if said else "")
        )


def _run_child(request: Path, output: Path, timeout: float | None, name: str) -> int:
    """Run the child to its end or kill it (and what it started) after `timeout` s."""
    import wvb

    source_root = str(Path(wvb.__file__).resolve().parents[1])
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(p for p in (source_root, env.get("PYTHONPATH")) if p)
    with output.open("wb") as out:
        child = subprocess.Popen(
            [sys.executable, "-m", "wvb.bridge.opensees_process", str(request)],
            stdin=subprocess.DEVNULL, stdout=out, stderr=out, env=env, start_new_session=True,
        )  # fmt: skip
        try:
            return child.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            raise ScenarioError(
                f"bridge.script: {name} failed: it ran longer than bridge.timeout = {timeout:g} s"
            ) from None
        finally:  # the time limit, wvb itself interrupted, or what the script left running
            _kill_group(child)


def _kill_group(child: subprocess.Popen) -> None:
    """Kill the child's session (its own process group), whatever is left of it."""
    try:
        os.killpg(child.pid, signal.SIGKILL)
    except (ProcessLookupError, PermissionError):
        pass
    child.wait()


def _exit_text(code: int) -> str:
    if code < 0:
        return f"killed by signal {signal.Signals(-code).name}"
    return f"exit code {code}"


def _last_line(path: Path) -> str:
    try:
        with path.open("rb") as fh:
            fh.seek(max(0, path.stat().st_size - 4096))
            text = fh.read().decode("utf-8", "replace")
    except OSError:
        return ""
    lines = [ln.strip() for ln in text.splitlines() if ln.strip()]
    return lines[-1][:200] if lines else ""


def _child(request: Path) -> None:
    """The child's work: the modes to RESULT, or an input error's message to ERROR."""
    import resource

    signal.signal(signal.SIGXFSZ, signal.SIG_IGN)  # a write past the cap fails, not the process
    hard = resource.getrlimit(resource.RLIMIT_FSIZE)[1]
    cap = OUTPUT_LIMIT if hard == resource.RLIM_INFINITY else min(OUTPUT_LIMIT, hard)
    resource.setrlimit(resource.RLIMIT_FSIZE, (cap, hard))
    asked = json.loads(request.read_text(encoding="utf-8"))
    folder = request.parent
    try:
        modes = modes_in_this_process(Path(asked["script"]), asked["deck_nodes"],
                                      asked["n_modes"], asked["max_frequency"])  # fmt: skip
    except ScenarioError as exc:
        (folder / ERROR).write_text(str(exc), encoding="utf-8")
        return
    partial = folder / f".{RESULT}.tmp.npz"
    np.savez(partial, **{name: getattr(modes, name) for name in OpenSeesModes.__slots__})
    os.replace(partial, folder / RESULT)


if __name__ == "__main__":
    _child(Path(sys.argv[1]))

"""Run wvb commands as a user would, in one process under an address-space limit, each command
under a time limit; print what each gave as JSON.

    python limited_cli.py CASES.json RESULTS.json MEMORY_BYTES SECONDS

CASES.json: a list of {"args": [...], "file_size": bytes or null}. A command past its time limit
is stopped (TimeoutError); one past the memory limit fails to allocate (MemoryError): either is
recorded as the command's exception, never as a pass.
"""

from __future__ import annotations

import json
import resource
import signal
import sys
import time
import traceback


def _alarm(signum, frame):
    raise TimeoutError("the command ran past its time limit")


def main(cases_path: str, results_path: str, memory: int, seconds: int) -> None:
    resource.setrlimit(resource.RLIMIT_AS, (memory, memory))
    from typer.testing import CliRunner

    from wvb.cli import app

    runner = CliRunner()
    signal.signal(signal.SIGALRM, _alarm)
    signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
    file_limit = resource.getrlimit(resource.RLIMIT_FSIZE)
    results = []
    for case in json.loads(open(cases_path, encoding="utf-8").read()):
        start = time.perf_counter()
        if case.get("file_size"):
            resource.setrlimit(resource.RLIMIT_FSIZE, (case["file_size"], file_limit[1]))
        signal.alarm(seconds)
        try:
            result = runner.invoke(app, case["args"], catch_exceptions=True)
            code, err = result.exit_code, result.stderr
            if result.exception is not None and not isinstance(result.exception, SystemExit):
                err += "".join(traceback.format_exception(result.exception))
                code = f"exception {type(result.exception).__name__}"
        finally:
            signal.alarm(0)
            resource.setrlimit(resource.RLIMIT_FSIZE, file_limit)
        results.append({
            "code": code, "stderr": err[-3000:], "stdout": result.stdout[-3000:],
            "seconds": time.perf_counter() - start,
            "peak_rss_mib": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024,
        })  # fmt: skip
    with open(results_path, "w", encoding="utf-8") as fh:
        json.dump(results, fh)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4]))

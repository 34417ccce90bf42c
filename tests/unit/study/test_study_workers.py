"""The local cluster's workers: one thread of numerical libraries each, and glibc's malloc left
free to reuse memory (no fixed trim threshold from Dask's nanny)."""

from __future__ import annotations

import os

from wvb.study.execute import dask_client
from wvb.wind.srm import fft_threads


def _environment() -> dict:
    from wvb.wind.srm import fft_threads

    return {
        "trim": os.environ.get("MALLOC_TRIM_THRESHOLD_"),
        "omp": os.environ.get("OMP_NUM_THREADS"),
        "fft": fft_threads(),
    }


def test_workers_run_single_threaded_without_a_fixed_malloc_trim_threshold():
    with dask_client(None, 1) as client:
        (seen,) = client.run(_environment).values()
    assert seen == {"trim": None, "omp": "1", "fft": 1}


def test_the_field_uses_every_core_outside_a_worker(monkeypatch):
    monkeypatch.delenv("OMP_NUM_THREADS", raising=False)
    assert fft_threads() == (os.cpu_count() or 1)
    monkeypatch.setenv("OMP_NUM_THREADS", "1")
    assert fft_threads() == 1

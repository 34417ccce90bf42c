"""The reproducers of hangs, memory blow-ups and unclear answers, run as a user runs them: in a
process of their own under a 4 GiB address-space limit, each under a 60 s time limit
(`tests/harness/limited_cli.py`). A command that asks for more memory fails to allocate and one
that runs too long is stopped: either is a failure here, never a pass. Each must end with its
exit code and a message naming the key or the file."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
from test_reliability import BEAM  # the same beam as the in-process tests

MEMORY = 4 * 2**30  # [bytes] address space of the process that runs the commands
SECONDS = 60  # [s] each command's time limit
HARNESS = Path(__file__).parents[1] / "harness" / "limited_cli.py"

RUN = ("run", "{B}", "-o", "{out}")
CHECK = ("check", "{B}")
CASES = {
    # name: (args, exit code, text the message must hold, the file size limit in bytes)
    "NaN after a library's warning (beta 1e-300)":
        (RUN + ("--set", "solver.beta=1e-300"), 3, "numerical failure", None),
    "NaN from a vanishing deck mass":
        (RUN + ("--set", "bridge.mass_per_length=1e-300"), 3, "numerical failure", None),
    "speed 1e-9 km/h (34 TiB)":
        (RUN + ("--set", "train.speed_kmh=1e-9"), 2, "train.speed_kmh: the run would take", None),
    "wind frequency step 1e-9 (30 GiB)":
        (RUN + ("--set", "wind.frequency_step=1e-9"), 2,
         "wind.frequency_step: the wind field needs about", None),
    "time step 1e-7":
        (RUN + ("--set", "solver.dt=1e-7"), 2, "solver.dt: the run needs about", None),
    "track spacing 1e-7":
        (RUN + ("--set", "track.spacing=1e-7"), 2,
         "track.spacing: the track irregularities need about", None),
    "approach length 1e300":
        (CHECK + ("--set", "train.approach_length=1e300"), 2,
         "train.approach_length: must be <= 100000", None),
    "wind height at the roughness length":
        (RUN + ("--set", "wind.height=0.01", "--set", "wind.roughness_length=0.01"), 2,
         "wind.height: must be above the roughness length", None),
    "unloading cutoff 1e-300":
        (RUN + ("--set", "criteria.unloading_cutoff=1e-300"), 2,
         "criteria.unloading_cutoff: must be >= 0.1", None),
    "output interval longer than the run":
        (RUN + ("--set", "output.interval=10.0"), 0, "warning: output.interval: 10 s is as long",
         None),
    "time step coarse against the highest mode":
        (RUN + ("--set", "solver.dt=0.01", "--set", "criteria.unloading_cutoff=10"), 0,
         "warning: solver.dt: 0.01 s is coarse", None),
    "n_modes = true":
        (CHECK + ("--set", "bridge.n_modes=true"), 2, "bridge.n_modes: must be a number", None),
    "a path with ~ to nobody":
        (CHECK + ("--set", 'train.vehicle="~nouser/x.toml"'), 2, "cannot expand ~", None),
    "an output folder under a file":
        (("run", "{B}", "-o", "{tmp}/afile/out"), 2, "cannot write there", None),
    "TOML nested 400 deep": (("check", "{tmp}/deep.toml"), 2, "nested", None),
    "a FIFO for a scenario": (("check", "{tmp}/fifo.toml"), 2, "not a regular", None),
    "a full disk while results.nc is written":
        (RUN, 2, "results.nc: cannot be written (File too large)", 100_000),
    "a modal file with a NaN frequency":
        (("check", "{tmp}/modal-nan.toml"), 2, "bridge.path: nan.nc has a frequency", None),
    "a modal file with damping 5":
        (("check", "{tmp}/modal-damp.toml"), 2, "bridge.path: damp.nc has damping ratios", None),
    "a modal file with components lat, vert, tors":
        (("check", "{tmp}/modal-names.toml"), 2, "bridge.path: names.nc has shape components",
         None),
    "a modal file with a zero mode":
        (("check", "{tmp}/modal-zero.toml"), 2, "its shape is zero at every station", None),
    "a modal file with a mode twice":
        (("check", "{tmp}/modal-twice.toml"), 2, "are the same mode", None),
}  # fmt: skip


def _modal_files(tmp: Path) -> None:
    """Modal files with one fault each, from the beam's own modes, and scenarios naming them."""
    import numpy as np

    import wvb

    ds = wvb.modal_basis(wvb.load_scenario(str(tmp / "B.toml")))
    faults = {
        "nan": ds.assign(frequency=ds["frequency"].where(ds["mode"] != 2)),
        "damp": ds.assign(damping_ratio=ds["damping_ratio"] * 0 + 5.0),
        "names": ds.assign_coords(component=["lat", "vert", "tors"]),
        "zero": ds.assign(shape=ds["shape"].where(ds["mode"] != 1, 0.0)),
        "twice": ds.isel(mode=[0, 1, 1, 2]),
    }
    text = BEAM
    for line in ("span = 25.0\n", "EI = 8.5347e10\n", "mass_per_length = 2303.0\n"):
        text = text.replace(line, "")
    for name, faulty in faults.items():
        faulty.to_netcdf(tmp / f"{name}.nc")
        (tmp / f"modal-{name}.toml").write_text(
            text.replace(
                'model = "simple-beam"', f'model = "modal-file"\npath = "{name}.nc"'
            ).replace("mean_speed = 20.0", "mean_speed = 20.0\nheight = 10.0"),
            encoding="utf-8",
        )
    assert np.isnan(faults["nan"]["frequency"].values[1])


@pytest.fixture(scope="module")
def limited(tmp_path_factory) -> dict[str, dict]:
    """Each case's exit code, output, seconds and the process's peak memory so far."""
    tmp = tmp_path_factory.mktemp("limited")
    (tmp / "B.toml").write_text(BEAM, encoding="utf-8")
    (tmp / "afile").write_text("x", encoding="utf-8")
    (tmp / "deep.toml").write_text("a = " + "[" * 400 + "]" * 400 + "\n", encoding="utf-8")
    os.mkfifo(tmp / "fifo.toml")
    _modal_files(tmp)
    cases = [
        {"args": [a.format(B=tmp / "B.toml", tmp=tmp, out=tmp / f"out{i}") for a in args],
         "file_size": size}
        for i, (args, _, _, size) in enumerate(CASES.values())
    ]  # fmt: skip
    (tmp / "cases.json").write_text(json.dumps(cases), encoding="utf-8")
    subprocess.run(
        [sys.executable, str(HARNESS), str(tmp / "cases.json"), str(tmp / "results.json"),
         str(MEMORY), str(SECONDS)],
        check=True, timeout=SECONDS * len(cases), cwd=tmp,
    )  # fmt: skip
    results = json.loads((tmp / "results.json").read_text(encoding="utf-8"))
    return dict(zip(CASES, results, strict=True))


@pytest.mark.parametrize("name", list(CASES))
def test_each_reproducer_ends_with_its_exit_code_within_the_limits(limited, name):
    _, code, message, _ = CASES[name]
    got = limited[name]
    assert got["code"] == code, got["stderr"][-800:]
    assert message in got["stderr"], got["stderr"][-800:]
    assert "Traceback" not in got["stderr"] and got["seconds"] < SECONDS

"""The reproducers of faults and bad inputs: each ends with its exit code and a message naming
the key or the file, within seconds."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

BEAM = """
[bridge]
model = "simple-beam"
span = 25.0
EI = 8.5347e10
mass_per_length = 2303.0
n_modes = 3
[train]
vehicle = "ICE3"
cars = 1
speed_kmh = 200.0
approach_length = 20.0
[track]
spectrum = "german-low"
[wind]
mean_speed = 20.0
"""


def test_a_failed_run_leaves_its_partial_results_flagged_and_no_earlier_files(
    wvb_cli, write_toml, tmp_path
):
    import xarray as xr

    path, out = write_toml(BEAM), tmp_path / "out"
    assert wvb_cli("run", path, "-o", out).exit_code == 0
    assert (out / "summary.json").is_file() and (out / "report.html").is_file()
    assert wvb_cli("run", path, "-o", out, "--set", "solver.beta=1e-300").exit_code == 3
    assert not (out / "summary.json").exists() and not (out / "report.html").exists()
    with xr.open_dataset(out / "results.nc") as ds:
        assert ds.attrs["partial"] == 1 and ds.attrs["partial_last_step"] >= 0


def test_an_output_folder_under_a_file_is_refused_before_any_work(wvb_cli, write_toml, tmp_path):
    (tmp_path / "afile").write_text("x", encoding="utf-8")
    result = wvb_cli("run", write_toml(BEAM), "-o", tmp_path / "afile" / "out")
    assert (
        result.exit_code == 2 and "-o " in result.stderr and "cannot write there" in result.stderr
    )


def test_an_output_interval_as_long_as_the_run_is_a_warning(wvb_cli, write_toml, tmp_path):
    result = wvb_cli("run", write_toml(BEAM), "-o", tmp_path / "o", "--set", "output.interval=100")
    assert result.exit_code == 0
    assert "wvb: warning: output.interval: 100 s is as long as the run" in result.stderr


def test_deep_toml_and_markup_in_user_text(wvb_cli, tmp_path):
    deep = tmp_path / "deep.toml"
    deep.write_text("a = " + "[" * 400 + "]" * 400 + "\n", encoding="utf-8")
    result = wvb_cli("check", deep)
    assert result.exit_code == 2 and "nested" in result.stderr
    text = tmp_path / "emoji.toml"
    text.write_text('title = ":x: [bold]x[/bold]"\n', encoding="utf-8")
    shown = wvb_cli("check", text)
    assert shown.exit_code == 0 and ":x: [bold]x[/bold]" in shown.stdout


@pytest.mark.parametrize(
    ("change", "message"),
    [
        (lambda d: d.assign(frequency=d["frequency"].where(d["mode"] != 2)), "frequency"),
        (lambda d: d.assign(damping_ratio=d["damping_ratio"] * 0 + 5.0), "damping ratios"),
        (lambda d: d.assign_coords(component=["lat", "vert", "tors"]), "shape components"),
    ],
)  # fmt: skip
def test_wvb_check_reads_the_modal_file(wvb_cli, write_toml, tmp_path, change, message):
    import wvb

    ds = wvb.modal_basis(wvb.load_scenario(write_toml(BEAM)))  # the content of modes.nc
    change(ds).to_netcdf(tmp_path / "bad.nc")
    text = BEAM.replace(
        'model = "simple-beam"', f'model = "modal-file"\npath = "{tmp_path}/bad.nc"'
    )
    for line in ("span = 25.0\n", "EI = 8.5347e10\n", "mass_per_length = 2303.0\n"):
        text = text.replace(line, "")
    text = text.replace("mean_speed = 20.0", "mean_speed = 20.0\nheight = 10.0")
    result = wvb_cli("check", write_toml(text, "m.toml"))
    assert result.exit_code == 2 and "bridge.path" in result.stderr and message in result.stderr


def test_a_sweep_resumed_after_its_vehicle_file_changed_refuses(wvb_cli, write_toml, tmp_path):
    from wvb.vehicle.library import library_dir

    car = tmp_path / "car.toml"
    car.write_text((library_dir() / "ICE3.toml").read_text(encoding="utf-8"), encoding="utf-8")
    base = write_toml(
        '[bridge]\nmodel = "rigid"\nlength = 20.0\n[train]\n'
        f'vehicle = "{car}"\nspeed_kmh = 200.0\napproach_length = 5.0\n[track]\n'
        'spectrum = "none"\n',
        "base.toml",
    )
    study = write_toml(f'scenario = "{base}"\nseeds = 1\n[grid]\n"train.speed_kmh" = [200.0]\n',
                       "study.toml")  # fmt: skip
    out = tmp_path / "sw"
    assert wvb_cli("sweep", study, "-o", out, "--workers", "1").exit_code == 0
    car.write_text(car.read_text(encoding="utf-8").replace("ICE3", "ICE3 edited", 1), "utf-8")
    again = wvb_cli("sweep", study, "-o", out, "--workers", "1")
    assert again.exit_code == 2 and str(car) in again.stderr and "changed since" in again.stderr
    rerun_changed = wvb_cli("sweep", study, "-o", out, "--workers", "1", "--rerun-changed")
    assert rerun_changed.exit_code == 0 and "1 run" in rerun_changed.stdout
    # a case whose summary.json is not a summary is run again (the file as it is now)
    (case,) = [p for p in (out / "cases").iterdir() if p.is_dir()]
    (case / "summary.json").write_text("{}", encoding="utf-8")
    rerun = wvb_cli("sweep", study, "-o", out, "--workers", "1")
    assert rerun.exit_code == 0 and "1 run" in rerun.stdout
    assert "checks" in json.loads((case / "summary.json").read_text(encoding="utf-8"))


def test_a_sweep_runs_only_the_case_whose_summary_was_deleted(wvb_cli, write_toml, tmp_path):
    base = write_toml(
        '[bridge]\nmodel = "rigid"\nlength = 20.0\n[train]\nvehicle = "ICE3"\n'
        'speed_kmh = 200.0\napproach_length = 5.0\n[track]\nspectrum = "none"\n',
        "base.toml",
    )
    study = write_toml(f'scenario = "{base}"\nseeds = 1\n[grid]\n'
                       '"train.speed_kmh" = [150.0, 200.0]\n', "study.toml")  # fmt: skip
    out = tmp_path / "sw"
    assert wvb_cli("sweep", study, "-o", out, "--workers", "1").exit_code == 0
    summaries = sorted((out / "cases").glob("*/summary.json"))
    kept = summaries[1].stat().st_mtime_ns
    summaries[0].unlink()
    again = wvb_cli("sweep", study, "-o", out, "--workers", "1")
    assert again.exit_code == 0 and "2 cases: 1 run, 1 already finished" in again.stdout
    assert summaries[0].is_file() and summaries[1].stat().st_mtime_ns == kept


def test_a_modal_cache_entry_with_nan_is_computed_again(tmp_path, monkeypatch):
    import numpy as np

    from wvb.bridge import cache

    monkeypatch.setenv("WVB_CACHE_DIR", str(tmp_path))
    calls = []

    def compute():
        calls.append(1)
        return cache.RawModes(np.array([1.0, 2.0]), np.array([0.0, 1.0]), np.zeros((2, 2, 6)),
                              np.zeros((2, 4)), np.zeros((1, 2, 3, 4)))  # fmt: skip

    first = cache.cached_modes("test", "k", compute)
    path = next(tmp_path.rglob("test-k.npz"))
    bad = {name: getattr(first, name) for name in cache.RawModes.__slots__}
    bad["frequency"] = np.array([np.nan, 2.0])
    np.savez(path, **bad)
    with pytest.warns(cache.CacheWarning, match="not finite"):
        again = cache.cached_modes("test", "k", compute)
    assert len(calls) == 2 and np.all(np.isfinite(again.frequency))


def test_a_file_that_cannot_be_written_is_an_error_naming_it(tmp_path, monkeypatch):
    import os

    from wvb.errors import ScenarioError
    from wvb.files import write_text

    def full(*args, **kwargs):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(os, "replace", full)
    with pytest.raises(ScenarioError, match="summary.json: cannot be written .No space left"):
        write_text(tmp_path / "summary.json", "{}")
    assert not list(tmp_path.iterdir())


def test_a_damaged_numba_cache_is_cleared_and_the_command_run_again(monkeypatch, tmp_path):
    """An error raised while numba reads its cache (here one made to come from numba's caching
    module) clears the cache, says so, and runs the command once more."""
    from wvb import _jit_cache, cli

    cache = tmp_path / "numba"
    (cache / "solve_x").mkdir(parents=True)
    (cache / "solve_x" / "loop.nbi").write_bytes(b"")
    monkeypatch.setenv("NUMBA_CACHE_DIR", str(cache))
    calls = []

    def command():
        calls.append(1)
        if len(calls) == 1:
            code = compile("raise EOFError('Ran out of input')", "numba/core/caching.py", "exec")
            exec(code, {})
        return "done"

    assert cli._once_more_on_a_damaged_cache(command) == "done"
    assert len(calls) == 2 and not list(cache.iterdir())
    try:
        exec(compile("raise ValueError('x')", "elsewhere.py", "exec"), {})
    except ValueError as exc:
        assert not _jit_cache.from_damaged_cache(exc)


def test_a_time_step_coarse_against_the_highest_mode_is_a_warning(wvb_cli, write_toml, tmp_path):
    """The beam's third mode is at 138 Hz: dt = 0.01 s gives it 0.73 steps a period."""
    result = wvb_cli("run", write_toml(BEAM), "-o", tmp_path / "o", "--set", "solver.dt=0.01",
                     "--set", "criteria.unloading_cutoff=10")  # fmt: skip
    assert result.exit_code == 0
    assert "wvb: warning: solver.dt: 0.01 s is coarse against the highest retained mode " \
        "(mode 3, 138 Hz)" in result.stderr  # fmt: skip
    summary = json.loads((tmp_path / "o" / "summary.json").read_text(encoding="utf-8"))
    assert any(w.startswith("solver.dt: 0.01 s is coarse") for w in summary["warnings"])
    fine = wvb_cli("run", write_toml(BEAM), "-o", tmp_path / "f")
    assert fine.exit_code == 0 and "coarse" not in fine.stderr


@pytest.mark.parametrize(
    ("make", "message"),
    [
        (lambda d: __import__("os").mkfifo(d / "s.toml") or d / "s.toml", "not a regular"),
        (lambda d: Path("/dev/null"), "not a regular scenario file (a device, pipe or socket)"),
        (lambda d: d, "a folder, not a scenario file"),
        (lambda d: d / ("a" * 300 + ".toml"), "name is longer than 255 bytes"),
    ],
)
def test_special_files_and_long_names_are_named_as_such(wvb_cli, tmp_path, make, message):
    result = wvb_cli("check", make(tmp_path))
    assert result.exit_code == 2 and message in result.stderr and "no such" not in result.stderr
    vehicle = wvb_cli("check", "hongyancun-ice3", "--set", 'train.vehicle="/dev/null.toml"')
    assert vehicle.exit_code == 2 and "train.vehicle" in vehicle.stderr


def test_a_file_system_that_refuses_a_write_is_exit_2_naming_the_file(capsys):
    """A full disk, a quota or a file size limit anywhere (a cache, a library's file) is an
    input error naming the file, not an internal error; nor is it a damaged numba cache."""
    import errno

    import typer

    from wvb import _jit_cache, cli

    def command(debug: bool = False):
        raise OSError(errno.ENOSPC, "No space left on device", "/data/out/x.bin")

    with pytest.raises(typer.Exit) as info:
        cli._guarded(command)()
    assert info.value.exit_code == 2
    assert "/data/out/x.bin: cannot be written (No space left on device)" in capsys.readouterr().err
    assert not _jit_cache.from_damaged_cache(OSError(errno.EDQUOT, "Disk quota exceeded"))

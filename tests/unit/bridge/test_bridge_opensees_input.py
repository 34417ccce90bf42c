"""OpenSeesPy bridges that cannot be used: a failing script, deck nodes that do not exist."""

from __future__ import annotations

from pathlib import Path

import pytest

from wvb.bridge.api import build_modal_basis
from wvb.errors import ScenarioError
from wvb.scenario import load_scenario
from wvb.solve.plan import plan_run

pytest.importorskip("openseespy.opensees")

GOOD = """
import openseespy.opensees as ops
ops.wipe()
ops.model("basic", "-ndm", 3, "-ndf", 6)
for i in range(11):
    ops.node(i + 1, 3.0 * i, 0.0, 1.0)
    ops.mass(i + 1, 1000.0, 1000.0, 1000.0, 500.0, 0.0, 0.0)
ops.geomTransf("Linear", 1, 0.0, 0.0, 1.0)
for i in range(10):
    ops.element("elasticBeamColumn", i + 1, i + 1, i + 2, 0.1, 2e11, 8e10, 0.01, 0.02, 0.05, 1)
ops.fix(1, 1, 1, 1, 1, 0, 0)
ops.fix(11, 0, 1, 1, 1, 0, 0)
"""


def _scenario(tmp_path: Path, script: str, nodes: str = "[1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11]"):
    (tmp_path / "model.py").write_text(script, encoding="utf-8")
    toml = tmp_path / "s.toml"
    toml.write_text(
        f'[bridge]\nmodel = "opensees"\nscript = "model.py"\ndeck_nodes = {nodes}\nn_modes = 4\n',
        encoding="utf-8",
    )
    return toml


def test_a_script_that_fails_names_the_key_and_its_error(tmp_path: Path, wvb_cli):
    toml = _scenario(tmp_path, GOOD.replace("ops.fix(11", "ops.fixx(11"))
    with pytest.raises(ScenarioError) as err:
        build_modal_basis(load_scenario(str(toml)).bridge)
    message = str(err.value)
    assert message.startswith("bridge.script: model.py failed: AttributeError")
    assert "fixx" in message and "\n" not in message
    result = wvb_cli("modes", toml, "-o", tmp_path / "out")
    assert result.exit_code == 2 and "bridge.script" in result.stderr


def test_a_script_that_raises_an_opensees_error(tmp_path: Path):
    toml = _scenario(
        tmp_path, GOOD + "\nops.element('elasticBeamColumn', 99, 1, 999, 1, 1, 1, 1, 1, 1, 1)\n"
    )
    with pytest.raises(ScenarioError, match=r"^bridge\.script: model\.py failed: "):
        build_modal_basis(load_scenario(str(toml)).bridge)


def test_deck_nodes_that_do_not_exist(tmp_path: Path, wvb_cli):
    toml = _scenario(tmp_path, GOOD, "[1, 2, 3, 42]")
    with pytest.raises(ScenarioError, match=r"^bridge\.deck_nodes: node 42 does not exist"):
        build_modal_basis(load_scenario(str(toml)).bridge)
    result = wvb_cli("modes", toml, "-o", tmp_path / "out")
    assert result.exit_code == 2
    assert "bridge.deck_nodes: node 42 does not exist" in result.stderr


def test_deck_nodes_out_of_order(tmp_path: Path):
    toml = _scenario(tmp_path, GOOD, "[1, 3, 2]")
    with pytest.raises(ScenarioError, match=r"bridge\.deck_nodes: the nodes must rise along X"):
        assert plan_run(load_scenario(str(toml))).deck is None  # never: the nodes are checked


def test_the_deck_length_comes_from_the_modes(tmp_path: Path):
    toml = _scenario(tmp_path, GOOD)
    plan = plan_run(load_scenario(str(toml)))
    assert plan.deck.length == pytest.approx(30.0) and plan.extent.bridge_length == plan.deck.length
    basis = build_modal_basis(load_scenario(str(toml)).bridge)
    assert basis.n_mode == 4 and basis.length == pytest.approx(30.0)
    assert basis.track_lines == {"axis": (0.0, 0.0)} and basis.deck_height is None


def test_the_script_runs_once_per_run(tmp_path: Path, monkeypatch):
    """A whole run (extent, wind field, modes, report's modes) runs the user's script once on a
    cold modal cache and not at all on a warm one (its modes, and so its length, are cached)."""
    import wvb

    monkeypatch.setenv("WVB_CACHE_DIR", str(tmp_path / "cache"))
    counter = tmp_path / "runs.txt"
    toml = _scenario(tmp_path, GOOD + f"\nopen({str(counter)!r}, 'a').write('x')\n")
    keys = {
        "train.vehicle": "moving-force", "train.force": 1e5, "train.speed_kmh": 100.0,
        "train.approach_length": 5.0, "wind.mean_speed": 10.0, "wind.height": 20.0,
        "solver.dt": 0.005,
    }  # fmt: skip
    out = wvb.simulate(load_scenario(str(toml), keys))
    assert out.attrs["bridge_length"] == pytest.approx(30.0)
    assert counter.read_text(encoding="utf-8") == "x"
    plan = plan_run(load_scenario(str(toml), keys))
    wvb.simulate(plan)
    assert (plan.wind_field.station_x[-1], plan.irregularity.x[0]) == (30.0, plan.extent.x_start)
    assert counter.read_text(encoding="utf-8") == "x"  # the warm cache: no second run


@pytest.mark.parametrize(
    ("body", "message"),
    [
        ("import time\nwhile True:\n    time.sleep(0.01)\n", "ran longer than bridge.timeout"),
        ("import os\nos._exit(0)\n", "called os._exit(0)"),
        ("import sys\nsys.exit(0)\n", "SystemExit"),
        ("import sys\nwhile True:\n    sys.stdout.write('x' * 1000000)\n", "failed"),
        ("with open('big.bin', 'wb') as f:\n    while True:\n        f.write(b'0' * 2**20)\n",
         "File too large"),
        ("import os, signal\nos.kill(os.getpid(), signal.SIGSEGV)\n",
         "its process ended (killed by signal SIGSEGV) without a model"),
        ("x = 1\n", "node 1 does not exist"),
    ],
)  # fmt: skip
def test_a_script_cannot_hang_end_wvb_or_fill_the_disk(tmp_path: Path, monkeypatch, body, message):
    """The script runs in a process of its own: a time limit (bridge.timeout), its end (os._exit,
    sys.exit, a crash) and a cap on what it writes, each an input error naming bridge.script or
    the deck nodes, within seconds; a script that builds no model is one too."""
    import time

    from wvb.bridge.opensees_process import OUTPUT_LIMIT, opensees_modes

    monkeypatch.chdir(tmp_path)
    script = tmp_path / "bad.py"
    script.write_text(body, encoding="utf-8")
    start = time.perf_counter()
    with pytest.raises(ScenarioError, match=r"^bridge\.(script: bad.py failed|deck_nodes)") as info:
        opensees_modes(script, [1, 2], 2, None, timeout=2.0)
    assert message in str(info.value)
    assert time.perf_counter() - start < 30.0
    assert not (tmp_path / "big.bin").exists() or (tmp_path / "big.bin").stat().st_size \
        <= OUTPUT_LIMIT  # fmt: skip


def test_the_time_limit_holds_on_a_worker_thread(tmp_path: Path):
    """A Dask worker runs cases on threads: the limit does not rely on the main thread's alarm."""
    from concurrent.futures import ThreadPoolExecutor

    from wvb.bridge.opensees_process import opensees_modes

    script = tmp_path / "hang.py"
    script.write_text("while True:\n    pass\n", encoding="utf-8")
    with ThreadPoolExecutor(1) as pool:
        future = pool.submit(opensees_modes, script, [1, 2], 2, None, 2.0)
        with pytest.raises(ScenarioError, match="ran longer than bridge.timeout = 2 s"):
            future.result(timeout=60)

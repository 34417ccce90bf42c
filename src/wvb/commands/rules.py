"""`wvb rules`: an operator's wind-warning table from a probability study's fragility curves."""

from __future__ import annotations

import json
from pathlib import Path

from rich.console import Console
from rich.table import Table

from wvb.errors import ScenarioError
from wvb.files import folder_lock, write_json, write_text
from wvb.scenario.study import PROBABILITY
from wvb.study.cases import load_plan
from wvb.study.rules import rules_table


def rules_command(
    study_path: Path,
    out_dir: Path,
    scheduler: str | None,
    workers: int,
    stdout: Console,
    stderr: Console,
    dashboard: bool = False,
    rerun_changed: bool = False,
) -> None:
    """Draw `out_dir/rules.json`, its plot and report from `out_dir/critical.json` of the same
    study, running `wvb critical` first where it is missing or was made by another search."""
    from wvb.study.plots import write_rules_plot
    from wvb.study.report import rules_report

    out_dir = Path(out_dir)
    plan = load_plan(study_path)
    crit, rules = plan.study.critical, plan.study.rules
    if crit.statistic != PROBABILITY:
        raise ScenarioError(
            f"critical.statistic: `wvb rules` needs 'probability', got {crit.statistic!r}"
        )
    if set(plan.study.other_axes) != {"train.speed_kmh"}:
        raise ScenarioError(
            "grid: `wvb rules` needs train.speed_kmh as the grid's only axis beside "
            f"wind.mean_speed, got {list(plan.study.other_axes) or 'none'}"
        )
    rows = _stored_rows(out_dir / "critical.json", plan)
    if rows is None:
        from wvb.commands.critical import critical_command

        stderr.print("wvb: no critical.json of this study in the folder: running the search",
                     markup=False)  # fmt: skip
        critical_command(study_path, out_dir, scheduler, workers, stdout, stderr,
                         dashboard=dashboard, rerun_changed=rerun_changed)  # fmt: skip
        rows = json.loads((out_dir / "critical.json").read_text(encoding="utf-8"))
    anemometer = None
    if rules.anemometer_height is not None:
        from wvb.solve.plan import plan_run

        roughness = plan.base.wind.roughness_length
        if roughness is None:
            raise ScenarioError(
                "rules.anemometer_height: the log profile needs wind.roughness_length in the base "
                "scenario (it gives u_star)"
            )
        anemometer = (rules.anemometer_height, plan_run(plan.base).wind_height, roughness)
    table = rules_table(rows, rules.target, rules.wind_bands, crit.confidence, anemometer)
    with folder_lock(out_dir):
        path = write_json(out_dir / "rules.json", table)
        plot = write_rules_plot(table, rows, out_dir / "plots" / "rules.png")
        report = write_text(out_dir / "rules.html", rules_report(plan, table, {"rules": plot}))
    stdout.print(_table(table))
    stdout.print(f"wrote {path}, {report} and {plot}", markup=False)


def _stored_rows(path: Path, plan) -> list[dict] | None:
    """critical.json's rows if the folder holds this study's probability search, else None."""
    if not path.is_file():
        return None
    try:
        rows = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None
    crit = plan.study.critical
    speeds = {float(v) for v in plan.study.grid["train.speed_kmh"]}
    same = (
        isinstance(rows, list)
        and rows
        and all(
            isinstance(r, dict)
            and r.get("statistic") == PROBABILITY
            and r.get("wind_range") == list(crit.wind_range)
            and r.get("tolerance") == crit.tolerance
            and r.get("confidence") == crit.confidence
            and r.get("criterion") in crit.criteria
            and [t.get("probability") for t in r.get("targets", [])] in ([], list(crit.targets))
            and r.get("seeds", 0) <= crit.max_seeds
            for r in rows
        )
        and {float(r.get("train.speed_kmh", -1)) for r in rows} == speeds
        and {r["criterion"] for r in rows} == set(crit.criteria)
    )
    return rows if same else None


def _table(rules: dict) -> Table:
    table = Table(title=f"wind-warning rule: p = {rules['target']:g} in one crossing "
                  f"({rules['wind']})")  # fmt: skip
    for name in ("mean wind [m/s]", "highest permitted train speed [km/h]"):
        table.add_column(name)
    for band in rules["rows"]:
        permitted = band["max_train_speed_kmh"]
        table.add_row(f"{band['wind_from']:g} - {band['wind_to']:g}",
                      "stop" if permitted is None else f"{permitted:g}")  # fmt: skip
    return table

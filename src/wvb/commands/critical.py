"""`wvb critical`: the critical wind speed per point of the other grid axes and per criterion."""

from __future__ import annotations

from pathlib import Path

from rich.console import Console
from rich.table import Table

from wvb.commands.tables import grid_table
from wvb.files import folder_lock, write_json
from wvb.scenario.study import PROBABILITY
from wvb.study.cases import load_plan
from wvb.study.critical import critical_rows
from wvb.study.execute import Runner
from wvb.study.store import CaseStore

OUTPUT_MODULES = ("wvb.study.plots", "wvb.study.report", "matplotlib.backends.backend_agg")
"""What draws the plots and writes the report: loaded while the cases run (`Runner`)."""


def critical_command(
    study_path: Path,
    out_dir: Path,
    scheduler: str | None,
    workers: int,
    stdout: Console,
    stderr: Console,
    dashboard: bool = False,
    rerun_changed: bool = False,
) -> None:
    """Search the critical wind speeds into `out_dir/critical.json`, draw the safety envelope.

    Each case runs `wvb.simulate` and `wvb.summarize` in a Dask worker
    (`wvb.study.execute.run_case`).
    """
    out_dir = Path(out_dir)
    plan = load_plan(study_path)
    store = CaseStore(out_dir / "cases", rerun_changed=rerun_changed)
    with folder_lock(out_dir), Runner(store, scheduler, workers, stderr, dashboard=dashboard,
                                      preload=OUTPUT_MODULES) as runner:  # fmt: skip
        rows = critical_rows(plan, runner)
        runner.finish()  # the cluster closes while the files are written
        for message in runner.warnings:
            stderr.print(f"wvb: warning: {message}", markup=False)
        path, plot, report = _write_outputs(plan, rows, out_dir, stdout, stderr)
    stdout.print(f"{runner.ran} cases run; wrote {path}, {report} and {plot}", markup=False)


def _write_outputs(plan, rows: list[dict], out_dir: Path, stdout: Console, stderr: Console):
    """critical.json, the plots (of a probability study, the two at once: `wvb.side_by_side`)
    and the report (their paths); the table of the rows printed."""
    from wvb.side_by_side import side_by_side
    from wvb.study.plots import write_envelope_plot, write_fragility_plot
    from wvb.study.report import write_critical_report

    path = write_json(out_dir / "critical.json", rows)
    keys = list(plan.study.other_axes)

    def envelope() -> Path:
        return write_envelope_plot(
            rows, keys, plan.base.train.speed_kmh, out_dir / "plots" / "safety_envelope.png"
        )

    if plan.study.critical.statistic == PROBABILITY:
        plot, fragility = side_by_side(
            envelope,
            lambda: write_fragility_plot(rows, keys, out_dir / "plots" / "fragility.png"),
            "the fragility plot",
        )
        plots = {"safety_envelope": plot, "fragility": fragility}
        stdout.print(_probability_table(rows, keys))
    else:
        plot = envelope()
        plots = {"safety_envelope": plot}
        stdout.print(_table(rows, keys, plan.study.critical.statistic))
    for row in rows:
        if row["bracket"] == "failed":
            error = row["error"]
            stderr.print(
                f"wvb: warning: the search of {row['criterion']} failed at {error['case']}: "
                f"{error['message']}",
                markup=False,
            )
    report = write_critical_report(out_dir / "report.html", plan, rows, keys, plots)
    return path, plot, report


def _table(rows: list[dict], keys: list[str], statistic: str) -> Table:
    table, _ = grid_table(f"critical mean wind speed \\[m/s] ({statistic} over the seeds)", keys,
                          ["criterion", "limit", "critical", "bracket", "safe up to"])  # fmt: skip
    for row in rows:
        critical = row["critical_wind_speed"]
        safe = row["safe_wind_speed"]
        table.add_row(
            *(str(row[k]) for k in keys),
            row["criterion"],
            "-" if row["limit"] is None else f"{row['limit']:.4g}",
            "-" if critical is None else f"{critical:.4g}",
            row["bracket"],
            "-" if safe is None else f"{safe:.4g}",
        )
    return table


def _probability_table(rows: list[dict], keys: list[str]) -> Table:
    confidence = rows[0].get("confidence", 0.9) if rows else 0.9
    table, _ = grid_table(
        "mean wind speed \\[m/s] at each probability of exceedance in one crossing "
        f"({100 * confidence:.0f} % interval; * wider than the tolerance)",
        keys, ["criterion", "p", "wind", "interval", "median", "beta", "seeds", "bracket"],
    )  # fmt: skip
    for row in rows:
        fit = row.get("fragility")
        for t in row.get("targets") or [None]:
            table.add_row(
                *(str(row[k]) for k in keys),
                row["criterion"],
                "-" if t is None else f"{t['probability']:g}",
                "-" if t is None else f"{t['wind_speed']:.3g}",
                "-"
                if t is None
                else f"{t['interval'][0]:.3g}-{t['interval'][1]:.3g}"
                + ("" if t["converged"] else " *"),
                "-" if not fit else f"{fit['median']:.3g}",
                "-" if not fit else f"{fit['beta']:.2g}",
                str(row["seeds"]),
                row["bracket"],
            )
    return table

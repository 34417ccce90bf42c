"""`report.html` of a sweep: one self-contained page (figures embedded, no links, no scripts).

The study and its base scenario, the cases (finished, failed with their errors), the checked
criteria at every grid point over the seeds against their limits, and the sweep's figures.
"""

from __future__ import annotations

from collections.abc import Mapping
from html import escape
from pathlib import Path

import numpy as np
import xarray as xr

from wvb.files import write_text
from wvb.output.report import STYLE, figure_html, table
from wvb.scenario.study import PROBABILITY
from wvb.study.cases import StudyPlan


def _point_rows(ds: xr.Dataset, criteria: list[str]):
    """Rows (grid values, then max and mean over the seeds of each criterion) and row classes."""
    keys = [d for d in ds.dims if d != "seed"]
    stacked = ds.stack(point=keys) if keys else ds.expand_dims(point=[0])
    rows, classes = [], []
    for i in range(stacked.sizes["point"]):
        at = stacked.isel(point=i)
        row: list[object] = [at[k].item() for k in keys]
        failing = False
        for name in criteria:
            values = at[f"checks.{name}.value"].values
            limit = at[f"checks.{name}.limit"].values
            finite = values[np.isfinite(values)]
            worst = float(finite.max()) if finite.size else None
            mean = float(finite.mean()) if finite.size else None
            bound = float(np.nanmax(limit)) if np.isfinite(limit).any() else None
            failing |= worst is not None and bound is not None and worst > bound
            row += [worst, mean, bound]
        failed = int(np.nansum(at["case_failed"].values))
        rows.append([*row, failed])
        classes.append("fail" if failing else "pass")
    header = [*keys]
    for name in criteria:
        header += [f"{name} max", "mean", "limit"]
    return [*header, "failed cases"], rows, classes


def errors_html(errors: Mapping[str, dict]) -> str:
    """The failed cases with the kind and message of their error."""
    if not errors:
        return "<p>No case failed.</p>"
    rows = [[name, e.get("kind", ""), e.get("message", "")] for name, e in sorted(errors.items())]
    return table(["case", "kind", "message"], rows)


def sweep_report(
    plan: StudyPlan,
    ds: xr.Dataset,
    errors: Mapping[str, dict],
    plots: Mapping[str, Path],
) -> str:
    """The HTML text of a sweep's report."""
    criteria = sorted(
        {name.split(".")[1] for name in ds.data_vars if str(name).startswith("checks.")}
    )
    header, rows, classes = _point_rows(ds, criteria)
    study = plan.study
    axes = ", ".join(f"{k} ({len(v)})" for k, v in study.grid.items()) or "none"
    parts = [
        f"<h1>Sweep: {escape(plan.path.stem)}</h1>",
        f"<p>Base scenario: {escape(plan.base.title or study.scenario)}. Grid: {escape(axes)}; "
        f"{study.seeds} seed(s), the same at every point. Cases: {ds.attrs['cases']}, finished "
        f"{ds.attrs['cases_finished']}, failed {ds.attrs['cases_failed']}.</p>",
        "<h2>Checks at each grid point</h2>",
        "<p>The largest and the mean value over the seeds of each checked criterion (the "
        "limits of the base scenario's active set); a row is marked when the largest exceeds "
        "the limit.</p>",
        table(header, rows, classes),
        "<h2>Failed cases</h2>",
        errors_html(errors),
        "<h2>Figures</h2>",
        *(figure_html(stem, path) for stem, path in plots.items()),
        "<h2>The study</h2>",
        f"<pre>{escape(plan.text)}</pre>",
        "<h2>The base scenario with [set], resolved</h2>",
        f"<pre>{escape(ds.attrs['scenario'])}</pre>",
        f"<p>wvb {escape(str(ds.attrs['version']))}</p>",
    ]
    body = "\n".join(parts)
    return (
        '<!DOCTYPE html>\n<html lang="en"><head><meta charset="utf-8">'
        f"<title>wvb sweep {escape(plan.path.stem)}</title><style>{STYLE}</style></head>"
        f"<body>\n{body}\n</body></html>\n"
    )


def write_sweep_report(
    path: Path,
    plan: StudyPlan,
    ds: xr.Dataset,
    errors: Mapping[str, dict],
    plots: Mapping[str, Path],
) -> Path:
    """Write the sweep's report.html atomically."""
    return write_text(path, sweep_report(plan, ds, errors, plots))


def critical_report(
    plan: StudyPlan, rows: list[dict], keys: list[str], plots: Mapping[str, Path]
) -> str:
    """The HTML text of `wvb critical`'s report: the safety envelope, the table of critical wind
    speeds, and for each row the wind speeds the search evaluated with their seeds' values."""
    study = plan.study
    statistic = study.critical.statistic
    header = [*keys, "criterion", "code", "limit", "critical [m/s]", "safe up to [m/s]",
              "bracket", "seeds"]  # fmt: skip
    table_rows = [
        [*(row[k] for k in keys), row["criterion"], row.get("code"), row["limit"],
         row["critical_wind_speed"], row["safe_wind_speed"], row["bracket"], row.get("seeds")]
        for row in rows
    ]  # fmt: skip
    classes = ["fail" if row["bracket"] == "failed" else "pass" for row in rows]
    if statistic == PROBABILITY:
        header = [*keys, "criterion", "limit", "target p", "wind [m/s]", "interval [m/s]",
                  "median [m/s]", "beta", "seeds", "bracket"]  # fmt: skip
        table_rows, classes = [], []
        for row in rows:
            fit = row.get("fragility") or {}
            for t in row.get("targets") or [{}]:
                interval = t.get("interval")
                table_rows.append([
                    *(row[k] for k in keys), row["criterion"], row["limit"], t.get("probability"),
                    t.get("wind_speed"),
                    None if interval is None else f"{interval[0]:.4g} - {interval[1]:.4g}",
                    fit.get("median"), fit.get("beta"), row.get("seeds"), row["bracket"],
                ])  # fmt: skip
                classes.append("fail" if row["bracket"] == "failed" or not t.get("converged",
                               True) else "pass")  # fmt: skip
    details = []
    for row in rows:
        where = ", ".join(f"{k} = {row[k]}" for k in keys) or "the base scenario"
        if statistic == PROBABILITY:
            details += [f"<h3>{escape(row['criterion'])} at {escape(where)}</h3>",
                        table(["wind [m/s]", "seeds", "exceeded", "k / n", "interval"], [
                            [e["wind_speed"], e["seeds"], e.get("exceeded"), e.get("probability"),
                             "-" if "probability_interval" not in e else
                             "{:.3g} - {:.3g}".format(*e["probability_interval"])]
                            for e in row.get("evaluations", [])])]  # fmt: skip
            continue
        evaluated = [
            [e["wind_speed"], e["value"], "exceeded" if e["exceeded"] else "holds",
             ", ".join(f"{v:.4g}" for v in e.get("values", []) if v is not None),
             e.get("overturned", 0)]
            for e in row.get("evaluations", [])
        ]  # fmt: skip
        details += [
            f"<h3>{escape(row['criterion'])} at {escape(where)}</h3>",
            table(
                ["wind [m/s]", f"{statistic} [-]", "verdict", "per seed", "overturned"], evaluated
            ),  # fmt: skip
        ]
    parts = [
        f"<h1>Critical wind speeds: {escape(plan.path.stem)}</h1>",
        f"<p>Base scenario: {escape(plan.base.title or study.scenario)}. {_method(study)}</p>",
        "<h2>The safety envelope</h2>",
        *(figure_html(stem, path) for stem, path in plots.items()),
        "<h2>Critical wind speeds</h2>",
        table(header, table_rows, classes),
        "<h2>The cases behind each row</h2>",
        *details,
        "<h2>The study</h2>",
        f"<pre>{escape(plan.text)}</pre>",
    ]
    body = "\n".join(parts)
    return (
        '<!DOCTYPE html>\n<html lang="en"><head><meta charset="utf-8">'
        f"<title>wvb critical {escape(plan.path.stem)}</title><style>{STYLE}</style></head>"
        f"<body>\n{body}\n</body></html>\n"
    )


def _method(study) -> str:
    statistic = study.critical.statistic
    if statistic == PROBABILITY:
        crit = study.critical
        return (
            "The probability that a crossing's maximum exceeds the limit, against the mean wind "
            "speed at deck level (10-min mean): exact binomial (Clopper-Pearson) intervals at each "
            "wind speed, a lognormal fragility curve fitted by maximum likelihood over all of "
            "them, and the wind speeds at the target probabilities with "
            f"{100 * crit.confidence:.0f} % profile-likelihood intervals; seeds added near each "
            f"target until its interval is no wider than {crit.tolerance:g} m/s, up to "
            f"{crit.max_seeds} at one wind speed "
            "(docs/studies.md). The envelope shows the wind speed of the lowest target."
        )
    return (
        f"The mean wind speed at deck level above which the {escape(statistic)} over the seeds of "
        "each criterion exceeds its limit, by bracketing and bisection (docs/reference.md, "
        "`wvb critical`)."
    )


def write_critical_report(
    path: Path, plan: StudyPlan, rows: list[dict], keys: list[str], plots: Mapping[str, Path]
) -> Path:
    """Write `wvb critical`'s report.html atomically."""
    return write_text(path, critical_report(plan, rows, keys, plots))


def rules_report(plan: StudyPlan, rules: dict, plots: Mapping[str, Path]) -> str:
    """The HTML text of `wvb rules`' report: the table, its plot and how it was drawn."""
    anemometer = "anemometer_height" in rules
    header = ["mean wind from [m/s]", "to [m/s]", "highest permitted train speed [km/h]"]
    if anemometer:
        header += [f"at the anemometer ({rules['anemometer_height']:g} m) from [m/s]", "to [m/s]"]
    body_rows = [
        [b["wind_from"], b["wind_to"],
         "stop" if b["max_train_speed_kmh"] is None else b["max_train_speed_kmh"],
         *([b["anemometer_from"], b["anemometer_to"]] if anemometer else [])]
        for b in rules["rows"]
    ]  # fmt: skip
    classes = ["fail" if b["max_train_speed_kmh"] is None else "pass" for b in rules["rows"]]
    speed_rows = [
        [s["train_speed_kmh"], s["governing_criterion"], s["wind_speed"],
         None if s["interval"] is None else "{:.4g} - {:.4g}".format(*s["interval"]), s["allowed"]]
        for s in rules["speeds"]
    ]  # fmt: skip
    parts = [
        f"<h1>Wind-warning rule: {escape(plan.path.stem)}</h1>",
        f"<p>Base scenario: {escape(plan.base.title or plan.study.scenario)}. Wind: "
        f"{escape(rules['wind'])}. A band permits the highest train speed of the study at which, "
        f"and at every slower speed, the probability that one crossing exceeds a criterion's limit "
        f"stays below {rules['target']:g} up to the band's upper edge, at the lower end of the "
        f"{100 * rules['confidence']:.0f} % interval of that wind speed (docs/studies.md).</p>",
        table(header, body_rows, classes),
        *(figure_html(stem, path) for stem, path in plots.items()),
        "<h2>The allowed wind per train speed</h2>",
        table(
            [
                "train speed [km/h]",
                "governing criterion",
                f"wind at p = {rules['target']:g} [m/s]",
                "interval [m/s]",
                "allowed up to [m/s]",
            ],
            speed_rows,
        ),  # fmt: skip
        "<h2>The study</h2>",
        f"<pre>{escape(plan.text)}</pre>",
    ]
    body = "\n".join(parts)
    return (
        '<!DOCTYPE html>\n<html lang="en"><head><meta charset="utf-8">'
        f"<title>wvb rules {escape(plan.path.stem)}</title><style>{STYLE}</style></head>"
        f"<body>\n{body}\n</body></html>\n"
    )

"""An operator's wind-warning table from the fragility curves of `wvb critical` (probability).

For each train speed v of the study, the allowed wind U_allowed(v) is the lower end of the
confidence interval of the wind speed at which the probability of exceedance in one crossing
reaches the rule's target, the least over the criteria (the curve is fitted again from the
counts of critical.json, so that any target may be asked). A band of mean wind [from, to) permits
the highest study speed v such that U_allowed(v') >= to for v and for every slower speed v' (an
operator slows down through the lower speeds); none of them: stop. A criterion that the search
never found exceeded in its range allows up to the range's top; one exceeded at its bottom allows
nothing. The wind of the table is the 10-minute mean at deck level; with `anemometer_height` the
table also gives it at the anemometer by the log profile U(z) ~ ln(z / z0).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np

from wvb.errors import ScenarioError
from wvb.study.fragility import fit_fragility

SPEED_KEY = "train.speed_kmh"
WIND_STATED = "10-min mean at deck level"


def allowed_wind(row: dict[str, Any], target: float, confidence: float) -> dict[str, Any]:
    """[m/s] What one row of critical.json allows: the wind speed at the target probability, its
    interval and the allowed wind (the interval's lower end)."""
    lo, hi = row["wind_range"]
    if row["bracket"] == "above":
        return {"wind_speed": None, "interval": None, "allowed": float(hi)}
    if row["bracket"] == "below":
        return {"wind_speed": None, "interval": None, "allowed": 0.0}
    if row["bracket"] != "inside":
        where = row.get("error", {}).get("case", "a case")
        raise ScenarioError(
            f"critical.json: the search of {row['criterion']} at {SPEED_KEY} = "
            f"{row.get(SPEED_KEY)} failed ({where}); no rule can be drawn from it"
        )
    done = [e for e in row["evaluations"] if "exceeded" in e]
    fit = fit_fragility(
        np.array([e["wind_speed"] for e in done]),
        np.array([e["exceeded"] for e in done]),
        np.array([e["seeds"] for e in done]),
        confidence,
    )
    wind, (w_lo, w_hi) = fit.wind_at(target), fit.wind_interval(target)
    return {"wind_speed": wind, "interval": [w_lo, w_hi], "allowed": min(w_lo, float(hi))}


def log_profile_factor(height: float, deck_height: float, roughness: float) -> float:
    """[-] U(height) / U(deck_height) of the log profile with roughness length `roughness` [m]."""
    return math.log(height / roughness) / math.log(deck_height / roughness)


def rules_table(
    rows: Sequence[dict[str, Any]],
    target: float,
    wind_bands: Sequence[float],
    confidence: float,
    anemometer: tuple[float, float, float] | None = None,
) -> dict[str, Any]:
    """The content of rules.json.

    Parameters
    ----------
    rows : sequence of dict
        critical.json's rows (statistic "probability"), each with `train.speed_kmh`.
    target : float
        [-] The probability of exceedance in one crossing a permitted speed may reach.
    wind_bands : sequence of float
        [m/s] Rising edges of the bands of mean wind at deck level.
    confidence : float
        [-] Of the intervals whose lower ends are the allowed winds.
    anemometer : (height, deck height, roughness length) in m, optional
        To state the bands at an anemometer too.
    """
    speeds: dict[float, dict[str, Any]] = {}
    for row in rows:
        if SPEED_KEY not in row:
            raise ScenarioError(f"grid: `wvb rules` needs the train speed as a grid axis "
                                f"({SPEED_KEY})")  # fmt: skip
        v = float(row[SPEED_KEY])
        got = allowed_wind(row, target, confidence)
        if v not in speeds or got["allowed"] < speeds[v]["allowed"]:
            speeds[v] = {**got, "governing_criterion": row["criterion"]}
    order = sorted(speeds)
    table = []
    for a, b in zip(wind_bands, wind_bands[1:], strict=False):
        permitted = None
        for v in order:
            if speeds[v]["allowed"] < b:
                break
            permitted = v
        band: dict[str, Any] = {"wind_from": a, "wind_to": b, "max_train_speed_kmh": permitted}
        if anemometer is not None:
            factor = log_profile_factor(*anemometer)
            band.update(anemometer_from=a * factor, anemometer_to=b * factor)
        table.append(band)
    out: dict[str, Any] = {
        "target": target,
        "wind": WIND_STATED,
        "confidence": confidence,
        "rows": table,
        "speeds": [{"train_speed_kmh": v, **speeds[v]} for v in order],
    }
    if anemometer is not None:
        out["anemometer_height"] = anemometer[0]
        out["deck_height"] = anemometer[1]
        out["roughness_length"] = anemometer[2]
    return out

"""Aggregation (seeds per object first, then objects), per-round team curves, the Table I and
runtime statistics, and the markdown formatting helpers."""

import math
import warnings
from collections import defaultdict

import numpy as np

from .tables import MISSION_KEY, mission_key, object_key

# --------------------------------------------------------------------------------------
# Aggregation
# --------------------------------------------------------------------------------------


def nanmean(values):
    a = np.asarray(list(values), dtype=float)
    a = a[np.isfinite(a)]
    return float(a.mean()) if a.size else float("nan")


def per_object(rows, value):
    """{object_key: mean over the rows (seeds) of value(row)}; value is a column or callable."""
    fn = value if callable(value) else (lambda r: r[value])
    acc = defaultdict(list)
    for r in rows:
        acc[object_key(r)].append(fn(r))
    return {k: nanmean(v) for k, v in acc.items()}


def aggregate(rows, value):
    """Mean over objects of the per-object mean over seeds."""
    return nanmean(per_object(rows, value).values())


def forward_fill(values_by_round, last_round, first_round=0):
    """Array over rounds first_round..last_round; a round without a (finite) value takes the
    last known value (a stopped mission keeps its final value); rounds before the first known
    value stay NaN."""
    n = last_round - first_round + 1
    out = np.full(max(n, 0), np.nan)
    last = float("nan")
    for i in range(n):
        v = values_by_round.get(first_round + i, float("nan"))
        if v is not None and math.isfinite(v):
            last = v
        out[i] = last
    return out


def mission_round_values(round_rows, metric):
    """{mission_key: {round: team value}}; the team value of a round is the mean over the
    robots' rows of that round (they are identical by construction)."""
    acc = defaultdict(lambda: defaultdict(list))
    for r in round_rows:
        acc[mission_key(r)][r["round"]].append(r[metric])
    return {m: {rd: nanmean(v) for rd, v in d.items()} for m, d in acc.items()}


def team_curves(round_rows, metric, team_size):
    """Per-iteration team curves for one team size.

    Returns (rounds, {strategy: {"mean", "p25", "p75", "n_objects", "per_object"}}) or None when
    there are no rows of that team size.  Every mission is forward-filled up to the largest
    round of any mission of that team size, averaged over seeds per object, then the mean and
    the 25/75 percentiles are taken over objects."""
    rows = [r for r in round_rows if r["team_size"] == team_size]
    if not rows:
        return None
    first = min(r["round"] for r in rows)
    last = max(r["round"] for r in rows)
    series = mission_round_values(rows, metric)
    by_strategy = defaultdict(lambda: defaultdict(list))
    for m, vals in series.items():
        row = dict(zip(MISSION_KEY, m))
        by_strategy[row["strategy"]][object_key(row)].append(forward_fill(vals, last, first))
    return np.arange(first, last + 1), curve_bands(by_strategy)


def curve_bands(by_strategy):
    """{strategy: {object: [curve, ...]}} -> per strategy: the mean curve over objects (each
    object's curves averaged first), its 25/75 percentiles, the object count and the per-object
    curves."""
    out = {}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", category=RuntimeWarning)
        for s, objs in by_strategy.items():
            per_obj = {k: np.nanmean(np.vstack(a), axis=0) for k, a in sorted(objs.items())}
            M = np.vstack(list(per_obj.values()))
            out[s] = {"mean": np.nanmean(M, axis=0),
                      "p25": np.nanpercentile(M, 25, axis=0),
                      "p75": np.nanpercentile(M, 75, axis=0),
                      "n_objects": len(per_obj), "per_object": per_obj}
    return out


def improvement_pct(ours, base):
    """(ours - base) / base * 100, NaN when undefined."""
    if not (math.isfinite(ours) and math.isfinite(base)) or base == 0:
        return float("nan")
    return (ours - base) / base * 100.0


def reduction_pct(ours, base):
    """Relative reduction of a lower-is-better value: (base - ours) / base * 100."""
    if not (math.isfinite(ours) and math.isfinite(base)) or base == 0:
        return float("nan")
    return (base - ours) / base * 100.0


def table1(res, team_size):
    """Rows for the Table I analogue at one team size: list of dicts with okey, class, name,
    map_nbv, frontier, improvement; plus the objects that only one of the two strategies ran."""
    m = per_object(res.runs_of("map_nbv", team_size), "team_points_seen")
    f = per_object(res.runs_of("frontier", team_size), "team_points_seen")
    rows = []
    for k in sorted(set(m) & set(f)):
        rows.append({"okey": k, "class": k[0], "name": res.names[k], "map_nbv": m[k],
                     "frontier": f[k], "improvement": improvement_pct(m[k], f[k])})
    only = sorted(set(m) ^ set(f))
    return rows, [res.names[k] for k in only]


def runtime_table(res):
    """{(strategy, team_size): mean assignment ms per round}, from runs.csv assignment_ms_mean."""
    return {(s, t): aggregate(res.runs_of(s, t), "assignment_ms_mean")
            for s in res.strategies for t in res.team_sizes if res.has(s, t)}


def runtime_ratio(res, team_size, slow="centralized_optimal", fast="map_nbv"):
    a = aggregate(res.runs_of(slow, team_size), "assignment_ms_mean")
    b = aggregate(res.runs_of(fast, team_size), "assignment_ms_mean")
    if not (math.isfinite(a) and math.isfinite(b)) or b <= 0:
        return float("nan")
    return a / b


def coverage_per_metre(row):
    d = row["distance_flown_total"]
    return row["coverage"] / d if d > 0 else float("nan")


# --------------------------------------------------------------------------------------
# Formatting helpers
# --------------------------------------------------------------------------------------


def finite(x):
    return x is not None and isinstance(x, (int, float)) and math.isfinite(x)


def fmt(x, spec="%.3g"):
    return spec % x if finite(x) else "n/a"


def fmt_pct(x):
    return "%.2f%%" % x if finite(x) else "n/a"


def md_table(headers, rows, align=None):
    align = align or ["l"] + ["r"] * (len(headers) - 1)
    sep = {"l": "---", "r": "---:", "c": ":---:"}
    out = ["| " + " | ".join(headers) + " |", "|" + "|".join(sep[a] for a in align) + "|"]
    for r in rows:
        out.append("| " + " | ".join(str(c) for c in r) + " |")
    return "\n".join(out)

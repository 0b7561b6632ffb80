"""Metrics that separate strategies: per-mission series over rounds and team distance, the table
at stop, coverage against distance flown (curves and the normalised area under them), and the
distance a team needs to reach a fraction of its view space's ceiling.

A mission's series has one record per planning round, in round order: the round's team values
(the mean over the robots' rows of that round, identical by construction) and the team distance
flown when the round was recorded: the largest `team_distance_flown` of the round's rows (the
evaluator writes it as the running sum over the robots' records), or, for tables without that
column, the sum over robots of each one's last `distance_flown` so far.

Coverage against distance is a step function: a record's value from its team distance on, the
last value held after the stop, and before the mission's first record the coverage of the
initial capture.  That one is not recorded; all strategies of an (object, team size, seed)
start from the same capture and coverage does not decrease, so it is estimated as the lowest
first-record value of any of them (an upper bound of it, the same for all of them).  Counting
0 there instead would reward a short first flight far more than any later view.
"""

import math
from collections import OrderedDict, defaultdict

import numpy as np

from .stats import aggregate, curve_bands, finite, nanmean
from .tables import MISSION_KEY, ceiling_table, mission_key, object_key, strategy_view_spaces

SERIES_METRICS = ("coverage", "coverage_strict", "fscore_strict", "cd_l2", "cd_l2_accuracy",
                  "team_points_seen")
CEILING_FRACTIONS = (0.90, 0.95)
CURVE_POINTS = 201  # samples of the coverage-vs-distance curves per team size

# Columns of the table at stop: (runs.csv column, header, format, needs a new column).
STOP_COLUMNS = [
    ("coverage", "coverage (2%)", "%.3f", False),
    ("coverage_strict", "coverage (1%)", "%.3f", True),
    ("fscore_strict", "F-score (1%)", "%.3f", True),
    ("cd_l2", "CD-l2 gt->cloud (m^2)", "%.4g", False),
    ("cd_l2_accuracy", "CD-l2 cloud->gt (m^2)", "%.4g", True),
    ("team_points_seen", "points seen", "%.0f", False),
    ("distance_flown_total", "team distance (m)", "%.1f", False),
    ("rounds", "rounds", "%.2f", False),
    ("fallbacks", "fallback decisions", "%.2f", True),
]


def _row_of(m):
    return dict(zip(MISSION_KEY, m))


def budget_key(m):
    """(object, class, source, team_size, seed) of a mission key: missions sharing a budget."""
    r = _row_of(m)
    return (r["object"], r["class"], r["source"], r["team_size"], r["seed"])


def mission_series(round_rows):
    """{mission_key: [record, ...]} in round order; a record is a dict with 'round', 'distance'
    (team distance flown, m, non-decreasing) and the team value of every SERIES_METRICS column
    (NaN where the table has none)."""
    by = defaultdict(lambda: defaultdict(list))
    for r in round_rows:
        by[mission_key(r)][r["round"]].append(r)
    out = {}
    for m, rounds in by.items():
        flown, recs, last_d = {}, [], 0.0
        for rd in sorted(rounds):
            rows = rounds[rd]
            for r in rows:
                if finite(r["distance_flown"]):
                    flown[r["robot_id"]] = r["distance_flown"]
            team = [r.get("team_distance_flown", float("nan")) for r in rows]
            team = [v for v in team if finite(v)]
            d = max(team) if team else float(sum(flown.values()))
            last_d = max(last_d, d)
            rec = {"round": rd, "distance": last_d}
            for c in SERIES_METRICS:
                rec[c] = nanmean(r.get(c, float("nan")) for r in rows)
            recs.append(rec)
        out[m] = recs
    return out


def _steps(recs, metric, initial=0.0):
    """(distances, values) of a series with NaN values forward-filled (leading NaN: initial);
    None when the series has no value of the metric at all."""
    d = np.array([r["distance"] for r in recs], dtype=float)
    v = np.array([r[metric] for r in recs], dtype=float)
    if not np.isfinite(v).any():
        return None
    last = initial
    for i in range(v.size):
        if math.isfinite(v[i]):
            last = v[i]
        v[i] = last
    return np.maximum.accumulate(d), v


def step_values(recs, metric, grid, initial=0.0):
    """The mission's coverage-against-distance step function sampled at the distances in grid
    (initial before the first record, the last value held after the stop); None without
    values."""
    s = _steps(recs, metric, initial)
    if s is None:
        return None
    d, v = s
    idx = np.searchsorted(d, np.asarray(grid, dtype=float), side="right") - 1
    return np.where(idx >= 0, v[np.clip(idx, 0, None)], initial)


def coverage_auc(recs, metric, budget, initial=0.0):
    """Normalised area under the step function from 0 to budget (initial before the first
    record): integral / budget, in [0, 1] for a coverage; NaN when budget is not positive or
    the series has no value."""
    s = _steps(recs, metric, initial)
    if s is None or not (finite(budget) and budget > 0):
        return float("nan")
    d, v = s
    edges = np.concatenate([[0.0], np.minimum(d, budget), [budget]])
    return float(np.sum(np.concatenate([[initial], v]) * np.diff(edges)) / budget)


def first_value(recs, metric):
    for r in recs:
        if finite(r[metric]):
            return r[metric]
    return float("nan")


def initial_values(series, metric):
    """{budget_key: the initial capture's value, estimated as the lowest first-record value of
    any strategy on that object, team size and seed}."""
    out = {}
    for m, recs in series.items():
        v = first_value(recs, metric)
        if finite(v):
            k = budget_key(m)
            out[k] = min(out.get(k, v), v)
    return out


def distance_to_reach(recs, metric, target):
    """Team distance at the first record whose value reaches target; inf when none does."""
    for r in recs:
        if finite(r[metric]) and r[metric] >= target - 1e-12:
            return r["distance"]
    return float("inf")


def final_distance(recs):
    return recs[-1]["distance"] if recs else float("nan")


def budgets(series):
    """{budget_key: D}: the largest final team distance of any strategy on that object, team
    size and seed."""
    out = defaultdict(float)
    for m, recs in series.items():
        d = final_distance(recs)
        if finite(d):
            out[budget_key(m)] = max(out[budget_key(m)], d)
    return dict(out)


def _group_stats(missions, value_of):
    """{(strategy, team_size): per_object-then-objects mean} of value_of(mission_key)."""
    acc = defaultdict(lambda: defaultdict(list))
    for m in missions:
        r = _row_of(m)
        acc[(r["strategy"], r["team_size"])][object_key(r)].append(value_of(m))
    out = {}
    for k, objs in acc.items():
        per = [nanmean(v) for v in objs.values()]
        out[k] = {"mean": nanmean(per), "n_objects": sum(1 for p in per if finite(p)),
                  "n_missions": sum(len(v) for v in objs.values())}
    return out


def auc_table(series, metric):
    """{(strategy, team_size): {"mean", "n_objects", "n_missions"}} of the normalised area under
    coverage against team distance, each mission up to its (object, team size, seed) budget;
    plus the per-mission values in "per_mission" of the returned second item."""
    b, c0 = budgets(series), initial_values(series, metric)
    per_mission = {m: coverage_auc(recs, metric, b.get(budget_key(m), float("nan")),
                                   c0.get(budget_key(m), 0.0))
                   for m, recs in series.items()}
    return _group_stats(series, lambda m: per_mission[m]), per_mission


def mission_ceiling(res, m, table=None, spaces=None):
    """The ceiling of the view space of a mission's strategy on its object, or None."""
    table = ceiling_table(res) if table is None else table
    spaces = strategy_view_spaces(res.experiment) if spaces is None else spaces
    r = _row_of(m)
    vs = spaces.get(r["strategy"])
    if vs is None:
        return None
    return table.get((r["object"], vs))


def reach_table(res, series, fractions=CEILING_FRACTIONS, metric="coverage"):
    """Distance to reach each fraction of the ceiling (ceilings.csv), per strategy and team size.

    Returns OrderedDict {(strategy, team_size): {fraction: {"median", "never", "n"}}}: the median
    over missions of the team distance at the first record reaching fraction x ceiling (a
    mission that never does counts as infinitely far, so the median is inf when half or more
    never reach it), how many never reach it, and the missions with a ceiling.  Empty when no
    mission has a ceiling."""
    table, spaces = ceiling_table(res), strategy_view_spaces(res.experiment)
    acc = defaultdict(lambda: defaultdict(list))
    for m, recs in series.items():
        c = mission_ceiling(res, m, table, spaces)
        if c is None or not finite(c):
            continue
        r = _row_of(m)
        for f in fractions:
            acc[(r["strategy"], r["team_size"])][f].append(distance_to_reach(recs, metric, f * c))
    out = OrderedDict()
    for s in res.strategies:
        for t in res.team_sizes:
            if (s, t) not in acc:
                continue
            out[(s, t)] = {}
            for f in fractions:
                d = np.array(acc[(s, t)][f], dtype=float)
                out[(s, t)][f] = {"median": float(np.median(d)), "never": int(np.isinf(d).sum()),
                                  "n": int(d.size)}
    return out


def stop_table(res):
    """{(strategy, team_size): {column: mean over objects of the per-object seed mean}} for the
    STOP_COLUMNS, plus "n_objects" and "seeds" (distinct seeds)."""
    out = OrderedDict()
    for s in res.strategies:
        for t in res.team_sizes:
            runs = res.runs_of(s, t)
            if not runs:
                continue
            d = {c: aggregate(runs, c) for c, _, _, _ in STOP_COLUMNS}
            d["n_objects"] = len({object_key(r) for r in runs})
            d["seeds"] = len({r["seed"] for r in runs})
            out[(s, t)] = d
    return out


def distance_curves(series, metric, team_size, n_points=CURVE_POINTS):
    """Coverage against team distance for one team size, as team_curves: (grid, {strategy:
    {"mean", "p25", "p75", "n_objects", "per_object"}}) or None without missions of that size.
    The grid runs from 0 to the largest final team distance of the team size; each mission is
    sampled from its step function (held flat after its stop; before its first record the
    initial_values estimate of its object, team size and seed), averaged over seeds per object,
    then the mean and the 25/75 percentiles are taken over objects."""
    ms = {m: recs for m, recs in series.items() if _row_of(m)["team_size"] == team_size}
    if not ms:
        return None
    top = max([final_distance(r) for r in ms.values() if finite(final_distance(r))] + [0.0])
    grid = np.linspace(0.0, top if top > 0 else 1.0, n_points)
    c0 = initial_values(ms, metric)
    by_strategy = defaultdict(lambda: defaultdict(list))
    for m, recs in ms.items():
        v = step_values(recs, metric, grid, c0.get(budget_key(m), 0.0))
        if v is not None:
            r = _row_of(m)
            by_strategy[r["strategy"]][object_key(r)].append(v)
    return grid, curve_bands(by_strategy)

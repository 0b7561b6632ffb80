#!/usr/bin/python3
"""Turn a MAP-NBV benchmark results folder into REPORT.md plus PNG figures.

Usage:
    make_report.py RESULTS_DIR [--out RESULTS_DIR/REPORT.md] [--notes NOTES.md]
                   [--title TITLE] [--command "command that produced the results"]

RESULTS_DIR holds the batch evaluator's output:
    rounds.csv       one row per robot per planning round (required)
    runs.csv         one row per mission, final values at stop (required)
    experiment.yaml  the experiment definition (optional, shown verbatim)
    ceilings.csv     oracle ceiling of each view space per mesh (optional, written by
                     launch_scripts/view_space_ceilings.sh; needs experiment.yaml's objects)
Figures go to RESULTS_DIR/figures/.  Exit status: 0 on success, 2 on bad input (the message
names the file, the line and the column).

Aggregation everywhere: a mission is (object, class, source, strategy, team_size, seed);
values are first averaged over seeds per object, then over objects (NaN cells are ignored).
"""

import argparse
import csv
import math
import os
import sys
import warnings
from collections import OrderedDict, defaultdict

import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

# --------------------------------------------------------------------------------------
# Strategies: fixed order (map_nbv first), labels and colours; unknown names come after.
# --------------------------------------------------------------------------------------

KNOWN_STRATEGIES = ["map_nbv", "centralized_optimal", "centralized_greedy", "io_ip",
                    "frontier", "oracle", "random"]
STRATEGY_LABELS = {
    "map_nbv": "MAP-NBV (CO(d)-CP(d)-Greedy)",
    "centralized_optimal": "CO(c)-CP(c)-Optimal",
    "centralized_greedy": "CO(c)-CP(c)-Greedy",
    "io_ip": "IO-IP",
    "frontier": "Frontier baseline",
    "oracle": "Oracle",
    "random": "Random",
}
STRATEGY_COLOURS = {
    "map_nbv": "#1f77b4",              # blue
    "centralized_optimal": "#2ca02c",  # green
    "centralized_greedy": "#bcbd22",   # olive
    "io_ip": "#d62728",                # red
    "frontier": "#ff7f0e",             # orange
    "oracle": "#7f7f7f",               # grey
    "random": "#8c564b",               # brown
}
EXTRA_COLOURS = ["#9467bd", "#e377c2", "#17becf", "#393b79", "#637939", "#8c6d31",
                 "#843c39", "#7b4173", "#3182bd", "#31a354"]

# Verdict rules for the side-by-side with the paper (documented in the report).
TOL_PP = 3.0            # (a), (b): percentage points around the paper's value / range
TOL_FACTOR = 1.5        # (c): runtime ratio within a factor of the paper's
COMPARABLE_PCT = 10.0   # (d): |CD-l2 gap to optimal| <= this % counts as "comparable"
MARGINAL_PCT = 5.0      # (e): |greedy's CD-l2 gain over MAP-NBV| <= this % is "marginal"

PAPER_TABLE1_MEAN = 19.41          # printed mean of the Improvement column (2 robots)
PAPER_TABLE1_RECOMPUTED = 21.91    # mean of (map_nbv - baseline)/baseline over its own rows
PAPER_IOIP_RANGE = (17.0, 22.0)    # relative CD-l2 improvement over IO-IP, 2/4/6 robots
PAPER_SPEEDUP = OrderedDict([(4, 2.0), (6, 10.0)])  # optimal time / MAP-NBV time

COVERAGE_NOTE = "fraction of ground-truth points within the coverage threshold"

# --------------------------------------------------------------------------------------
# Input
# --------------------------------------------------------------------------------------

STR, OPT_STR, INT, OPT_INT, FLOAT, OPT_FLOAT = "str", "opt_str", "int", "opt_int", "float", \
    "opt_float"

ROUNDS_COLUMNS = OrderedDict([
    ("object", STR), ("class", OPT_STR), ("source", OPT_STR), ("strategy", STR),
    ("team_size", INT), ("seed", INT), ("robot_id", INT), ("round", INT), ("status", STR),
    ("robot_points_seen", FLOAT), ("team_points_seen", FLOAT), ("cd_l2", FLOAT),
    ("coverage", FLOAT), ("distance_flown", FLOAT), ("planning_ms", FLOAT),
    ("assignment_ms", FLOAT), ("bytes_sent", FLOAT), ("gain", OPT_FLOAT),
    ("view_index", OPT_INT), ("subgraph_size", OPT_INT),
])
RUNS_COLUMNS = OrderedDict([
    ("object", STR), ("class", OPT_STR), ("source", OPT_STR), ("strategy", STR),
    ("team_size", INT), ("seed", INT), ("rounds", FLOAT), ("team_points_seen", FLOAT),
    ("cd_l2", FLOAT), ("coverage", FLOAT), ("distance_flown_total", FLOAT),
    ("distance_flown_max", FLOAT), ("planning_ms_mean", FLOAT), ("assignment_ms_mean", FLOAT),
    ("assignment_optimal", OPT_FLOAT), ("bytes_sent_total", FLOAT), ("wall_s", FLOAT),
])
CEILING_COLUMNS = OrderedDict([
    ("mesh", STR), ("view_space", STR), ("views", INT), ("ceiling", FLOAT),
    ("greedy_views", INT), ("greedy_coverage", FLOAT),
])
# The frontier baseline's view spheres that mapnbv_view_space_ceiling knows, by (pitched,
# elevations in degrees).
FRONTIER_SPHERES = {(False, (-15.0, 0.0, 15.0)): "frontier_sphere",
                    (True, (-15.0, 0.0, 15.0, 45.0, 70.0)): "frontier_sphere_pitched"}
KNOWN_STATUSES = {"chosen", "no_gain", "no_feasible_candidate", "stopped"}
MISSION_KEY = ("object", "class", "source", "strategy", "team_size", "seed")


class InputError(Exception):
    """Bad or missing input; main() prints it and exits with status 2."""


def _parse_cell(raw, kind, path, line, col):
    where = "%s: line %d, column '%s'" % (path, line, col)
    if kind in (STR, OPT_STR):
        if kind == STR and not raw:
            raise InputError("%s: empty value (a name is required)" % where)
        return raw
    if not raw:
        if kind in (OPT_INT, OPT_FLOAT):
            return float("nan")
        raise InputError("%s: empty value, expected a number" % where)
    try:
        v = float(raw)
    except ValueError:
        raise InputError("%s: '%s' is not a number" % (where, raw)) from None
    if kind in (INT, OPT_INT):
        if not math.isfinite(v) or v != int(v):
            raise InputError("%s: '%s' is not an integer" % (where, raw))
        return int(v)
    return v


def read_table(path, columns):
    """Read a CSV file with (at least) the given columns; returns a list of typed dicts.

    Each row also gets '_line' (its line number in the file).  Raises InputError naming the
    file, the line and the column on any problem."""
    if not os.path.isfile(path):
        raise InputError("%s: file not found" % path)
    rows = []
    with open(path, newline="", encoding="utf-8-sig") as f:
        reader = csv.reader(f)
        try:
            header = [h.strip() for h in next(reader)]
        except StopIteration:
            raise InputError("%s: file is empty (no header line)" % path) from None
        except csv.Error as e:
            raise InputError("%s: line 1: %s" % (path, e)) from None
        missing = [c for c in columns if c not in header]
        if missing:
            raise InputError("%s: missing column%s %s in the header (line 1); expected columns: %s"
                             % (path, "s" if len(missing) > 1 else "",
                                ", ".join("'%s'" % c for c in missing), ",".join(columns)))
        dups = sorted({c for c in header if header.count(c) > 1 and c in columns})
        if dups:
            raise InputError("%s: duplicate column%s %s in the header (line 1)"
                             % (path, "s" if len(dups) > 1 else "",
                                ", ".join("'%s'" % c for c in dups)))
        index = {c: header.index(c) for c in columns}
        try:
            for rec in reader:
                line = reader.line_num
                if not rec or all(not x.strip() for x in rec):
                    continue
                if len(rec) != len(header):
                    raise InputError("%s: line %d has %d fields, the header has %d"
                                     % (path, line, len(rec), len(header)))
                row = {c: _parse_cell(rec[i].strip(), columns[c], path, line, c)
                       for c, i in index.items()}
                row["_line"] = line
                rows.append(row)
        except csv.Error as e:
            raise InputError("%s: line %d: %s" % (path, reader.line_num, e)) from None
    if not rows:
        raise InputError("%s: no data rows after the header" % path)
    return rows


class Results:
    """The parsed contents of a results folder."""

    def __init__(self, folder):
        self.folder = folder
        self.rounds_path = os.path.join(folder, "rounds.csv")
        self.runs_path = os.path.join(folder, "runs.csv")
        self.experiment_path = os.path.join(folder, "experiment.yaml")
        if not os.path.isdir(folder):
            raise InputError("%s: results folder not found" % folder)
        self.rounds = read_table(self.rounds_path, ROUNDS_COLUMNS)
        self.runs = read_table(self.runs_path, RUNS_COLUMNS)
        self.experiment_text = None
        if os.path.isfile(self.experiment_path):
            with open(self.experiment_path, encoding="utf-8", errors="replace") as f:
                self.experiment_text = f.read()
        self.experiment = None
        if self.experiment_text is not None:
            import yaml
            try:
                self.experiment = yaml.safe_load(self.experiment_text)
            except yaml.YAMLError as e:
                raise InputError("%s: not valid YAML: %s" % (self.experiment_path, e)) from None
            if not isinstance(self.experiment, dict):
                raise InputError("%s: expected a mapping at the top level" % self.experiment_path)
        self.ceilings_path = os.path.join(folder, "ceilings.csv")
        self.ceilings = (read_table(self.ceilings_path, CEILING_COLUMNS)
                         if os.path.isfile(self.ceilings_path) else None)
        both = self.rounds + self.runs
        self.strategies = order_strategies({r["strategy"] for r in both})
        self.team_sizes = sorted({r["team_size"] for r in both})
        self.objects = sorted({object_key(r) for r in both})
        self.seeds = sorted({r["seed"] for r in both})
        self.names = object_display_names(self.objects)
        self._by_st = defaultdict(list)
        for r in self.runs:
            self._by_st[(r["strategy"], r["team_size"])].append(r)

    def runs_of(self, strategy, team_size):
        return self._by_st.get((strategy, team_size), [])

    def has(self, strategy, team_size=None):
        if team_size is None:
            return any(self.runs_of(strategy, t) for t in self.team_sizes)
        return bool(self.runs_of(strategy, team_size))


def strategy_view_spaces(experiment):
    """{strategy name: the view space whose ceiling bounds it, or None when the ceiling tool does
    not know it}, from experiment.yaml's strategies (type, name, view_space, frontier)."""
    out = {}
    for entry in (experiment or {}).get("strategies") or []:
        if isinstance(entry, str):
            entry = {"type": entry}
        if not isinstance(entry, dict) or "type" not in entry:
            continue
        name = entry.get("name", entry["type"])
        if entry["type"] == "frontier":
            f = entry.get("frontier") or {}
            key = (bool(f.get("pitch_to_centre", False)),
                   tuple(float(e) for e in f.get("elevations_deg", (-15.0, 0.0, 15.0))))
            out[name] = FRONTIER_SPHERES.get(key)
        else:
            out[name] = (entry.get("view_space") or {}).get("type", "paper")
    return out


def ceiling_table(res):
    """{(object id, view space): ceiling} via experiment.yaml's objects_resolved (mesh -> id)."""
    meshes = {}
    for o in (res.experiment or {}).get("objects_resolved") or []:
        if isinstance(o, dict) and "mesh" in o and "id" in o:
            meshes[o["mesh"]] = o["id"]
    out = {}
    for r in res.ceilings or []:
        if r["mesh"] in meshes:
            out[(meshes[r["mesh"]], r["view_space"])] = r["ceiling"]
    return out


def object_key(row):
    """Objects sort by class, then name, then source."""
    return (row["class"], row["object"], row["source"])


def mission_key(row):
    return tuple(row[c] for c in MISSION_KEY)


def object_display_names(okeys):
    count = defaultdict(int)
    for _, name, _ in okeys:
        count[name] += 1
    return {k: (k[1] if count[k[1]] == 1 else "%s (%s)" % (k[1], k[2] or k[0])) for k in okeys}


def order_strategies(names):
    known = [s for s in KNOWN_STRATEGIES if s in names]
    return known + sorted(n for n in names if n not in KNOWN_STRATEGIES)


def strategy_colour(name, all_names=()):
    if name in STRATEGY_COLOURS:
        return STRATEGY_COLOURS[name]
    extra = sorted(n for n in set(all_names) | {name} if n not in STRATEGY_COLOURS)
    return EXTRA_COLOURS[extra.index(name) % len(EXTRA_COLOURS)]


def strategy_label(name):
    return STRATEGY_LABELS.get(name, name)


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
    return np.arange(first, last + 1), out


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


def verdict_target(ours, target, tol):
    """Higher is better: matches within +-tol of target."""
    if not finite(ours):
        return "not measured"
    if ours > target + tol:
        return "exceeds"
    if ours < target - tol:
        return "falls short"
    return "matches"


def verdict_range(ours, lo, hi, tol):
    if not finite(ours):
        return "not measured"
    if ours > hi + tol:
        return "exceeds"
    if ours < lo - tol:
        return "falls short"
    return "matches"


def verdict_factor(ours, target, factor):
    if not finite(ours):
        return "not measured"
    if ours > target * factor:
        return "exceeds"
    if ours < target / factor:
        return "falls short"
    return "matches"


# --------------------------------------------------------------------------------------
# Figures
# --------------------------------------------------------------------------------------


def _save(fig, path):
    fig.savefig(path, dpi=100)
    plt.close(fig)


def _grouped_bars(ax, res, strategies, team_sizes, value_of, log=False):
    """Bars grouped by team size, one bar per strategy; value_of(s, t) -> float."""
    n = max(len(strategies), 1)
    width = 0.8 / n
    x = np.arange(len(team_sizes))
    for i, s in enumerate(strategies):
        vals = np.array([value_of(s, t) for t in team_sizes], dtype=float)
        if log:
            vals = np.where(vals > 0, vals, np.nan)
        ax.bar(x - 0.4 + width * (i + 0.5), vals, width, label=strategy_label(s),
               color=strategy_colour(s, res.strategies))
    ax.set_xticks(x)
    ax.set_xticklabels(["%d robots" % t for t in team_sizes])
    if log:
        ax.set_yscale("log")
    ax.grid(axis="y", alpha=0.3)


def fig_summary(res, path, summary):
    fig, axes = plt.subplots(1, 3, figsize=(14, 5), constrained_layout=True)
    specs = [("points", "points seen at stop", "team points seen (points)"),
             ("cd", "CD-l2 at stop (lower is better)", "directional CD-l2 (m$^2$)"),
             ("coverage", "coverage at stop", "coverage (fraction of ground truth)")]
    for ax, (key, title, ylabel) in zip(axes, specs):
        _grouped_bars(ax, res, res.strategies, res.team_sizes,
                      lambda s, t: summary.get((s, t), {}).get(key, float("nan")))
        ax.set_title(title)
        ax.set_ylabel(ylabel)
        ax.set_xlabel("team size")
    axes[0].legend(fontsize=8, loc="best")
    fig.suptitle("Final reconstruction per strategy and team size (mean over objects)")
    _save(fig, path)


def fig_ceilings(res, path, rows):
    """Coverage bars per strategy and team size with the ceiling of its view space as a tick."""
    strategies = [s for s in res.strategies if any((s, t) in rows for t in res.team_sizes)]
    fig, ax = plt.subplots(figsize=(max(7, 1.2 * len(strategies) * len(res.team_sizes)), 4.5),
                           constrained_layout=True)
    n = max(len(strategies), 1)
    width = 0.8 / n
    x = np.arange(len(res.team_sizes))
    for i, s in enumerate(strategies):
        xs = x - 0.4 + width * (i + 0.5)
        cov = [rows[(s, t)][1] if (s, t) in rows else float("nan") for t in res.team_sizes]
        ceil = [rows[(s, t)][2] if (s, t) in rows else float("nan") for t in res.team_sizes]
        ax.bar(xs, cov, width, label=strategy_label(s), color=strategy_colour(s, res.strategies))
        ax.scatter(xs, ceil, marker="_", s=300, color="k", zorder=3,
                   label="ceiling of its view space" if i == 0 else None)
    ax.set_xticks(x)
    ax.set_xticklabels(["%d robots" % t for t in res.team_sizes])
    lo = min([v[1] for v in rows.values() if finite(v[1])] + [1.0])
    ax.set_ylim(max(0.0, lo - 0.1), 1.01)
    ax.set_ylabel("coverage at stop (mean over objects)")
    ax.grid(axis="y", alpha=0.3)
    ax.legend(fontsize=8, loc="lower right")
    ax.set_title("Coverage at stop against the oracle ceiling of each strategy's view space")
    _save(fig, path)


def fig_table1(res, path, tables):
    n = len(tables)
    nobj = max(len(rows) for rows, _ in tables.values())
    fig, axes = plt.subplots(n, 1, figsize=(max(10, 0.7 * nobj + 3), 4.5 * n),
                             constrained_layout=True, squeeze=False)
    for ax, (t, (rows, _)) in zip(axes[:, 0], tables.items()):
        x = np.arange(len(rows))
        m = [r["map_nbv"] for r in rows]
        f = [r["frontier"] for r in rows]
        ax.bar(x - 0.2, m, 0.4, label=strategy_label("map_nbv"), color=strategy_colour("map_nbv"))
        ax.bar(x + 0.2, f, 0.4, label=strategy_label("frontier"),
               color=strategy_colour("frontier"))
        top = max([v for v in m + f if finite(v)] or [1.0])
        for xi, r in zip(x, rows):
            h = max(v for v in (r["map_nbv"], r["frontier"], 0.0) if finite(v))
            ax.text(xi, h + 0.02 * top, fmt_pct(r["improvement"]), ha="center", va="bottom",
                    fontsize=8)
        prev = None
        for i, r in enumerate(rows):
            if r["class"] != prev:
                if i:
                    ax.axvline(i - 0.5, color="k", lw=0.8, ls="--", alpha=0.5)
                ax.text(i - 0.45, top * 1.14, r["class"] or "(no class)", fontsize=9,
                        style="italic", va="top")
                prev = r["class"]
        ax.set_ylim(0, top * 1.2)
        ax.set_xticks(x)
        ax.set_xticklabels([r["name"] for r in rows], rotation=30, ha="right", fontsize=9)
        ax.set_ylabel("points seen at stop (points)")
        ax.set_xlabel("object")
        ax.set_title("Points seen at stop, MAP-NBV vs frontier baseline, %d robots "
                     "(label: improvement)" % t)
        ax.legend(fontsize=8, loc="upper right")
        ax.grid(axis="y", alpha=0.3)
    _save(fig, path)


def fig_curves(res, path, curves, ylabel, title):
    n = len(curves)
    fig, axes = plt.subplots(1, n, figsize=(max(7.0, 14.0 * n / 3.0), 5), constrained_layout=True,
                             squeeze=False)
    for ax, (t, (x, per)) in zip(axes[0], curves.items()):
        for s in res.strategies:
            if s not in per:
                continue
            c = per[s]
            col = strategy_colour(s, res.strategies)
            ax.plot(x, c["mean"], marker="o", ms=4, color=col,
                    label="%s (%d obj.)" % (strategy_label(s), c["n_objects"]))
            ax.fill_between(x, c["p25"], c["p75"], color=col, alpha=0.15, lw=0)
        ax.set_title("%d robots" % t)
        ax.set_xlabel("iteration (planning round)")
        ax.set_ylabel(ylabel)
        ax.grid(alpha=0.3)
        if len(x) <= 15:
            ax.set_xticks(x)
    axes[0][0].legend(fontsize=8, loc="best")
    fig.suptitle(title + " (mean over objects, band: 25-75 percentile over objects)")
    _save(fig, path)


def fig_runtime(res, path, rt, ratios):
    fig, axes = plt.subplots(1, 2, figsize=(14, 5), constrained_layout=True)
    ax = axes[0]
    for s in res.strategies:
        ts = [t for t in res.team_sizes if (s, t) in rt and finite(rt[(s, t)]) and rt[(s, t)] > 0]
        if ts:
            ax.plot(ts, [rt[(s, t)] for t in ts], marker="o",
                    color=strategy_colour(s, res.strategies), label=strategy_label(s))
    ax.set_yscale("log")
    ax.set_xticks(res.team_sizes)
    ax.set_xlabel("team size (robots)")
    ax.set_ylabel("team assignment time per round (ms, log scale)")
    ax.set_title("Mean assignment time per round")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8, loc="best")
    ax = axes[1]
    ts = [t for t in res.team_sizes if finite(ratios.get(t))]
    if ts:
        x = np.arange(len(ts))
        ax.bar(x, [ratios[t] for t in ts], 0.5, color=strategy_colour("centralized_optimal"),
               label="ours")
        for xi, t in zip(x, ts):
            ax.text(xi, ratios[t], "%.2fx" % ratios[t], ha="center", va="bottom", fontsize=9)
            if t in PAPER_SPEEDUP:
                ax.plot([xi - 0.3, xi + 0.3], [PAPER_SPEEDUP[t]] * 2, color="k", lw=2,
                        label="paper" if t == [u for u in ts if u in PAPER_SPEEDUP][0] else None)
        ax.set_xticks(x)
        ax.set_xticklabels(["%d robots" % t for t in ts])
        ax.legend(fontsize=8)
    else:
        ax.text(0.5, 0.5, "not measured", ha="center", va="center", transform=ax.transAxes)
    ax.axhline(1.0, color="k", lw=0.8, ls=":")
    ax.set_xlabel("team size")
    ax.set_ylabel("optimal / MAP-NBV assignment time (x)")
    ax.set_title("Runtime ratio CO(c)-CP(c)-Optimal / MAP-NBV")
    ax.grid(axis="y", alpha=0.3)
    _save(fig, path)


def fig_distance(res, path, dist, cpm):
    fig, axes = plt.subplots(1, 2, figsize=(14, 5), constrained_layout=True)
    _grouped_bars(axes[0], res, res.strategies, res.team_sizes,
                  lambda s, t: dist.get((s, t), float("nan")))
    axes[0].set_title("Team distance flown at stop (sum over robots)")
    axes[0].set_ylabel("team distance flown (m)")
    axes[0].set_xlabel("team size")
    axes[0].legend(fontsize=8, loc="best")
    _grouped_bars(axes[1], res, res.strategies, res.team_sizes,
                  lambda s, t: cpm.get((s, t), float("nan")))
    axes[1].set_title("Coverage per metre flown")
    axes[1].set_ylabel("coverage / team distance (1/m)")
    axes[1].set_xlabel("team size")
    _save(fig, path)


def fig_headline(path, claims):
    """One panel per claim: our value per team size (bars) against the paper (line / band)."""
    fig, axes = plt.subplots(2, 3, figsize=(15, 8), constrained_layout=True)
    axes = axes.ravel()
    for ax, c in zip(axes, claims):
        x = np.arange(len(c["values"]))
        ax.set_xticks(x)
        ax.set_xticklabels(["%d robots" % t for t, _ in c["values"]])
        ax.set_xlim(-0.6, len(c["values"]) - 0.4)
        labelled = set()

        def once(name):
            if name in labelled:
                return None
            labelled.add(name)
            return name

        for xi, (t, v) in zip(x, c["values"]):
            band = c["band"](t)
            if band is not None:
                ax.fill_between([xi - 0.35, xi + 0.35], [band[0]] * 2, [band[1]] * 2, color="k",
                                alpha=0.12, lw=0, label=once("'matches' band"))
            ref = c["paper"](t)
            for r in (ref if isinstance(ref, tuple) else (ref,)):
                if r is not None:
                    ax.plot([xi - 0.35, xi + 0.35], [r] * 2, color="k", lw=2,
                            label=once("paper"))
            if finite(v):
                ax.bar(xi, v, 0.5, color=strategy_colour("map_nbv"), label=once("ours"))
                ax.text(xi, v, c["fmt"] % v, ha="center", va="bottom" if v >= 0 else "top",
                        fontsize=9)
            else:
                ax.text(xi, 0.5, "not\nmeasured", ha="center", va="center", fontsize=9,
                        transform=ax.get_xaxis_transform())
        if c.get("log"):
            ax.set_yscale("log")
        else:
            ax.axhline(0, color="k", lw=0.6)
        ax.set_title(c["title"], fontsize=10)
        ax.set_ylabel(c["ylabel"])
        ax.grid(axis="y", alpha=0.3)
        handles, labels = ax.get_legend_handles_labels()
        if handles:
            ax.legend(fontsize=8, loc="best")
    for ax in axes[len(claims):]:
        ax.axis("off")
    fig.suptitle("Paper headline claims vs this benchmark")
    _save(fig, path)


# --------------------------------------------------------------------------------------
# Report
# --------------------------------------------------------------------------------------


class Report:
    def __init__(self, res, out_path, title, notes_text, command, argv):
        self.res = res
        self.out_path = out_path
        self.fig_dir = os.path.join(res.folder, "figures")
        os.makedirs(self.fig_dir, exist_ok=True)
        os.makedirs(os.path.dirname(os.path.abspath(out_path)), exist_ok=True)
        self.title = title
        self.notes_text = notes_text
        self.command = command
        self.argv = argv
        self.lines = []
        self.figures = []
        self.skipped = []

    # -- helpers ------------------------------------------------------------------------
    def w(self, text=""):
        self.lines.append(text)

    def figure(self, name, caption):
        path = os.path.join(self.fig_dir, name)
        rel = os.path.relpath(path, os.path.dirname(os.path.abspath(self.out_path)))
        self.figures.append(path)
        self.w("![%s](%s)" % (caption, rel.replace(os.sep, "/")))
        self.w()
        return path

    def skip(self, section, why):
        self.skipped.append((section, why))
        self.w("*Skipped: %s*" % why)
        self.w()

    # -- sections -----------------------------------------------------------------------
    def header(self):
        res = self.res
        self.w("# " + self.title)
        self.w()
        classes = sorted({k[0] for k in res.objects})
        missions = {mission_key(r) for r in res.runs}
        self.w("Results folder: `%s`. %d missions (`runs.csv`, %d rows), %d per-round rows "
               "(`rounds.csv`); %d objects in %d classes (%s); strategies: %s; team sizes: %s; "
               "seeds: %s." % (
                   res.folder, len(missions), len(res.runs), len(res.rounds), len(res.objects),
                   len(classes), ", ".join(c or "(none)" for c in classes),
                   ", ".join("`%s`" % s for s in res.strategies),
                   ", ".join(str(t) for t in res.team_sizes),
                   ", ".join(str(s) for s in res.seeds)))
        self.w()
        self.w("Aggregation: every number is first averaged over seeds per object, then over "
               "objects. Final values (\"at stop\") come from `runs.csv`, per-iteration curves "
               "from `rounds.csv`. CD-l2 is the directional Chamfer distance ground truth -> team "
               "cloud (squared metres, lower is better); coverage is the %s." % COVERAGE_NOTE)
        self.w()
        checks = self.data_checks()
        if checks:
            self.w("**Data checks:**")
            self.w()
            for c in checks:
                self.w("- " + c)
            self.w()

    def data_checks(self):
        res = self.res
        out = []
        run_keys = [mission_key(r) for r in res.runs]
        dup = len(run_keys) - len(set(run_keys))
        if dup:
            out.append("%d duplicate mission rows in `runs.csv` (same object, strategy, team size "
                       "and seed); they are averaged like seeds." % dup)
        round_keys = {mission_key(r) for r in res.rounds}
        only_runs = set(run_keys) - round_keys
        only_rounds = round_keys - set(run_keys)
        if only_runs:
            out.append("%d missions in `runs.csv` have no rows in `rounds.csv` (e.g. %s)."
                       % (len(only_runs), "/".join(str(x) for x in sorted(only_runs)[0])))
        if only_rounds:
            out.append("%d missions in `rounds.csv` have no row in `runs.csv` (e.g. %s)."
                       % (len(only_rounds), "/".join(str(x) for x in sorted(only_rounds)[0])))
        groups = defaultdict(list)
        for r in res.rounds:
            groups[mission_key(r) + (r["round"],)].append(r)
        bad = 0
        for g in groups.values():
            for col in ("team_points_seen", "cd_l2", "coverage"):
                v = [r[col] for r in g if finite(r[col])]
                if v and max(v) - min(v) > 1e-9 * max(1.0, abs(max(v))):
                    bad += 1
                    break
        if bad:
            out.append("%d (mission, round) groups have team values that differ between robots; "
                       "their mean is used." % bad)
        unknown = sorted({r["status"] for r in res.rounds} - KNOWN_STATUSES)
        if unknown:
            out.append("unknown status values in `rounds.csv`: %s." % ", ".join(unknown))
        return out

    def section_summary(self):
        res = self.res
        self.w("## 1. Summary")
        self.w()
        self.summary = {}
        rows = []
        for s in res.strategies:
            for t in res.team_sizes:
                runs = res.runs_of(s, t)
                if not runs:
                    continue
                d = {"points": aggregate(runs, "team_points_seen"),
                     "cd": aggregate(runs, "cd_l2"), "coverage": aggregate(runs, "coverage"),
                     "rounds": aggregate(runs, "rounds"),
                     "distance": aggregate(runs, "distance_flown_total"),
                     "assign": aggregate(runs, "assignment_ms_mean"),
                     "n": len(runs), "n_obj": len({object_key(r) for r in runs})}
                self.summary[(s, t)] = d
                rows.append(["`%s`" % s, t, fmt(d["points"], "%.0f"), fmt(d["cd"], "%.4g"),
                             fmt(d["coverage"], "%.3f"), fmt(d["rounds"], "%.2f"),
                             fmt(d["distance"], "%.1f"), fmt(d["assign"], "%.3g"), d["n"],
                             d["n_obj"]])
        p = self.figure("summary.png", "Final points seen, CD-l2 and coverage per strategy")
        fig_summary(res, p, self.summary)
        self.w(md_table(["strategy", "team size", "points seen", "CD-l2 (m^2)", "coverage",
                         "rounds", "team distance (m)", "assignment (ms/round)", "runs",
                         "objects"], rows, ["l"] + ["r"] * 9))
        self.w()
        self.section_ceilings()

    def section_ceilings(self):
        """Each strategy's coverage at stop against the oracle ceiling of its view space
        (ceilings.csv): what all its candidate views together could see at all."""
        res = self.res
        self.w("### Coverage against the ceiling of each view space")
        self.w()
        if res.ceilings is None:
            self.w("*No `ceilings.csv` in the results folder: `launch_scripts/view_space_ceilings.sh "
                   "%s` computes it.*" % res.folder)
            self.w()
            return
        spaces = strategy_view_spaces(res.experiment)
        table = ceiling_table(res)
        if not table:
            self.skip("ceilings", "`ceilings.csv` names no mesh of `experiment.yaml`'s "
                      "`objects_resolved`, so no object has a ceiling.")
            return
        self.ceiling_rows = OrderedDict()
        rows, unknown = [], []
        for s in res.strategies:
            vs = spaces.get(s)
            if vs is None:
                unknown.append(s)
                continue
            for t in res.team_sizes:
                pairs = [(r["coverage"], table[(r["object"], vs)]) for r in res.runs_of(s, t)
                         if (r["object"], vs) in table and finite(r["coverage"])]
                if not pairs:
                    continue
                cov = nanmean(p[0] for p in pairs)
                ceil = nanmean(p[1] for p in pairs)
                ratio = nanmean(p[0] / p[1] for p in pairs if p[1] > 0)
                self.ceiling_rows[(s, t)] = (vs, cov, ceil, ratio, len(pairs))
                rows.append(["`%s`" % s, "`%s`" % vs, t, fmt(cov, "%.3f"), fmt(ceil, "%.3f"),
                             fmt(ratio, "%.3f"), len(pairs)])
        if not rows:
            self.skip("ceilings", "no strategy ran on a view space that `ceilings.csv` covers.")
            return
        self.w("The ceiling of a view space is the coverage that all its candidate views together "
               "reach with the ground truth as the prediction (`mapnbv_view_space_ceiling`, exact "
               "ray casting, the same coverage threshold): no strategy on that view space can do "
               "better. Means over the objects with a ceiling (per-mission ratio, then mean).")
        self.w()
        p = self.figure("ceilings.png", "Coverage at stop against the view-space ceiling")
        fig_ceilings(res, p, self.ceiling_rows)
        self.w(md_table(["strategy", "view space", "team size", "coverage", "ceiling",
                         "coverage / ceiling", "objects"], rows, ["l", "l"] + ["r"] * 5))
        self.w()
        if unknown:
            self.w("No ceiling for %s: its view space is not one the ceiling tool computes."
                   % ", ".join("`%s`" % u for u in unknown))
            self.w()

    def section_table1(self):
        res = self.res
        self.w("## 2. Points seen: MAP-NBV vs frontier baseline (Table I analogue)")
        self.w()
        self.table1 = OrderedDict()
        missing = [s for s in ("map_nbv", "frontier") if not res.has(s)]
        if missing:
            self.skip("Table I", "strategy %s not in the results (present: %s), so there is no "
                      "MAP-NBV vs frontier comparison." % (
                          " and ".join("`%s`" % m for m in missing),
                          ", ".join("`%s`" % s for s in res.strategies)))
            return
        for t in res.team_sizes:
            if res.has("map_nbv", t) and res.has("frontier", t):
                rows, only = table1(res, t)
                if rows:
                    self.table1[t] = (rows, only)
        if not self.table1:
            self.skip("Table I", "no team size where both `map_nbv` and `frontier` ran the same "
                      "object.")
            return
        self.w("Improvement = (MAP-NBV - frontier) / frontier x 100, per object (mean over seeds "
               "first); the paper uses 2 robots (Table I: +19.41%% on average). Larger value in "
               "bold.")
        self.w()
        p = self.figure("table1_points_seen.png", "Points seen per object, MAP-NBV vs frontier")
        fig_table1(res, p, self.table1)
        for t, (rows, only) in self.table1.items():
            self.w("### %d robots" % t)
            self.w()
            out, prev = [], None
            for r in rows:
                cls = r["class"] if r["class"] != prev else ""
                prev = r["class"]
                mb, fb = fmt(r["map_nbv"], "%.0f"), fmt(r["frontier"], "%.0f")
                if finite(r["map_nbv"]) and finite(r["frontier"]):
                    if r["map_nbv"] > r["frontier"]:
                        mb = "**%s**" % mb
                    elif r["frontier"] > r["map_nbv"]:
                        fb = "**%s**" % fb
                out.append([cls, r["name"], mb, fb, fmt_pct(r["improvement"])])
            imps = [r["improvement"] for r in rows]
            mean_imp = nanmean(imps)
            mean_m = nanmean(r["map_nbv"] for r in rows)
            mean_f = nanmean(r["frontier"] for r in rows)
            out.append(["**Mean**", "(%d objects)" % len(rows), fmt(mean_m, "%.0f"),
                        fmt(mean_f, "%.0f"), "**%s**" % fmt_pct(mean_imp)])
            self.w(md_table(["Class", "Model", "MAP-NBV", "Frontier", "Improvement"], out,
                            ["l", "l", "r", "r", "r"]))
            self.w()
            wins = sum(1 for r in rows if finite(r["improvement"]) and r["improvement"] > 0)
            self.w("Mean improvement at %d robots: **%s** (MAP-NBV sees more points on %d of %d "
                   "objects; improvement of the mean points seen: %s)."
                   % (t, fmt_pct(mean_imp), wins, len(rows),
                      fmt_pct(improvement_pct(mean_m, mean_f))))
            if only:
                self.w(" Objects run by only one of the two strategies (left out): %s."
                       % ", ".join(only))
            self.w()

    def section_curves(self):
        res = self.res
        self.w("## 3. Reconstruction vs iteration (Fig. 6 analogue)")
        self.w()
        self.w("Team values after each planning round (all robots' observations combined), one "
               "subplot per team size. A mission that stopped keeps its last value for later "
               "iterations (forward fill up to the last round of any mission of that team size). "
               "Line: mean over objects; band: 25-75 percentile over objects.")
        self.w()
        self.curves = {}
        for metric, name, ylabel, title in (
                ("cd_l2", "fig6_cd_l2.png", "directional CD-l2 (m$^2$)",
                 "Team CD-l2 (ground truth -> team cloud) vs iteration"),
                ("coverage", "fig6_coverage.png", "coverage (fraction of ground truth)",
                 "Team coverage vs iteration")):
            curves = OrderedDict()
            for t in res.team_sizes:
                c = team_curves(res.rounds, metric, t)
                if c is not None:
                    curves[t] = c
            self.curves[metric] = curves
            label = "CD-l2" if metric == "cd_l2" else "Coverage"
            self.w("### %s vs iteration" % label)
            self.w()
            if not curves:
                self.skip("Fig. 6 " + metric, "no per-round rows.")
                continue
            p = self.figure(name, title)
            fig_curves(res, p, curves, ylabel, title)
            spec = "%.4g" if metric == "cd_l2" else "%.3f"
            for t, (x, per) in curves.items():
                rows = [["`%s`" % s] + [fmt(v, spec) for v in per[s]["mean"]]
                        for s in res.strategies if s in per]
                self.w("%s, %d robots (mean over objects):" % (label, t))
                self.w()
                self.w(md_table(["strategy"] + ["it %d" % i for i in x], rows))
                self.w()

    def section_runtime(self):
        res = self.res
        self.w("## 4. Runtime")
        self.w()
        self.w("Mean team assignment time per round (`runs.csv` `assignment_ms_mean`: the whole "
               "team's decision time for a round), and the ratio CO(c)-CP(c)-Optimal / MAP-NBV "
               "per team size. The paper (Xeon Silver-4208, RTX 2080Ti) reports 2x at 4 robots "
               "and 10x at 6.")
        self.w()
        self.rt = runtime_table(res)
        self.ratios = OrderedDict()
        have_ratio = res.has("centralized_optimal") and res.has("map_nbv")
        for t in res.team_sizes:
            self.ratios[t] = runtime_ratio(res, t) if have_ratio else float("nan")
        p = self.figure("runtime.png", "Assignment time per round and optimal/MAP-NBV ratio")
        fig_runtime(res, p, self.rt, self.ratios)
        rows = []
        for s in res.strategies:
            rows.append(["`%s`" % s] + [fmt(self.rt.get((s, t)), "%.3g") for t in res.team_sizes])
        if have_ratio:
            rows.append(["**optimal / map_nbv**"] +
                        ["**%s**" % ("%.2fx" % self.ratios[t] if finite(self.ratios[t]) else "n/a")
                         for t in res.team_sizes])
        self.w(md_table(["assignment ms/round"] + ["%d robots" % t for t in res.team_sizes], rows))
        self.w()
        rows = [["`%s`" % s] + [fmt(aggregate(res.runs_of(s, t), "planning_ms_mean"), "%.3g")
                                if res.has(s, t) else "n/a" for t in res.team_sizes]
                for s in res.strategies]
        self.w("Per-robot decision time (`planning_ms_mean`, ms):")
        self.w()
        self.w(md_table(["planning ms/robot"] + ["%d robots" % t for t in res.team_sizes], rows))
        self.w()
        if not have_ratio:
            missing = [s for s in ("centralized_optimal", "map_nbv") if not res.has(s)]
            self.skip("runtime ratio", "the ratio needs %s, missing from the results."
                      % " and ".join("`%s`" % m for m in missing))
        else:
            parts = []
            for t in res.team_sizes:
                opt = [r["assignment_optimal"] for r in res.runs_of("centralized_optimal", t)
                       if finite(r["assignment_optimal"])]
                if opt:
                    solved = sum(1 for v in opt if v >= 0.5)
                    parts.append("%d robots: %d of %d runs" % (t, solved, len(opt)))
            if parts:
                self.w("Centralized optimal assignments solved to optimality (else cut by the "
                       "time budget, which caps its runtime and so the ratio): %s."
                       % "; ".join(parts))
                self.w()

    def section_distance(self):
        res = self.res
        self.w("## 5. Distance flown")
        self.w()
        self.dist = {k: aggregate(res.runs_of(*k), "distance_flown_total")
                     for k in self.summary}
        self.cpm = {k: aggregate(res.runs_of(*k), coverage_per_metre) for k in self.summary}
        dmax = {k: aggregate(res.runs_of(*k), "distance_flown_max") for k in self.summary}
        self.w("Team distance = sum over robots of the distance flown until the stop; coverage "
               "per metre = final coverage / team distance, per mission (missions that did not "
               "fly are left out of it).")
        self.w()
        p = self.figure("distance.png", "Team distance flown and coverage per metre")
        fig_distance(res, p, self.dist, self.cpm)
        rows = [["`%s`" % s, t, fmt(self.dist[(s, t)], "%.1f"), fmt(dmax[(s, t)], "%.1f"),
                 fmt(self.summary[(s, t)]["coverage"], "%.3f"), fmt(self.cpm[(s, t)], "%.4g")]
                for (s, t) in self.summary]
        self.w(md_table(["strategy", "team size", "team distance (m)", "max robot distance (m)",
                         "coverage", "coverage per metre (1/m)"], rows))
        self.w()

    def headline_claims(self):
        """Rows of the side-by-side table and the panels of its figure."""
        res = self.res
        rows, panels = [], []

        def cd(s, t):
            return aggregate(res.runs_of(s, t), "cd_l2") if res.has(s, t) else float("nan")

        # (a) Table I mean improvement, 2 robots
        a = nanmean(r["improvement"] for r in self.table1[2][0]) if 2 in getattr(
            self, "table1", {}) else float("nan")
        if finite(a):
            ours = "%+.2f%% (%d objects)" % (a, len(self.table1[2][0]))
        elif res.has("map_nbv", 2) and res.has("frontier", 2):
            ours = "not measured (no object run by both at 2 robots)"
        else:
            ours = self._nm(("map_nbv", "frontier"), 2)
        rows.append(["(a)", "MAP-NBV sees more points than the frontier baseline (2 robots, mean "
                     "per-object improvement)", "+19.41%% (recomputed from its Table I: +%.2f%%)"
                     % PAPER_TABLE1_RECOMPUTED, ours, verdict_target(a, PAPER_TABLE1_MEAN, TOL_PP)])
        panels.append({"title": "(a) points seen vs frontier", "ylabel": "improvement (%)",
                       "values": [(2, a)], "fmt": "%.1f%%",
                       "paper": lambda t: PAPER_TABLE1_MEAN if t == 2 else None,
                       "band": lambda t: (PAPER_TABLE1_MEAN - TOL_PP, PAPER_TABLE1_MEAN + TOL_PP)})
        # (b) CD-l2 relative improvement over IO-IP
        vals = []
        for t in (2, 4, 6):
            b = reduction_pct(cd("map_nbv", t), cd("io_ip", t))
            vals.append((t, b))
            rows.append(["(b) %d robots" % t, "MAP-NBV's CD-l2 at stop lower than IO-IP's: "
                         "(io_ip - map_nbv) / io_ip", "17-22%",
                         ("%.2f%%" % b) if finite(b) else self._nm(("map_nbv", "io_ip"), t),
                         verdict_range(b, PAPER_IOIP_RANGE[0], PAPER_IOIP_RANGE[1], TOL_PP)])
        panels.append({"title": "(b) CD-l2 reduction vs IO-IP", "ylabel": "reduction (%)",
                       "values": vals, "fmt": "%.1f%%", "paper": lambda t: PAPER_IOIP_RANGE,
                       "band": lambda t: (PAPER_IOIP_RANGE[0] - TOL_PP,
                                          PAPER_IOIP_RANGE[1] + TOL_PP)})
        # (c) runtime ratio
        vals = []
        for t, paper in PAPER_SPEEDUP.items():
            c = runtime_ratio(res, t) if res.has("centralized_optimal", t) and res.has(
                "map_nbv", t) else float("nan")
            vals.append((t, c))
            rows.append(["(c) %d robots" % t, "CO(c)-CP(c)-Optimal slower than MAP-NBV "
                         "(assignment time ratio)", "%gx" % paper,
                         ("%.2fx" % c) if finite(c) else self._nm(("centralized_optimal",
                                                                   "map_nbv"), t),
                         verdict_factor(c, paper, TOL_FACTOR)])
        panels.append({"title": "(c) runtime optimal / MAP-NBV", "ylabel": "ratio (x, log)",
                       "values": vals, "fmt": "%.2fx", "log": True,
                       "paper": lambda t: PAPER_SPEEDUP.get(t),
                       "band": lambda t: (PAPER_SPEEDUP[t] / TOL_FACTOR,
                                          PAPER_SPEEDUP[t] * TOL_FACTOR)})
        # (d) comparable to optimal
        sizes = res.team_sizes or [2, 4, 6]
        vals = []
        for t in sizes:
            g = improvement_pct(cd("map_nbv", t), cd("centralized_optimal", t))
            vals.append((t, g))
            v = "not measured"
            if finite(g):
                v = "matches" if abs(g) <= COMPARABLE_PCT else ("falls short" if g > 0
                                                                 else "exceeds")
            rows.append(["(d) %d robots" % t, "MAP-NBV performs comparably to CO(c)-CP(c)-Optimal:"
                         " CD-l2 gap (map_nbv - optimal) / optimal", "\"comparably\" (no number; "
                         "within +-%g%% here)" % COMPARABLE_PCT,
                         ("%+.2f%%" % g) if finite(g) else self._nm(("map_nbv",
                                                                     "centralized_optimal"), t),
                         v])
        panels.append({"title": "(d) CD-l2 gap MAP-NBV vs optimal", "ylabel": "gap (%, >0: worse)",
                       "values": vals, "fmt": "%+.1f%%", "paper": lambda t: None,
                       "band": lambda t: (-COMPARABLE_PCT, COMPARABLE_PCT)})
        # (e) centralized greedy only marginally better
        vals = []
        for t in sizes:
            e = reduction_pct(cd("centralized_greedy", t), cd("map_nbv", t))
            vals.append((t, e))
            v = "not measured"
            if finite(e):
                v = "matches" if abs(e) <= MARGINAL_PCT else ("falls short" if e > 0
                                                               else "exceeds")
            rows.append(["(e) %d robots" % t, "CO(c)-CP(c)-Greedy only marginally better than "
                         "MAP-NBV: CD-l2 (map_nbv - greedy) / map_nbv", "\"marginally\" (no "
                         "number; within +-%g%% here)" % MARGINAL_PCT,
                         ("%+.2f%%" % e) if finite(e) else self._nm(("map_nbv",
                                                                     "centralized_greedy"), t),
                         v])
        panels.append({"title": "(e) CD-l2 gain of central greedy over MAP-NBV",
                       "ylabel": "gain (%, >0: greedy better)", "values": vals, "fmt": "%+.1f%%",
                       "paper": lambda t: None, "band": lambda t: (-MARGINAL_PCT, MARGINAL_PCT)})
        return rows, panels

    def _nm(self, strategies, t):
        missing = [s for s in strategies if not self.res.has(s, t)]
        if missing:
            return "not measured (no %d-robot %s runs)" % (t, "/".join("`%s`" % m for m in missing))
        return "not measured"

    def section_headline(self):
        self.w("## 6. Side by side with the paper")
        self.w()
        rows, panels = self.headline_claims()
        self.headline_rows = rows
        p = self.figure("headline.png", "Paper headline claims vs this benchmark")
        fig_headline(p, panels)
        self.w(md_table(["#", "claim", "paper", "ours", "verdict"], rows,
                        ["l", "l", "r", "r", "l"]))
        self.w()
        self.w("Verdict rules (higher = better for MAP-NBV): (a) matches within +-%g percentage "
               "points of 19.41%%, exceeds above, falls short below; (b) matches within 17-22%% "
               "+-%g points; (c) matches within a factor %g of the paper's ratio (exceeds: MAP-NBV "
               "relatively faster); (d) matches if |gap| <= %g%%, falls short if MAP-NBV is worse "
               "by more, exceeds if better by more; (e) matches if |gain| <= %g%%, falls short if "
               "central greedy is better by more, exceeds if MAP-NBV is better by more. CD-l2 "
               "values are the means over objects at stop (`runs.csv`); the paper's (a) is "
               "AirSim, (b)-(e) ShapeNet. The paper's Table I improvement column does not follow "
               "from its own point counts: (MAP-NBV - baseline) / baseline over its 20 rows "
               "averages %.2f%%, the printed column 19.41%%."
               % (TOL_PP, TOL_PP, TOL_FACTOR, COMPARABLE_PCT, MARGINAL_PCT,
                  PAPER_TABLE1_RECOMPUTED))
        self.w()

    def section_screenshots(self):
        """Offline renders of traced missions (figures/screens/<mission>/, written by
        mapnbv_render_trace): the iteration strip (Fig. 1 analogue) and top-down flight paths
        (Fig. 5 analogue) of each."""
        root = os.path.join(self.res.folder, "figures", "screens")
        if not os.path.isdir(root):
            return
        missions = sorted(d for d in os.listdir(root) if os.path.isdir(os.path.join(root, d)))
        shown = []
        for m in missions:
            images = [f for f in ("strip_iso.png", "paths_top.png") if os.path.isfile(os.path.join(root, m, f))]
            if images:
                shown.append((m, images))
        if not shown:
            return
        self.w("## Looking at the missions")
        self.w()
        self.w("Rendered offline (OSMesa, `mapnbv_render_trace`) from the mission traces: per mission "
               "the iteration strip (observations coloured by robot, the prediction in grey, candidate "
               "views coloured by gain, chosen views bold; as the paper's Fig. 1) and the flight paths "
               "seen from above (as Fig. 5).")
        self.w()
        rel = os.path.relpath(root, os.path.dirname(os.path.abspath(self.out_path)))
        for m, images in shown:
            self.w("**%s**" % m.replace("__", ", "))
            self.w()
            for f in images:
                self.w("![%s %s](%s/%s/%s)" % (m, f[:-4], rel, m, f))
                self.w()

    def section_notes(self):
        if self.notes_text is None:
            return
        self.w("## 7. Analysis")
        self.w()
        self.w(self.notes_text.rstrip())
        self.w()

    def section_reproduce(self):
        res = self.res
        self.w("## %d. Reproduce" % (8 if self.notes_text is not None else 7))
        self.w()
        if self.command:
            self.w("Results produced with:")
            self.w()
            self.w("```bash")
            self.w(self.command)
            self.w("```")
        else:
            self.w("The command that produced the results was not recorded (pass `--command`).")
        self.w()
        self.w("Report generated with:")
        self.w()
        self.w("```bash")
        self.w(" ".join(_shell_quote(a) for a in ["make_report.py"] + list(self.argv)))
        self.w("```")
        self.w()
        if res.experiment_text is not None:
            fence = "```"
            while fence in res.experiment_text:
                fence += "`"
            self.w("<details><summary>experiment.yaml</summary>")
            self.w()
            self.w(fence + "yaml")
            self.w(res.experiment_text.rstrip("\n"))
            self.w(fence)
            self.w()
            self.w("</details>")
            self.w()
        else:
            self.w("No `experiment.yaml` in the results folder.")
            self.w()
        self.w("Files:")
        self.w()
        base = os.path.dirname(os.path.abspath(self.out_path))
        files = [(res.rounds_path, "%d rows" % len(res.rounds)),
                 (res.runs_path, "%d rows" % len(res.runs))]
        if res.experiment_text is not None:
            files.append((res.experiment_path, "experiment definition"))
        files += [(p, "figure") for p in self.figures]
        for p, what in files:
            rel = os.path.relpath(p, base).replace(os.sep, "/")
            size = os.path.getsize(p) if os.path.exists(p) else 0
            self.w("- [`%s`](%s): %s, %s" % (rel, rel, what, _size(size)))
        self.w()

    def build(self):
        self.header()
        self.section_summary()
        self.section_table1()
        self.section_curves()
        self.section_runtime()
        self.section_distance()
        self.section_headline()
        self.section_screenshots()
        self.section_notes()
        self.section_reproduce()
        with open(self.out_path, "w", encoding="utf-8") as f:
            f.write("\n".join(self.lines).rstrip("\n") + "\n")
        return self.out_path


def _size(n):
    return "%.1f KB" % (n / 1024.0) if n < 1024 * 1024 else "%.1f MB" % (n / 1048576.0)


def _shell_quote(s):
    import shlex
    return shlex.quote(s)


def make_report(results_dir, out=None, notes=None, title=None, command=None, argv=None):
    """Build the report; returns the Report (out path in .out_path). Raises InputError.

    argv (the command-line arguments, for the Reproduce section) defaults to the equivalent
    of the given keyword arguments."""
    if argv is None:
        argv = [results_dir]
        for flag, v in (("--out", out), ("--notes", notes), ("--title", title),
                        ("--command", command)):
            if v is not None:
                argv += [flag, v]
    results_dir = os.path.normpath(results_dir)
    res = Results(results_dir)
    notes_text = None
    if notes:
        if not os.path.isfile(notes):
            raise InputError("%s: notes file not found" % notes)
        with open(notes, encoding="utf-8") as f:
            notes_text = f.read()
    out = out or os.path.join(results_dir, "REPORT.md")
    title = title or "MAP-NBV evaluation: %s" % os.path.basename(os.path.abspath(results_dir))
    rep = Report(res, out, title, notes_text, command, argv)
    rep.build()
    return rep


def main(argv=None):
    argv = list(sys.argv[1:] if argv is None else argv)
    ap = argparse.ArgumentParser(
        prog="make_report.py",
        description="Write REPORT.md and figures/ for a MAP-NBV benchmark results folder "
                    "(rounds.csv, runs.csv, optional experiment.yaml).")
    ap.add_argument("results_dir", metavar="RESULTS_DIR")
    ap.add_argument("--out", help="report path (default RESULTS_DIR/REPORT.md)")
    ap.add_argument("--notes", help="markdown file included under 'Analysis'")
    ap.add_argument("--title", help="report title")
    ap.add_argument("--command", help="the command that produced the results (Reproduce section)")
    args = ap.parse_args(argv)
    try:
        rep = make_report(args.results_dir, args.out, args.notes, args.title, args.command, argv)
    except InputError as e:
        print("make_report.py: error: %s" % e, file=sys.stderr)
        return 2
    print("wrote %s (%d figures in %s)" % (rep.out_path, len(rep.figures), rep.fig_dir))
    for section, why in rep.skipped:
        print("skipped %s: %s" % (section, why))
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""The paper's headline numbers, the verdict rules of the side-by-side table, and the paired
comparisons with bootstrap confidence intervals over objects.

Paired comparison of strategy A against B at one team size: per object, the mean over seeds of
A and of B, then a per-object statistic (a relative difference in %, a difference in
percentage points, or the log of a ratio); its mean over the objects that both ran is the
estimate, and a percentile bootstrap over objects (BOOTSTRAP_RESAMPLES resamples with
replacement, a fixed RNG seed, numpy only) gives the 95% interval.  Verdict: "supported" when
the interval excludes zero in the claim's direction, "contradicted" when it excludes zero the
other way, "inconclusive" otherwise; an equivalence claim ("comparably", "marginally") is
supported when the interval lies inside its band, contradicted when it lies outside it.
"""

import math
from collections import OrderedDict

import numpy as np

from .stats import finite, per_object
from .tables import object_key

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

BOOTSTRAP_RESAMPLES = 10000
BOOTSTRAP_SEED = 20240517          # fixed: the same tables give the same intervals
CI_LEVEL = 0.95
MIN_OBJECTS = 3                    # fewer paired objects: no verdict


def verdict_target(ours, target, tol):
    """Higher is better: matches within +-tol of target."""
    return verdict_range(ours, target, target, tol)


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
# Paired comparisons
# --------------------------------------------------------------------------------------


def bootstrap_mean_ci(values, n_resamples=BOOTSTRAP_RESAMPLES, seed=BOOTSTRAP_SEED,
                      level=CI_LEVEL):
    """(mean, low, high): the mean of the finite values and its percentile bootstrap interval
    (resampling the values with replacement); NaNs when there is no value."""
    v = np.asarray(list(values), dtype=float)
    v = v[np.isfinite(v)]
    if v.size == 0:
        return float("nan"), float("nan"), float("nan")
    rng = np.random.default_rng(seed)
    chunk = max(1, min(n_resamples, 2000000 // v.size))  # bounded memory for many objects
    means = []
    done = 0
    while done < n_resamples:
        k = min(chunk, n_resamples - done)
        means.append(v[rng.integers(0, v.size, size=(k, v.size))].mean(axis=1))
        done += k
    means = np.concatenate(means)
    tail = 50.0 * (1.0 - level)
    lo, hi = np.percentile(means, [tail, 100.0 - tail])
    return float(v.mean()), float(lo), float(hi)


def per_object_statistic(a, b, kind):
    """The per-object statistic of A against B: 'rel' (A - B) / B x 100, 'red' (B - A) / B x
    100, 'pp' (A - B) x 100 (fractions to percentage points), 'logratio' log(A / B)."""
    if not (finite(a) and finite(b)):
        return float("nan")
    if kind == "rel":
        return (a - b) / b * 100.0 if b != 0 else float("nan")
    if kind == "red":
        return (b - a) / b * 100.0 if b != 0 else float("nan")
    if kind == "pp":
        return (a - b) * 100.0
    if kind == "logratio":
        return math.log(a / b) if a > 0 and b > 0 else float("nan")
    raise ValueError("unknown statistic %r" % kind)


def paired(res, metric, a, b, team_size, kind):
    """Per-object statistic of strategy a against b at one team size, after the mean over seeds
    per object.  Returns {"values": {object_key: value}, "seeds": sorted distinct seed counts
    per object and strategy, "only": objects run by one of the two}."""
    ra, rb = res.runs_of(a, team_size), res.runs_of(b, team_size)
    pa, pb = per_object(ra, metric), per_object(rb, metric)
    values = OrderedDict()
    for k in sorted(set(pa) & set(pb)):
        v = per_object_statistic(pa[k], pb[k], kind)
        if finite(v):
            values[k] = v
    seeds = set()
    for rows in (ra, rb):
        per = {}
        for r in rows:
            if object_key(r) in values:
                per.setdefault(object_key(r), set()).add(r["seed"])
        seeds |= {len(s) for s in per.values()}
    return {"values": values, "seeds": sorted(seeds), "only": sorted(set(pa) ^ set(pb))}


def verdict_ci(lo, hi, direction=1, band=None, n=None, min_objects=MIN_OBJECTS):
    """supported / contradicted / inconclusive from an interval (see the module docstring);
    'not measured' without an interval."""
    if not (finite(lo) and finite(hi)):
        return "not measured"
    if n is not None and n < min_objects:
        return "inconclusive"
    if band is not None:
        if -band <= lo and hi <= band:
            return "supported"
        if lo > band or hi < -band:
            return "contradicted"
        return "inconclusive"
    if direction > 0:
        return "supported" if lo > 0 else ("contradicted" if hi < 0 else "inconclusive")
    return "supported" if hi < 0 else ("contradicted" if lo > 0 else "inconclusive")


def frontier_baselines(strategies):
    """The frontier baselines to hold MAP-NBV against: `frontier` (the paper's baseline) and
    every variant in the results named frontier_* (e.g. on the default's view space)."""
    return ["frontier"] + sorted(s for s in (strategies or []) if s.startswith("frontier_"))


def map_nbv_profiles(strategies):
    """The MAP-NBV runs whose claims are checked: `map_nbv` (the default profile) and every
    variant in the results named map_nbv_* (e.g. map_nbv_paper, the paper's profile)."""
    return ["map_nbv"] + sorted(s for s in (strategies or []) if s.startswith("map_nbv_"))


def claim_specs(team_sizes, strategies=None):
    """The claims checked with paired intervals: dicts with id, text, a, b, metric, kind,
    team_size, direction (+1: the statistic is positive if the claim holds, -1: negative) or
    band (equivalence within +-band), paper (text) and needs (an optional column). All claims
    are checked for `map_nbv`; for the other MAP-NBV profiles in `strategies` only those against
    the frontier baselines, (a), (f) and (g): IO-IP and the central strategies plan on the
    default's view space, so (b)-(e) would compare view spaces, not team strategies. (f) and (g)
    are checked against every frontier baseline there."""
    sizes = list(team_sizes) or [2, 4, 6]
    out = []
    for a in map_nbv_profiles(strategies):
        claims = _claims_of(a, "MAP-NBV" if a == "map_nbv" else "MAP-NBV (%s)" % a, sizes, strategies)
        out += [c for c in claims if a == "map_nbv" or c["id"] in ("(a)", "(f)", "(g)")]
    return out


def _claims_of(a, who, sizes, strategies):
    out = [dict(id="(a)", text="%s sees more points than the frontier baseline: "
                "(%s - frontier) / frontier" % (who, a), a=a, b="frontier",
                metric="team_points_seen", kind="rel", team_size=2, direction=1,
                paper="+%.2f%%" % PAPER_TABLE1_MEAN)]
    for t in (2, 4, 6):
        out.append(dict(id="(b)", text="%s's CD-l2 at stop lower than IO-IP's: (io_ip - "
                        "%s) / io_ip" % (who, a), a=a, b="io_ip", metric="cd_l2", kind="red",
                        team_size=t, direction=1, paper="%g-%g%%" % PAPER_IOIP_RANGE))
    for t, ratio in PAPER_SPEEDUP.items():
        out.append(dict(id="(c)", text="CO(c)-CP(c)-Optimal slower than %s: assignment "
                        "time ratio (geometric mean)" % who, a="centralized_optimal", b=a,
                        metric="assignment_ms_mean", kind="logratio", team_size=t, direction=1,
                        paper="%gx" % ratio))
    for t in sizes:
        out.append(dict(id="(d)", text="%s comparable to CO(c)-CP(c)-Optimal: CD-l2 gap "
                        "(%s - optimal) / optimal within +-%g%%" % (who, a, COMPARABLE_PCT),
                        a=a, b="centralized_optimal", metric="cd_l2", kind="rel",
                        team_size=t, band=COMPARABLE_PCT, paper="\"comparably\""))
    for t in sizes:
        out.append(dict(id="(e)", text="CO(c)-CP(c)-Greedy only marginally better: CD-l2 "
                        "(%s - greedy) / %s within +-%g%%" % (a, a, MARGINAL_PCT),
                        a="centralized_greedy", b=a, metric="cd_l2", kind="red",
                        team_size=t, band=MARGINAL_PCT, paper="\"marginally\""))
    def baseline(f):
        return "the frontier baseline" if f == "frontier" else f
    for f in frontier_baselines(strategies):
        for t in sizes:
            out.append(dict(id="(f)", text="%s covers more at 1%% than %s: coverage_strict at "
                            "stop, %s - %s (points)" % (who, baseline(f), a, f), a=a, b=f,
                            metric="coverage_strict", kind="pp", team_size=t, direction=1,
                            paper="(not in the paper)", needs="coverage_strict"))
    for f in frontier_baselines(strategies):
        for t in sizes:
            out.append(dict(id="(g)", text="%s flies less than %s: team distance (%s - "
                            "%s) / %s" % (who, baseline(f), a, f, f), a=a, b=f, metric="distance_flown_total",
                            kind="rel", team_size=t, direction=-1, paper="(not in the paper)"))
    return out


def evaluate_claim(res, spec):
    """A claim's numbers: dict with estimate, low, high (in the claim's unit: % / points / x),
    n (objects), seeds, verdict, why (when not measured)."""
    out = dict(spec, estimate=float("nan"), low=float("nan"), high=float("nan"), n=0, seeds=[],
               verdict="not measured", why="")
    missing = [s for s in (spec["a"], spec["b"]) if not res.has(s, spec["team_size"])]
    if missing:
        out["why"] = "no %d-robot %s runs" % (spec["team_size"],
                                              "/".join("`%s`" % m for m in missing))
        return out
    if spec.get("needs") and not res.has_column("runs", spec["needs"]):
        out["why"] = "re-run needed: no `%s` in `runs.csv`" % spec["needs"]
        return out
    p = paired(res, spec["metric"], spec["a"], spec["b"], spec["team_size"], spec["kind"])
    vals = list(p["values"].values())
    if not vals:
        out["why"] = "no object run by both"
        return out
    est, lo, hi = bootstrap_mean_ci(vals)
    out.update(n=len(vals), seeds=p["seeds"], verdict=verdict_ci(
        lo, hi, spec.get("direction", 1), spec.get("band"), len(vals)))
    if spec["kind"] == "logratio":
        est, lo, hi = math.exp(est), math.exp(lo), math.exp(hi)
    out.update(estimate=est, low=lo, high=hi)
    return out


def paired_per_round(series, metric, a, b, team_size, kind="pp"):
    """Strategy a against b at one team size, round by round: per mission the team value after
    round k (a mission keeps its last value after it stops), per object the mean over seeds,
    then the per-object statistic and its bootstrap interval over objects. Returns a list of
    dicts (round, estimate, low, high, n, verdict: the claim "a at least b", supported when the
    interval lies above zero, contradicted when below), rounds 0 to the last round either ran."""
    runs = {}  # (strategy, object key) -> [per-seed list of (round, value)]
    last = -1
    for m, recs in series.items():
        obj, cls, src, strategy, t, _seed = m
        if t != team_size or strategy not in (a, b):
            continue
        vals = [(r["round"], r[metric]) for r in recs if finite(r[metric])]
        if vals:
            runs.setdefault((strategy, (cls, obj, src)), []).append(vals)
            last = max(last, vals[-1][0])

    def at(vals, k):  # the value after round k; NaN before the first record
        v = [x for rd, x in vals if rd <= k]
        return v[-1] if v else float("nan")
    out = []
    objects = sorted({o for (s, o) in runs if s == a} & {o for (s, o) in runs if s == b})
    for k in range(last + 1):
        values = []
        for o in objects:
            va = [at(v, k) for v in runs[(a, o)]]
            vb = [at(v, k) for v in runs[(b, o)]]
            va, vb = [x for x in va if finite(x)], [x for x in vb if finite(x)]
            if va and vb:
                values.append(per_object_statistic(sum(va) / len(va), sum(vb) / len(vb), kind))
        est, lo, hi = bootstrap_mean_ci(values)
        out.append(dict(round=k, estimate=est, low=lo, high=hi, n=len(values),
                        verdict=verdict_ci(lo, hi, 1, n=len(values))))
    return out


def format_interval(c):
    """'+10.00% [+9.10%, +11.00%]' in the claim's unit."""
    if not finite(c["estimate"]):
        return "n/a"
    if c["kind"] == "logratio":
        return "%.2fx [%.2fx, %.2fx]" % (c["estimate"], c["low"], c["high"])
    unit = " pts" if c["kind"] == "pp" else "%"
    return "%+.2f%s [%+.2f%s, %+.2f%s]" % (c["estimate"], unit, c["low"], unit, c["high"], unit)


def format_seeds(seeds):
    if not seeds:
        return "n/a"
    return str(seeds[0]) if len(seeds) == 1 else "%d-%d" % (seeds[0], seeds[-1])

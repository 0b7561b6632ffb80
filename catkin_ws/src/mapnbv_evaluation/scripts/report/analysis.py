"""The report's newer parts, as a mixin of document.Report: the source stamp (commits), the
metrics that separate strategies (table at stop, coverage against round and distance, area
under coverage against distance, distance to the ceiling) and the paired comparisons with
bootstrap intervals."""

from collections import Counter, OrderedDict

from .claims import (BOOTSTRAP_RESAMPLES, BOOTSTRAP_SEED, MIN_OBJECTS, claim_specs,
                     evaluate_claim, format_interval, format_seeds, frontier_baselines,
                     map_nbv_profiles, paired_per_round)
from .figures import fig_auc, fig_curves, fig_paired, fig_reach
from .metrics import (CEILING_FRACTIONS, STOP_COLUMNS, auc_table, budgets, distance_curves,
                      mission_series, reach_table, stop_table)
from .stats import finite, fmt, md_table, nanmean, team_curves
from .tables import mission_key


class AnalysisSections:
    """Needs the Report helpers w, figure, skip and the attribute res."""

    # -- source stamp -------------------------------------------------------------------
    def stamp(self):
        """Lines saying which commit(s) the runs come from, and warnings when they are several
        or from a dirty tree."""
        res = self.res
        merged = res.experiment_commit()
        merge_txt = ("; tables merged at `%s` (`experiment.yaml` `commit`)" % merged
                     if merged else "")
        if not res.has_column("runs", "commit"):
            return ["**Source:** commit not recorded (`runs.csv` has no `commit` column: results "
                    "of an older `mapnbv_evaluate`; a re-run stamps them)%s." % merge_txt]
        per_mission = {}
        for r in res.runs:
            per_mission[mission_key(r)] = r["commit"] or "(none)"
        counts = Counter(per_mission.values())
        commits = sorted(counts, key=lambda c: (-counts[c], c))
        out = ["**Source:** runs from commit%s %s%s." % (
            "s" if len(commits) > 1 else "",
            ", ".join("`%s` (%d mission%s)" % (c, counts[c], "" if counts[c] == 1 else "s")
                      if len(commits) > 1 else "`%s`" % c for c in commits), merge_txt)]
        real = [c for c in commits if c not in ("(none)", "unknown")]
        bases = {c.split("+")[0] for c in real}
        if len(commits) > 1:
            out.append("**Warning:** the runs come from %d different commits%s: the tables may mix "
                       "code versions; re-run them from one clean commit (`mapnbv_evaluate "
                       "--force`) for one source." % (len(commits), "" if len(bases) > 1 else
                                                      " (clean and dirty trees of one commit)"))
        dirty = sum(n for c, n in counts.items() if c.endswith("+dirty"))
        if dirty:
            out.append("**Warning:** %d of %d missions ran from a tree with uncommitted changes "
                       "(`+dirty`): their commit does not pin the code that made them."
                       % (dirty, len(per_mission)))
        unstamped = sum(n for c, n in counts.items() if c in ("(none)", "unknown"))
        if unstamped:
            out.append("**Warning:** %d of %d missions have no commit (`unknown`: run outside a "
                       "git checkout, or empty: an older run)." % (unstamped, len(per_mission)))
        if merged and merged.endswith("+dirty"):
            out.append("Note: the merge itself ran from a dirty tree.")
        return out

    # -- metrics that separate strategies -----------------------------------------------
    def _coverage_metric(self):
        """coverage_strict when rounds.csv has it, else coverage (with its label)."""
        if self.res.has_column("rounds", "coverage_strict"):
            return "coverage_strict", "coverage at 1% (`coverage_strict`)"
        return "coverage", "coverage at 2% (`coverage`; no `coverage_strict` in `rounds.csv`)"

    def section_separating(self):
        res = self.res
        self.w("## Metrics that separate strategies")
        self.w()
        missing = res.missing_columns()
        if missing:
            lost = []
            if not res.has_column("runs", "coverage_strict"):
                lost.append("coverage and F-score at 1%, claim (f)")
            if not res.has_column("runs", "cd_l2_accuracy"):
                lost.append("CD-l2 cloud -> ground truth")
            if not res.has_column("runs", "fallbacks"):
                lost.append("fallback counts")
            if not res.has_column("runs", "commit"):
                lost.append("the commit stamp")
            used = []
            if not res.has_column("rounds", "coverage_strict"):
                used.append("the curves and the area use the 2% coverage")
            if not res.has_column("rounds", "team_distance_flown"):
                used.append("team distance is summed from each robot's `distance_flown`")
            why = ("these tables predate %s (older `mapnbv_evaluate`): not computed here: %s%s."
                   % ("; ".join(missing), ", ".join(lost) or "nothing",
                      ("; " + "; ".join(used)) if used else ""))
            self.skipped.append(("new metrics (re-run needed)", why))
            self.w("*Re-run needed for part of this section: %s*" % why)
            self.w()
        self.series = mission_series(res.rounds)
        self.section_stop()
        self.section_coverage_curves()
        self.section_auc()
        self.section_reach()

    def section_stop(self):
        res = self.res
        self.w("### At stop")
        self.w()
        self.w("Means over objects of the per-object mean over seeds (`runs.csv`). Coverage at "
               "2% is the report's `coverage`; at 1% of the object size (the fusion voxel) views "
               "still separate. CD-l2 gt->cloud is `cd_l2` (completeness), cloud->gt "
               "`cd_l2_accuracy` (how wrong what was seen is); both m^2, lower is better.")
        self.w()
        cols = [c for c in STOP_COLUMNS if not c[3] or res.has_column("runs", c[0])]
        self.stop = stop_table(res)
        rows = [["`%s`" % s, t] + [fmt(d[c], spec) for c, _, spec, _ in cols] +
                [d["n_objects"], d["seeds"]] for (s, t), d in self.stop.items()]
        self.w(md_table(["strategy", "team size"] + [h for _, h, _, _ in cols] +
                        ["objects", "seeds"], rows))
        self.w()

    def section_coverage_curves(self):
        res = self.res
        metric, label = self._coverage_metric()
        self.w("### Coverage against round and against team distance")
        self.w()
        self.w("Team %s after each planning round and against the team's total distance flown "
               "(`team_distance_flown`, else the sum of the robots' `distance_flown`). A mission "
               "keeps its last value after it stops; against distance, a value counts from the "
               "distance at which it was recorded on, and before a mission's first record it is "
               "the initial capture's (not recorded: estimated as the lowest first-record value "
               "of any strategy on that object, team size and seed, which all start from the "
               "same capture). Line: mean over objects of the mean over seeds; band: 25-75 "
               "percentile over objects." % label)
        self.w()
        by_round, by_dist = OrderedDict(), OrderedDict()
        for t in res.team_sizes:
            c = team_curves(res.rounds, metric, t)
            if c is not None:
                by_round[t] = c
            c = distance_curves(self.series, metric, t)
            if c is not None:
                by_dist[t] = c
        if not by_round:
            self.skip("coverage curves", "no per-round rows.")
            return
        short = "coverage (1%)" if metric == "coverage_strict" else "coverage (2%)"
        p = self.figure("coverage_vs_round.png", "Coverage against planning round")
        self.plot(fig_curves, res, p, by_round, short, "Team %s vs iteration" % short)
        p = self.figure("coverage_vs_distance.png", "Coverage against team distance flown")
        self.plot(fig_curves, res, p, by_dist, short, "Team %s vs team distance flown" % short,
                  xlabel="team distance flown (m, sum over robots)", steps=True)
        if metric != "coverage_strict":
            self.w("Per-round values: the coverage tables of section 3.")
            self.w()
            return
        for t, (x, per) in by_round.items():
            rows = [["`%s`" % s] + [fmt(v, "%.3f") for v in per[s]["mean"]]
                    for s in res.strategies if s in per]
            self.w("Coverage (1%%), %d robots (mean over objects):" % t)
            self.w()
            self.w(md_table(["strategy"] + ["it %d" % i for i in x], rows))
            self.w()

    def section_auc(self):
        res = self.res
        metric, label = self._coverage_metric()
        self.w("### Area under coverage against distance")
        self.w()
        self.w("Per mission, the integral of %s over team distance from 0 to a budget D, divided "
               "by D: 1 would be full coverage from the first metre. D is common to the "
               "strategies of an (object, team size, seed): the largest final team distance of any "
               "of them; a mission that stopped earlier holds its last value to D, and before its "
               "first record counts the initial capture's estimate (as in the curves). Mean over "
               "objects of the mean over seeds; higher is better." % label)
        self.w()
        self.auc, self.auc_missions = auc_table(self.series, metric)
        if not self.auc:
            self.skip("area under coverage", "no per-round rows.")
            return
        p = self.figure("coverage_auc.png", "Area under coverage against team distance")
        self.plot(fig_auc, res, p, self.auc, "area / D (coverage %s)"
                  % ("1%" if metric == "coverage_strict" else "2%"))
        b = budgets(self.series)
        rows = [["`%s`" % s] + [fmt(self.auc[(s, t)]["mean"], "%.3f") if (s, t) in self.auc
                                else "n/a" for t in res.team_sizes]
                for s in res.strategies if any((s, t) in self.auc for t in res.team_sizes)]
        rows.append(["budget D (m, mean)"] + [fmt(nanmean(v for k, v in b.items() if k[3] == t),
                                                  "%.1f") for t in res.team_sizes])
        self.w(md_table(["area / D"] + ["%d robots" % t for t in res.team_sizes], rows))
        self.w()

    def section_reach(self):
        res = self.res
        self.w("### Distance to the ceiling")
        self.w()
        if res.ceilings is None:
            self.w("*No `ceilings.csv` in the results folder (see above): the distance to the "
                   "ceiling needs it.*")
            self.w()
            return
        self.reach = reach_table(res, self.series)
        if not self.reach:
            self.skip("distance to the ceiling", "no mission has a ceiling of its view space in "
                      "`ceilings.csv`.")
            return
        self.w("Per mission, the team distance at the first round whose coverage (2%%, the "
               "ceiling's tolerance) reaches %s of the ceiling of its strategy's view space "
               "(`ceilings.csv`, joined as above). Median over missions, counting a mission that "
               "never reaches it as infinitely far (so \"never\" when half or more do not), and "
               "how many never reach it. Lower is better."
               % " and ".join("%d%%" % round(100 * f) for f in CEILING_FRACTIONS))
        self.w()
        p = self.figure("ceiling_distance.png", "Team distance to reach the ceiling")
        self.plot(fig_reach, res, p, self.reach, CEILING_FRACTIONS)
        headers = ["strategy", "team size"]
        for f in CEILING_FRACTIONS:
            headers += ["%d%%: median (m)" % round(100 * f), "%d%%: never" % round(100 * f)]
        rows = []
        for (s, t), d in self.reach.items():
            row = ["`%s`" % s, t]
            for f in CEILING_FRACTIONS:
                m = d[f]["median"]
                row += ["never" if m == float("inf") else fmt(m, "%.1f"),
                        "%d of %d" % (d[f]["never"], d[f]["n"])]
            rows.append(row)
        self.w(md_table(headers, rows))
        self.w()

    # -- paired comparisons -------------------------------------------------------------
    def section_paired(self):
        res = self.res
        self.w("## Paired comparisons over objects")
        self.w()
        seeds = sorted(res.seeds)
        self.w("Each claim compares two strategies at one team size on the objects both ran: per "
               "object the mean over seeds of each, then the per-object relative difference (%%), "
               "difference (coverage, percentage points) or ratio (geometric mean); the estimate "
               "is their mean over objects, the interval a 95%% percentile bootstrap over objects "
               "(%d resamples, RNG seed %d). Seeds in the results: %s."
               % (BOOTSTRAP_RESAMPLES, BOOTSTRAP_SEED, ", ".join(str(s) for s in seeds)))
        self.w()
        self.claims = [evaluate_claim(res, spec) for spec in claim_specs(res.team_sizes, res.strategies)]
        p = self.figure("paired_claims.png", "Paired differences with 95% bootstrap intervals")
        self.plot(fig_paired, p, self.claims)
        rows, seen = [], set()
        for c in self.claims:
            ours = format_interval(c) if finite(c["estimate"]) else "not measured (%s)" % c["why"]
            first = (c["id"], c["text"]) not in seen  # a claim's rows: one per team size
            seen.add((c["id"], c["text"]))
            rows.append([c["id"] if first else "", c["text"] if first else "", c["team_size"],
                         c["paper"], ours, c["n"] or "n/a", format_seeds(c["seeds"]),
                         c["verdict"]])
        self.w(md_table(["#", "claim", "team size", "paper", "ours: mean [95% CI]", "objects",
                         "seeds per object", "verdict"], rows,
                        ["l", "l", "r", "r", "r", "r", "r", "l"]))
        self.w()
        self.w("Verdict: **supported** when the interval excludes zero (a ratio of 1) in the "
               "claim's direction, **contradicted** when it excludes it the other way, "
               "**inconclusive** when it contains it or fewer than %d objects are paired; for "
               "(d) and (e), claims of equivalence, supported when the interval lies inside the "
               "band, contradicted when it lies wholly outside it. The interval is over objects "
               "only: with one seed it does not include run-to-run noise. Unlike section 6 "
               "(paper's number vs ours), this asks whether the direction of a claim holds on "
               "these objects." % MIN_OBJECTS)
        self.w()
        counts = Counter(c["verdict"] for c in self.claims)
        self.w("Summary: %s." % ", ".join("%d %s" % (counts[v], v) for v in
                                            ("supported", "contradicted", "inconclusive",
                                             "not measured") if counts[v]))
        self.w()
        self.section_rounds_paired()

    def section_rounds_paired(self):
        """Coverage at 1% round by round, each MAP-NBV profile against each frontier baseline:
        "at least the baseline's coverage at every round" holds where no round is contradicted."""
        res = self.res
        if not res.has_column("rounds", "coverage_strict"):
            return
        pairs = [(a, f, t) for a in map_nbv_profiles(res.strategies) for f in
                 frontier_baselines(res.strategies) for t in res.team_sizes
                 if res.has(a, t) and res.has(f, t)]
        if not pairs:
            return
        self.w("### Coverage (1%) round by round against the frontier baselines")
        self.w()
        self.w("Per round k, the paired difference in team coverage at 1% after round k (points; a "
               "mission keeps its last value after it stops), with its 95% bootstrap interval over "
               "objects, as above. Verdict per round as for a directional claim; **no round "
               "contradicted** means MAP-NBV is not below the baseline at any round.")
        self.w()
        rows = []
        for a, f, t in pairs:
            per = paired_per_round(self.series, "coverage_strict", a, f, t)
            cells = ["%+.1f [%+.1f, %+.1f]%s" % (c["estimate"], c["low"], c["high"],
                                                 {"supported": " +", "contradicted": " -"}.get(
                                                     c["verdict"], ""))
                     if finite(c["estimate"]) else "n/a" for c in per]
            worst = [c["round"] for c in per if c["verdict"] == "contradicted"]
            rows.append(["`%s` - `%s`" % (a, f), t, " / ".join(cells),
                         "no round contradicted" if not worst else
                         "contradicted at round %s" % ", ".join(str(k) for k in worst)])
        self.w(md_table(["pair", "robots", "rounds 0, 1, ...: mean [95% CI] (+ supported, - "
                         "contradicted)", "at every round"], rows, ["l", "r", "l", "l"]))
        self.w()


"""The report's sections 1-6 (summary and ceilings, Table I, Fig. 6 curves, runtime, distance,
side by side with the paper), as a mixin of document.Report."""

from collections import OrderedDict

from .claims import (COMPARABLE_PCT, MARGINAL_PCT, PAPER_IOIP_RANGE, PAPER_SPEEDUP,
                     PAPER_TABLE1_MEAN, PAPER_TABLE1_RECOMPUTED, TOL_FACTOR, TOL_PP,
                     verdict_factor, verdict_range, verdict_target)
from .figures import (fig_ceilings, fig_curves, fig_distance, fig_headline, fig_runtime,
                      fig_summary, fig_table1)
from .stats import (aggregate, coverage_per_metre, finite, fmt, fmt_pct, improvement_pct,
                    md_table, nanmean, reduction_pct, runtime_ratio, runtime_table, table1,
                    team_curves)
from .tables import ceiling_table, object_key, strategy_view_spaces


class ClassicSections:
    """Sections 1-6; needs the Report helpers w, figure, skip and the attributes res, lines."""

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
        self.plot(fig_summary, res, p, self.summary)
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
               "better. Means over the missions with a ceiling (per-mission ratio, then mean).")
        self.w()
        p = self.figure("ceilings.png", "Coverage at stop against the view-space ceiling")
        self.plot(fig_ceilings, res, p, self.ceiling_rows)
        self.w(md_table(["strategy", "view space", "team size", "coverage", "ceiling",
                         "coverage / ceiling", "missions"], rows, ["l", "l"] + ["r"] * 5))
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
        self.plot(fig_table1, res, p, self.table1)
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
            self.plot(fig_curves, res, p, curves, ylabel, title)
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
        self.plot(fig_runtime, res, p, self.rt, self.ratios)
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
        self.plot(fig_distance, res, p, self.dist, self.cpm)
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
            v = verdict_range(-g, 0.0, 0.0, COMPARABLE_PCT)  # g > 0: MAP-NBV worse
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
            v = verdict_range(-e, 0.0, 0.0, MARGINAL_PCT)  # e > 0: greedy better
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
        self.plot(fig_headline, p, panels)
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

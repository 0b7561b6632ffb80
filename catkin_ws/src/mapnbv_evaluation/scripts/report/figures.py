"""The report's figures (matplotlib, Agg backend): one function per PNG."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from .claims import PAPER_SPEEDUP  # noqa: E402
from .stats import finite, fmt_pct  # noqa: E402
from .tables import strategy_colour, strategy_label  # noqa: E402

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


def fig_curves(res, path, curves, ylabel, title, xlabel="iteration (planning round)",
               steps=False):
    """One panel per team size; steps: a step function of a continuous x (no markers)."""
    n = len(curves)
    fig, axes = plt.subplots(1, n, figsize=(max(7.0, 14.0 * n / 3.0), 5), constrained_layout=True,
                             squeeze=False)
    for ax, (t, (x, per)) in zip(axes[0], curves.items()):
        for s in res.strategies:
            if s not in per:
                continue
            c = per[s]
            col = strategy_colour(s, res.strategies)
            label = "%s (%d obj.)" % (strategy_label(s), c["n_objects"])
            if steps:
                ax.plot(x, c["mean"], color=col, label=label, drawstyle="steps-post")
                ax.fill_between(x, c["p25"], c["p75"], color=col, alpha=0.15, lw=0, step="post")
            else:
                ax.plot(x, c["mean"], marker="o", ms=4, color=col, label=label)
                ax.fill_between(x, c["p25"], c["p75"], color=col, alpha=0.15, lw=0)
        ax.set_title("%d robots" % t)
        ax.set_xlabel(xlabel)
        ax.set_ylabel(ylabel)
        ax.grid(alpha=0.3)
        if not steps and len(x) <= 15:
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


def fig_auc(res, path, auc, ylabel):
    """Normalised area under coverage against team distance, per strategy and team size."""
    fig, ax = plt.subplots(figsize=(max(8, 1.1 * len(res.strategies) * len(res.team_sizes)), 4.5),
                           constrained_layout=True)
    _grouped_bars(ax, res, res.strategies, res.team_sizes,
                  lambda s, t: auc.get((s, t), {}).get("mean", float("nan")))
    vals = [v["mean"] for v in auc.values() if finite(v["mean"])]
    if vals:
        ax.set_ylim(max(0.0, min(vals) - 0.05), min(1.0, max(vals) + 0.05) + 0.01)
    ax.set_ylabel(ylabel)
    ax.set_xlabel("team size")
    ax.set_title("Area under coverage against team distance, up to a common budget per "
                 "object, team size and seed (/ budget)")
    ax.legend(fontsize=8, loc="lower right")
    _save(fig, path)


def fig_reach(res, path, reach, fractions):
    """Median team distance to reach each fraction of the ceiling; hatched where half or more
    of the missions never reach it (drawn at the largest finite median)."""
    fig, axes = plt.subplots(1, len(fractions), figsize=(14, 5), constrained_layout=True,
                             squeeze=False)
    finite_medians = [v[f]["median"] for v in reach.values() for f in fractions
                      if finite(v[f]["median"])]
    cap = max(finite_medians + [1.0]) * 1.1
    strategies = [s for s in res.strategies if any((s, t) in reach for t in res.team_sizes)]
    n = max(len(strategies), 1)
    width = 0.8 / n
    x = np.arange(len(res.team_sizes))
    for ax, f in zip(axes[0], fractions):
        for i, s in enumerate(strategies):
            xs = x - 0.4 + width * (i + 0.5)
            med = [reach[(s, t)][f]["median"] if (s, t) in reach else float("nan")
                   for t in res.team_sizes]
            col = strategy_colour(s, res.strategies)
            ax.bar(xs, [m if finite(m) else float("nan") for m in med], width,
                   label=strategy_label(s), color=col)
            never = [cap if (m == float("inf")) else float("nan") for m in med]
            ax.bar(xs, never, width, color="none", edgecolor=col, hatch="//", lw=0.8)
        ax.set_xticks(x)
        ax.set_xticklabels(["%d robots" % t for t in res.team_sizes])
        ax.set_ylabel("median team distance to reach it (m)")
        ax.set_xlabel("team size")
        ax.set_title("%d%% of the view space's ceiling (hatched: half or more never reach it)"
                     % round(100 * f), fontsize=10)
        ax.grid(axis="y", alpha=0.3)
    axes[0][0].legend(fontsize=8, loc="best")
    _save(fig, path)


def fig_paired(path, claims):
    """Forest plot of the paired comparisons: one panel per claim (its letter and the two
    strategies compared), one row per team size (estimate and 95% interval), the zero line (1
    for ratios) and equivalence bands."""
    groups = []
    for c in claims:
        key = (c["id"], c["a"], c["b"])
        if not groups or groups[-1][0] != key:
            groups.append((key, []))
        groups[-1][1].append(c)
    cols = min(4, max(1, len(groups)))
    rows = (len(groups) + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(4.2 * cols, 3.2 * rows), constrained_layout=True,
                             squeeze=False)
    axes = axes.ravel()
    colours = {"supported": "#2ca02c", "contradicted": "#d62728", "inconclusive": "#7f7f7f"}
    for ax, ((cid, _, _), cs) in zip(axes, groups):
        y = np.arange(len(cs))[::-1]
        ratio = cs[0]["kind"] == "logratio"
        ref = 1.0 if ratio else 0.0
        band = cs[0].get("band")
        if band is not None:
            ax.axvspan(-band, band, color="k", alpha=0.1, lw=0)
        ax.axvline(ref, color="k", lw=0.8)
        for yi, c in zip(y, cs):
            if finite(c["estimate"]):
                col = colours.get(c["verdict"], "#7f7f7f")
                ax.errorbar([c["estimate"]], [yi], xerr=[[c["estimate"] - c["low"]],
                                                        [c["high"] - c["estimate"]]],
                            fmt="o", color=col, capsize=4)
            else:
                ax.text(0.5, yi, "not measured", transform=ax.get_yaxis_transform(),
                        ha="center", va="center", fontsize=8)
        ax.set_yticks(y)
        ax.set_yticklabels(["%d robots" % c["team_size"] for c in cs])
        ax.set_ylim(-0.7, len(cs) - 0.3)
        if ratio:
            ax.set_xscale("log")
        unit = "x" if ratio else ("points" if cs[0]["kind"] == "pp" else "%")
        ax.set_xlabel("%s vs %s (%s)" % (cs[0]["a"], cs[0]["b"], unit), fontsize=8)
        ax.set_title("%s %s" % (cid, cs[0]["metric"]), fontsize=10)
        ax.grid(axis="x", alpha=0.3)
    for ax in axes[len(groups):]:
        ax.axis("off")
    fig.suptitle("Paired per-object differences, 95% bootstrap interval over objects "
                 "(green: supported, red: contradicted, grey: inconclusive)")
    _save(fig, path)

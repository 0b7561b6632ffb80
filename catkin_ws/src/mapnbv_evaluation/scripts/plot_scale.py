#!/usr/bin/python3
"""Teams and objects that grow: coverage, distance, rounds and round time against team size.

Usage:
    plot_scale.py RESULTS_DIR [--out RESULTS_DIR/SCALE.md] [--command "what made the results"]

RESULTS_DIR is a batch evaluator's output (mapnbv_evaluate, e.g. config/benchmark_scale.yaml):
rounds.csv (one row per robot per round) and runs.csv (one row per mission). Writes SCALE.md,
one table row per object, strategy and team size (means over seeds), and figures/scale.png
(four panels against team size, one line per object and strategy).

A round's decision time is that of its slowest communication subgraph: each subgraph decides
on its own (its robots' `assignment_ms`, the slowest preparation plus the selections in ID
order, as the ROS planners run it); flight time is not in it. Rounds in which every robot had
already stopped are not counted. Exit status 0, or 2 on bad input (the message names the file
and what is wrong).
"""

import argparse
import csv
import math
import os
import statistics
import sys
from collections import defaultdict

ROUND_COLUMNS = ("object", "strategy", "team_size", "seed", "robot_id", "round", "status", "assignment_ms")
RUN_COLUMNS = ("object", "strategy", "team_size", "seed", "rounds", "coverage", "distance_flown_total")


class InputError(Exception):
    pass


def read_csv(path, columns):
    try:
        with open(path, newline="") as f:
            reader = csv.DictReader(f)
            rows = list(reader)
            header = reader.fieldnames or []
    except OSError as e:
        raise InputError("%s: cannot read (%s)" % (path, e.strerror))
    missing = [c for c in columns if c not in header]
    if missing:
        raise InputError("%s: missing column(s) %s" % (path, ", ".join(missing)))
    if not rows:
        raise InputError("%s: no rows" % path)
    return rows


def number(row, key, path, line):
    try:
        v = float(row[key])
    except (TypeError, ValueError):
        raise InputError("%s line %d: column %s is '%s', expected a number" % (path, line, key, row[key]))
    return v


def round_times(rounds, path):
    """Per mission (object, strategy, team_size, seed): the decision time of each round that had
    an active robot, the slowest subgraph's (a subgraph's rows repeat its assignment_ms)."""
    per_round = defaultdict(float)
    active = set()
    for line, r in enumerate(rounds, start=2):
        mission = (r["object"], r["strategy"], int(number(r, "team_size", path, line)), r["seed"])
        key = mission + (int(number(r, "round", path, line)),)
        if r["status"] != "stopped":
            active.add(key)
            per_round[key] = max(per_round[key], number(r, "assignment_ms", path, line))
    out = defaultdict(list)
    for key in sorted(active):
        out[key[:4]].append(per_round[key])
    return out


def scale_summary(results_dir):
    """Rows of {object, strategy, team_size, coverage, distance, rounds, round_ms_median,
    round_ms_max, seeds}, means over seeds, sorted by object, strategy and team size."""
    rounds_path, runs_path = os.path.join(results_dir, "rounds.csv"), os.path.join(results_dir, "runs.csv")
    times = round_times(read_csv(rounds_path, ROUND_COLUMNS), rounds_path)
    groups = defaultdict(list)
    for line, r in enumerate(read_csv(runs_path, RUN_COLUMNS), start=2):
        team = int(number(r, "team_size", runs_path, line))
        t = times.get((r["object"], r["strategy"], team, r["seed"]), [])
        strict = r.get("coverage_strict") or ""  # coverage at 1% of the size (issue 15); older files lack it
        groups[(r["object"], r["strategy"], team)].append({
            "coverage": number(r, "coverage", runs_path, line),
            "coverage_strict": number(r, "coverage_strict", runs_path, line) if strict else math.nan,
            "commit": r.get("commit") or "",
            "distance": number(r, "distance_flown_total", runs_path, line),
            "rounds": number(r, "rounds", runs_path, line),
            "round_ms_median": statistics.median(t) if t else math.nan,
            "round_ms_max": max(t) if t else math.nan,
        })
    out = []
    for (obj, strategy, team), runs in sorted(groups.items()):
        row = {"object": obj, "strategy": strategy, "team_size": team, "seeds": len(runs)}
        for k in ("coverage", "coverage_strict", "distance", "rounds", "round_ms_median", "round_ms_max"):
            row[k] = statistics.fmean(x[k] for x in runs)
        row["commits"] = sorted({x["commit"] for x in runs if x["commit"]})
        out.append(row)
    return out


def plot(rows, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    strict = any(not math.isnan(r["coverage_strict"]) for r in rows)
    panels = [("coverage_strict", "coverage at 1% at stop") if strict else ("coverage", "coverage at stop"), ("distance", "team distance flown (m)"),
              ("rounds", "rounds"), ("round_ms_median", "round decision time (ms), median; dashed: max")]
    fig, axes = plt.subplots(1, 4, figsize=(17, 4))
    lines = defaultdict(list)
    for r in rows:
        lines[(r["object"], r["strategy"])].append(r)
    for ax, (key, title) in zip(axes, panels):
        for (obj, strategy), rs in sorted(lines.items()):
            rs = sorted(rs, key=lambda r: r["team_size"])
            x = [r["team_size"] for r in rs]
            h = ax.plot(x, [r[key] for r in rs], marker="o", label="%s (%s)" % (obj, strategy))[0]
            if key == "round_ms_median":
                ax.plot(x, [r["round_ms_max"] for r in rs], linestyle="--", color=h.get_color())
        ax.set_title(title, fontsize=10)
        ax.set_xlabel("robots")
        ax.set_xscale("log", base=2)
        ax.set_xticks(sorted({r["team_size"] for r in rows}))
        ax.get_xaxis().set_major_formatter(matplotlib.ticker.ScalarFormatter())
        ax.grid(alpha=0.3)
    axes[3].set_yscale("log")
    axes[0].legend(fontsize=8)
    fig.tight_layout()
    os.makedirs(os.path.dirname(path), exist_ok=True)
    fig.savefig(path, dpi=90)
    plt.close(fig)


def markdown(rows, command):
    lines = ["# Teams and objects that grow", ""]
    if command:
        lines += ["Made by `%s`." % command, ""]
    commits = sorted({c for r in rows for c in r["commits"]})
    if commits:
        lines += ["Commit(s): %s." % ", ".join(commits), ""]
    lines += ["Coverage counts a ground-truth point within 2% of the object's size (at 1%: within the fusion "
              "voxel). A round's decision time is its slowest communication subgraph's (the slowest "
              "preparation plus the selections in ID order); flight time excluded. Means over seeds.", "",
              "![scale](figures/scale.png)", "",
              "| object | strategy | robots | seeds | coverage | coverage at 1% | team distance (m) | rounds | "
              "round ms (median) | round ms (max) |",
              "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for r in rows:
        strict = "-" if math.isnan(r["coverage_strict"]) else "%.3f" % r["coverage_strict"]
        lines.append("| %s | %s | %d | %d | %.3f | %s | %.0f | %.1f | %.0f | %.0f |" % (
            r["object"], r["strategy"], r["team_size"], r["seeds"], r["coverage"], strict, r["distance"],
            r["rounds"], r["round_ms_median"], r["round_ms_max"]))
    return "\n".join(lines) + "\n"


def main(argv=None):
    ap = argparse.ArgumentParser(prog="plot_scale.py", description=__doc__.split("\n\n")[0])
    ap.add_argument("results_dir")
    ap.add_argument("--out", help="markdown file (default RESULTS_DIR/SCALE.md)")
    ap.add_argument("--command", default="", help="the command that produced the results, for the record")
    args = ap.parse_args(argv)
    try:
        rows = scale_summary(args.results_dir)
    except InputError as e:
        print("plot_scale.py: %s" % e, file=sys.stderr)
        return 2
    out = args.out or os.path.join(args.results_dir, "SCALE.md")
    plot(rows, os.path.join(os.path.dirname(os.path.abspath(out)), "figures", "scale.png"))
    with open(out, "w") as f:
        f.write(markdown(rows, args.command))
    print("wrote %s (%d rows)" % (out, len(rows)))
    return 0


if __name__ == "__main__":
    sys.exit(main())

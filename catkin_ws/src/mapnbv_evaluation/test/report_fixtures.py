"""Shared fixtures of mapnbv_evaluation's report tests: a synthetic results folder with known
numbers (what make_report.py must compute from it is in the comments next to the numbers), CSV
writers and helpers to run the script."""

import contextlib
import csv
import io
import os
import struct
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.join(HERE, "..", "scripts", "make_report.py")
sys.path.insert(0, os.path.join(HERE, "..", "scripts"))

import make_report as mr  # noqa: E402

# The synthetic results below plan on the paper's rings (tables.strategy_view_spaces).
os.environ["MAPNBV_CONFIG_DIR"] = os.path.join(HERE, "fixture_config")

PYTHON = "/usr/bin/python3" if os.path.exists("/usr/bin/python3") else sys.executable

# --------------------------------------------------------------------------------------
# Synthetic results folder with known numbers
# --------------------------------------------------------------------------------------

OBJECTS = [("plane_a", "airplane"), ("rocket_b", "rocket")]
STRATEGIES = ["map_nbv", "frontier", "io_ip", "centralized_optimal"]
TEAM_SIZES = [2, 4]

# final points seen: Table I at 2 robots 1200 vs 1000 -> 20.00 %, 550 vs 500 -> 10.00 %
# (mean 15.00 %); at 4 robots 1500 vs 1000 -> 50.00 %, 600 vs 500 -> 20.00 % (mean 35.00 %)
POINTS = {
    (2, "map_nbv"): [1200, 550], (2, "frontier"): [1000, 500],
    (2, "io_ip"): [900, 450], (2, "centralized_optimal"): [1250, 560],
    (4, "map_nbv"): [1500, 600], (4, "frontier"): [1000, 500],
    (4, "io_ip"): [1100, 520], (4, "centralized_optimal"): [1520, 610],
}
# final CD-l2: map_nbv mean 0.010, io_ip mean 0.0125 -> 20.00 % lower; optimal mean 0.0095
CD = {
    "map_nbv": [0.008, 0.012], "frontier": [0.02, 0.03], "io_ip": [0.0125, 0.0125],
    "centralized_optimal": [0.009, 0.010],
}
# assignment ms per round: ratio of means at 4 robots = 100 / 20 = 5.00x (mean of the
# per-object ratios would be 6), at 2 robots 25 / 10 = 2.50x
ASSIGN = {
    (2, "map_nbv"): [10, 10], (2, "centralized_optimal"): [25, 25],
    (4, "map_nbv"): [10, 30], (4, "centralized_optimal"): [80, 120],
    (2, "frontier"): [1, 1], (4, "frontier"): [2, 2], (2, "io_ip"): [3, 3], (4, "io_ip"): [5, 5],
}
N_ROUNDS = {"map_nbv": 4, "frontier": 2, "io_ip": 3, "centralized_optimal": 4}  # incl. stop row

EXPERIMENT_YAML = "name: synthetic\nstrategies: [map_nbv, frontier, io_ip, centralized_optimal]\n"
COMMIT = "0db9f0d1a2b3"
NEW_ROUNDS_HEADER = list(mr.ROUNDS_COLUMNS) + list(mr.ROUNDS_NEW_COLUMNS)
NEW_RUNS_HEADER = list(mr.RUNS_COLUMNS) + list(mr.RUNS_NEW_COLUMNS)


def write_csv(path, header, rows):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        for r in rows:
            w.writerow([r[c] if c in r else "" for c in header])


def synthetic_rows(strategies=STRATEGIES, team_sizes=TEAM_SIZES, seed=1):
    rounds, runs = [], []
    for t in team_sizes:
        for s in strategies:
            for oi, (obj, cls) in enumerate(OBJECTS):
                pts, cd = POINTS[(t, s)][oi], CD[s][oi]
                cov = 0.9 if s != "frontier" else 0.7
                R = N_ROUNDS[s]
                ams = ASSIGN[(t, s)][oi]
                base = {"object": obj, "class": cls, "source": "procedural", "strategy": s,
                        "team_size": t, "seed": seed}
                for rd in range(R):
                    frac = (rd + 1) / R
                    for rid in range(t):
                        stop = rd == R - 1
                        r = dict(base, robot_id=rid, round=rd,
                                 status="stopped" if stop else "chosen",
                                 robot_points_seen=int(pts * frac / t) + rid,
                                 team_points_seen=int(pts * frac),
                                 cd_l2=cd * (R - rd), coverage=cov * frac,
                                 distance_flown=10.0 * rd, planning_ms=ams / t,
                                 assignment_ms=ams, bytes_sent=1000 * (rd + 1),
                                 gain="" if stop else 0.5, view_index="" if stop else rd,
                                 subgraph_size=t,
                                 # the evaluator's running sum: robots up to rid this round,
                                 # the others at the previous round
                                 team_distance_flown=10.0 * rd * (rid + 1)
                                 + 10.0 * max(rd - 1, 0) * (t - rid - 1),
                                 coverage_strict=0.8 * cov * frac,
                                 fscore_strict=0.7 * cov * frac, cd_l2_accuracy=cd * (R - rd) / 2)
                        rounds.append(r)
                runs.append(dict(base, rounds=R, team_points_seen=pts, cd_l2=cd, coverage=cov,
                                 distance_flown_total=10.0 * (R - 1) * t,
                                 distance_flown_max=10.0 * (R - 1), planning_ms_mean=ams / t,
                                 assignment_ms_mean=ams,
                                 assignment_optimal=1 if s == "centralized_optimal" else "",
                                 bytes_sent_total=1000 * R * t, wall_s=1.5,
                                 coverage_strict=0.8 * cov, fscore_strict=0.7 * cov,
                                 cd_l2_accuracy=cd / 2, fallbacks=1 if s == "map_nbv" else 0,
                                 commit=COMMIT))
    return rounds, runs


def write_tables(folder, rounds, runs, new_format=True):
    """rounds.csv and runs.csv in the new layout (with the newer columns) or the old one."""
    os.makedirs(folder, exist_ok=True)
    write_csv(os.path.join(folder, "rounds.csv"),
              NEW_ROUNDS_HEADER if new_format else list(mr.ROUNDS_COLUMNS), rounds)
    write_csv(os.path.join(folder, "runs.csv"),
              NEW_RUNS_HEADER if new_format else list(mr.RUNS_COLUMNS), runs)


def make_results(folder, strategies=STRATEGIES, team_sizes=TEAM_SIZES, experiment=True,
                 new_format=True):
    rounds, runs = synthetic_rows(strategies, team_sizes)
    write_tables(folder, rounds, runs, new_format)
    if experiment:
        with open(os.path.join(folder, "experiment.yaml"), "w") as f:
            f.write(EXPERIMENT_YAML + ("commit: %s\n" % COMMIT if new_format else ""))
    return folder


def run_main(argv):
    """mr.main(argv) with stdout / stderr captured: (rc, stdout, stderr)."""
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        rc = mr.main(argv)
    return rc, out.getvalue(), err.getvalue()


def png_info(path):
    with open(path, "rb") as f:
        head = f.read(24)
    if head[:8] != b"\x89PNG\r\n\x1a\n" or head[12:16] != b"IHDR":
        return None
    w, h = struct.unpack(">II", head[16:24])
    return w, h, os.path.getsize(path)


def round_row(obj, strategy, team_size, seed, rd, value, robot_id=0):
    """A minimal typed rounds row for the aggregation functions."""
    return {"object": obj, "class": "c", "source": "s", "strategy": strategy,
            "team_size": team_size, "seed": seed, "robot_id": robot_id, "round": rd,
            "cd_l2": value, "coverage": value}

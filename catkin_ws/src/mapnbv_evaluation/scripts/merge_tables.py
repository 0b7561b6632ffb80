#!/usr/bin/python3
"""Bring the missions of a re-run into a committed results folder's tables.

Usage:
    merge_tables.py RESULTS_DIR RERUN_DIR [RERUN_DIR ...] [--dry-run]

When code changes that only some strategies run, only those need running again; the committed
folder keeps the others' rows, each stamped in runs.csv with the commit that made it. Every
mission (object, strategy, team_size, seed) that a re-run holds replaces the same mission's rows
in RESULTS_DIR/runs.csv and RESULTS_DIR/rounds.csv (all its robots and rounds); missions the
re-run lacks stay as they are; new ones are added. Later RERUN_DIRs win over earlier ones.
Columns: the union, in the committed order first (a cell a table lacks stays empty).

mapnbv_evaluate --merge-only rebuilds the tables from the mission folders; this is for a
committed folder whose mission folders are gone (git keeps only the tables).
Exit status: 0 on success, 2 on bad input (the message names the file and what was expected).
"""

import argparse
import csv
import os
import sys

KEY = ("object", "strategy", "team_size", "seed")
TABLES = ("runs.csv", "rounds.csv")


class InputError(Exception):
    pass


def read_table(path):
    """(header, rows as dicts); the key columns must be there."""
    try:
        with open(path, newline="") as f:
            reader = csv.DictReader(f)
            header = list(reader.fieldnames or [])
            rows = list(reader)
    except OSError as e:
        raise InputError("%s: cannot read (%s)" % (path, e.strerror))
    missing = [k for k in KEY if k not in header]
    if missing:
        raise InputError("%s: expected the columns %s, missing %s" % (path, ", ".join(KEY), ", ".join(missing)))
    for i, r in enumerate(rows, start=2):
        if None in r or any(r[k] in (None, "") for k in KEY):
            raise InputError("%s line %d: expected %d cells with %s set" % (path, i, len(header), ", ".join(KEY)))
    return header, rows


def key(row):
    return tuple(row[k] for k in KEY)


def merge(base, reruns):
    """base, reruns: (header, rows). Returns (header, rows, replaced missions, added missions)."""
    header, rows = list(base[0]), list(base[1])
    replaced, added = set(), set()
    for h, new_rows in reruns:
        header += [c for c in h if c not in header]
        new_keys = {key(r) for r in new_rows}
        old_keys = {key(r) for r in rows}
        replaced |= new_keys & old_keys
        added |= new_keys - old_keys
        # The re-run's rows go where the mission's first row was, so the table keeps its order.
        first = {}
        for i, r in enumerate(rows):
            first.setdefault(key(r), i)
        by_key = {}
        for r in new_rows:
            by_key.setdefault(key(r), []).append(r)
        out = []
        for i, r in enumerate(rows):
            k = key(r)
            if k in by_key:
                if first[k] == i:
                    out += by_key[k]
                continue
            out.append(r)
        out += [r for r in new_rows if key(r) not in first]
        rows = out
    added -= replaced
    return header, rows, replaced, added


def write_table(path, header, rows):
    tmp = path + ".tmp"
    with open(tmp, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=header, restval="", lineterminator="\n")
        w.writeheader()
        w.writerows(rows)
    os.replace(tmp, path)  # a failure leaves the committed table as it was


def main(argv=None):
    ap = argparse.ArgumentParser(prog="merge_tables.py", description=__doc__.split("\n\n")[0])
    ap.add_argument("results_dir", metavar="RESULTS_DIR")
    ap.add_argument("reruns", metavar="RERUN_DIR", nargs="+")
    ap.add_argument("--dry-run", action="store_true", help="say what would change, write nothing")
    args = ap.parse_args(argv)
    try:
        merged = {}
        for t in TABLES:
            base = read_table(os.path.join(args.results_dir, t))
            reruns = [read_table(os.path.join(d, t)) for d in args.reruns]
            merged[t] = merge(base, reruns)
        runs_missions = {key(r) for r in merged["runs.csv"][1]}
        rounds_missions = {key(r) for r in merged["rounds.csv"][1]}
        if runs_missions != rounds_missions:
            odd = sorted(runs_missions ^ rounds_missions)[:3]
            raise InputError("the merged runs.csv and rounds.csv would name different missions (e.g. %s): "
                             "expected each re-run folder to hold both tables of the same missions"
                             % ", ".join("/".join(k) for k in odd))
    except InputError as e:
        print("merge_tables.py: error: %s" % e, file=sys.stderr)
        return 2
    header, rows, replaced, added = merged["runs.csv"]
    print("merge_tables.py: %d missions replaced, %d added, %d in all%s"
          % (len(replaced), len(added), len(rows), " (dry run: nothing written)" if args.dry_run else ""))
    if not args.dry_run:
        for t in TABLES:
            write_table(os.path.join(args.results_dir, t), merged[t][0], merged[t][1])
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/python3
"""Turn a MAP-NBV benchmark results folder into REPORT.md plus PNG figures.

Usage:
    make_report.py RESULTS_DIR [--out RESULTS_DIR/REPORT.md] [--notes NOTES.md]
                   [--title TITLE] [--command "command that produced the results"]
                   [--no-figures]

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

This file is the command line; the work is done by the package report/ next to it (importable
as this module too: make_report(...), main(...) and the helpers the tests use).
"""

import argparse
import os
import sys

# The package lives next to the real file (catkin's devel-space relay runs this file with
# __file__ set to its source path; the install space puts report/ beside it).
sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))

from report import *  # noqa: E402,F401,F403
from report import InputError, Report, make_report  # noqa: E402,F401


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
    ap.add_argument("--no-figures", action="store_true",
                    help="write the markdown only, without drawing figures/ (faster)")
    ap.add_argument("--config-dir", help="the nodes' YAML the results were made with, for the "
                    "planner's default view space (default: this repository's config/)")
    args = ap.parse_args(argv)
    if args.config_dir:
        if not os.path.isfile(os.path.join(args.config_dir, "planner.yaml")):
            print("make_report.py: error: --config-dir %s: no planner.yaml there" % args.config_dir,
                  file=sys.stderr)
            return 2
        os.environ["MAPNBV_CONFIG_DIR"] = args.config_dir
    try:
        rep = make_report(args.results_dir, args.out, args.notes, args.title, args.command, argv,
                          figures=not args.no_figures)
    except InputError as e:
        print("make_report.py: error: %s" % e, file=sys.stderr)
        return 2
    print("wrote %s (%d figures in %s%s)" % (rep.out_path, len(rep.figures), rep.fig_dir,
                                             "" if rep.draw_figures else ", not drawn"))
    for section, why in rep.skipped:
        print("skipped %s: %s" % (section, why))
    return 0


if __name__ == "__main__":
    sys.exit(main())

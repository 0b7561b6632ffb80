"""The report document: the Report class (helpers, header and data checks, the sections in
order, screenshots, notes, reproduce) and make_report()."""

import os
import shlex
from collections import defaultdict

from .analysis import AnalysisSections
from .claims import COVERAGE_NOTE
from .sections import ClassicSections
from .stats import finite
from .tables import KNOWN_STATUSES, InputError, Results, mission_key


class Report(AnalysisSections, ClassicSections):
    """Builds REPORT.md: the sections write markdown lines through w() and figures through
    figure(); build() writes the file."""

    def __init__(self, res, out_path, title, notes_text, command, argv, figures=True):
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
        self.draw_figures = figures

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

    def plot(self, fn, *args, **kwargs):
        """Draw a figure with fn (a figures.fig_* function) unless figures are off."""
        if self.draw_figures:
            fn(*args, **kwargs)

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
        for line in self.stamp():
            self.w(line)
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
            for col in ("team_points_seen", "cd_l2", "coverage", "coverage_strict",
                        "fscore_strict", "cd_l2_accuracy"):
                v = [r[col] for r in g if finite(r.get(col))]
                if v and max(v) - min(v) > 1e-9 * max(1.0, abs(max(v))):
                    bad += 1
                    break
        if bad:
            out.append("%d (mission, round) groups have team values that differ between robots; "
                       "their mean is used." % bad)
        for table in ("rounds", "runs"):
            if res.short_rows[table]:
                n = res.short_rows[table]
                out.append("%d row%s of `%s.csv` lack%s the newer columns (missions of an older "
                           "`mapnbv_evaluate` merged under the new header); their values of "
                           "those columns count as missing." % (n, "s" if n != 1 else "", table,
                                                                "" if n != 1 else "s"))
        unknown = sorted({r["status"] for r in res.rounds} - KNOWN_STATUSES)
        if unknown:
            out.append("unknown status values in `rounds.csv`: %s." % ", ".join(unknown))
        return out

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
        self.section_separating()
        self.section_paired()
        self.section_screenshots()
        self.section_notes()
        self.section_reproduce()
        with open(self.out_path, "w", encoding="utf-8") as f:
            f.write("\n".join(self.lines).rstrip("\n") + "\n")
        return self.out_path


def _size(n):
    return "%.1f KB" % (n / 1024.0) if n < 1024 * 1024 else "%.1f MB" % (n / 1048576.0)


def _shell_quote(s):
    return shlex.quote(s)


def make_report(results_dir, out=None, notes=None, title=None, command=None, argv=None,
                figures=True):
    """Build the report; returns the Report (out path in .out_path). Raises InputError.

    argv (the command-line arguments, for the Reproduce section) defaults to the equivalent
    of the given keyword arguments.  figures=False writes the markdown only (the figure links
    stay; the PNGs are neither drawn nor touched)."""
    if argv is None:
        argv = [results_dir]
        for flag, v in (("--out", out), ("--notes", notes), ("--title", title),
                        ("--command", command)):
            if v is not None:
                argv += [flag, v]
        if not figures:
            argv.append("--no-figures")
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
    rep = Report(res, out, title, notes_text, command, argv, figures)
    rep.build()
    return rep

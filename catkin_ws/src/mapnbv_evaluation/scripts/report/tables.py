"""Reading and validating a results folder: rounds.csv, runs.csv, experiment.yaml, ceilings.csv.

Columns are found by name (order free, extra columns ignored). The columns that the batch
evaluator added later (ROUNDS_NEW_COLUMNS, RUNS_NEW_COLUMNS) are optional: a table from before
has none of them and reads with NaN (numbers) or "" (names) in their place; Results.has_column
says whether a table has one with values. A row that lacks exactly a trailing run of optional
columns (an old mission's row merged under a new header) is padded the same way and counted in
Results.short_rows.
"""

import csv
import math
import os
import re
from collections import OrderedDict, defaultdict

# --------------------------------------------------------------------------------------
# Strategies: fixed order (map_nbv first), labels and colours; unknown names come after.
# --------------------------------------------------------------------------------------

KNOWN_STRATEGIES = ["map_nbv", "map_nbv_paper", "centralized_optimal", "centralized_greedy", "io_ip",
                    "frontier", "frontier_pitched_cap", "oracle", "random"]
STRATEGY_LABELS = {
    "map_nbv": "MAP-NBV (CO(d)-CP(d)-Greedy)",
    "map_nbv_paper": "MAP-NBV, paper profile",
    "centralized_optimal": "CO(c)-CP(c)-Optimal",
    "centralized_greedy": "CO(c)-CP(c)-Greedy",
    "io_ip": "IO-IP",
    "frontier": "Frontier baseline",
    "frontier_pitched_cap": "Frontier, pitched sphere + upper rings",
    "oracle": "Oracle",
    "random": "Random",
}
STRATEGY_COLOURS = {
    "map_nbv": "#1f77b4",              # blue
    "map_nbv_paper": "#aec7e8",        # light blue
    "centralized_optimal": "#2ca02c",  # green
    "centralized_greedy": "#bcbd22",   # olive
    "io_ip": "#d62728",                # red
    "frontier": "#ff7f0e",             # orange
    "frontier_pitched_cap": "#ffbb78",  # light orange
    "oracle": "#7f7f7f",               # grey
    "random": "#8c564b",               # brown
}
EXTRA_COLOURS = ["#9467bd", "#e377c2", "#17becf", "#393b79", "#637939", "#8c6d31",
                 "#843c39", "#7b4173", "#3182bd", "#31a354"]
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

# Appended by newer batch evaluators (rounds.csv after subgraph_size, runs.csv after wall_s).
ROUNDS_NEW_COLUMNS = OrderedDict([
    ("team_distance_flown", OPT_FLOAT),  # team's total distance when the record was made, m
    ("coverage_strict", OPT_FLOAT),      # coverage within 1% of the object size
    ("fscore_strict", OPT_FLOAT),        # F-score at that tolerance
    ("cd_l2_accuracy", OPT_FLOAT),       # CD-l2 team cloud -> ground truth, m^2
])
RUNS_NEW_COLUMNS = OrderedDict([
    ("coverage_strict", OPT_FLOAT), ("fscore_strict", OPT_FLOAT), ("cd_l2_accuracy", OPT_FLOAT),
    ("fallbacks", OPT_INT),              # decisions made on the planner's fallback prediction
    ("commit", OPT_STR),                 # git commit of the source that made the run
])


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


def read_table(path, columns, optional=None):
    """Read a CSV file with (at least) the given columns; returns a list of typed dicts.

    Each row also gets '_line' (its line number in the file).  Raises InputError naming the
    file, the line and the column on any problem.  See read_table_ex for optional columns."""
    return read_table_ex(path, columns, optional)[0]


def read_table_ex(path, columns, optional=None):
    """read_table with optional columns: returns (rows, present, short).

    optional: {column: kind} parsed when the header has it; every row gets each optional column
    (NaN or "" when the header lacks it).  present: the optional columns in the header.  short:
    how many rows lacked a trailing run of optional columns (padded as empty)."""
    optional = optional or OrderedDict()
    if not os.path.isfile(path):
        raise InputError("%s: file not found" % path)
    rows, short = [], 0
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
        wanted = list(columns) + [c for c in optional if c not in columns]
        dups = sorted({c for c in header if header.count(c) > 1 and c in wanted})
        if dups:
            raise InputError("%s: duplicate column%s %s in the header (line 1)"
                             % (path, "s" if len(dups) > 1 else "",
                                ", ".join("'%s'" % c for c in dups)))
        kinds = OrderedDict((c, columns[c]) for c in columns)
        present = [c for c in optional if c in header and c not in columns]
        for c in present:
            kinds[c] = optional[c]
        absent = [c for c in optional if c not in kinds]
        index = {c: header.index(c) for c in kinds}
        # How short a row may be: the header's trailing optional columns may be missing.
        min_len = len(header)
        while min_len > 0 and header[min_len - 1] in present:
            min_len -= 1
        try:
            for rec in reader:
                line = reader.line_num
                if not rec or all(not x.strip() for x in rec):
                    continue
                if len(rec) != len(header):
                    if not min_len <= len(rec) < len(header):
                        raise InputError("%s: line %d has %d fields, the header has %d"
                                         % (path, line, len(rec), len(header)))
                    short += 1
                    rec = rec + [""] * (len(header) - len(rec))
                row = {c: _parse_cell(rec[i].strip(), kinds[c], path, line, c)
                       for c, i in index.items()}
                for c in absent:
                    row[c] = "" if optional[c] in (STR, OPT_STR) else float("nan")
                row["_line"] = line
                rows.append(row)
        except csv.Error as e:
            raise InputError("%s: line %d: %s" % (path, reader.line_num, e)) from None
    if not rows:
        raise InputError("%s: no data rows after the header" % path)
    return rows, present, short


class Results:
    """The parsed contents of a results folder."""

    def __init__(self, folder):
        self.folder = folder
        self.rounds_path = os.path.join(folder, "rounds.csv")
        self.runs_path = os.path.join(folder, "runs.csv")
        self.experiment_path = os.path.join(folder, "experiment.yaml")
        if not os.path.isdir(folder):
            raise InputError("%s: results folder not found" % folder)
        self.rounds, rounds_new, rounds_short = read_table_ex(self.rounds_path, ROUNDS_COLUMNS,
                                                              ROUNDS_NEW_COLUMNS)
        self.runs, runs_new, runs_short = read_table_ex(self.runs_path, RUNS_COLUMNS,
                                                        RUNS_NEW_COLUMNS)
        self.new_columns = {"rounds": rounds_new, "runs": runs_new}
        self.short_rows = {"rounds": rounds_short, "runs": runs_short}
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

    def has_column(self, table, column):
        """Whether rounds.csv / runs.csv ('rounds' / 'runs') has this optional column with at
        least one value (a finite number, or a non-empty name)."""
        if column not in self.new_columns[table]:
            return False
        for r in (self.rounds if table == "rounds" else self.runs):
            v = r[column]
            if (isinstance(v, str) and v) or (not isinstance(v, str) and math.isfinite(v)):
                return True
        return False

    def missing_columns(self):
        """The optional columns without values, as 'file: col, col' strings (empty: none)."""
        out = []
        for table, cols in (("rounds", ROUNDS_NEW_COLUMNS), ("runs", RUNS_NEW_COLUMNS)):
            miss = [c for c in cols if not self.has_column(table, c)]
            if miss:
                out.append("`%s.csv` %s" % (table, ", ".join("`%s`" % c for c in miss)))
        return out

    def experiment_commit(self):
        """experiment.yaml's top-level commit, as written (from the text: YAML would read an
        all-digit hash as a number)."""
        if not self.experiment or self.experiment.get("commit") in (None, ""):
            return None
        m = re.search(r"""^commit:[ \t]*["']?([^"'\s#]+)""", self.experiment_text, re.M)
        return m.group(1) if m else str(self.experiment["commit"])


# The repository's node configuration: the planner's default view space and its profiles'.
CONFIG_DIR = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                           "..", "..", "..", "..", "..", "config"))


def default_config_dir():
    """Where the nodes' YAML is read from: $MAPNBV_CONFIG_DIR (make_report.py --config-dir),
    else this repository's config/."""
    return os.environ.get("MAPNBV_CONFIG_DIR") or CONFIG_DIR


def planner_view_space(config_dir=None, profile=None):
    """The candidates type of config_dir/planner.yaml, or of a profile's planner.yaml where it
    sets one; "paper" when neither says (the planner's built-in default)."""
    import yaml
    config_dir = config_dir or default_config_dir()
    for path in ([os.path.join(config_dir, "profiles", profile, "planner.yaml")] if profile else []) + \
            [os.path.join(config_dir, "planner.yaml")]:
        try:
            with open(path) as f:
                doc = yaml.safe_load(f) or {}
        except (OSError, yaml.YAMLError):
            continue
        t = ((doc.get("planner") or {}).get("candidates") or {}).get("type")
        if t:
            return t
    return "paper"


def strategy_view_spaces(experiment, config_dir=None):
    """{strategy name: the view space whose ceiling bounds it, or None when the ceiling tool does
    not know it}, from experiment.yaml's strategies (type, name, view_space, profile, frontier);
    a strategy without its own view space plans on the planner's (planner_view_space: this
    repository's config or --config-dir: a report of results made before a change of the default
    needs the config of their commit)."""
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
            out[name] = (entry.get("view_space") or {}).get("type") or \
                planner_view_space(config_dir, entry.get("profile"))
    return out


def _path_tail(path, parts=2):
    """The last `parts` components of a path ("procedural/airplane_000.obj")."""
    return "/".join(os.path.normpath(str(path)).replace("\\", "/").split("/")[-parts:])


def ceiling_table(res):
    """{(object id, view space): ceiling} via experiment.yaml's objects_resolved (mesh -> id).
    A mesh matches by its path, or else by its last two components when those name one object
    only: ceilings computed in another checkout (another root) still join."""
    meshes, tails = {}, defaultdict(set)
    for o in (res.experiment or {}).get("objects_resolved") or []:
        if isinstance(o, dict) and "mesh" in o and "id" in o:
            meshes[o["mesh"]] = o["id"]
            tails[_path_tail(o["mesh"])].add(o["id"])
    out = {}
    for r in res.ceilings or []:
        oid = meshes.get(r["mesh"])
        if oid is None and len(tails.get(_path_tail(r["mesh"]), ())) == 1:
            oid = next(iter(tails[_path_tail(r["mesh"])]))
        if oid is not None:
            out[(oid, r["view_space"])] = r["ceiling"]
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



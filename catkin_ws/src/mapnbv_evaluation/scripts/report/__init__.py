"""MAP-NBV benchmark report: a results folder (rounds.csv, runs.csv, experiment.yaml,
ceilings.csv) -> REPORT.md plus PNG figures.  scripts/make_report.py is the command line.

Modules: tables (input and validation), stats (aggregation, formatting), metrics (per-mission
series, area under coverage against distance, distance to the ceiling), claims (paper numbers,
verdicts, paired bootstrap comparisons), figures, sections (sections 1-6), analysis (source
stamp, metrics that separate strategies, paired comparisons), document (Report, make_report).
"""

from .claims import *  # noqa: F401,F403
from .document import Report, make_report  # noqa: F401
from .figures import *  # noqa: F401,F403
from .metrics import *  # noqa: F401,F403
from .stats import *  # noqa: F401,F403
from .tables import *  # noqa: F401,F403
from .tables import _parse_cell  # noqa: F401

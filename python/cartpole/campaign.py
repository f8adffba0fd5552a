"""Campaigns from Python (docs/python.md, "Campaigns"): the `cartpole campaign` of a campaign file,
and a campaign directory read back as numpy columns.

    result = cartpole.campaign.run("campaigns/track_starts.yaml", "out/track_starts", workers=2)
    result.runs["metric.theta_rms"], result.summary["base"]["pass_rate"], result.show(3)

A campaign directory is read through the same checks as `cartpole campaign show` (the database's
tables, its plan and its rows are verified before anything is returned).
"""

import os

import numpy as np

from . import _cartpole


class Campaign:
    """A campaign directory read back (load()): runs (dict of numpy columns), summary (dict),
    name, file, show(i), to_pandas()."""

    def __init__(self, directory, loaded):
        self.directory = directory
        self.name = loaded["name"]
        self.file = loaded["file"]
        self.summary = loaded["summary"]
        self.runs = _columns(loaded["rows"])
        self.isolation = None  # run() sets the workers it ran: "thread" or "process"

    def __len__(self):
        return len(self.runs.get("run_index", ()))

    def show(self, index, compare=False):
        """Run `index`'s fully resolved scenario as YAML text (`cartpole campaign show --run`);
        save it and `cartpole run` (or cartpole.compile) reproduces the run."""
        return _cartpole._campaign_show(self.directory, int(index), bool(compare))

    def to_pandas(self):
        """The runs table as a pandas.DataFrame (needs pandas, which cartpole does not)."""
        try:
            import pandas
        except ImportError as missing:
            raise ImportError("Campaign.to_pandas needs pandas (Debian: python3-pandas); runs has the same columns "
                              "as numpy arrays") from missing
        return pandas.DataFrame(self.runs)

    def __repr__(self):
        return f"<cartpole.campaign.Campaign {self.name!r}: {len(self)} runs in {self.directory}>"


def _number_or_text(values):
    try:
        return np.array([float(v) for v in values], dtype=np.float64)
    except ValueError:
        return np.array(values, dtype=object)


def _columns(rows):
    if not rows:
        return {}
    columns = {}
    for name in rows[0]:
        values = [row[name] for row in rows]
        if name.startswith("metric."):
            columns[name] = np.array([np.nan if v is None else v for v in values], dtype=np.float64)
        elif name.startswith("vary."):
            columns[name] = _number_or_text(values)  # an axis value is YAML text: a number, or a choice's text
        elif name in ("run_index", "seed"):
            columns[name] = np.array(values, dtype=np.int64 if name == "run_index" else np.uint64)
        elif name == "passed":
            columns[name] = np.array(values, dtype=np.bool_)
        elif name == "wall_time_s":
            columns[name] = np.array(values, dtype=np.float64)
        else:
            columns[name] = np.array(values, dtype=object)
    return columns


def load(directory):
    """The campaign in `directory` (the output of `cartpole campaign --out`): a Campaign.
    Raises cartpole.Error for a directory that holds no campaign or a damaged database."""
    return Campaign(str(directory), _cartpole._campaign_load(str(directory)))


def run(file, out, workers=None, keep_telemetry="failures", isolation=None, executable=None):
    """Runs (or resumes) the campaign `file` into the directory `out`, as `cartpole campaign FILE
    --out OUT` does (campaign.sqlite, summary.json; no report.html), and returns load(out), whose
    `isolation` says which workers ran.
    workers: how many (default: the machine's cores). keep_telemetry: "none", "failures" or "all".
    isolation: "thread" (Python controllers named by the scenarios take turns on the GIL),
    "process" (each worker a `cartpole` process: parallel, and a crashing controller ends its run
    as "crashed"), or None: process when a controller is a plugin or python and a cartpole
    executable is known, else thread. executable: the `cartpole` command the processes run
    (default: the environment variable CARTPOLE_EXECUTABLE); isolation="process" without one
    raises cartpole.Error."""
    workers = 0 if workers is None else int(workers)
    if workers < 0:
        raise ValueError(f"campaign.run: workers must be a positive number, got {workers}")
    if isolation not in (None, "thread", "process"):
        raise ValueError(f"campaign.run: isolation must be 'thread', 'process' or None, got {isolation!r}")
    if executable is None:
        executable = os.environ.get("CARTPOLE_EXECUTABLE", "")
    report = _cartpole._campaign_run(str(file), str(out), workers, str(keep_telemetry), isolation or "",
                                     str(executable))
    result = load(out)
    result.isolation = report["isolation"]
    return result
